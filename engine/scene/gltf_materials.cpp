// Luster engine: glTF materials and textures -> Scene (see gltf_materials.h).
#include "scene/gltf_materials.h"
#include "scene/gltf_checks.h"

#include "scene/gltf_loader.h"

#include <glm/glm.hpp>

#include <algorithm>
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
    c.warn(where + ": texture " + std::to_string(texIndex) +
           " has no core image source; replaced by the default (white, or flat for a normal map)");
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
    c.warn(where + ": image " + std::to_string(source) +
           " could not be loaded; replaced by the default (white, or flat for a normal map)");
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

// A finite number from an extension object, else `fallback`.
double number(const tinygltf::Value& obj, const char* key, double fallback) {
  if (!obj.IsObject() || !obj.Has(key)) return fallback;
  const tinygltf::Value& v = obj.Get(key);
  const double d = v.IsNumber() ? v.GetNumberAsDouble() : fallback;
  return std::isfinite(d) ? d : fallback;
}

// KHR_materials_emissive_strength: a scale >= 0 on emissiveFactor (default 1).
float emissiveStrength(const tinygltf::Material& g, const std::string& where, MatCtx& c) {
  const auto it = g.extensions.find("KHR_materials_emissive_strength");
  if (it == g.extensions.end()) return 1.0f;
  const double s = number(it->second, "emissiveStrength", 1.0);
  if (s < 0.0) {
    c.warn(where + ": KHR_materials_emissive_strength " + std::to_string(s) + " < 0; 1 used");
    return 1.0f;
  }
  return static_cast<float>(s);
}

// KHR_materials_transmission: transmissionFactor in [0, 1] (default 0). The transmission texture
// is not read (the factor alone drives the IOR-free approximation; warned once per material).
float transmissionFactor(const tinygltf::Material& g, const std::string& where, MatCtx& c) {
  const auto it = g.extensions.find("KHR_materials_transmission");
  if (it == g.extensions.end()) return 0.0f;
  const double t = number(it->second, "transmissionFactor", 0.0);
  if (t < 0.0 || t > 1.0)
    c.warn(where + ": KHR_materials_transmission factor " + std::to_string(t) + " clamped to [0, 1]");
  if (it->second.Has("transmissionTexture"))
    c.warn(where + ": KHR_materials_transmission transmissionTexture is not read (the factor alone is used)");
  return static_cast<float>(std::min(std::max(t, 0.0), 1.0));
}

// glTF alphaMode / alphaCutoff. BLEND materials are drawn per eye after the passes (not here).
bool alphaMode(const tinygltf::Material& g, const std::string& where, Material& m, std::string& err) {
  if (g.alphaMode.empty() || g.alphaMode == "OPAQUE") {
    m.alphaMode = AlphaMode::Opaque;
  } else if (g.alphaMode == "MASK") {
    m.alphaMode = AlphaMode::Mask;
    if (!std::isfinite(g.alphaCutoff) || g.alphaCutoff < 0.0) {
      err = where + ": alphaCutoff " + std::to_string(g.alphaCutoff) + " is not a number >= 0";
      return false;
    }
    m.alphaCutoff = static_cast<float>(g.alphaCutoff);
  } else if (g.alphaMode == "BLEND") {
    m.alphaMode = AlphaMode::Blend;
  } else {
    err = where + ": alphaMode '" + g.alphaMode + "' is not OPAQUE, MASK or BLEND";
    return false;
  }
  return true;
}

// textureInfo.texCoord and KHR_texture_transform (offset, rotation, scale, texCoord override).
void textureTransform(MatCtx& c, int texCoord, const tinygltf::ExtensionMap& ext, const std::string& where,
                      TextureTransform& t) {
  t = TextureTransform{};
  if (const auto it = ext.find("KHR_texture_transform"); it != ext.end() && it->second.IsObject()) {
    const tinygltf::Value& v = it->second;
    auto pair = [&](const char* key, glm::vec2& out) {
      if (!v.Has(key) || !v.Get(key).IsArray() || v.Get(key).ArrayLen() != 2) return;
      const tinygltf::Value& a = v.Get(key);
      const double x = a.Get(0).IsNumber() ? a.Get(0).GetNumberAsDouble() : NAN;
      const double y = a.Get(1).IsNumber() ? a.Get(1).GetNumberAsDouble() : NAN;
      if (std::isfinite(x) && std::isfinite(y)) out = glm::vec2(x, y);
    };
    pair("offset", t.offset);
    pair("scale", t.scale);
    t.rotation = static_cast<float>(number(v, "rotation", 0.0));
    if (v.Has("texCoord") && v.Get("texCoord").IsNumber()) texCoord = v.Get("texCoord").GetNumberAsInt();
  }
  t.texCoord = texCoord == 1 ? 1 : 0;
  if (texCoord > 1 || texCoord < 0) {
    if (!c.warnedTexCoord) c.warn(where + ": TEXCOORD_" + std::to_string(texCoord) + " is read as TEXCOORD_0");
    c.warnedTexCoord = true;
  }
}

// An extension's textureInfo object (a tinygltf::Value): its index, texCoord and KHR_texture_transform.
bool extensionTexture(MatCtx& c, const tinygltf::Value& ext, const char* key, bool srgb, const std::string& where,
                      int& texture, TextureTransform& transform, std::string& err) {
  texture = -1;
  transform = TextureTransform{};
  if (!ext.IsObject() || !ext.Has(key) || !ext.Get(key).IsObject()) return true;
  const tinygltf::Value& info = ext.Get(key);
  const int index = static_cast<int>(number(info, "index", -1.0));
  const int texCoord = static_cast<int>(number(info, "texCoord", 0.0));
  tinygltf::ExtensionMap nested;
  if (info.Has("extensions") && info.Get("extensions").IsObject())
    for (const std::string& k : info.Get("extensions").Keys()) nested[k] = info.Get("extensions").Get(k);
  textureTransform(c, texCoord, nested, where + " " + key, transform);
  return convertTexture(c, index, srgb, where + " " + key, texture, err);
}

// KHR_materials_clearcoat: factor, roughness and their textures (R and G); the coat normal map is
// not read (the coat uses the geometric normal, with a warning when a file has one).
bool clearcoat(MatCtx& c, const tinygltf::Material& g, const std::string& where, Material& m, std::string& err) {
  const auto it = g.extensions.find("KHR_materials_clearcoat");
  if (it == g.extensions.end()) return true;
  const tinygltf::Value& e = it->second;
  m.clearcoatFactor = glm::clamp(static_cast<float>(number(e, "clearcoatFactor", 0.0)), 0.0f, 1.0f);
  m.clearcoatRoughnessFactor = glm::clamp(static_cast<float>(number(e, "clearcoatRoughnessFactor", 0.0)), 0.0f, 1.0f);
  if (e.IsObject() && e.Has("clearcoatNormalTexture"))
    c.warn(where +
           ": KHR_materials_clearcoat clearcoatNormalTexture is not supported; the coat uses the surface's "
           "geometric normal");
  return extensionTexture(c, e, "clearcoatTexture", false, where, m.clearcoatTexture, m.uvTransform[kSlotClearcoat],
                          err) &&
         extensionTexture(c, e, "clearcoatRoughnessTexture", false, where, m.clearcoatRoughnessTexture,
                          m.uvTransform[kSlotClearcoatRoughness], err);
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
    if (g.emissiveFactor.size() == 3 && finiteAll(g.emissiveFactor))
      m.emissiveFactor = glm::max(glm::vec3(g.emissiveFactor[0], g.emissiveFactor[1], g.emissiveFactor[2]), 0.0f);
    m.emissiveFactor *= emissiveStrength(g, where, c);
    if (!alphaMode(g, where, m, err) || !clearcoat(c, g, where, m, err)) return false;
    m.transmission = transmissionFactor(g, where, c);
    if (!convertTexture(c, pbr.baseColorTexture.index, true, where + " baseColorTexture", m.baseColorTexture, err) ||
        !convertTexture(c, pbr.metallicRoughnessTexture.index, false, where + " metallicRoughnessTexture",
                        m.metallicRoughnessTexture, err) ||
        !convertTexture(c, g.normalTexture.index, false, where + " normalTexture", m.normalTexture, err) ||
        !convertTexture(c, g.emissiveTexture.index, true, where + " emissiveTexture", m.emissiveTexture, err))
      return false;
    textureTransform(c, pbr.baseColorTexture.texCoord, pbr.baseColorTexture.extensions, where + " baseColorTexture",
                     m.uvTransform[kSlotBaseColor]);
    textureTransform(c, pbr.metallicRoughnessTexture.texCoord, pbr.metallicRoughnessTexture.extensions,
                     where + " metallicRoughnessTexture", m.uvTransform[kSlotMetallicRoughness]);
    textureTransform(c, g.normalTexture.texCoord, g.normalTexture.extensions, where + " normalTexture",
                     m.uvTransform[kSlotNormal]);
    textureTransform(c, g.emissiveTexture.texCoord, g.emissiveTexture.extensions, where + " emissiveTexture",
                     m.uvTransform[kSlotEmissive]);
    c.scene.materials.push_back(std::move(m));
  }
  return true;
}

}  // namespace luster::engine::gltf_detail
