#!/usr/bin/env bash
# Command 2 of the README: install, build and run the whole test suite, then the whole suite
# again under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure --timeout 900 -j "$(nproc)")
if [ "${TUMORVIS_SKIP_SANITIZERS:-0}" != "1" ]; then
  # The whole suite again under AddressSanitizer + UndefinedBehaviorSanitizer (+ LeakSanitizer),
  # gcc, every test binary of the build (docs/notes/sanitizers.md): Logic's unit tests, the
  # sample-data, registration, GUI (offscreen Qt) and PACS tests, and the CLI suites through the
  # sanitized tumorvis and tumorvis-workstation. The sample study is generated once, by the
  # sanitized tumorvis (CTest fixture SampleStudy_generated_once), and copied by every suite that
  # starts from it. Left out: AccuracyBench (a benchmark run as a test) and SampleStudyIndex's
  # five registrations (past its 600 s limit under ASan on a loaded 2-core machine; the same
  # registerRigid runs sanitized in RigidRegistration, the same index build with the true
  # transforms in SampleStudyIndex.With_the_true_transforms...). The Python tests are not
  # in this build (a sanitized extension cannot load into an uninstrumented interpreter).
  # Leaks of Qt, fontconfig and the other system libraries at exit are suppressed by library
  # (cmake/lsan-suppressions.txt); none of ours. -O1 -g1: building is most of this step's time.
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTUMORVIS_SANITIZE=ON \
        -DTUMORVIS_BUILD_BENCHMARKS=OFF -DTUMORVIS_BUILD_PYTHON=OFF -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" >/dev/null
  # For the build too: test discovery runs each sanitized test binary (--gtest_list_tests).
  export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
         LSAN_OPTIONS="suppressions=$PWD/cmake/lsan-suppressions.txt:print_suppressions=0"
  cmake --build build-asan --parallel "$(nproc)"
  (cd build-asan && ctest --output-on-failure --timeout 900 -j "$(nproc)" \
       -E '^AccuracyBench\.|^SampleStudyIndex\.With_registered_transforms')
fi
if [ "${TUMORVIS_SKIP_FUZZ:-0}" != "1" ]; then
  # The fuzz targets' short run (Testing/Fuzz, libFuzzer + ASan + UBSan, clang): 3000 executions
  # per target on the synthetic seeds (and Debian's pydicom files), then every input that once
  # crashed or hung. Only the readers are built (TUMORVIS_FUZZ_SAMPLE_SEEDS=OFF): about a minute.
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DTUMORVIS_FUZZ=ON \
        -DTUMORVIS_FUZZ_SAMPLE_SEEDS=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only" >/dev/null
  cmake --build build-fuzz --parallel "$(nproc)" --target tv_fuzz_corpus tv_fuzz_dicom tv_fuzz_nifti tv_fuzz_json tv_fuzz_seg tv_fuzz_rtstruct
  (cd build-fuzz && ctest --output-on-failure --timeout 900 -j "$(nproc)")
fi
