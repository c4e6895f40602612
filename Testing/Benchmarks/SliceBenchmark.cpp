// One 2D view update as the workstation does it while scrolling: the Colin27 T1 resliced
// along patient axes (linear), a tumor index overlaid (nearest), the lens circle; at 512
// pixels on the longer side and at the T1's own 1 mm spacing.
// Run: build/Testing/Benchmarks/tv_slice_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include "Comparison/SliceImage.h"
#include "IO/NiftiIO.h"

#include <benchmark/benchmark.h>

using namespace tv;

namespace {

struct Scene {
  ImageF t1 = readNiftiFloat(TUMORVIS_CH2_PATH);
  ImageU8 index;
  glm::dvec3 centre{0.0};
  Scene() {
    const Geometry& g = t1.geometry;
    index = ImageU8(g, 0);
    centre = g.indexToWorld(glm::dvec3(g.size[0] - 1, g.size[1] - 1, g.size[2] - 1) * 0.5);
    // A T1+T2 ball of 20 mm radius with a PET core, so the overlay path is exercised.
    for (std::size_t k = 0; k < g.size[2]; ++k)
      for (std::size_t j = 0; j < g.size[1]; ++j)
        for (std::size_t i = 0; i < g.size[0]; ++i) {
          const double d = glm::length(g.indexToWorld(glm::dvec3(double(i), double(j), double(k))) - centre);
          index.at(i, j, k) = d < 10 ? 7 : d < 20 ? 3 : 0;
        }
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

} // namespace

BENCHMARK_MAIN();
