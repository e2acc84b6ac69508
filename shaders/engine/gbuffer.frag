#version 460
// Luster engine G-buffer pass, fragment stage: view-space normal (octahedral) and the
// glTF metallic-roughness BRDF split into a view-independent diffuse layer and a
// specular layer shaded from view.shadingEye (not necessarily the camera).
// Forward variant (LUSTER_ENG_FORWARD): the same shading summed into one colour target, as an
// application renders each eye of a two-view stereo frame. Alpha-test variant
// (LUSTER_ENG_ALPHA_TEST, glTF alphaMode MASK): fragments with alpha below the cutoff are
// discarded. Every texture is sampled through its slot's UV set and KHR_texture_transform;
// emission is added to the diffuse layer.
#extension GL_GOOGLE_include_directive : require
#include "engine/engine_shared.h"

layout(location = 0) in vec3 inWorldPos;
layout(location = 1) in vec3 inWorldNormal;
layout(location = 2) in vec4 inWorldTangent;
layout(location = 3) in vec2 inUv;
layout(location = 4) in vec2 inUv1;

layout(set = 0, binding = LUSTER_ENG_BIND_VIEW, std140) uniform ViewBlock { LusterEngView view; };
layout(set = 0, binding = LUSTER_ENG_BIND_MATERIALS, std430) readonly buffer MaterialBlock {
  LusterEngMaterial materials[];
};
layout(set = 0, binding = LUSTER_ENG_BIND_BASECOLOR) uniform sampler2D baseColorTex;
layout(set = 0, binding = LUSTER_ENG_BIND_METALROUGH) uniform sampler2D metalRoughTex;
layout(set = 0, binding = LUSTER_ENG_BIND_NORMALMAP) uniform sampler2D normalTex;
layout(set = 0, binding = LUSTER_ENG_BIND_EMISSIVE) uniform sampler2D emissiveTex;
layout(set = 0, binding = LUSTER_ENG_BIND_ENVIRONMENT) uniform sampler2D environmentTex;
layout(set = 0, binding = LUSTER_ENG_BIND_BRDF_LUT) uniform sampler2D brdfLut;
layout(set = 0, binding = LUSTER_ENG_BIND_CLEARCOAT) uniform sampler2D clearcoatTex;
layout(set = 0, binding = LUSTER_ENG_BIND_CLEARCOAT_ROUGHNESS) uniform sampler2D clearcoatRoughTex;
layout(set = 0, binding = LUSTER_ENG_BIND_SCENE_DEPTH) uniform sampler2D sceneDepth;
layout(push_constant, std430) uniform DrawBlock { LusterEngDraw draw; };

layout(constant_id = LUSTER_ENG_SPEC_FORWARD) const bool LUSTER_ENG_FORWARD = false;
layout(constant_id = LUSTER_ENG_SPEC_ALPHA_TEST) const bool LUSTER_ENG_ALPHA_TEST = false;
layout(constant_id = LUSTER_ENG_SPEC_TRANSPARENT) const bool LUSTER_ENG_TRANSPARENT = false;
layout(constant_id = LUSTER_ENG_SPEC_ROUGHNESS) const bool LUSTER_ENG_ROUGHNESS = true;

// Location 0 is a vec4 so that both variants share it: the G-buffer's R16G16_SNORM normal keeps
// .xy (a format drops the components it lacks), the forward variant's RGBA16F colour keeps all.
layout(location = 0) out vec4 outColor0;
layout(location = 1) out vec4 outDiffuse;   // B10G11R11 (alpha dropped) or RGBA16F
layout(location = 2) out vec4 outSpecular;
// R8_UNORM: perceptual roughness (the passes' w_g input; LUSTER_ENG_ROUGHNESS)
layout(location = 3) out vec4 outRoughness;
layout(location = 4) out vec4 outFirstPerson;  // R8_UNORM: 1 on first-person draws (the passes' layer mask)

const float PI = 3.14159265358979;

// KHR_lights_punctual: incident irradiance on a surface facing the light (before N.L),
// and the unit direction towards the light.
vec3 lightIrradiance(LusterEngLight l, vec3 p, out vec3 L) {
  int type = int(l.directionType.w);
  if (type == LUSTER_ENG_LIGHT_DIRECTIONAL) {
    L = -l.directionType.xyz;
    return l.radiance.rgb;  // lux
  }
  vec3 d = l.positionRange.xyz - p;
  float dist2 = max(dot(d, d), 1e-8);
  float dist = sqrt(dist2);
  L = d / dist;
  float atten = 1.0 / dist2;  // inverse square, candela -> lux
  float range = l.positionRange.w;
  if (range > 0.0) {
    // The spec's recommended window: smooth to zero at `range`.
    float r = dist / range;
    float w = clamp(1.0 - r * r * r * r, 0.0, 1.0);
    atten *= w * w;
  }
  if (type == LUSTER_ENG_LIGHT_SPOT) {
    float cd = dot(l.directionType.xyz, -L);
    float a = clamp(cd * l.spot.x + l.spot.y, 0.0, 1.0);
    atten *= a * a;
  }
  return l.radiance.rgb * atten;
}

// GGX specular (D * Vis * F) * N.L of one light for a lobe of alpha^2 = a2 and Fresnel F0.
vec3 ggxLight(vec3 N, vec3 V, vec3 L, float NV, float a2, vec3 F0) {
  float NL = dot(N, L);
  if (NL <= 0.0) return vec3(0.0);
  vec3 H = normalize(L + V);
  float NH = max(dot(N, H), 0.0);
  float VH = max(dot(V, H), 0.0);
  vec3 F = F0 + (1.0 - F0) * pow(1.0 - VH, 5.0);
  return luster_eng_ggx_d(NH, a2) * luster_eng_smith_vis(NL, NV, a2) * F * NL;
}

// The UV a texture slot samples: its set (TEXCOORD_0/1) through its KHR_texture_transform.
vec2 slotUv(LusterEngMaterial m, int slot) {
  vec4 r0 = m.uvRows[2 * slot], r1 = m.uvRows[2 * slot + 1];
  vec3 uv = vec3(r0.w > 0.5 ? inUv1 : inUv, 1.0);
  return vec2(dot(r0.xyz, uv), dot(r1.xyz, uv));
}

void main() {
  LusterEngMaterial m = materials[int(draw.params.x)];
  vec4 base = m.baseColorFactor * texture(baseColorTex, slotUv(m, LUSTER_ENG_SLOT_BASECOLOR));
  // glTF alphaMode MASK: alpha (factor * texture) below the cutoff is not there at all.
  if (LUSTER_ENG_ALPHA_TEST && base.a < m.emissive.w) discard;
  vec4 mr = texture(metalRoughTex, slotUv(m, LUSTER_ENG_SLOT_METALROUGH));
  float metallic = clamp(m.factors.x * mr.b, 0.0, 1.0);
  float roughness = clamp(m.factors.y * mr.g, LUSTER_ENG_MIN_ROUGHNESS, 1.0);

  // Shading frame. Back faces only reach here for double-sided materials: flip to face them.
  vec3 N = normalize(inWorldNormal);
  if (!gl_FrontFacing) N = -N;
  vec3 Ncoat = N;  // KHR_materials_clearcoat without a coat normal map: the geometric normal
  if (m.factors.w > 0.5) {
    vec3 T = inWorldTangent.xyz - N * dot(N, inWorldTangent.xyz);
    float tl = length(T);
    if (tl > 1e-6) {  // no usable tangent: keep the geometric normal
      T /= tl;
      vec3 B = cross(N, T) * (inWorldTangent.w < 0.0 ? -1.0 : 1.0);
      vec3 tn = texture(normalTex, slotUv(m, LUSTER_ENG_SLOT_NORMAL)).xyz * 2.0 - 1.0;
      tn.xy *= m.factors.z;
      N = normalize(mat3(T, B, N) * tn);
    }
  }

  // Keep the normal in the hemisphere visible from the camera: interpolated and mapped
  // normals can tilt away at silhouettes, which would give the stereo passes (and the
  // shading) normals pointing into the surface.
  vec3 camPos = vec3(inverse(view.view)[3]);
  vec3 Vcam = normalize(camPos - inWorldPos);
  float nv = dot(N, Vcam);
  if (nv < 0.01) N = normalize(N + (0.01 - nv) * Vcam);
  float nvc = dot(Ncoat, Vcam);
  if (nvc < 0.01) Ncoat = normalize(Ncoat + (0.01 - nvc) * Vcam);

  // BRDF, split: diffuse is view independent (it gets reprojected), specular uses shadingEye.
  vec3 V = normalize(view.shadingEye.xyz - inWorldPos);
  float NV = max(dot(N, V), 1e-4);
  float alpha = roughness * roughness;
  float a2 = alpha * alpha;
  vec3 F0 = mix(vec3(0.04), base.rgb, metallic);
  vec3 diffuseColor = base.rgb * (1.0 - metallic);

  // Emission is view independent: it goes with the diffuse layer (reprojected to both eyes).
  vec3 emission = m.emissive.rgb * texture(emissiveTex, slotUv(m, LUSTER_ENG_SLOT_EMISSIVE)).rgb;
  // KHR_materials_clearcoat: a dielectric GGX lobe on top, into the specular layer.
  // (Uncoated materials, the usual case, skip its two texture reads: the branch is per material.)
  float coat = 0.0;
  float coatRoughness = 1.0;
  if (m.clearcoat.x > 0.0) {
    coat = clamp(m.clearcoat.x * texture(clearcoatTex, slotUv(m, LUSTER_ENG_SLOT_CLEARCOAT)).r, 0.0, 1.0);
    coatRoughness = clamp(m.clearcoat.y * texture(clearcoatRoughTex, slotUv(m, LUSTER_ENG_SLOT_CLEARCOAT_ROUGHNESS)).g,
                          LUSTER_ENG_MIN_ROUGHNESS, 1.0);
  }
  float coatA2 = coatRoughness * coatRoughness * coatRoughness * coatRoughness;
  float NVc = max(dot(Ncoat, V), 1e-4);
  vec3 coatSpecular = vec3(0.0);

  vec3 diffuse = emission;
  vec3 specular = vec3(0.0);
  if (view.environment.x > 0.5) {
    // Image-based lighting replaces the ambient terms: irradiance from 9 SH coefficients into the
    // (view-independent) diffuse layer, the split-sum specular from shadingEye's reflection
    // direction into the specular layer.
    diffuse += diffuseColor * (1.0 / PI) * luster_eng_sh_irradiance(view.sh, N);
    vec3 R = 2.0 * dot(N, V) * N - V;
    vec3 pre =
        textureLod(environmentTex, luster_eng_equirect_uv(R), luster_eng_env_lod(roughness, view.environment.y)).rgb;
    vec2 ab = texture(brdfLut, vec2(NV, roughness)).rg;
    specular += luster_eng_env_specular(pre, F0, ab);
    if (coat > 0.0) {
      vec3 Rc = 2.0 * dot(Ncoat, V) * Ncoat - V;
      vec3 preC = textureLod(environmentTex, luster_eng_equirect_uv(Rc),
                             luster_eng_env_lod(coatRoughness, view.environment.y)).rgb;
      vec2 abC = texture(brdfLut, vec2(NVc, coatRoughness)).rg;
      coatSpecular += luster_eng_env_specular(preC, vec3(LUSTER_ENG_CLEARCOAT_F0), abC);
    }
  } else {
    diffuse += view.ambient.rgb * diffuseColor;
    specular += view.ambient.rgb * F0 * LUSTER_ENG_AMBIENT_SPECULAR;
  }
  int count = int(view.ambient.w);
  for (int i = 0; i < count; ++i) {
    vec3 L;
    vec3 E = lightIrradiance(view.lights[i], inWorldPos, L);
    float NL = dot(N, L);
    if (NL > 0.0) {
      diffuse += diffuseColor * (1.0 / PI) * NL * E;
      specular += ggxLight(N, V, L, NV, a2, F0) * E;
    }
    if (coat > 0.0) coatSpecular += ggxLight(Ncoat, V, L, NVc, coatA2, vec3(LUSTER_ENG_CLEARCOAT_F0)) * E;
  }
  if (coat > 0.0) {
    // The coat reflects F_c of the light before it reaches the base (Khronos: base * (1 - coat *
    // F_c(N.V)) + coat * coat lobe). The diffuse layer must not depend on the eye, so it is
    // attenuated by the coat's hemispherical average Fresnel instead.
    float Fc = LUSTER_ENG_CLEARCOAT_F0 + (1.0 - LUSTER_ENG_CLEARCOAT_F0) * pow(1.0 - NVc, 5.0);
    specular = specular * (1.0 - coat * Fc) + coat * coatSpecular;
    diffuse = emission + (diffuse - emission) * (1.0 - coat * LUSTER_ENG_CLEARCOAT_F_AVG);
  }
  // The radiance formats hold no NaN/negatives meaningfully; clamp to the B10G11R11 range.
  diffuse = clamp(diffuse, vec3(0.0), vec3(64512.0));
  specular = clamp(specular, vec3(0.0), vec3(64512.0));
  if (LUSTER_ENG_TRANSPARENT) {
    // Per-eye depth test against the eye's opaque depth (reversed-Z: smaller is farther), after
    // all texture reads so that no derivative is taken after a discard.
    if (gl_FragCoord.z < texelFetch(sceneDepth, ivec2(gl_FragCoord.xy), 0).r) discard;
    // Premultiplied "over": coverage a (BLEND: base alpha; otherwise 1) and transmission t, IOR
    // free: the transmitted part replaces the diffuse lobe and lets (1 - alpha) of the background
    // through untinted; the specular reflection stays whole.
    float a = draw.params.w > 0.5 ? clamp(base.a, 0.0, 1.0) : 1.0;
    float t = clamp(draw.params.z, 0.0, 1.0);
    outColor0 = vec4(min(a * ((1.0 - t) * diffuse + specular), vec3(65504.0)), a * (1.0 - t));
    outDiffuse = vec4(0.0, 0.0, 0.0, a * (1.0 - t));
    return;
  }
  if (LUSTER_ENG_FORWARD) {
    // The composite the performance path presents (L = D + S, alpha 1 = no hole); the sum is
    // kept below the half-float maximum so it cannot become +inf.
    outColor0 = vec4(min(diffuse + specular, vec3(65504.0)), 1.0);
    return;
  }
  outColor0 = vec4(luster_eng_oct_encode(normalize(mat3(view.view) * N)), 0.0, 0.0);
  outDiffuse = vec4(diffuse, 1.0);
  outSpecular = vec4(specular, 1.0);
  // The lean pipeline's target 3 has no image (a VK_NULL_HANDLE view): the store is compiled out.
  if (LUSTER_ENG_ROUGHNESS) outRoughness = vec4(roughness, 0.0, 0.0, 0.0);
  outFirstPerson = vec4(draw.normal0.w, 0.0, 0.0, 0.0);
}
