// Luster engine: CPU reference of the G-buffer BRDF (see brdf_cpu.h).
#include "gbuffer/brdf_cpu.h"

#include <algorithm>
#include <cmath>

namespace luster::engine {

namespace {
constexpr float kPi = 3.14159265358979f;
constexpr size_t kMaxLights = 16;       // LUSTER_ENG_MAX_LIGHTS
constexpr float kMinRoughness = 0.03f;  // LUSTER_ENG_MIN_ROUGHNESS
constexpr float kAmbientSpecular = 0.5f;

// Trowbridge-Reitz / GGX normal distribution.
float ggxD(float nh, float alpha) {
  const float a2 = alpha * alpha;
  const float d = nh * nh * (a2 - 1.0f) + 1.0f;
  return a2 / (kPi * d * d);
}

// Height-correlated Smith visibility, G2 / (4 N.L N.V) (Heitz 2014).
float smithGgxCorrelatedV(float nl, float nv, float alpha) {
  const float a2 = alpha * alpha;
  const float gv = nl * std::sqrt(nv * nv * (1.0f - a2) + a2);
  const float gl = nv * std::sqrt(nl * nl * (1.0f - a2) + a2);
  return 0.5f / (gv + gl);
}
}  // namespace

glm::vec3 lightIrradianceCpu(const Light& light, const glm::vec3& p, glm::vec3& toLight) {
  const glm::vec3 radiance = light.color * light.intensity;
  if (light.type == Light::Type::Directional) {
    toLight = -glm::normalize(light.direction);
    return radiance;
  }
  const glm::vec3 d = light.position - p;
  const float dist = std::max(glm::length(d), 1e-4f);
  toLight = d / dist;
  float atten = 1.0f / (dist * dist);
  if (light.range > 0.0f) {
    const float w = std::clamp(1.0f - std::pow(dist / light.range, 4.0f), 0.0f, 1.0f);
    atten *= w * w;
  }
  if (light.type == Light::Type::Spot) {
    const float cosOuter = std::cos(light.outerConeAngle);
    const float cosInner = std::cos(light.innerConeAngle);
    const float cd = glm::dot(glm::normalize(light.direction), -toLight);
    const float a = std::clamp((cd - cosOuter) / std::max(1e-3f, cosInner - cosOuter), 0.0f, 1.0f);
    atten *= a * a;
  }
  return radiance * atten;
}

ShadingResult shadeCpu(const ShadingInput& in, const std::vector<Light>& lights, const glm::vec3& ambient) {
  const glm::vec3 n = glm::normalize(in.normal);
  const glm::vec3 v = glm::normalize(in.eye - in.position);
  const float nv = std::max(glm::dot(n, v), 1e-4f);
  const float metallic = std::clamp(in.metallic, 0.0f, 1.0f);
  const float roughness = std::clamp(in.roughness, kMinRoughness, 1.0f);
  const float alpha = roughness * roughness;
  const glm::vec3 f0 = glm::mix(glm::vec3(0.04f), in.baseColor, metallic);
  const glm::vec3 albedo = in.baseColor * (1.0f - metallic);

  ShadingResult r;
  r.diffuse = ambient * albedo;
  r.specular = ambient * f0 * kAmbientSpecular;
  // One GGX lobe's reflected radiance for light direction l and irradiance e.
  auto lobe = [&](const glm::vec3& l, const glm::vec3& e, float a, const glm::vec3& fresnel0) {
    const float nl = glm::dot(n, l);
    const glm::vec3 h = glm::normalize(l + v);
    const float nh = std::max(glm::dot(n, h), 0.0f);
    const float vh = std::max(glm::dot(v, h), 0.0f);
    const glm::vec3 f = fresnel0 + (glm::vec3(1.0f) - fresnel0) * std::pow(1.0f - vh, 5.0f);
    return ggxD(nh, a) * smithGgxCorrelatedV(nl, nv, a) * f * nl * e;
  };
  const float coat = std::clamp(in.clearcoat, 0.0f, 1.0f);
  const float coatRoughness = std::clamp(in.clearcoatRoughness, kMinRoughness, 1.0f);
  glm::vec3 coatSpecular(0.0f);
  for (size_t i = 0; i < std::min(lights.size(), kMaxLights); ++i) {
    glm::vec3 l;
    const glm::vec3 e = lightIrradianceCpu(lights[i], in.position, l);
    const float nl = glm::dot(n, l);
    if (nl <= 0.0f) continue;
    r.diffuse += albedo / kPi * nl * e;
    r.specular += lobe(l, e, alpha, f0);
    if (coat > 0.0f) coatSpecular += lobe(l, e, coatRoughness * coatRoughness, glm::vec3(0.04f));
  }
  if (coat > 0.0f) {
    const float fc = 0.04f + 0.96f * std::pow(1.0f - nv, 5.0f);
    r.specular = r.specular * (1.0f - coat * fc) + coat * coatSpecular;
    r.diffuse *= 1.0f - coat * (0.04f + 0.96f / 21.0f);
  }
  return r;
}

}  // namespace luster::engine
