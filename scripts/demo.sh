#!/usr/bin/env bash
# Command 1 of the README: install, build, and run the main job on the sample study:
# generate it, describe every series, import it as an archive folder, convert the baseline series to NIfTI, register every
# series to the baseline T1 (saving the transforms) and build the tumor index, its overlap
# statistics and the ellipsoids of its components, render the baseline T1 and the
# TumorComparison views headless, all under out/. Then, with a display, the workstation opens
# the study; without one, a screenshot of it (offscreen Qt) joins the report.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
tumorvis=build/Modules/Cli/tumorvis
mkdir -p out
"$tumorvis" sample-data out/sample-study
for tp in tp1 tp2; do "$tumorvis" info "out/sample-study/$tp"; done
# The way a real patient comes in: an archive folder of DICOM files to a study folder.
"$tumorvis" study import out/sample-study -o out/imported-study
for s in T1 T2 PET; do "$tumorvis" convert "out/sample-study/tp1/$s" -o "out/tp1_$s.nii.gz"; done
"$tumorvis" convert out/sample-study/tp1/PET --suv -o out/tp1_PET_suv.nii.gz
"$tumorvis" index --study out/sample-study --transforms-out out/transforms -o out/tumor_index.nii.gz
"$tumorvis" stats out/tumor_index.nii.gz | tee out/stats.txt
"$tumorvis" stats out/tumor_index.nii.gz --json > out/stats.json
"$tumorvis" ellipsoids out/tumor_index.nii.gz | tee out/ellipsoids.txt
"$tumorvis" render --volume out/sample-study/tp1/T1 --tf t1-skin --view 30,10 --ssao --contours \
  -o out/render_t1_face.png --json > out/render_t1_face.json
"$tumorvis" render --volume out/sample-study/tp1/T1 --tf t1-brain --view 90,0 --depth-darkening \
  -o out/render_t1_side.png --json > out/render_t1_side.json
"$tumorvis" render --volume out/sample-study/tp1/T1 --tf t1-brain --brain-mask out/sample-study/masks/tp1_brain.nii.gz \
  --view 30,15 --ssao -o out/render_t1_brain.png --json > out/render_t1_brain.json
"$tumorvis" slice --volume out/sample-study/tp1/T1 --overlay out/tumor_index.nii.gz --fuse out/sample-study/tp1/PET \
  --fuse-transform out/transforms/tp1_PET_from_reference.tfm --position -28,-15,22 --size 512 -o out/slice_fused.png --json > out/slice_fused.json
"$tumorvis" render --volume out/sample-study/tp1/T1 --tf t1-skin --view 30,15 --light -40,30 --model auto \
  -o out/render_t1_auto.png --json > out/render_t1_auto.json
"$tumorvis" compare --study out/sample-study --transforms out/transforms -o out/compare_ --json > out/compare.json
workstation=build/bin/tumorvis-workstation
if [ -n "${DISPLAY:-}" ] && [ -z "${TUMORVIS_HEADLESS:-}" ]; then
  echo "demo: opening the workstation on $DISPLAY (the study registered above, transforms in out/transforms)"
  "$workstation" --study out/sample-study --transforms out/transforms
else
  QT_QPA_PLATFORM=offscreen "$workstation" --study out/sample-study --transforms out/transforms \
    --screenshot out/workstation.png
  echo "demo: no display: the workstation's window is in out/workstation.png"
fi
echo "demo: sample study in out/sample-study; NIfTI, transforms, tumor index, statistics, ellipsoids, renders,"
echo "      TumorComparison views (out/compare_*.png, out/compare.json) and out/workstation.png in out/"
