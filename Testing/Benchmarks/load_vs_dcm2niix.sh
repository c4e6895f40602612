#!/usr/bin/env bash
# Loader benchmark: time and peak memory to load the 181-slice sample T1 series and write
# it as NIfTI, Tumorvis (`tumorvis convert`) against dcm2niix on the same folder, in one
# run. Median of N runs (default 5). Usage: load_vs_dcm2niix.sh [BUILD_DIR] [N]
set -euo pipefail
build="${1:-build}"
runs="${2:-5}"
tumorvis="$build/Modules/Cli/tumorvis"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
"$tumorvis" sample-data "$work/study" >/dev/null
series="$work/study/tp1/T1"

median() { sort -n | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

measure() { # name, command...
  local name="$1"; shift
  : >"$work/times"
  for _ in $(seq "$runs"); do
    rm -rf "$work/out"; mkdir -p "$work/out"
    /usr/bin/time -f "%e %M" -o "$work/one" "$@" >/dev/null 2>&1
    cat "$work/one" >>"$work/times"
  done
  local t m
  t=$(awk '{print $1}' "$work/times" | median)
  m=$(awk '{print $2}' "$work/times" | median)
  printf '%-34s median %6.3f s   peak RSS %7.1f MiB   (%s runs)\n' "$name" "$t" "$(echo "$m / 1024" | bc -l)" "$runs"
}

echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(uname -m)"
echo "series:  181 slices of 181x217 int16 (Colin27 T1)"
measure "tumorvis info (scan + load)" "$tumorvis" info "$series"
measure "tumorvis convert -> .nii" "$tumorvis" convert "$series" -o "$work/out/t1.nii"
measure "dcm2niix -z n -> .nii" dcm2niix -z n -o "$work/out" "$series"
measure "tumorvis convert -> .nii.gz" "$tumorvis" convert "$series" -o "$work/out/t1.nii.gz"
measure "dcm2niix -z y -> .nii.gz" dcm2niix -z y -o "$work/out" "$series"
