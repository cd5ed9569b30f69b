#!/usr/bin/env bash
# Remakes the demo's brain template from the MNI152 grey + white matter maps, placed over the demo
# subject's brain (centroid and volume of its skull-strip mask), both in tests/data (see
# tests/data/NOTICE.md), and the brain fit case
# (brain_case/: that template and ICP markers on the subject's skull-strip mask, no
# attachments). Needs a built plasticfit-cli.
# Usage: resources/demo/make_demo.sh [path/to/plasticfit-cli]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
cli=${1:-$here/../../build/release/app/cli/plasticfit-cli}
data=$here/../../tests/data/volumes
# The maps are 0-255 probabilities: their sum above 0.2 x 255 is the brain.
"$cli" surface "$data/mni152/mni_icbm152_gm_tal_nlin_sym_09a_converted.nii.gz" \
  "$data/mni152/mni_icbm152_wm_tal_nlin_sym_09a_converted.nii.gz" \
  --threshold 51 --smooth-mm 2.5 --grid-mm 2.5 --target-vertices 3000 \
  --align-to "$data/kmeans-t1/KmeansTest_T1RawSkullStrip.nii.gz" --align-threshold 0 \
  -o "$here/brain_template.obj"
# The brain fit case: 300 ICP markers on the outline of the subject's brain in 8 axial, 8 coronal
# and 8 sagittal slices, evenly spaced along each outline, as a clinician would click them.
# Fit it with: plasticfit-cli fit resources/demo/brain_case -o OUTDIR
mkdir -p "$here/brain_case"
cp "$here/brain_template.obj" "$here/brain_case/template.obj"
"$cli" sample-boundary "$data/kmeans-t1/KmeansTest_T1RawSkullStrip.nii.gz" -n 300 --slices 8 \
  -o "$here/brain_case/icp.csv"
