// Skeleton + surface change of every mask of the sample study's true tumor index (time
// point 1 against 2). Run: build/Testing/Benchmarks/tv_change_benchmark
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

} // namespace

BENCHMARK(BM_SkeletonAndChange)->Arg(0)->Arg(1)->Arg(2)->ArgName("mask")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
