// The tumor context view (issue 20's goal: a full frame at 548x446 in <= 150 ms and <= 3x a
// Blinn-Phong frame of the same size) on the Colin27 T1 with the t1-brain preset, as the
// workstation opens a study: a T1+T2 tumor ball of 20 mm radius with a PET core at the
// volume's centre, restricted to the brain (Colin27's ch2bet, brain:1) or with the scalp
// (brain:0), 0.5 mm steps, four orbit views in turn. Beside it, in the same process, the
// ray caster's Blinn-Phong frame of the same volume, TF, camera, size and step, and the ratio
// of the two measured frame by frame (one context frame, one Blinn-Phong frame, alternating,
// so a change in the machine's load hits both).
// The CPU column is the whole process's (both threads): on a loaded machine, half of it is what
// the real time would be on two idle cores.
// Run: build/Testing/Benchmarks/tv_context_view_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "Comparison/TumorComparison.h"
#include "Comparison/TumorViewRenderer.h"
#include "IO/NiftiIO.h"
#include "Rendering/VolumeRenderer.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <memory>

using namespace tv;

namespace {

constexpr int kWidth = 548, kHeight = 446;

/// The module loaded with the T1, the tumor ball and the brain mask.
struct Scene {
  TumorComparison module;
  Scene() {
    ImageF t1 = readNiftiFloat(TUMORVIS_CH2_PATH);
    const Geometry g = t1.geometry;
    const glm::dvec3 centre = g.indexToWorld(glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) * 0.5);
    ImageU8 index(g, 0);
    for (std::size_t k = 0; k < g.size[2]; ++k)
      for (std::size_t j = 0; j < g.size[1]; ++j)
        for (std::size_t i = 0; i < g.size[0]; ++i) {
          const double d = glm::length(g.indexToWorld(glm::dvec3(double(i), double(j), double(k))) - centre);
          index.at(i, j, k) = d < 10 ? 7 : d < 20 ? 3 : 0;
        }
    const ImageF bet = readNiftiFloat(TUMORVIS_CH2BET_PATH);
    ImageU8 brain(g, 0);
    for (std::size_t n = 0; n < brain.voxels.size(); ++n) brain.voxels[n] = bet.voxels[n] > 0 ? 1 : 0;
    module.load(std::move(t1), std::move(index));
    module.setBrainMask(brain);
  }
  /// The context view's request for view `frame` (the views in turn).
  ContextViewRequest request(bool inBrain, std::uint64_t frame) {
    static const double views[4][2] = {{30, 15}, {100, 5}, {200, -10}, {300, 25}};
    module.setContextInBrain(inBrain);
    module.setOrbit(views[frame % 4][0], views[frame % 4][1]);
    return module.contextViewRequest(kWidth, kHeight);
  }
};

Scene& scene() {
  static Scene s;
  return s;
}

/// The ray caster's Blinn-Phong request for the same volume, TF, camera, size and step.
RenderRequest blinnPhong(const ContextViewRequest& c) {
  RenderRequest r;
  r.volume = c.context;
  r.transferFunction = c.contextTf;
  r.camera = c.camera;
  r.model = IlluminationModel::Phong;
  r.phong = c.phong;
  r.width = c.width;
  r.height = c.height;
  r.rayCast.stepMm = c.stepMm;
  return r;
}

double milliseconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

void ContextView(benchmark::State& state) {
  const bool inBrain = state.range(0) != 0;
  EffectGraph graph;
  renderContextView(scene().request(inBrain, 0), graph); // builds the cached structures
  std::uint64_t frame = 0;
  for (auto _ : state) benchmark::DoNotOptimize(renderContextView(scene().request(inBrain, frame++), graph).color.data());
}

void BlinnPhongSameFrame(benchmark::State& state) {
  const bool inBrain = state.range(0) != 0;
  EffectGraph graph;
  renderVolume(blinnPhong(scene().request(inBrain, 0)), graph);
  std::uint64_t frame = 0;
  for (auto _ : state) benchmark::DoNotOptimize(renderVolume(blinnPhong(scene().request(inBrain, frame++)), graph).color.data());
}

/// One context frame and one Blinn-Phong frame per iteration; the time reported is the
/// context frame's, the counter `ratio` the context / Blinn-Phong time over the iterations.
void ContextOverBlinnPhong(benchmark::State& state) {
  const bool inBrain = state.range(0) != 0;
  EffectGraph contextGraph, phongGraph;
  renderContextView(scene().request(inBrain, 0), contextGraph);
  renderVolume(blinnPhong(scene().request(inBrain, 0)), phongGraph);
  std::uint64_t frame = 0;
  double context = 0, phong = 0;
  for (auto _ : state) {
    const ContextViewRequest request = scene().request(inBrain, frame++);
    auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(renderContextView(request, contextGraph).color.data());
    const double ms = milliseconds(start);
    start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(renderVolume(blinnPhong(request), phongGraph).color.data());
    phong += milliseconds(start);
    context += ms;
    state.SetIterationTime(ms / 1000.0);
  }
  state.counters["ratio"] = context / phong;
  state.counters["phong_ms"] = phong / double(frame);
}

} // namespace

BENCHMARK(ContextView)->ArgNames({"brain"})->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(8);
BENCHMARK(BlinnPhongSameFrame)->ArgNames({"brain"})->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime()->Iterations(8);
BENCHMARK(ContextOverBlinnPhong)->ArgNames({"brain"})->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(8);
BENCHMARK_MAIN();
