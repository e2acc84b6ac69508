#include "layers.h"

#include "io/exr_check.h"
#include "io/image_io.h"

#include "options.h"

#include <tinyexr.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>

namespace luster::convert {

namespace {

/// The pass a (layer-stripped) name stands for, in lower case without spaces or underscores, so
/// that Blender's short names and the compositor's long ones ("Diffuse Color") both match.
std::string canonicalPass(const std::string& name) {
  std::string k;
  for (char ch : name)
    if (ch != ' ' && ch != '_') k += char(std::tolower(static_cast<unsigned char>(ch)));
  static const std::map<std::string, std::string> kAliases = {{"diffcol", "DiffCol"},   {"diffusecolor", "DiffCol"},
                                                              {"diffdir", "DiffDir"},   {"diffusedirect", "DiffDir"},
                                                              {"diffind", "DiffInd"},   {"diffuseindirect", "DiffInd"},
                                                              {"glosscol", "GlossCol"}, {"glossycolor", "GlossCol"},
                                                              {"glossdir", "GlossDir"}, {"glossydirect", "GlossDir"},
                                                              {"glossind", "GlossInd"}, {"glossyindirect", "GlossInd"},
                                                              {"depth", "Depth"},       {"z", "Depth"},
                                                              {"normal", "Normal"},     {"emit", "Emit"},
                                                              {"emission", "Emit"}};
  const auto it = kAliases.find(k);
  return it == kAliases.end() ? std::string() : it->second;
}

/// Component letter to its index: R/X = 0, G/Y = 1, B/Z = 2 (A/W = 3); a depth channel may be any.
int componentIndex(const std::string& c) {
  if (c.size() != 1) return -1;
  switch (std::toupper(static_cast<unsigned char>(c[0]))) {
    case 'R':
    case 'X':
      return 0;
    case 'G':
    case 'Y':
      return 1;
    case 'B':
    case 'Z':
      return 2;
    case 'A':
    case 'W':
      return 3;
    default:
      return -1;
  }
}

struct Pass {
  std::array<int, 4> channel{-1, -1, -1, -1};  ///< EXR channel index per component
  int any = -1;                                ///< the first channel seen (depth: Z, V, R ...)
};

bool readM44(const EXRHeader& header, LayerCamera& cam) {
  for (int a = 0; a < header.num_custom_attributes; ++a) {
    const EXRAttribute& at = header.custom_attributes[a];
    if (std::strcmp(at.name, "worldToCamera") != 0 || std::strcmp(at.type, "m44f") != 0 || at.size != 64) continue;
    float m[16];
    std::memcpy(m, at.value, 64);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) cam.worldToView[size_t(r) * 4 + size_t(c)] = m[c * 4 + r];  // Imath: row vectors
    cam.source = "the EXR header's worldToCamera";
    return true;
  }
  return false;
}

}  // namespace

bool loadCameraJson(const std::string& path, LayerCamera& out, std::string& error) {
  if (!checkInputPath("--camera-json", path, error)) return false;
  std::ifstream in(path, std::ios::binary);
  nlohmann::json j;
  try {
    in >> j;
  } catch (const std::exception& e) {
    error = "The camera file " + path + " is not valid JSON: " + e.what();
    return false;
  }
  out = LayerCamera{};
  out.source = "--camera-json " + path;
  if (!j.is_object() || !j.contains("world_to_view")) {
    error = "The camera file " + path + " must hold {\"world_to_view\": [[4 rows of 4 numbers]], \"hfov_deg\": DEG}.";
    return false;
  }
  std::vector<double> m;
  const auto& w = j["world_to_view"];
  if (w.is_array())
    for (const auto& row : w) {
      if (row.is_array())
        for (const auto& v : row) m.push_back(v.is_number() ? v.get<double>() : NAN);
      else
        m.push_back(row.is_number() ? row.get<double>() : NAN);
    }
  if (m.size() != 16 || !std::all_of(m.begin(), m.end(), [](double v) { return std::isfinite(v); })) {
    error = "The camera file " + path + ": \"world_to_view\" must be 4 rows of 4 finite numbers (or 16, row-major).";
    return false;
  }
  for (size_t i = 0; i < 16; ++i) out.worldToView[i] = float(m[i]);
  if (j.contains("hfov_deg")) {
    const auto& f = j["hfov_deg"];
    if (!f.is_number() || !(f.get<double>() > 0.0 && f.get<double>() < 180.0)) {
      error = "The camera file " + path + ": \"hfov_deg\" must be a number in (0, 180).";
      return false;
    }
    out.hfovDeg = float(f.get<double>());
  }
  return true;
}

bool readLayersExr(const std::string& path, LayerInputs& out, std::string& error) {
  const std::string what = "--layers " + path;
  out = LayerInputs{};
  if (!checkInputPath("--layers", path, error)) return false;
  EXRVersion version;
  if (ParseEXRVersionFromFile(&version, path.c_str()) != TINYEXR_SUCCESS) {
    error = what + " is not a readable OpenEXR file.";
    return false;
  }
  if (version.multipart || version.tiled || version.non_image) {
    error = what + ": multipart, tiled and deep EXR files are not supported (Blender writes single-part scanline).";
    return false;
  }
  EXRHeader header;
  InitEXRHeader(&header);
  const char* err = nullptr;
  if (ParseEXRHeaderFromFile(&header, &version, path.c_str(), &err) != TINYEXR_SUCCESS) {
    error = what + " could not be decoded: truncated or corrupt EXR header (" + (err ? err : "unknown error") + ").";
    if (err) FreeEXRErrorMessage(err);
    FreeEXRHeader(&header);
    return false;
  }
  struct HeaderGuard {
    EXRHeader* h;
    ~HeaderGuard() { FreeEXRHeader(h); }
  } headerGuard{&header};
  const int64_t w = int64_t(header.data_window.max_x) - header.data_window.min_x + 1;
  const int64_t h = int64_t(header.data_window.max_y) - header.data_window.min_y + 1;
  if (w <= 0 || h <= 0 || w > kMaxImageSide || h > kMaxImageSide || uint64_t(w * h) > kMaxImagePixels) {
    error = what + " is " + std::to_string(w) + "x" + std::to_string(h) + ", outside 1.." +
            std::to_string(kMaxImageSide) + " px per side and 64 Mpx.";
    return false;
  }
  std::string why;  // the declared pixels against the file's size, before tinyexr allocates them
  const EXRBox2i& window = header.data_window;
  if (!engine::exrPixelsFitTheFile(path, window.min_x, window.min_y, window.max_x, window.max_y, header.pixel_types,
                                   header.num_channels, why)) {
    error = what + " could not be decoded: the file " + why + ".";
    return false;
  }
  // Group the channels: "<layer>.<pass>.<component>", the layer possibly empty or dotted.
  std::map<std::string, std::map<std::string, Pass>> layers;  // layer -> pass -> channels
  for (int c = 0; c < header.num_channels; ++c) {
    if (header.pixel_types[c] != TINYEXR_PIXELTYPE_HALF && header.pixel_types[c] != TINYEXR_PIXELTYPE_FLOAT) {
      error = what + ": channel " + header.channels[c].name + " is not a half or float channel.";
      return false;
    }
    header.requested_pixel_types[c] = TINYEXR_PIXELTYPE_FLOAT;
    const std::string name = header.channels[c].name;
    const size_t dot = name.rfind('.');
    std::string component = dot == std::string::npos ? name : name.substr(dot + 1);
    std::string rest = dot == std::string::npos ? std::string() : name.substr(0, dot);
    const size_t dot2 = rest.rfind('.');
    std::string layer = dot2 == std::string::npos ? std::string() : rest.substr(0, dot2);
    std::string pass = canonicalPass(dot2 == std::string::npos ? rest : rest.substr(dot2 + 1));
    if (rest.empty() && canonicalPass(name) == "Depth") pass = "Depth";  // a bare "Z" channel
    if (pass.empty()) continue;                                          // Combined, AO, ... unused
    Pass& p = layers[layer][pass];
    const int k = componentIndex(component);
    if (k >= 0 && p.channel[size_t(k)] < 0) p.channel[size_t(k)] = c;
    if (p.any < 0 || (pass == "Depth" && (component == "Z" || component == "V"))) p.any = c;
  }
  std::vector<std::string> candidates;
  for (const auto& [layer, passes] : layers)
    if (passes.count("DiffCol")) candidates.push_back(layer);
  if (candidates.empty()) {
    error = what +
            " has no DiffCol pass (channels like \"ViewLayer.DiffCol.R\"); enable the Diffuse and Glossy "
            "Color/Direct/Indirect and Z passes in the renderer.";
    return false;
  }
  out.viewLayer = candidates[0];
  if (candidates.size() > 1) out.notes.push_back("several view layers hold passes; using '" + out.viewLayer + "'");
  std::map<std::string, Pass> passes = layers[out.viewLayer];
  if (!passes.count("Depth") && layers.count("") && layers[""].count("Depth")) passes["Depth"] = layers[""]["Depth"];
  for (const auto& [name, p] : passes) out.passes.push_back(name);
  for (const char* need : {"DiffCol", "DiffDir", "GlossCol", "GlossDir", "Depth"}) {
    if (!passes.count(need)) {
      std::string found;
      for (const std::string& p : out.passes) found += (found.empty() ? "" : ", ") + p;
      error = what + " lacks the " + need + " pass in layer '" + out.viewLayer + "' (it has " + found + ").";
      return false;
    }
  }
  for (const char* colour : {"DiffCol", "DiffDir", "DiffInd", "GlossCol", "GlossDir", "GlossInd", "Emit", "Normal"}) {
    if (!passes.count(colour)) continue;
    const Pass& p = passes[colour];
    if (p.channel[0] < 0 || p.channel[1] < 0 || p.channel[2] < 0) {
      error = what + ": the " + std::string(colour) + " pass needs three channels (R, G, B or X, Y, Z).";
      return false;
    }
  }
  for (const char* optional : {"DiffInd", "GlossInd"})
    if (!passes.count(optional)) out.notes.push_back(std::string("no ") + optional + " pass: taken as 0");

  EXRImage exr;
  InitEXRImage(&exr);
  const bool loaded = LoadEXRImageFromFile(&exr, &header, path.c_str(), &err) == TINYEXR_SUCCESS;
  if (!loaded || !exr.images) {
    error = what + " could not be decoded: truncated or corrupt EXR (" + (err ? err : "unknown error") + ").";
    if (err) FreeEXRErrorMessage(err);
    // After a failed load tinyexr has already freed the image's planes: FreeEXRImage would free them
    // again (found by fuzz_layers; tests/sanitizers/lsan.supp notes the small leak this leaves).
    if (loaded) FreeEXRImage(&exr);
    return false;
  }
  const uint32_t W = uint32_t(w), H = uint32_t(h);
  const size_t n = size_t(W) * H;
  auto plane = [&](int c) { return reinterpret_cast<const float*>(exr.images[c]); };
  auto rgb = [&](const char* name, size_t i, int k) {
    const auto it = passes.find(name);
    return it == passes.end() ? 0.0f : plane(it->second.channel[size_t(k)])[i];
  };
  auto init = [&](LoadedImage& im, uint32_t channels) {
    im.png = false;
    im.bitDepth = 32;
    im.image = {W, H, channels, std::vector<float>(n * channels)};
  };
  init(out.diffuse, 3);
  init(out.specular, 3);
  init(out.depth, 1);
  const bool normals = passes.count("Normal") != 0;
  if (normals) init(out.normals, 3);
  const float* z = plane(passes["Depth"].any);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      out.diffuse.image.pixels[i * 3 + size_t(k)] =
          rgb("DiffCol", i, k) * (rgb("DiffDir", i, k) + rgb("DiffInd", i, k)) + rgb("Emit", i, k);
      out.specular.image.pixels[i * 3 + size_t(k)] =
          rgb("GlossCol", i, k) * (rgb("GlossDir", i, k) + rgb("GlossInd", i, k));
      if (normals) out.normals.image.pixels[i * 3 + size_t(k)] = rgb("Normal", i, k);
    }
    out.depth.image.pixels[i] = z[i];
  }
  FreeEXRImage(&exr);
  LayerCamera cam;
  if (readM44(header, cam)) out.headerCamera = cam;
  // The same finiteness rule as single files: a NaN anywhere, or an Inf outside the depth, is refused.
  for (size_t i = 0; i < n; ++i) {
    const float d = out.depth.image.pixels[i];
    const bool badDepth = std::isnan(d) || (std::isinf(d) && d < 0.0f);
    bool badColour = false;
    for (int k = 0; k < 3; ++k)
      badColour = badColour || !std::isfinite(out.diffuse.image.pixels[i * 3 + size_t(k)]) ||
                  !std::isfinite(out.specular.image.pixels[i * 3 + size_t(k)]) ||
                  (normals && !std::isfinite(out.normals.image.pixels[i * 3 + size_t(k)]));
    if (badDepth || badColour) {
      error = what + ": pixel (" + std::to_string(i % W) + ", " + std::to_string(i / W) + ") has a non-finite " +
              (badDepth ? "depth (NaN or -Inf)" : "colour or normal (NaN or Inf in a pass)") +
              "; luster-convert refuses non-finite inputs rather than sanitising them.";
      return false;
    }
  }
  return true;
}

bool writeLayersExr(const std::string& path, uint32_t width, uint32_t height, std::vector<NamedChannel> channels,
                    const std::array<float, 16>* worldToView, std::string& error) {
  std::sort(channels.begin(), channels.end(),
            [](const NamedChannel& a, const NamedChannel& b) { return a.name < b.name; });
  const size_t n = size_t(width) * height;
  std::vector<EXRChannelInfo> info(channels.size());
  std::vector<int> types(channels.size(), TINYEXR_PIXELTYPE_FLOAT);
  std::vector<float*> planes(channels.size());
  for (size_t c = 0; c < channels.size(); ++c) {
    if (channels[c].values.size() != n || channels[c].name.size() >= sizeof(info[c].name)) {
      error = "writeLayersExr: channel " + channels[c].name + " has the wrong size or too long a name.";
      return false;
    }
    std::memset(&info[c], 0, sizeof(EXRChannelInfo));
    std::snprintf(info[c].name, sizeof(info[c].name), "%s", channels[c].name.c_str());
    planes[c] = channels[c].values.data();
  }
  EXRHeader header;
  InitEXRHeader(&header);
  EXRImage exr;
  InitEXRImage(&exr);
  exr.num_channels = int(channels.size());
  exr.images = reinterpret_cast<unsigned char**>(planes.data());
  exr.width = int(width);
  exr.height = int(height);
  header.num_channels = int(channels.size());
  header.channels = info.data();
  header.pixel_types = types.data();
  header.requested_pixel_types = types.data();
  header.compression_type = TINYEXR_COMPRESSIONTYPE_ZIP;
  float m44[16];
  EXRAttribute attribute;
  if (worldToView) {
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) m44[c * 4 + r] = (*worldToView)[size_t(r) * 4 + size_t(c)];
    std::memset(&attribute, 0, sizeof(attribute));
    std::snprintf(attribute.name, sizeof(attribute.name), "worldToCamera");
    std::snprintf(attribute.type, sizeof(attribute.type), "m44f");
    attribute.value = reinterpret_cast<unsigned char*>(m44);
    attribute.size = 64;
    header.custom_attributes = &attribute;
    header.num_custom_attributes = 1;
  }
  const std::string tmp = engine::atomicTempPath(path);
  const char* err = nullptr;
  if (SaveEXRImageToFile(&exr, &header, tmp.c_str(), &err) != TINYEXR_SUCCESS) {
    error = "Could not write the EXR " + tmp + ": " + (err ? err : "unknown tinyexr error") + ".";
    if (err) FreeEXRErrorMessage(err);
    std::remove(tmp.c_str());
    return false;
  }
  return engine::commitAtomic(tmp, path, error);
}

}  // namespace luster::convert

namespace luster::convert {

bool loadLayerSet(const Options& o, const std::string& path, LoadedImage& diffuse, LoadedImage& specular,
                  LoadedImage& depth, LoadedImage& normals, float& hfovDeg, std::vector<std::string>& warnings,
                  std::string& error) {
  LayerInputs in;
  if (!readLayersExr(path, in, error)) return false;
  std::optional<LayerCamera> cam;
  if (!o.cameraJson.empty()) {
    LayerCamera c;
    if (!loadCameraJson(o.cameraJson, c, error)) return false;
    cam = c;
  } else {
    cam = in.headerCamera;
  }
  if (cam && cam->hfovDeg) {
    if (o.hfovSet && std::fabs(*cam->hfovDeg - o.hfovDeg) > 1e-3f) {
      error = "--hfov " + std::to_string(o.hfovDeg) + " disagrees with hfov_deg " + std::to_string(*cam->hfovDeg) +
              " in " + cam->source + "; give one.";
      return false;
    }
    hfovDeg = *cam->hfovDeg;
  }
  for (const std::string& note : in.notes) warnings.push_back(path + ": " + note);
  if (!in.normals.image.pixels.empty()) {
    if (!cam) {
      warnings.push_back(path +
                         ": its Normal pass is in world space and no camera was given (--camera-json, or a "
                         "worldToCamera header attribute): using the constant normal (0, 0, 1) instead");
      in.normals = LoadedImage{};
    } else {
      const auto& m = cam->worldToView;  // rotation part; normals are directions
      std::vector<float>& px = in.normals.image.pixels;
      for (size_t i = 0; i + 2 < px.size(); i += 3) {
        const float x = px[i], y = px[i + 1], z = px[i + 2];
        px[i] = m[0] * x + m[1] * y + m[2] * z;
        px[i + 1] = m[4] * x + m[5] * y + m[6] * z;
        px[i + 2] = m[8] * x + m[9] * y + m[10] * z;
      }
    }
  }
  diffuse = std::move(in.diffuse);
  specular = std::move(in.specular);
  depth = std::move(in.depth);
  normals = std::move(in.normals);
  return true;
}

}  // namespace luster::convert
