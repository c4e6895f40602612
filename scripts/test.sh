#!/usr/bin/env bash
# Command 2 of the README: install, build and run the whole test suite, then the Logic unit tests
# and the bad-input CLI tests again under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure --timeout 900 -j "$(nproc)")
if [ "${TUMORVIS_SKIP_SANITIZERS:-0}" != "1" ]; then
  # The suite again under AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer), picked
  # by value within the CI budget (docs/notes/rel.md): every unit-test binary of Logic whose code
  # indexes memory by hand - loaders, segmentation readers, tumor index, skeleton, ellipsoids and
  # qhull, the ray caster and the illumination volumes, the patient slicer - and the bad-input,
  # cancel and message CLI tests through the sanitized tumorvis. Left out: the registration tests
  # (ITK's optimizer, minutes under ASan), the GUI tests (the Qt tree: about 50 more sanitized
  # objects, and Mesa's own leaks), every test that generates the sample study first (the
  # sample-data tests, SampleStudyIndex, the two module sessions, the Cli/CliSeg/CliSlice/
  # CliStudyImport/CliCompare suites), AccuracyBench (a benchmark: minutes without sanitizers), and
  # the tests whose executables this build does not make (PACS, Python, the installed tree).
  # -O1 -g1: building is most of this step's time, and -O1 keeps ASan's reports exact.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTUMORVIS_SANITIZE=ON \
        -DTUMORVIS_BUILD_BENCHMARKS=OFF -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" >/dev/null
  cmake --build build-asan --parallel "$(nproc)" --target tv_io_tests tv_core_tests tv_cli_tests tv_tumor_tests \
        tv_rendering_tests tv_comparison_tests
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure --timeout 900 -j "$(nproc)" \
       -E '_NOT_BUILT$|_under_Xvfb$|^Logic_includes|^Installed_tree|^Pacs|^Python_|^(CliCompare|CliCompareChange|Cli|CliStudyImport|CliSeg|CliSlice|SampleStudyIndex|TumorComparisonModule|IlluminationLabModule|AccuracyBench)\.|^CliOutputs\.Sample_data_regenerates')
fi
