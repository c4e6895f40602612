// tumorvis sample-data OUTDIR [--t1 CH2.nii.gz [--brain CH2BET.nii.gz]] [--seed N]
#include "Arguments.h"
#include "Commands.h"
#include "TerminalProgress.h"

#include "SampleStudyGenerator.h"

#include <cstdio>

namespace tv::cli {

int runSampleData(int argc, char** argv) {
  Arguments args(argc, argv, 2, {"--t1", "--brain", "--seed"}, {});
  if (args.positional().size() != 1) throw UsageError{"sample-data takes one OUTDIR"};
  sample::SampleStudyOptions options;
  options.t1Path = args.value("--t1").value_or(TUMORVIS_CH2_PATH);
  options.seed = std::uint64_t(args.integer("--seed", 0, 0, 1000000));
  // Another T1 has no brain of its own unless one is given.
  options.brainPath = args.value("--brain").value_or(args.value("--t1") ? "" : TUMORVIS_CH2BET_PATH);
  TerminalProgress progress;
  sample::generateSampleStudy(args.positional()[0], options, progress);
  std::printf("sample study written to %s\n", args.positional()[0].c_str());
  return 0;
}

} // namespace tv::cli
