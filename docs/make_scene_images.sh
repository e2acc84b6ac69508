#!/bin/sh
# Regenerates docs/images/scene_*.png: every glTF in the shared assets folder, the default scene
# and the real walkthrough, each lit by the default environment (the procedural studio) and its
# generated key light or its own lights, one frame (walkthrough t = 0.5: a generated walkthrough
# looks from the front there) at 320x180 on lavapipe.
# Writes the diffuse, specular and composite previews of the demo's --dump (tonemapped, exposure
# 1), shown by docs/scenes.md and docs/gbuffer.md.
# Usage: docs/make_scene_images.sh [BUILD_DIR]   (assets: $LUSTER_ASSETS_DIR or ../shared/assets)
set -eu
build=${1:-build/release}
assets=${LUSTER_ASSETS_DIR:-../shared/assets}
demo="$build/demo/luster-demo"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p docs/images
render() {  # NAME SCENE (empty: the default scene)
  name=$1
  scene=$2
  shift 2
  if [ -n "$scene" ]; then set -- --scene "$scene"; fi
  "$demo" --headless --frames 1 --t 0.5 --size 320x180 --device cpu --out "$tmp/$name" --dump "$tmp/$name/dump" "$@" \
    >"$tmp/$name.log" 2>&1 || { cat "$tmp/$name.log"; exit 1; }
  for target in diffuse specular composite; do
    cp "$tmp/$name/dump/${target}_preview.png" "docs/images/scene_${name}_$target.png"
  done
  echo "docs/images/scene_${name}_*.png"
}
render default ""
render real-walkthrough engine/scene/descriptions/real-walkthrough.json
find "$assets" -name '*.gltf' -o -name '*.glb' | sort | while read -r f; do
  render "$(basename "${f%.*}" | tr 'A-Z_.' 'a-z--')" "$f"
done
