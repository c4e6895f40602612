// Skeleton + surface change of every mask of the sample study's true tumor index (time
// point 1 against 2), and the frame time of the change closeup (issue 15) at the closeup's
// size: idle (384 x 384, the size `tumorvis compare` renders) and while dragging (half size,
// what the workstation's views render during a drag), of the mask that changed most, with
// the closeup's default camera and lens. Run: build/Testing/Benchmarks/tv_change_benchmark
#include "Comparison/TumorComparison.h"
#include "IO/NiftiIO.h"
#include "SampleStudyGenerator.h"
#include "Tumor/SurfaceChange.h"

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

using namespace tv;

namespace {

const ImageU8& index() {
  static const ImageU8 i = [] {
    char pattern[] = "/tmp/tumorvis-bench-XXXXXX";
    const std::string root = std::string(mkdtemp(pattern)) + "/study";
    sample::generateSampleStudy(root, {TUMORVIS_CH2_PATH});
    ImageU8 loaded = readNiftiMask(root + "/truth/index_reference.nii.gz");
    std::filesystem::remove_all(std::filesystem::path(root).parent_path());
    return loaded;
  }();
  return i;
}

void BM_SkeletonAndChange(benchmark::State& state) {
  const int kind = int(state.range(0));
  const ImageU8& i = index();
  ImageU8 before(i.geometry, 0), after(i.geometry, 0);
  for (std::size_t n = 0; n < i.voxels.size(); ++n) {
    before.voxels[n] = (i.voxels[n] >> kind) & 1;
    after.voxels[n] = (i.voxels[n] >> (kind + 3)) & 1;
  }
  std::size_t vectors = 0;
  for (auto _ : state) vectors = computeSurfaceChange(before, after).vectors.size();
  state.counters["vectors"] = double(vectors);
}

/// The module on the true index (a blank context: the change closeup does not read it),
/// its change surface built once.
TumorComparison& module() {
  static TumorComparison* m = [] {
    auto* created = new TumorComparison;
    created->load(ImageF(index().geometry, 0.f), index());
    created->changeSurface();
    return created;
  }();
  return *m;
}

void BM_ChangeCloseupFrame(benchmark::State& state) {
  const int size = int(state.range(0));
  TumorComparison& m = module();
  m.setChangeOptions(state.range(1) != 0, m.state().changeHeightMap, m.state().changeExaggeration, m.state().changeSkeleton);
  std::size_t arrows = 0;
  for (auto _ : state) arrows = m.renderChange(size, size).arrowsDrawn;
  state.counters["triangles"] = double(m.changeSurface()->triangles.size());
  state.counters["arrows"] = double(arrows);
}

void BM_ChangeSurfaceBuild(benchmark::State& state) {
  const ImageU8& i = index();
  const int mask = largestChangeMask(i);
  for (auto _ : state) benchmark::DoNotOptimize(buildChangeSurface(i, mask, 0, 1).triangles.size());
}

} // namespace

BENCHMARK(BM_ChangeCloseupFrame)->Args({384, 0})->Args({192, 0})->Args({384, 1})->ArgNames({"size", "arrows"})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ChangeSurfaceBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkeletonAndChange)->Arg(0)->Arg(1)->Arg(2)->ArgName("mask")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
