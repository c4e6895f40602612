// One 2D view update as the workstation does it while scrolling: the Colin27 T1 resliced
// along patient axes (linear), a tumor index overlaid (nearest), the lens circle; at 512
// pixels on the longer side and at the T1's own 1 mm spacing; with a PET (2 mm grid, through
// a rigid transform) fused over it; and the tumor context view restricted to the brain mask
// (Colin27's ch2bet) with the t1-brain preset.
// Run: build/Testing/Benchmarks/tv_slice_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "Comparison/SliceImage.h"
#include "Comparison/TumorComparison.h"
#include "IO/NiftiIO.h"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace tv;

namespace {

struct Scene {
  ImageF t1 = readNiftiFloat(TUMORVIS_CH2_PATH);
  ImageU8 index;
  ImageF pet;
  RigidTransform toPet;
  glm::dvec3 centre{0.0};
  Scene() {
    const Geometry& g = t1.geometry;
    index = ImageU8(g, 0);
    centre = g.centre();
    // A T1+T2 ball of 20 mm radius with a PET core, so the overlay path is exercised.
    for (std::size_t k = 0; k < g.size[2]; ++k)
      for (std::size_t j = 0; j < g.size[1]; ++j)
        for (std::size_t i = 0; i < g.size[0]; ++i) {
          const double d = glm::length(g.indexToWorld(glm::dvec3(double(i), double(j), double(k))) - centre);
          index.at(i, j, k) = d < 10 ? 7 : d < 20 ? 3 : 0;
        }
    // A PET on its own 2 mm grid, rotated 5 degrees and shifted as a registration leaves it:
    // a hot ball in a warm background (SUV).
    Geometry pg = g;
    pg.spacing = g.spacing * 2.0;
    pg.size = {g.size[0] / 2, g.size[1] / 2, g.size[2] / 2};
    pet = ImageF(pg, 0.f);
    for (std::size_t k = 0; k < pg.size[2]; ++k)
      for (std::size_t j = 0; j < pg.size[1]; ++j)
        for (std::size_t i = 0; i < pg.size[0]; ++i) {
          const double d = glm::length(pg.indexToWorld(glm::dvec3(double(i), double(j), double(k))) - centre);
          pet.at(i, j, k) = float(1.0 + 5.0 * std::exp(-d * d / 200.0));
        }
    toPet = RigidTransform::fromEuler(glm::dvec3(0, 0, glm::radians(5.0)), centre, glm::dvec3(2, -3, 1));
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

void BM_SliceViewUpdate(benchmark::State& state) {
  const Scene& s = scene();
  SliceRequest r;
  r.background = &s.t1;
  r.index = &s.index;
  r.axis = SliceAxis(state.range(0));
  r.longSide = int(state.range(1));
  r.windowLo = 0;
  r.windowHi = 255;
  r.lensCentre = s.centre;
  r.lensRadiusMm = 25;
  int slice = 0;
  for (auto _ : state) {
    // A new plane every frame, as while scrolling.
    r.through = s.centre;
    r.through[int(r.axis)] += double(slice++ % 21 - 10);
    const SliceResult result = renderSlice(r);
    benchmark::DoNotOptimize(result.image.rgb.data());
    state.counters["pixels"] = double(result.grid.width * result.grid.height);
  }
}
BENCHMARK(BM_SliceViewUpdate)
    ->ArgNames({"axis", "long_side"})
    ->Args({2, 512})
    ->Args({1, 512})
    ->Args({0, 512})
    ->Args({2, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The same with the PET fused over the T1 (a second reslice through its transform, the hot map).
void BM_FusedSliceViewUpdate(benchmark::State& state) {
  const Scene& s = scene();
  SliceRequest r;
  r.background = &s.t1;
  r.index = &s.index;
  r.fusion = &s.pet;
  r.fusionTransform = s.toPet;
  r.fusionLo = 0;
  r.fusionHi = 6;
  r.axis = SliceAxis(state.range(0));
  r.longSide = int(state.range(1));
  r.windowLo = 0;
  r.windowHi = 255;
  r.lensCentre = s.centre;
  r.lensRadiusMm = 25;
  int slice = 0;
  for (auto _ : state) {
    r.through = s.centre;
    r.through[int(r.axis)] += double(slice++ % 21 - 10);
    const SliceResult result = renderSlice(r);
    benchmark::DoNotOptimize(result.image.rgb.data());
  }
}
BENCHMARK(BM_FusedSliceViewUpdate)
    ->ArgNames({"axis", "long_side"})
    ->Args({2, 512})
    ->Args({1, 512})
    ->Args({0, 512})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

/// The tumor context view at 512 x 512 (0.5 mm steps) with the context restricted to the brain
/// mask and the t1-brain preset, orbiting (the caches built once, before timing).
void BM_ContextViewBrain(benchmark::State& state) {
  const Scene& s = scene();
  static TumorComparison module;
  static bool loaded = false;
  if (!loaded) {
    module.load(s.t1, s.index);
    const ImageF bet = readNiftiFloat(TUMORVIS_CH2BET_PATH);
    ImageU8 brain(s.t1.geometry, 0);
    for (std::size_t n = 0; n < brain.voxels.size(); ++n) brain.voxels[n] = bet.voxels[n] > 0 ? 1 : 0;
    module.setBrainMask(brain);
    loaded = true;
  }
  module.setContextInBrain(state.range(0) != 0);
  module.renderContextView(512, 512); // caches
  double azimuth = 30;
  for (auto _ : state) {
    module.setOrbit(azimuth, module.state().elevationDeg);
    azimuth += 5;
    const RenderResult result = module.renderContextView(512, 512);
    benchmark::DoNotOptimize(result.color.data());
  }
}
BENCHMARK(BM_ContextViewBrain)->ArgNames({"brain"})->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(5);

} // namespace

BENCHMARK_MAIN();
