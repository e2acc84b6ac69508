#!/usr/bin/env bash
# Regenerates docs/images/convert/layers/ for docs/convert.md ("From a multi-layer EXR"): the example
# scene written as a renderer's multi-layer EXR, converted to every output format by the very command
# the docs show. Usage: tools/convert/make_docs_example.sh [path/to/luster-convert]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
EXE=${1:-$ROOT/build/release/tools/convert/luster-convert}
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
cd "$WORK"
set -x
"$EXE" --make-example ex/in
"$EXE" --layers ex/in/scene.exr --camera-json ex/in/camera.json --max-disparity 6 \
  --formats half-sbs,half-tb,cross,mpo,jps --cpu --out ex/out
"$EXE" --mpo-info ex/out/stereo.mpo
set +x
DST=$ROOT/docs/images/convert/layers
mkdir -p "$DST"
cp ex/out/sbs_half.png ex/out/tb_half.png ex/out/cross.png ex/out/anaglyph.png ex/out/left.png ex/out/right.png "$DST/"
# JPEG viewers show a .jps as the side-by-side JPEG it is, and an .mpo as its first (left) image.
cp ex/out/stereo.jps "$DST/stereo_jps.jpg"
cp ex/out/stereo.mpo "$DST/stereo_mpo.jpg"
cp ex/in/camera.json "$DST/camera.json"
ls -l "$DST"
