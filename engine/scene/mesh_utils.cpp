// Luster engine: mesh helpers (bounds, generated normals/tangents, primitive shapes).
#include "scene/mesh_utils.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace luster::engine {

namespace {

constexpr float kPi = 3.14159265358979f;

// Any unit vector perpendicular to n (n unit length).
glm::vec3 anyPerpendicular(const glm::vec3& n) {
  const glm::vec3 a = std::abs(n.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  return glm::normalize(glm::cross(a, n));
}

// Triangles of the procedural shapes are written counter-clockwise seen from outside (glTF's
// front face); this pass enforces it against the analytic normals so a sign slip in a
// generator cannot turn a shape inside out.
void orientToNormals(Mesh& m) {
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    const Vertex& a = m.vertices[m.indices[t]];
    const Vertex& b = m.vertices[m.indices[t + 1]];
    const Vertex& c = m.vertices[m.indices[t + 2]];
    const glm::vec3 g = glm::cross(b.position - a.position, c.position - a.position);
    if (glm::dot(g, a.normal + b.normal + c.normal) < 0.0f) std::swap(m.indices[t + 1], m.indices[t + 2]);
  }
}

void finish(Mesh& m) {
  orientToNormals(m);
  generateTangents(m);
  computeMeshBounds(m);
}

}  // namespace

void computeMeshBounds(Mesh& mesh) {
  if (mesh.vertices.empty()) {
    mesh.boundsMin = mesh.boundsMax = glm::vec3(0.0f);
    return;
  }
  mesh.boundsMin = mesh.boundsMax = mesh.vertices.front().position;
  for (const Vertex& v : mesh.vertices) {
    mesh.boundsMin = glm::min(mesh.boundsMin, v.position);
    mesh.boundsMax = glm::max(mesh.boundsMax, v.position);
  }
}

void generateFlatNormals(Mesh& mesh) {
  std::vector<Vertex> out;
  out.reserve(mesh.indices.size());
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    Vertex v[3] = {mesh.vertices[mesh.indices[t]], mesh.vertices[mesh.indices[t + 1]],
                   mesh.vertices[mesh.indices[t + 2]]};
    glm::vec3 n = glm::cross(v[1].position - v[0].position, v[2].position - v[0].position);
    const float len = glm::length(n);
    // A zero-area triangle has no normal; +Z keeps the vertex valid (it covers no pixels anyway).
    n = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
    for (Vertex& x : v) {
      x.normal = n;
      out.push_back(x);
    }
  }
  mesh.vertices = std::move(out);
  for (size_t i = 0; i < mesh.indices.size(); ++i) mesh.indices[i] = static_cast<uint32_t>(i);
}

void generateTangents(Mesh& mesh) {
  const size_t n = mesh.vertices.size();
  std::vector<glm::vec3> tan(n, glm::vec3(0.0f)), bit(n, glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const Vertex& a = mesh.vertices[i[0]];
    const Vertex& b = mesh.vertices[i[1]];
    const Vertex& c = mesh.vertices[i[2]];
    const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
    const glm::vec2 d1 = b.uv - a.uv, d2 = c.uv - a.uv;
    const float det = d1.x * d2.y - d2.x * d1.y;
    if (std::abs(det) < 1e-12f || !std::isfinite(det)) continue;
    // Solve [e1 e2] = [T B] [d1 d2]; unnormalised, so big triangles weigh more.
    const glm::vec3 tt = (e1 * d2.y - e2 * d1.y) / det;
    const glm::vec3 bb = (e2 * d1.x - e1 * d2.x) / det;
    for (uint32_t k : i) {
      tan[k] += tt;
      bit[k] += bb;
    }
  }
  for (size_t k = 0; k < n; ++k) {
    Vertex& v = mesh.vertices[k];
    const glm::vec3 nn = v.normal;
    glm::vec3 t = tan[k] - nn * glm::dot(nn, tan[k]);
    const float len = glm::length(t);
    if (!(len > 1e-8f) || !std::isfinite(len)) {
      v.tangent = glm::vec4(anyPerpendicular(nn), 1.0f);
      continue;
    }
    t /= len;
    const float w = glm::dot(glm::cross(nn, t), bit[k]) < 0.0f ? -1.0f : 1.0f;
    v.tangent = glm::vec4(t, w);
  }
}

Mesh makeUvSphere(float radius, int segments, int rings) {
  segments = std::max(segments, 3);
  rings = std::max(rings, 2);
  Mesh m;
  // One extra column duplicates the seam so u runs 0..1 without wrapping.
  for (int r = 0; r <= rings; ++r) {
    const float v = static_cast<float>(r) / static_cast<float>(rings);
    const float theta = v * kPi;  // 0 at the north pole (+Y)
    for (int s = 0; s <= segments; ++s) {
      const float u = static_cast<float>(s) / static_cast<float>(segments);
      const float phi = u * 2.0f * kPi;
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
      Vertex vx;
      vx.position = radius * n;
      vx.normal = n;
      vx.uv = glm::vec2(u, v);
      m.vertices.push_back(vx);
    }
  }
  const uint32_t row = static_cast<uint32_t>(segments + 1);
  for (uint32_t r = 0; r < static_cast<uint32_t>(rings); ++r) {
    for (uint32_t s = 0; s < static_cast<uint32_t>(segments); ++s) {
      const uint32_t a = r * row + s, b = a + row, c = b + 1, d = a + 1;
      // The pole rows are fans: skip the zero-area half of each quad.
      if (r != 0) m.indices.insert(m.indices.end(), {a, b, d});
      if (r + 1 != static_cast<uint32_t>(rings)) m.indices.insert(m.indices.end(), {d, b, c});
    }
  }
  finish(m);
  return m;
}

Mesh makeBox(const glm::vec3& size) {
  Mesh m;
  const glm::vec3 h = 0.5f * size;
  // Each face: normal n and in-plane axes u, v with cross(u, v) = n.
  const glm::vec3 faces[6][3] = {
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}, {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}}, {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}, {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},  {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  };
  const float corner[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (const auto& f : faces) {
    const uint32_t base = static_cast<uint32_t>(m.vertices.size());
    for (const auto& c : corner) {
      Vertex v;
      v.position = h * (f[0] + c[0] * f[1] + c[1] * f[2]);
      v.normal = f[0];
      v.uv = glm::vec2(0.5f * (c[0] + 1.0f), 0.5f * (1.0f - c[1]));
      m.vertices.push_back(v);
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  }
  finish(m);
  return m;
}

Mesh makeCylinder(float radius, float height, int segments, int stacks) {
  segments = std::max(segments, 3);
  stacks = std::max(stacks, 1);
  Mesh m;
  const float hy = 0.5f * height;
  const uint32_t row = static_cast<uint32_t>(segments + 1);
  for (int ring = 0; ring <= stacks; ++ring) {
    const float v01 = static_cast<float>(ring) / static_cast<float>(stacks);  // 0 at the top
    for (int s = 0; s <= segments; ++s) {
      const float u = static_cast<float>(s) / static_cast<float>(segments);
      const float phi = u * 2.0f * kPi;
      const glm::vec3 n(std::cos(phi), 0.0f, -std::sin(phi));
      Vertex v;
      v.position = radius * n + glm::vec3(0.0f, hy - height * v01, 0.0f);
      v.normal = n;
      v.uv = glm::vec2(u, v01);
      m.vertices.push_back(v);
    }
  }
  for (uint32_t r = 0; r < static_cast<uint32_t>(stacks); ++r) {
    for (uint32_t s = 0; s < static_cast<uint32_t>(segments); ++s) {
      const uint32_t a = r * row + s;
      m.indices.insert(m.indices.end(), {a, a + row, a + 1, a + 1, a + row, a + row + 1});
    }
  }
  // Caps: their own vertices with the axis normal, so the rim edge stays sharp.
  for (int cap = 0; cap < 2; ++cap) {
    const float y = cap == 0 ? hy : -hy;
    const glm::vec3 n(0.0f, cap == 0 ? 1.0f : -1.0f, 0.0f);
    const uint32_t centre = static_cast<uint32_t>(m.vertices.size());
    Vertex c;
    c.position = glm::vec3(0.0f, y, 0.0f);
    c.normal = n;
    c.uv = glm::vec2(0.5f);
    m.vertices.push_back(c);
    for (int s = 0; s < segments; ++s) {
      const float phi = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(segments);
      Vertex v;
      v.position = glm::vec3(radius * std::cos(phi), y, -radius * std::sin(phi));
      v.normal = n;
      v.uv = glm::vec2(0.5f + 0.5f * std::cos(phi), 0.5f - 0.5f * std::sin(phi));
      m.vertices.push_back(v);
    }
    for (uint32_t s = 0; s < static_cast<uint32_t>(segments); ++s) {
      const uint32_t a = centre + 1 + s, b = centre + 1 + (s + 1) % static_cast<uint32_t>(segments);
      m.indices.insert(m.indices.end(), {centre, a, b});
    }
  }
  finish(m);
  return m;
}

Mesh makeTorus(float major, float minor, int segments, int sides) {
  segments = std::max(segments, 3);
  sides = std::max(sides, 3);
  Mesh m;
  // Seam columns and rows are duplicated so u and v run 0..1 without wrapping (as the sphere).
  for (int i = 0; i <= segments; ++i) {
    const float u = static_cast<float>(i) / static_cast<float>(segments);
    const float phi = u * 2.0f * kPi;
    const glm::vec3 radial(std::cos(phi), 0.0f, -std::sin(phi));
    for (int j = 0; j <= sides; ++j) {
      const float v = static_cast<float>(j) / static_cast<float>(sides);
      const float theta = v * 2.0f * kPi;
      const glm::vec3 n = std::cos(theta) * radial + glm::vec3(0.0f, std::sin(theta), 0.0f);
      Vertex vx;
      vx.position = major * radial + minor * n;
      vx.normal = n;
      vx.uv = glm::vec2(u, v);
      m.vertices.push_back(vx);
    }
  }
  const uint32_t col = static_cast<uint32_t>(sides + 1);
  for (uint32_t i = 0; i < static_cast<uint32_t>(segments); ++i) {
    for (uint32_t j = 0; j < static_cast<uint32_t>(sides); ++j) {
      const uint32_t a = i * col + j, b = a + col;
      m.indices.insert(m.indices.end(), {a, b, a + 1, a + 1, b, b + 1});
    }
  }
  finish(m);
  return m;
}

}  // namespace luster::engine
