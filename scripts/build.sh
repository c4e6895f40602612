#!/usr/bin/env bash
# Configures and builds Tumorvis (Release) into build/ (or $TUMORVIS_BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${TUMORVIS_BUILD_DIR:-build}"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$build" --parallel "$(nproc)"
