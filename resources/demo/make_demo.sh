#!/usr/bin/env bash
# Remakes the demo's brain template from the MNI152 grey + white matter maps, placed over the demo
# subject's brain (centroid and volume of its skull-strip mask). Needs a built plasticfit-cli.
# Usage: resources/demo/make_demo.sh [path/to/plasticfit-cli]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
cli=${1:-$here/../../build/release/app/cli/plasticfit-cli}
data=$here/../../../shared/data/volumes
# The maps are 0-255 probabilities: their sum above 0.2 x 255 is the brain.
"$cli" surface "$data/mni152/mni_icbm152_gm_tal_nlin_sym_09a_converted.nii.gz" \
  "$data/mni152/mni_icbm152_wm_tal_nlin_sym_09a_converted.nii.gz" \
  --threshold 51 --smooth-mm 2.5 --grid-mm 2.5 --target-vertices 3000 \
  --align-to "$data/kmeans-t1/KmeansTest_T1RawSkullStrip.nii.gz" --align-threshold 0 \
  -o "$here/brain_template.obj"
