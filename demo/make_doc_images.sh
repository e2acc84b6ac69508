#!/bin/sh
# Regenerates docs/images/gbuffer_*.png: the default scene's last walkthrough frame (8 frames)
# and one real scene (webxr-garage), 640x360 on lavapipe. The demo's --dump writes the float
# EXRs and the previews used here. Usage: demo/make_doc_images.sh BUILD_DIR
set -eu
build=${1:-build/release}
assets=${LUSTER_ASSETS_DIR:-../shared/assets}
demo="$build/demo/luster-demo"
tmp=$(mktemp -d)
"$demo" --headless --frames 8 --size 640x360 --device cpu --out "$tmp/default" --dump "$tmp/default/dump"
"$demo" --headless --frames 1 --size 640x360 --device cpu --out "$tmp/garage" --dump "$tmp/garage/dump" \
        --scene "$assets/webxr-garage/garage.gltf"
mkdir -p docs/images
for s in default garage; do
  for target in depth normal diffuse specular composite; do
    cp "$tmp/$s/dump/${target}_preview.png" "docs/images/gbuffer_${s}_$target.png"
  done
done
rm -rf "$tmp"
