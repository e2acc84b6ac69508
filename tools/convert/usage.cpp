// luster-convert: the --help text (kept apart from the parser to keep both files short).
#include "options.h"

namespace luster::convert {

std::string usage() {
  return R"(luster-convert: diffuse + specular layers and a depth map to a stereo pair with
highlight microdisparity (Templin et al. 2012, the 2D-to-3D use case). See docs/convert.md.

Inputs (one set, or --batch):
  --diffuse FILE        diffuse layer: PNG 8/16-bit (sRGB-encoded) or EXR (linear); 1, 3 or 4 channels
  --specular FILE       specular layer, same formats and size as --diffuse
  --depth FILE          depth map, 1 channel: 16-bit (or 8-bit) PNG or EXR
  --normals FILE        optional view-space normals: PNG (n*0.5+0.5) or EXR (signed); 3 or 4 channels.
                        Without it: the constant normal (0,0,1), as in the paper
  --layers FILE.exr     a renderer's multi-layer EXR instead of the files above (Blender Cycles/EEVEE
                        passes DiffCol DiffDir DiffInd GlossCol GlossDir GlossInd Depth|Z [Normal Emit]);
                        its depth is metric; its world-space Normal needs a camera (below)
  --camera-json FILE    {"world_to_view": 4x4 (rows), "hfov_deg": DEG} for --layers (else the EXR
                        header's worldToCamera, if any)
  --batch LIST          text file, one set per line: diffuse specular depth [normals], or one
                        multi-layer EXR; '#' comments
Depth and camera:
  --depth-kind K        linear | inverse | disparity | metric (default linear; metric with --layers)
  --sky-depth Z         metric: depth >= Z (and +inf) is sky, at infinity (default 1e9)
  --near Z --far Z      view-distance range of the depth map (linear, inverse: required there)
  --zero-parallax Z     distance of the screen plane (default 2 / (1/near + 1/far))
  --max-disparity P     largest per-eye shift in the image, px, (0, 512] (default 8)
  --interaxial B        eye separation in the units of near/far (instead of --max-disparity)
  --hfov DEG            horizontal field of view, (0, 180) (default 60)
Microdisparity and reprojection:
  --wb PX               basic highlight shift w_b, output px, [0, 4] (default 1.5)
  --cmax C              curvature cut-off c_max > 0 (default 0.03)
  --edge-threshold T    depth-edge threshold > 0 (default 0.02)
  --constraints FILE    JSON {"constraints": [{"x":..,"y":..,"h":..,"eps":..}]}, output px
  --mode M              fast | search | exact (default exact)
  --steps N             search steps, 1..64 (default 8)
  --cpu                 run the CPU reference instead of the GPU library
Outputs:
  --out DIR             left.exr right.exr left.png right.png sbs.png anaglyph.png
  --formats LIST        also any of half-sbs,half-tb,cross,mpo,jps: sbs_half.png tb_half.png
                        cross.png stereo.mpo stereo.jps (JPS: right eye in the left half)
  --player-names        name those files <set>_Half_SBS.png <set>_Half_TB.png <set>_RL.png
                        <set>_MPO.mpo <set>_RL.jps (the suffixes 3D players detect)
  --dump                also w_c.exr w_e.exr w_a.exr w.exr wbar_L.exr wbar_R.exr hole_L.exr hole_R.exr
  --exposure E          exposure of the PNGs, > 0 (default 1)
  --force               batch: convert sets whose outputs are newer than their inputs too
  --report FILE         batch: the summary as JSON (each set, its time, disparity, hole %, error)
  --help                this text
Exit status: 0 success, 1 a set failed (bad input, or the run failed), 2 bad command line.
)";
}

}  // namespace luster::convert
