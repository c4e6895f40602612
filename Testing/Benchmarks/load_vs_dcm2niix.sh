#!/usr/bin/env bash
# Loader benchmark: time and peak memory to load the 181-slice sample T1 series and write
# it as NIfTI, Tumorvis (`tumorvis convert`) against dcm2niix on the same folder, in one
# run. Median of N runs (default 5) of wall time, CPU time (user + system: less disturbed by
# other jobs on a shared machine) and peak RSS, and the ratios of the two .nii rows.
# Usage: load_vs_dcm2niix.sh [BUILD_DIR] [N]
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
    /usr/bin/time -f "%e %M %U %S" -o "$work/one" "$@" >/dev/null 2>&1
    cat "$work/one" >>"$work/times"
  done
  local t m c
  t=$(awk '{print $1}' "$work/times" | median)
  m=$(awk '{print $2}' "$work/times" | median)
  c=$(awk '{print $3 + $4}' "$work/times" | median)
  printf '%-34s median %6.3f s   CPU %6.3f s   peak RSS %7.1f MiB   (%s runs)\n' "$name" "$t" "$c" "$(echo "$m / 1024" | bc -l)" "$runs"
  echo "$t $c $m" >"$work/last"
}

echo "machine: $(nproc) cores, $(awk '/MemTotal/ {printf "%.0f GiB", $2/1048576}' /proc/meminfo), $(uname -m)"
echo "series:  181 slices of 181x217 int16 (Colin27 T1)"
measure "tumorvis info (scan + load)" "$tumorvis" info "$series"
measure "tumorvis convert -> .nii" "$tumorvis" convert "$series" -o "$work/out/t1.nii"
read -r ours_t ours_c ours_m <"$work/last"
measure "dcm2niix -z n -> .nii" dcm2niix -z n -o "$work/out" "$series"
read -r peer_t peer_c peer_m <"$work/last"
printf 'convert / dcm2niix -z n:  wall %.2f   CPU %.2f   peak RSS %.2f   (load average %s)\n' \
  "$(echo "$ours_t / $peer_t" | bc -l)" "$(echo "$ours_c / $peer_c" | bc -l)" "$(echo "$ours_m / $peer_m" | bc -l)" \
  "$(cut -d' ' -f1 /proc/loadavg)"
measure "tumorvis convert -> .nii.gz" "$tumorvis" convert "$series" -o "$work/out/t1.nii.gz"
measure "dcm2niix -z y -> .nii.gz" dcm2niix -z y -o "$work/out" "$series"
