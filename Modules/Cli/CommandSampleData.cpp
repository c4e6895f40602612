// tumorvis sample-data: `tumorvis sample-data --help` lists the options (declared below).
#include "Commands.h"
#include "TerminalProgress.h"

#include "SampleStudyGenerator.h"

#include <cstdio>

namespace tv::cli {

namespace {

struct SampleDataOptions {
  std::string folder;
  std::optional<std::string> t1, brain;
  std::uint64_t seed = 0;
};

void declare(CLI::App& command, SampleDataOptions& o) {
  addPositional(command, "OUTDIR", o.folder, "the study folder (regenerated only when it holds nothing but its study.json's files)");
  addInteger(command, "--seed", "N", o.seed, 0, 1000000, "another synthetic patient (0: the sample study, byte for byte)");
  addText(command, "--t1", "CH2.nii.gz", o.t1, "the reference T1 (default: Debian's Colin27)");
  addText(command, "--brain", "CH2BET.nii.gz", o.brain, "its brain mask (default: Colin27's, only with the default T1)");
}

int run(const SampleDataOptions& o) {
  sample::SampleStudyOptions options;
  options.t1Path = o.t1.value_or(TUMORVIS_CH2_PATH);
  options.seed = o.seed;
  // Another T1 has no brain of its own unless one is given.
  options.brainPath = o.brain.value_or(o.t1 ? "" : TUMORVIS_CH2BET_PATH);
  TerminalProgress progress;
  sample::generateSampleStudy(o.folder, options, progress);
  std::printf("sample study written to %s\n", o.folder.c_str());
  return 0;
}

} // namespace

void addSampleDataCommand(CommandTable& table) {
  table.add(table.top(), "sample-data", "write the two-time-point sample study (seed 0) or another synthetic patient", declare,
            run);
}

} // namespace tv::cli
