#!/usr/bin/env bash
# The README gallery (thesis figure 6.1): the seven illumination models on the same view of
# the sample T1, and each model's frame and build time (median of RUNS, default 3).
#   bash scripts/gallery.sh [BUILD_DIR] [STUDY_DIR] [SIZE] [RUNS]
# Writes docs/images/gallery/MODEL.png and prints a Markdown table of the times.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}; study=${2:-out/sample-study}; size=${3:-512}; runs=${4:-3}
tumorvis="$build/Modules/Cli/tumorvis"
[ -d "$study/tp1/T1" ] || "$tumorvis" sample-data "$study"
mkdir -p docs/images/gallery
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
echo "| model | frame ms | build ms | built |"
echo "|---|---|---|---|"
for model in phong half-angle directional-occlusion multidirectional-occlusion shadow-volume spherical-harmonics ambient-occlusion; do
  frames=(); builds=()
  for run in $(seq "$runs"); do
    json=$("$tumorvis" render --volume "$study/tp1/T1" --tf t1-skin --model "$model" --view 30,15 --light -40,30 \
      --size "${size}x${size}" -o "docs/images/gallery/$model.png" --json 2>/dev/null)
    # One frame: its auxiliary pass is the build; the rest is the frame itself.
    read -r frame build built < <(python3 -c '
import json, sys
f = json.loads(sys.stdin.read())["frames"][0]
aux = f["passes"].get("auxiliary", 0.0)
print("%.0f %.0f %s" % (f["total_ms"] - aux, aux, "+".join(f["built"]) or "-"))' <<<"$json")
    frames+=("$frame"); builds+=("$build")
  done
  echo "| $model | $(printf '%s\n' "${frames[@]}" | median) | $(printf '%s\n' "${builds[@]}" | median) | ${built} |"
done
