#!/usr/bin/env bash
# Command 2 of the README: install, build and run the whole test suite, then the loader
# tests again under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
(cd build && ctest --output-on-failure --timeout 900 -j "$(nproc)")
if [ "${TUMORVIS_SKIP_SANITIZERS:-0}" != "1" ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTUMORVIS_SANITIZE=ON \
        -DTUMORVIS_BUILD_BENCHMARKS=OFF >/dev/null
  cmake --build build-asan --parallel "$(nproc)" --target tv_io_tests tv_core_tests tv_cli_tests
  # The loaders' unit tests, and the bad-input CLI tests through the sanitized tumorvis binary
  # (the crafted inputs of issue 14: NaN geometry, truncated NIfTI, absurd DICOM sizes, bad numbers).
  (cd build-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
     ctest --output-on-failure -j "$(nproc)" \
       -R '^(DicomLoading|BadInput|CorruptNifti|CorruptDicom|Nifti|PetSuv|Geometry|RigidTransform|Resampling|DicomUid|CliNumbers|CliTransferFunctions|CliStats|CliGeometry|CliInfo|CliRegister|CliSkeleton|CliErrors)\.')
fi
