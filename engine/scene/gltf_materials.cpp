// Luster engine: glTF materials and textures -> Scene (see gltf_materials.h).
#include "scene/gltf_materials.h"
#include "scene/gltf_checks.h"

#include "scene/gltf_loader.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstring>
#include <map>

namespace luster::engine::gltf_detail {

namespace {

struct MatCtx {
  const tinygltf::Model& model;
  Scene& scene;
  std::vector<std::string>* warnings;
  std::map<std::pair<int, bool>, int> textures;  // (image, srgb) -> scene texture: decoded once
  bool warnedTexCoord;

  void warn(const std::string& w) {
    if (warnings) warnings->push_back(w);
  }
};

// Converts image `source` into a scene texture (cached per colour space).
bool convertTexture(MatCtx& c, int texIndex, bool srgb, const std::string& where, int& out, std::string& err) {
  out = -1;
  if (texIndex < 0) return true;
  const auto& m = c.model;
  if (static_cast<size_t>(texIndex) >= m.textures.size()) {
    err = where + ": texture " + std::to_string(texIndex) + " does not exist";
    return false;
  }
  const int source = m.textures[static_cast<size_t>(texIndex)].source;
  if (source < 0) {  // e.g. only a KHR_texture_basisu / EXT_texture_webp source: unsupported
    c.warn(where + ": texture " + std::to_string(texIndex) + " has no core image source; ignored");
    return true;
  }
  if (static_cast<size_t>(source) >= m.images.size()) {
    err = where + ": texture " + std::to_string(texIndex) + " refers to missing image " + std::to_string(source);
    return false;
  }
  const auto key = std::make_pair(source, srgb);
  if (auto it = c.textures.find(key); it != c.textures.end()) {
    out = it->second;
    return true;
  }
  const tinygltf::Image& img = m.images[static_cast<size_t>(source)];
  if (img.width <= 0 || img.height <= 0 || img.image.empty()) {
    c.warn(where + ": image " + std::to_string(source) + " could not be loaded; the texture is ignored");
    return true;
  }
  const size_t w = static_cast<size_t>(img.width), h = static_cast<size_t>(img.height);
  const size_t comp = static_cast<size_t>(img.component), bytes = img.bits == 16 ? 2 : 1;
  if (w > size_t(GltfLimits::kMaxTextureSize) || h > size_t(GltfLimits::kMaxTextureSize) || comp < 1 || comp > 4 ||
      (img.bits != 8 && img.bits != 16) || img.image.size() != w * h * comp * bytes) {
    err = where + ": image " + std::to_string(source) + " has an unsupported layout (" + std::to_string(w) + "x" +
          std::to_string(h) + ", " + std::to_string(comp) + " channels, " + std::to_string(img.bits) + " bits)";
    return false;
  }
  Texture t;
  t.width = static_cast<uint32_t>(w);
  t.height = static_cast<uint32_t>(h);
  t.srgb = srgb;
  t.rgba8.resize(w * h * 4);
  for (size_t p = 0; p < w * h; ++p) {
    uint8_t ch[4] = {0, 0, 0, 255};
    for (size_t k = 0; k < comp; ++k) {
      const uint8_t* s = img.image.data() + (p * comp + k) * bytes;
      if (bytes == 2) {
        uint16_t v;
        std::memcpy(&v, s, 2);
        ch[k] = static_cast<uint8_t>(v >> 8);
      } else {
        ch[k] = *s;
      }
    }
    // Grey (+alpha) images replicate the grey channel, as samplers would read them.
    if (comp <= 2) {
      ch[3] = comp == 2 ? ch[1] : 255;
      ch[1] = ch[2] = ch[0];
    }
    std::memcpy(&t.rgba8[p * 4], ch, 4);
  }
  out = static_cast<int>(c.scene.textures.size());
  c.scene.textures.push_back(std::move(t));
  c.textures[key] = out;
  return true;
}

}  // namespace

bool convertMaterials(const tinygltf::Model& model, Scene& scene, std::vector<std::string>* warnings,
                      std::string& err) {
  MatCtx c{model, scene, warnings, {}, false};
  for (size_t i = 0; i < c.model.materials.size(); ++i) {
    const tinygltf::Material& g = c.model.materials[i];
    const auto& pbr = g.pbrMetallicRoughness;
    const std::string where = label("material", static_cast<int>(i), g.name);
    Material m;
    m.name = g.name;
    if (pbr.baseColorFactor.size() == 4 && finiteAll(pbr.baseColorFactor))
      m.baseColorFactor =
          glm::vec4(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2], pbr.baseColorFactor[3]);
    auto factor = [](double v, float fallback) { return std::isfinite(v) ? static_cast<float>(v) : fallback; };
    m.metallicFactor = glm::clamp(factor(pbr.metallicFactor, 1.0f), 0.0f, 1.0f);
    m.roughnessFactor = glm::clamp(factor(pbr.roughnessFactor, 1.0f), 0.0f, 1.0f);
    m.normalScale = factor(g.normalTexture.scale, 1.0f);
    m.doubleSided = g.doubleSided;
    if (!convertTexture(c, pbr.baseColorTexture.index, true, where + " baseColorTexture", m.baseColorTexture, err) ||
        !convertTexture(c, pbr.metallicRoughnessTexture.index, false, where + " metallicRoughnessTexture",
                        m.metallicRoughnessTexture, err) ||
        !convertTexture(c, g.normalTexture.index, false, where + " normalTexture", m.normalTexture, err))
      return false;
    if (pbr.baseColorTexture.texCoord != 0 || pbr.metallicRoughnessTexture.texCoord != 0 ||
        g.normalTexture.texCoord != 0) {
      if (!c.warnedTexCoord) c.warn(where + ": textures on TEXCOORD_1+ are read with TEXCOORD_0");
      c.warnedTexCoord = true;
    }
    c.scene.materials.push_back(std::move(m));
  }
  return true;
}

}  // namespace luster::engine::gltf_detail
