// Minimum-volume ellipsoids of every component of the sample study's true tumor index:
// the whole job, and Khachiyan on hull vertices against all voxel corners, with and
// without away steps. Run: build/Testing/Benchmarks/tv_ellipsoid_benchmark
#include "Core/Image.h"
#include "IO/NiftiIO.h"
#include "SampleStudyGenerator.h"
#include "Tumor/Components.h"
#include "Tumor/MinimumVolumeEllipsoid.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>

using namespace tv;

namespace {

struct Fixture {
  Geometry geometry;
  std::vector<Component> components; ///< of all six masks
  Fixture() {
    char pattern[] = "/tmp/tumorvis-bench-XXXXXX";
    const std::string root = std::string(mkdtemp(pattern)) + "/study";
    sample::generateSampleStudy(root, {TUMORVIS_CH2_PATH});
    const ImageU8 index = readNiftiMask(root + "/truth/index_reference.nii.gz");
    geometry = index.geometry;
    for (int bit = 0; bit < 6; ++bit) {
      ImageU8 mask(index.geometry, 0);
      for (std::size_t n = 0; n < mask.voxels.size(); ++n) mask.voxels[n] = (index.voxels[n] >> bit) & 1;
      for (auto& c : connectedComponents(mask)) components.push_back(std::move(c));
    }
    std::filesystem::remove_all(std::filesystem::path(root).parent_path());
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void run(benchmark::State& state, bool hull, bool away) {
  const Fixture& f = fixture();
  MveeSettings s;
  s.tolerance = 1e-4;
  s.hullReduction = hull;
  s.awaySteps = away;
  double points = 0, iterations = 0;
  for (auto _ : state) {
    points = iterations = 0;
    for (const Component& c : f.components) {
      const Ellipsoid e = componentEllipsoid(c.voxels, f.geometry, s);
      benchmark::DoNotOptimize(e.volumeMm3);
      points += double(e.points);
      iterations += e.iterations;
    }
  }
  state.counters["components"] = double(f.components.size());
  state.counters["points"] = points;
  state.counters["iterations"] = iterations;
}

void BM_EllipsoidsHullAway(benchmark::State& s) { run(s, true, true); }
void BM_EllipsoidsHullPlain(benchmark::State& s) { run(s, true, false); }
void BM_EllipsoidsAllCornersAway(benchmark::State& s) { run(s, false, true); }
void BM_EllipsoidsAllCornersPlain(benchmark::State& s) { run(s, false, false); }

} // namespace

BENCHMARK(BM_EllipsoidsHullAway)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EllipsoidsHullPlain)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EllipsoidsAllCornersAway)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EllipsoidsAllCornersPlain)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();
