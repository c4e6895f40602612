// The ray-casting pass alone on the sample T1 (Colin27), 512x512, t1-skin, 0.5 mm, the four
// views of the peer benchmark in turn (one frame per iteration), 2 threads, cached structures
// warm: frame time unshaded and Blinn-Phong, per brick size (empty-space leaping), Blinn-Phong
// with a semi-transparent TF (the peer benchmark's second TF), and unshaded with it (the march
// and classification alone); and what a TF
// change costs the empty-space structures; what a new volume and each frame cost Blinn-Phong's
// normals. Run:
//   build/Testing/Benchmarks/tv_raycast_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "IO/NiftiIO.h"
#include "Rendering/FramingCamera.h"
#include "Rendering/VolumeRenderer.h"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace tv;

namespace {

const ImageF& colin() {
  static const ImageF t1 = readNiftiFloat(TUMORVIS_CH2_PATH);
  return t1;
}

/// The same voxels as 16-bit integers (Colin27's are whole numbers 0..255): half the bytes.
const Image<std::uint16_t>& colin16() {
  static const Image<std::uint16_t> t1 = [] {
    Image<std::uint16_t> out(colin().geometry, 0);
    for (std::size_t n = 0; n < out.voxels.size(); ++n) out.voxels[n] = std::uint16_t(std::lround(colin().voxels[n]));
    return out;
  }();
  return t1;
}

/// The semi-transparent TF: t1-skin's colours, opacity a ramp from 0 at 30 % of the
/// volume's range to 0.6 at its top (0..255 on Colin27), where early termination helps less.
TransferFunction semiTransparent() {
  TransferFunction tf = TransferFunction::load("t1-skin");
  tf.opacity = {{0, 0.0}, {0.3 * 255, 0.0}, {255, 0.6}};
  return tf;
}

enum class Opacity { Skin, Transparent, SemiTransparent };

template <typename T>
void frames(benchmark::State& state, const Image<T>& t1, IlluminationModel model, Opacity opacity = Opacity::Skin) {
  const Geometry& g = t1.geometry;
  RenderRequest r;
  r.volume = &t1;
  r.transferFunction = TransferFunction::load("t1-skin");
  if (opacity == Opacity::Transparent) r.transferFunction.opacity = {{0, 0.0}, {255, 0.0}};
  if (opacity == Opacity::SemiTransparent) r.transferFunction = semiTransparent();
  r.model = model;
  r.width = r.height = 512;
  r.threads = 2;
  r.rayCast.stepMm = 0.5;
  r.rayCast.earlyTerminationOpacity = 0.99;
  r.rayCast.brickSize = int(state.range(0));
  const double views[4][2] = {{0, 0}, {60, 15}, {150, -10}, {240, 30}};
  EffectGraph graph;
  renderVolume(r, graph); // builds the cached structures
  std::uint64_t samples = 0, frame = 0;
  for (auto _ : state) { // one frame per iteration, the views in turn
    const auto& v = views[frame++ % 4];
    r.camera = framingCamera(g, v[0], v[1]);
    samples += renderVolume(r, graph).samples;
  }
  state.counters["samples"] = double(samples) / double(frame);
}

void Unshaded(benchmark::State& state) { frames(state, colin(), IlluminationModel::None); }
void BlinnPhong(benchmark::State& state) { frames(state, colin(), IlluminationModel::Phong); }
/// Every brick empty: the per-frame cost without samples (rays, leaving the box, the image).
void Transparent(benchmark::State& state) { frames(state, colin(), IlluminationModel::None, Opacity::Transparent); }
/// The semi-transparent TF: rays run deep before they terminate.
void BlinnPhongSemiTransparent(benchmark::State& state) { frames(state, colin(), IlluminationModel::Phong, Opacity::SemiTransparent); }
/// The same unshaded: what the march and classification cost without the shading.
void UnshadedSemiTransparent(benchmark::State& state) { frames(state, colin(), IlluminationModel::None, Opacity::SemiTransparent); }
void Unshaded16(benchmark::State& state) { frames(state, colin16(), IlluminationModel::None); }
void BlinnPhong16(benchmark::State& state) { frames(state, colin16(), IlluminationModel::Phong); }

/// What a TF change costs the empty-space structures: brick distances (bricks of 4), the reach and cell bits.
void BrickClasses(benchmark::State& state) {
  const TransferFunctionTable table = TransferFunctionTable::build(TransferFunction::load("t1-skin"), 0, 255);
  const BrickMinMax bricks = BrickMinMax::build(colin(), 4);
  for (auto _ : state) benchmark::DoNotOptimize(classifyBricks(bricks, table));
}
/// The ray caster's reach through visible bricks (bricks of 4), from the classes.
void BrickReach(benchmark::State& state) {
  const TransferFunctionTable table = TransferFunctionTable::build(TransferFunction::load("t1-skin"), 0, 255);
  const BrickMinMax bricks = BrickMinMax::build(colin(), 4);
  const std::vector<std::uint8_t> classes = classifyBricks(bricks, table);
  for (auto _ : state) benchmark::DoNotOptimize(visibleReach(bricks, classes));
}
void CellBits(benchmark::State& state) {
  const TransferFunctionTable table = TransferFunctionTable::build(TransferFunction::load("t1-skin"), 0, 255);
  // As the effect graph builds them: after the brick classes, whose empty bricks are skipped.
  const BrickMinMax bricks = BrickMinMax::build(colin(), 4);
  const std::vector<std::uint8_t> classes = classifyBricks(bricks, table);
  const BrickLookup lookup(&bricks, &classes);
  for (auto _ : state) benchmark::DoNotOptimize(CellOccupancy::build(colin(), table, &lookup));
}

} // namespace

/// What a new volume costs ray-cast Blinn-Phong: the normal volume (a TF change keeps it), and
/// what every frame costs: the shading table of all normal codes.
void NormalVolumeBuild(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(NormalVolume::build(colin()));
}
void ShadingTableBuild(benchmark::State& state) {
  const Camera camera = Camera::orbit(glm::dvec3(0.0), 500, 60, 15, 30.0);
  for (auto _ : state)
    benchmark::DoNotOptimize(ShadingTable::build(worldLights({RenderLight{}}, camera), glm::vec3(-camera.forward()), BlinnPhongSettings{}));
}

BENCHMARK(NormalVolumeBuild)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(ShadingTableBuild)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BrickClasses)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BrickReach)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(CellBits)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Unshaded)->Arg(2)->Arg(3)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BlinnPhong)->Arg(2)->Arg(3)->Arg(4)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BlinnPhongSemiTransparent)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(UnshadedSemiTransparent)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Transparent)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(Unshaded16)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BlinnPhong16)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
