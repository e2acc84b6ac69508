#!/bin/sh
# Regenerates docs/images/demo/*.png from the viewer's swapchain screenshots under Xvfb.
# usage: tests/demo/make_viewer_doc_images.sh BUILD_DIR   (e.g. build/h7); run from the repo root.
set -eu
demo="$1/demo/luster-demo"
out=docs/images/demo
tmp=$(mktemp -d)
mkdir -p "$out"
shot() {  # name, then viewer flags; frame 0 of the walkthrough, paused
  xvfb-run -a -s "-screen 0 1920x1080x24" "$demo" --size 320x180 --frames 60 --pause --quit-after 2 \
    --constraints "$tmp/none.json" "$@" --screenshot "$out/$name.png" > "$tmp/log" 2>&1 || { cat "$tmp/log"; exit 1; }
}
for v in anaglyph sbs tb left right w_c w_e w_a w wbar_L wbar_R hole_L; do name=$v; shot --no-ui --view "$v"; done
# Artistic control: one click on the gold sphere places an anchor (h = 1), saved beside; raise h to 3.
xvfb-run -a -s "-screen 0 1920x1080x24" "$demo" --size 320x180 --frames 60 --pause --quit-after 2 \
  --click-at 0 112,95 --constraints "$tmp/c.json" --save-at-exit > "$tmp/log" 2>&1 || { cat "$tmp/log"; exit 1; }
sed -i 's/"strength": 1.0/"strength": 3.0/' "$tmp/c.json"
for v in w_a w wbar_L; do name=constraint_$v; shot --no-ui --view "$v" --constraints "$tmp/c.json"; done
# The panel in the anaglyph, at --hud-depth 4: near the auto rig's zero-parallax distance here
# (~4.8), so its two eye copies (and the anchor rings, drawn with it) lie ~2.6 px apart and it reads
# without glasses; the default 1.5 puts them ~28 px apart at this size.
name=constraint_panel
xvfb-run -a -s "-screen 0 1920x1080x24" "$demo" --size 960x540 --frames 60 --pause --quit-after 8 \
  --hud-depth 4 --constraints "$tmp/c.json" --screenshot "$out/$name.png" > "$tmp/log" 2>&1 ||
  { cat "$tmp/log"; exit 1; }
# The panel per eye at the HUD depth: side-by-side, manual rig (b 0.065, z_c 3), --hud-depth 1:
# s = (f_px b / 2)(1/1 - 1/3) = 6.75 px at 640 px: the left eye's panel sits 13.5 px right of the right eye's.
name=sbs_panel
xvfb-run -a -s "-screen 0 1920x1080x24" "$demo" --size 640x360 --frames 60 --pause --quit-after 8 --view sbs \
  --rig manual --hud-depth 1 --constraints "$tmp/none.json" --screenshot "$out/$name.png" > "$tmp/log" 2>&1 ||
  { cat "$tmp/log"; exit 1; }
cp "$tmp/c.json" "$out/example.constraints.json"
rm -rf "$tmp"
ls -l "$out"
