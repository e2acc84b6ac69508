// luster-convert: a renderer's multi-layer OpenEXR (Blender Cycles/EEVEE pass names) read into the
// tool's diffuse, specular, depth and view-space normal inputs; and the writer the tests and the
// docs' example use to make such files. Naming: docs/convert.md ("Multi-layer EXR").
#pragma once

#include "inputs.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace luster::convert {

/// The camera of a multi-layer EXR: rotation part used for the world-space Normal pass.
struct LayerCamera {
  std::array<float, 16> worldToView{};  ///< row-major, for column vectors: v_view = M * v_world
  std::optional<float> hfovDeg;
  std::string source;  ///< "--camera-json FILE" or "the EXR header's worldToCamera"
};

/// Reads --camera-json: {"world_to_view": [[4 rows of 4]] or [16, row-major], "hfov_deg": DEG}
/// (hfov_deg optional, in (0, 180)). The view space is the library's: x right, y up, looking down -z.
bool loadCameraJson(const std::string& path, LayerCamera& out, std::string& error);

/// The four inputs built from a multi-layer EXR.
struct LayerInputs {
  LoadedImage diffuse, specular, depth, normals;  ///< normals.image.pixels empty: no Normal pass
  std::string viewLayer;                          ///< the layer prefix used ("ViewLayer", or "")
  std::vector<std::string> passes;                ///< the pass names found there, for messages
  std::optional<LayerCamera> headerCamera;        ///< from the header's worldToCamera (m44f)
  std::vector<std::string> notes;                 ///< e.g. "no DiffInd pass: taken as 0"
};

/// Reads FILE.exr: channels "<layer>.<pass>.<component>" (Blender: "ViewLayer.DiffCol.R"; also
/// "<pass>.<component>" and a bare "Z"). diffuse = DiffCol * (DiffDir + DiffInd) + Emit,
/// specular = GlossCol * (GlossDir + GlossInd), depth = Depth (or Z) as metric view depth,
/// normals = Normal (world space, still to be rotated by prepareSet). Size limits and finiteness
/// are checked as for single files (+inf depth allowed: sky).
bool readLayersExr(const std::string& path, LayerInputs& out, std::string& error);

/// Reads `path` with readLayersExr and turns it into the tool's inputs: the Normal pass rotated to
/// view space with the camera (--camera-json, else the header's worldToCamera; with neither, the
/// normals are dropped with a warning: the constant normal is used). The camera's hfov_deg replaces
/// the default --hfov (both given and different: refused).
bool loadLayerSet(const Options& o, const std::string& path, LoadedImage& diffuse, LoadedImage& specular,
                  LoadedImage& depth, LoadedImage& normals, float& hfovDeg, std::vector<std::string>& warnings,
                  std::string& error);

/// One float channel of a multi-layer EXR to write.
struct NamedChannel {
  std::string name;  ///< full channel name, e.g. "ViewLayer.DiffCol.R"
  std::vector<float> values;
};

/// Writes a single-part scanline EXR with the given channels (sorted by name, as OpenEXR requires),
/// 32-bit float, ZIP; with `worldToCamera` the header gets that m44f attribute (Imath's row-vector
/// layout: the transpose of the row-major column-vector matrix given). Atomic (tmp + rename).
bool writeLayersExr(const std::string& path, uint32_t width, uint32_t height, std::vector<NamedChannel> channels,
                    const std::array<float, 16>* worldToView, std::string& error);

}  // namespace luster::convert
