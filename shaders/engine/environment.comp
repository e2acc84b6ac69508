#version 460
// Luster engine: the environment's device-side preparation (engine/gbuffer/environment_gpu.cpp),
// run once at load. Mode LUSTER_ENG_ENV_MODE_PREFILTER writes one level of the GGX prefiltered
// equirect chain: the radiance around each texel's direction R convolved with the GGX lobe
// (N = V = R, Karis 2013), importance-sampled and read from the source's mip chain at the lod
// that matches each sample's solid angle (Colbert & Krivanek 2007), so a modest sample count
// does not alias. Roughness 0 copies the source at the level's resolution. Mode
// LUSTER_ENG_ENV_MODE_LUT writes the split-sum BRDF LUT (u = N.V, v = roughness).
#extension GL_GOOGLE_include_directive : require
#include "engine/engine_shared.h"

layout(local_size_x = LUSTER_ENG_ENV_WG, local_size_y = LUSTER_ENG_ENV_WG) in;
layout(set = 0, binding = LUSTER_ENG_BIND_ENV_SOURCE) uniform sampler2D sourceTex;
layout(set = 0, binding = LUSTER_ENG_BIND_ENV_OUT, rgba16f) uniform writeonly image2D outImage;
layout(push_constant, std430) uniform Params { LusterEngEnvFilterParams p; };

void main() {
  ivec2 xy = ivec2(gl_GlobalInvocationID.xy);
  if (xy.x >= p.outWidth || xy.y >= p.outHeight) return;
  vec2 uv = (vec2(xy) + 0.5) / vec2(p.outWidth, p.outHeight);
  if (p.mode == LUSTER_ENG_ENV_MODE_LUT) {
    imageStore(outImage, xy, vec4(luster_eng_brdf_lut(uv.x, uv.y, uint(p.sampleCount)), 0.0, 1.0));
    return;
  }
  vec3 R = luster_eng_equirect_dir(uv);
  if (p.roughness <= 0.0) {
    imageStore(outImage, xy, vec4(textureLod(sourceTex, uv, p.sourceLod).rgb, 1.0));
    return;
  }
  float alpha = p.roughness * p.roughness;
  float a2 = alpha * alpha;
  vec3 T = luster_eng_tangent(R);
  vec3 B = cross(R, T);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  uint n = uint(p.sampleCount);
  for (uint i = 0u; i < n; ++i) {
    vec3 h = luster_eng_ggx_half(luster_eng_hammersley(i, n), alpha);
    vec3 H = T * h.x + B * h.y + R * h.z;
    vec3 L = 2.0 * dot(R, H) * H - R;
    float NL = dot(R, L);
    if (NL <= 0.0) continue;
    // pdf(L) = D NH / (4 VH) = D / 4 with N = V; the sample covers 1 / (n pdf) steradians, a
    // source texel at L's latitude 2 pi^2 / (w h) * sin(theta).
    float pdf = luster_eng_ggx_d(h.z, a2) * 0.25;
    vec2 uvL = luster_eng_equirect_uv(L);
    float texel = p.sourceTexelOmega * max(sin(uvL.y * LUSTER_ENG_PI), 1e-3);
    float lod = max(0.5 * log2(1.0 / (float(n) * pdf * texel)) + 1.0, 0.0);
    sum += textureLod(sourceTex, uvL, lod).rgb * NL;
    weight += NL;
  }
  imageStore(outImage, xy, vec4(sum / max(weight, 1e-6), 1.0));
}
