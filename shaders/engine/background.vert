#version 460
// Luster engine G-buffer pass, the background: one full-screen triangle at the sky's depth (0,
// reversed-Z infinitely far), drawn after the scene with depth test GREATER_OR_EQUAL and no depth
// write, so it covers exactly the pixels no geometry reached.
layout(location = 0) out vec2 outNdc;

void main() {
  vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2)) * 2.0 - 1.0;
  outNdc = p;
  gl_Position = vec4(p, 0.0, 1.0);
}
