#version 460
// Luster engine G-buffer pass, vertex stage: object to world to clip, world-space frame out.
#extension GL_GOOGLE_include_directive : require
#include "engine/engine_shared.h"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv;
layout(location = 4) in vec2 inUv1;

layout(set = 0, binding = LUSTER_ENG_BIND_VIEW, std140) uniform ViewBlock { LusterEngView view; };
layout(push_constant, std430) uniform DrawBlock { LusterEngDraw draw; };

layout(location = 0) out vec3 outWorldPos;
layout(location = 1) out vec3 outWorldNormal;
layout(location = 2) out vec4 outWorldTangent;
layout(location = 3) out vec2 outUv;
layout(location = 4) out vec2 outUv1;

void main() {
  vec4 world = draw.model * vec4(inPosition, 1.0);
  mat3 normalMatrix = mat3(draw.normal0.xyz, draw.normal1.xyz, draw.normal2.xyz);
  outWorldPos = world.xyz;
  outWorldNormal = normalMatrix * inNormal;
  // Tangents follow the surface (model matrix); a mirrored transform flips the bitangent.
  outWorldTangent = vec4(mat3(draw.model) * inTangent.xyz, inTangent.w * draw.params.y);
  outUv = inUv;
  outUv1 = inUv1;
  gl_Position = view.viewProj * world;
}
