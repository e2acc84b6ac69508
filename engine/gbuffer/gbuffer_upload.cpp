// Luster engine: what GBufferPass::create uploads once: the merged geometry and its draw list, the
// material table and textures, and the lights (see gbuffer.h).
#include "gbuffer/gbuffer_impl.h"

#include <glm/gtc/matrix_inverse.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace luster::engine {

using gbuffer_detail::mipCount;
using shader::LusterEngLight;
using shader::LusterEngMaterial;

bool GBufferPass::Impl::uploadGeometry(const Scene& scene, std::string& error) {
  // One merged vertex and index buffer; each mesh remembers its offsets.
  std::vector<Vertex> allVertices;
  std::vector<uint32_t> allIndices;
  std::vector<uint32_t> firstIndex(scene.meshes.size()), firstVertex(scene.meshes.size());
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const Mesh& m = scene.meshes[i];
    firstIndex[i] = uint32_t(allIndices.size());
    firstVertex[i] = uint32_t(allVertices.size());
    allVertices.insert(allVertices.end(), m.vertices.begin(), m.vertices.end());
    allIndices.insert(allIndices.end(), m.indices.begin(), m.indices.end());
  }
  const VkDeviceSize vbytes = allVertices.size() * sizeof(Vertex), ibytes = allIndices.size() * sizeof(uint32_t);
  vertices = createBuffer(*device, vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
  indices = createBuffer(*device, ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
  if (!vertices.buffer || !indices.buffer || !uploadBuffer(*device, vertices, allVertices.data(), vbytes) ||
      !uploadBuffer(*device, indices, allIndices.data(), ibytes)) {
    error = "Could not upload the scene's " + std::to_string(allVertices.size()) + " vertices to the GPU.";
    return false;
  }
  const int defaultMaterial = int(scene.materials.size());  // appended by uploadMaterials
  for (const Instance& inst : scene.instances) {
    if (inst.mesh < 0 || size_t(inst.mesh) >= scene.meshes.size()) {
      error = "An instance refers to mesh " + std::to_string(inst.mesh) + ", which the scene does not have.";
      return false;
    }
    const Mesh& m = scene.meshes[size_t(inst.mesh)];
    if (m.indices.empty()) continue;
    DrawItem d;
    d.firstIndex = firstIndex[size_t(inst.mesh)];
    d.indexCount = uint32_t(m.indices.size());
    d.vertexOffset = int32_t(firstVertex[size_t(inst.mesh)]);
    d.material = (m.material >= 0 && size_t(m.material) < scene.materials.size()) ? m.material : defaultMaterial;
    d.doubleSided = d.material < defaultMaterial && scene.materials[size_t(d.material)].doubleSided;
    d.masked = masked[size_t(d.material)];
    d.transparent = transparentMaterial[size_t(d.material)];
    d.centre = glm::vec3(inst.transform * glm::vec4(0.5f * (m.boundsMin + m.boundsMax), 1.0f));
    d.flip = inst.flipWinding;
    d.push.model = inst.transform;
    const glm::mat3 n = glm::inverseTranspose(glm::mat3(inst.transform));
    d.push.normal0 = glm::vec4(n[0], 0.0f);
    d.push.normal1 = glm::vec4(n[1], 0.0f);
    d.push.normal2 = glm::vec4(n[2], 0.0f);
    const float det = glm::determinant(glm::mat3(inst.transform));
    const Material* mat = d.material < defaultMaterial ? &scene.materials[size_t(d.material)] : nullptr;
    const float transmission = mat ? mat->transmission : 0.0f;
    const float blend = mat && mat->alphaMode == AlphaMode::Blend ? 1.0f : 0.0f;
    d.push.params = glm::vec4(float(d.material), det < 0.0f ? -1.0f : 1.0f, transmission, blend);
    // The first-person flag rides in the w of the first normal column (params is full).
    d.firstPerson = inst.firstPerson;
    d.push.normal0.w = inst.firstPerson ? 1.0f : 0.0f;
    (d.transparent ? transparentDraws : draws).push_back(d);
  }
  // Opaque before masked (one pipeline switch; alpha-tested fragments come after the early-tested
  // ones), then by material, so textures are pushed once per material run.
  std::stable_sort(draws.begin(), draws.end(), [](const DrawItem& a, const DrawItem& b) {
    return a.masked != b.masked ? !a.masked : a.material < b.material;
  });
  return true;
}

bool GBufferPass::Impl::uploadMaterials(const Scene& scene, std::string& error) {
  const VkImageUsageFlags usage =
      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  for (size_t i = 0; i < scene.textures.size(); ++i) {
    const Texture& t = scene.textures[i];
    if (t.width == 0 || t.height == 0 || t.rgba8.size() != size_t(t.width) * t.height * 4) {
      error = "Texture " + std::to_string(i) + " has " + std::to_string(t.rgba8.size()) + " bytes for " +
              std::to_string(t.width) + "x" + std::to_string(t.height) + " RGBA8 texels.";
      return false;
    }
    const VkFormat f = t.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM;
    Image img = createImage(*device, t.width, t.height, f, usage, mipCount(t.width, t.height));
    textures.push_back(img);
    if (!img.image || !uploadImage(*device, textures.back(), t.rgba8.data(), t.rgba8.size())) {
      error = "Could not upload texture " + std::to_string(i) + " (" + std::to_string(t.width) + "x" +
              std::to_string(t.height) + ").";
      return false;
    }
  }
  // 1x1 stand-ins keep the shader branch-free: white multiplies factors by 1, flat is (0,0,1).
  const uint8_t whiteTexel[4] = {255, 255, 255, 255}, flatTexel[4] = {128, 128, 255, 255};
  white = createImage(*device, 1, 1, VK_FORMAT_R8G8B8A8_UNORM, usage);
  flatNormal = createImage(*device, 1, 1, VK_FORMAT_R8G8B8A8_UNORM, usage);
  if (!uploadImage(*device, white, whiteTexel, 4) || !uploadImage(*device, flatNormal, flatTexel, 4)) {
    error = "Could not upload the 1x1 default textures.";
    return false;
  }

  std::vector<Material> mats = scene.materials;
  mats.push_back(Material{});  // glTF's default material: white, metallic 1, roughness 1
  std::vector<LusterEngMaterial> gpu;
  auto tex = [&](int i) { return (i >= 0 && size_t(i) < textures.size()) ? i : -1; };
  for (const Material& m : mats) {
    const int nt = tex(m.normalTexture);
    gpu.push_back(packMaterial(m, nt >= 0));
    baseTex.push_back(tex(m.baseColorTexture));
    mrTex.push_back(tex(m.metallicRoughnessTexture));
    normalTex.push_back(nt);
    emissiveTex.push_back(tex(m.emissiveTexture));
    clearcoatTex.push_back(tex(m.clearcoatTexture));
    clearcoatRoughTex.push_back(tex(m.clearcoatRoughnessTexture));
    // A transparent material is never alpha-tested (its coverage blends instead).
    transparentMaterial.push_back(m.transparent());
    masked.push_back(m.alphaMode == AlphaMode::Mask && !m.transparent());
  }
  const VkDeviceSize bytes = gpu.size() * sizeof(LusterEngMaterial);
  materials =
      createBuffer(*device, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false);
  if (!materials.buffer || !uploadBuffer(*device, materials, gpu.data(), bytes)) {
    error = "Could not upload the material table.";
    return false;
  }
  return true;
}

void GBufferPass::Impl::setLights(const Scene& scene) {
  uint32_t count = 0;
  for (const Light& l : scene.lights) {
    if (count == shader::LUSTER_ENG_MAX_LIGHTS) {
      std::fprintf(stderr, "luster: scene has %zu lights, the G-buffer pass shades the first %u\n", scene.lights.size(),
                   shader::LUSTER_ENG_MAX_LIGHTS);
      break;
    }
    LusterEngLight& g = viewTemplate.lights[count++];
    const int type = l.type == Light::Type::Point  ? shader::LUSTER_ENG_LIGHT_POINT
                     : l.type == Light::Type::Spot ? shader::LUSTER_ENG_LIGHT_SPOT
                                                   : shader::LUSTER_ENG_LIGHT_DIRECTIONAL;
    g.positionRange = glm::vec4(l.position, std::max(l.range, 0.0f));
    const float len = glm::length(l.direction);
    g.directionType = glm::vec4(len > 0.0f ? l.direction / len : glm::vec3(0, 0, -1), float(type));
    g.radiance = glm::vec4(l.color * l.intensity, 0.0f);
    // KHR_lights_punctual spot cone: scale/offset so that the shader's clamp(cd*s+o) is the ramp.
    const float cosOuter = std::cos(l.outerConeAngle), cosInner = std::cos(l.innerConeAngle);
    const float scale = 1.0f / std::max(1e-3f, cosInner - cosOuter);
    g.spot = glm::vec4(scale, -cosOuter * scale, 0.0f, 0.0f);
  }
  viewTemplate.ambient = glm::vec4(scene.ambient, float(count));
  if (hasEnvironment) {
    viewTemplate.environment = glm::vec4(1.0f, environment.lastLod, 0.0f, 0.0f);
    for (int i = 0; i < 9; ++i) viewTemplate.sh[i] = environment.sh[i];
  }
}

}  // namespace luster::engine
