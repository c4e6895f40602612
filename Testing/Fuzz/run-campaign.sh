#!/usr/bin/env bash
# The long fuzz run of issue 14: each target in turn (one process, nice TV_FUZZ_NICE, default
# 19), until it has done RUNS executions or the deadline's share for it is spent, whichever comes first.
# A crash does not end a target's turn: its input is copied to Testing/Fuzz/regressions/
# TARGET/ and the target starts again on its grown corpus. One summary line per target
# (executions, seconds, crashes) goes to OUT/summary.txt.
#
#   Testing/Fuzz/run-campaign.sh BUILD_FUZZ OUT DEADLINE_EPOCH [RUNS] [TARGET ...]
#   e.g. Testing/Fuzz/run-campaign.sh build-fuzz /tmp/campaign "$(date -d 12:15 +%s)" 1000000
# Two campaigns with disjoint targets and OUT folders can run side by side, one per core.
set -uo pipefail
build=$1 out=$2 deadline=$3 runs=${4:-1000000}
shift $(( $# >= 4 ? 4 : 3 ))
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(rtstruct seg dicom nifti json)
source_dir=$(cd "$(dirname "$0")" && pwd)
fuzz=$build/Testing/Fuzz
pydicom=/usr/lib/python3/dist-packages/pydicom/data/test_files
mkdir -p "$out"
# Per-target input size caps: the seeds' sizes (a SEG of the reference series is ~1 KB, the
# sample study's DICOM slices ~80 KB); longer inputs only slow every execution down.
declare -A max_len=([json]=16384 [rtstruct]=16384 [seg]=65536 [dicom]=131072 [nifti]=65536)
export ASAN_OPTIONS=detect_leaks=0:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1
left=${#targets[@]}
for target in "${targets[@]}"; do
  now=$(date +%s)
  share=$(( (deadline - now) / left ))
  left=$((left - 1))
  [ "$share" -gt 10 ] || { echo "$target: no time left" >> "$out/summary.txt"; continue; }
  end=$((now + share))
  corpus=$out/corpus/$target artifacts=$out/artifacts/$target
  mkdir -p "$corpus" "$artifacts"
  seeds=("$fuzz/seeds/$target")
  [ -d "$fuzz/seeds-sample/$target" ] && seeds+=("$fuzz/seeds-sample/$target")
  [ "$target" = dicom ] && [ -d "$pydicom" ] && seeds+=("$pydicom")
  done_runs=0 crashes=0 start=$now
  while [ "$done_runs" -lt "$runs" ] && [ "$(date +%s)" -lt $((end - 5)) ]; do
    log=$out/$target-$(date +%s).log
    nice -n "${TV_FUZZ_NICE:-19}" "$fuzz/tv_fuzz_$target" -runs=$((runs - done_runs)) -max_total_time=$((end - $(date +%s))) \
      -max_len=${max_len[$target]} -timeout=30 -rss_limit_mb=3072 -print_final_stats=1 \
      -artifact_prefix="$artifacts/" "$corpus" "${seeds[@]}" > "$log" 2>&1
    status=$?
    n=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
    [ -n "$n" ] || n=$(grep -o '^#[0-9]*' "$log" | tail -1 | tr -d '#')
    done_runs=$((done_runs + ${n:-0}))
    if [ "$status" -ne 0 ]; then
      crashes=$((crashes + 1))
      mkdir -p "$source_dir/regressions/$target"
      for a in "$artifacts"/*; do [ -e "$a" ] && mv "$a" "$source_dir/regressions/$target/"; done
      echo "$target: finding (status $status), see $log" >> "$out/summary.txt"
      [ "$crashes" -lt 20 ] || break # the same finding again and again: fix it first
    fi
  done
  echo "$target: $done_runs executions in $(( $(date +%s) - start )) s, $crashes crashes (corpus $(ls "$corpus" | wc -l) inputs)" >> "$out/summary.txt"
done
