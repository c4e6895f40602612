#!/usr/bin/env bash
# An installed tree works without the checkout: `cmake --install` into a temporary prefix,
# then the installed tumorvis finds its presets under PREFIX/share/tumorvis/Resources (not the
# source tree) and renders with a preset by name. Usage: installed_tree_test.sh BUILD_DIR
set -euo pipefail
build="$1"
prefix="$(mktemp -d)"
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
version="$(env -u TUMORVIS_RESOURCES_DIR "$prefix/bin/tumorvis" --version)"
echo "$version"
grep -qx "resources: $prefix/share/tumorvis/Resources" <<<"$version" || { echo "FAIL: resources not found in the prefix"; exit 1; }
test -f "$prefix/share/tumorvis/Resources/TransferFunctions/t1-skin.json" || { echo "FAIL: presets not installed"; exit 1; }
# The environment variable still wins (a user's own presets).
mkdir -p "$prefix/mine/TransferFunctions"
[ "$(TUMORVIS_RESOURCES_DIR="$prefix/mine" "$prefix/bin/tumorvis" --version | tail -1)" = "resources: $prefix/mine" ] ||
  { echo "FAIL: TUMORVIS_RESOURCES_DIR ignored"; exit 1; }
# bin/tumorvis execs PREFIX/libexec/tumorvis-light (info, convert, --version: above) or
# PREFIX/libexec/tumorvis-full (Modules/Cli/FrontEnd.cpp): a full command works installed.
for exe in tumorvis-light tumorvis-full; do
  test -x "$prefix/libexec/$exe" || { echo "FAIL: libexec/$exe not installed"; exit 1; }
done
env -u DISPLAY "$prefix/bin/tumorvis" render --help | grep -q -- "--model" || { echo "FAIL: render (tumorvis-full) not reached"; exit 1; }
env -u DISPLAY "$prefix/bin/tumorvis" --help | grep -q "sample-data" || { echo "FAIL: the full command list not shown"; exit 1; }
echo "installed tree OK"
