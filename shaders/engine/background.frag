#version 460
// Luster engine G-buffer pass, the background: the environment (the prefiltered chain's level 0,
// roughness 0) in the pixel's view direction. It is infinitely far, so it is view independent
// in the stereo sense and goes to the diffuse layer; normal, specular and roughness stay as
// cleared (sky = depth 0, the passes' input contract). Forward variant: the colour, alpha 1.
#extension GL_GOOGLE_include_directive : require
#include "engine/engine_shared.h"

layout(location = 0) in vec2 inNdc;

layout(set = 0, binding = LUSTER_ENG_BIND_VIEW, std140) uniform ViewBlock { LusterEngView view; };
layout(set = 0, binding = LUSTER_ENG_BIND_ENVIRONMENT) uniform sampler2D environmentTex;

layout(constant_id = LUSTER_ENG_SPEC_FORWARD) const bool LUSTER_ENG_FORWARD = false;

layout(location = 0) out vec4 outColor0;
layout(location = 1) out vec4 outDiffuse;
layout(location = 2) out vec4 outSpecular;
layout(location = 3) out vec4 outRoughness;
layout(location = 4) out vec4 outFirstPerson;  // the G-buffer's fifth target: the sky is never first person

void main() {
  // Two points on the pixel's ray (near plane and half-way to infinity) give its direction.
  vec4 a = view.invViewProj * vec4(inNdc, 1.0, 1.0);
  vec4 b = view.invViewProj * vec4(inNdc, 0.5, 1.0);
  vec3 dir = normalize(b.xyz / b.w - a.xyz / a.w);
  vec3 sky = min(textureLod(environmentTex, luster_eng_equirect_uv(dir), 0.0).rgb, vec3(64512.0));
  if (LUSTER_ENG_FORWARD) {
    outColor0 = vec4(sky, 1.0);
    return;
  }
  outColor0 = vec4(0.0);
  outDiffuse = vec4(sky, 1.0);
  outSpecular = vec4(0.0);
  outRoughness = vec4(0.0);
  outFirstPerson = vec4(0.0);
}
