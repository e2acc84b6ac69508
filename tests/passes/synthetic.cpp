#include "synthetic.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace luster::test {

SyntheticScene defaultScene() {
  SyntheticScene s;
  s.spheres = {{-1.1f, -0.3f, -4.0f, 0.7f, {0.8f, 0.2f, 0.2f}},
               {0.9f, -0.6f, -3.0f, 0.4f, {0.2f, 0.6f, 0.9f}},
               {0.25f, 0.45f, -5.0f, 0.12f, {0.9f, 0.8f, 0.3f}}};
  return s;
}

void projection(float yfov, float aspect, float m[16]) {
  const float f = 1.0f / std::tan(0.5f * yfov);
  std::fill(m, m + 16, 0.0f);
  m[0] = f / aspect;  // [0][0]
  m[5] = -f;          // [1][1]
  m[11] = -1.0f;      // [2][3]
  m[14] = 0.1f;       // [3][2] = znear
}

namespace {

struct Hit {
  float t = std::numeric_limits<float>::infinity();
  float n[3] = {0, 0, 0};
  float albedo[3] = {0, 0, 0};
};

void normalize3(float v[3]) {
  const float l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  for (int i = 0; i < 3; ++i) v[i] /= l;
}

}  // namespace

cpu::Frame render(const SyntheticScene& sc, uint32_t W, uint32_t H, const float m[16]) {
  cpu::Frame f;
  f.width = W;
  f.height = H;
  const size_t n = size_t(W) * H;
  f.depth.assign(n, 0.0f);
  f.normal.assign(n, {0, 0, 0});
  f.diffuse.assign(n, {0, 0, 0, 1});
  f.specular.assign(n, {0, 0, 0, 1});
  const float sx = m[0], sy = -m[5], znear = m[14];
  for (uint32_t y = 0; y < H; ++y) {
    for (uint32_t x = 0; x < W; ++x) {
      // Ray through the pixel centre: ndc = (x + 0.5) / W * 2 - 1; Vulkan y down.
      const float nx = (float(x) + 0.5f) / float(W) * 2.0f - 1.0f;
      const float ny = (float(y) + 0.5f) / float(H) * 2.0f - 1.0f;
      float dir[3] = {nx / sx, -ny / sy, -1.0f};  // z component -1: t is the view distance
      Hit h;
      for (const Sphere& s : sc.spheres) {
        const float oc[3] = {-s.cx, -s.cy, -s.cz};
        const float a = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
        const float b = 2.0f * (oc[0] * dir[0] + oc[1] * dir[1] + oc[2] * dir[2]);
        const float c = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - s.r * s.r;
        const float disc = b * b - 4 * a * c;
        if (disc < 0) continue;
        const float t = (-b - std::sqrt(disc)) / (2 * a);
        if (t > 0 && t < h.t) {
          h.t = t;
          for (int i = 0; i < 3; ++i) h.n[i] = (dir[i] * t - (&s.cx)[i]) / s.r;
          std::copy(s.albedo, s.albedo + 3, h.albedo);
        }
      }
      if (sc.floor && dir[1] < 0) {
        const float t = sc.floorY / dir[1];
        if (t > 0 && t < h.t) {
          h.t = t;
          h.n[0] = 0, h.n[1] = 1, h.n[2] = 0;
          const float px = dir[0] * t, pz = dir[2] * t;
          const bool check = (int(std::floor(px * 2.0f)) + int(std::floor(pz * 2.0f))) & 1;
          h.albedo[0] = h.albedo[1] = h.albedo[2] = check ? 0.7f : 0.3f;
        }
      }
      if (sc.backWall) {
        const float t = sc.wallZ / dir[2];
        if (t > 0 && t < h.t) {
          h.t = t;
          h.n[0] = 0, h.n[1] = 0, h.n[2] = 1;
          const float px = dir[0] * t, py = dir[1] * t;
          const bool stripe = int(std::floor(px * 3.0f + 100.0f)) & 1;
          h.albedo[0] = stripe ? 0.6f : 0.4f;
          h.albedo[1] = 0.5f + 0.1f * std::sin(py * 4.0f);
          h.albedo[2] = 0.4f;
        }
      }
      const size_t i = size_t(y) * W + x;
      if (!std::isfinite(h.t)) {
        f.diffuse[i] = {0.2f, 0.3f, 0.5f, 1.0f};  // sky: depth 0 (reversed-Z far), normal 0
        continue;
      }
      const float p[3] = {dir[0] * h.t, dir[1] * h.t, dir[2] * h.t};
      f.depth[i] = znear / h.t;  // reversed-Z infinite: depth = znear / distance
      f.normal[i] = {h.n[0], h.n[1], h.n[2]};
      float l[3] = {sc.light[0] - p[0], sc.light[1] - p[1], sc.light[2] - p[2]};
      normalize3(l);
      float v[3] = {-p[0], -p[1], -p[2]};
      normalize3(v);
      float hv[3] = {l[0] + v[0], l[1] + v[1], l[2] + v[2]};
      normalize3(hv);
      const float ndl = std::max(0.0f, h.n[0] * l[0] + h.n[1] * l[1] + h.n[2] * l[2]);
      const float ndh = std::max(0.0f, h.n[0] * hv[0] + h.n[1] * hv[1] + h.n[2] * hv[2]);
      const float spec = ndl > 0 ? 4.0f * std::pow(ndh, sc.shininess) : 0.0f;
      f.diffuse[i] = {h.albedo[0] * (0.1f + ndl), h.albedo[1] * (0.1f + ndl), h.albedo[2] * (0.1f + ndl), 1.0f};
      f.specular[i] = {spec, spec, spec, 1.0f};
    }
  }
  return f;
}

cpu::Settings defaultSettings(const float proj[16]) {
  cpu::Settings s;
  std::copy(proj, proj + 16, s.projection);
  return s;
}

namespace {
double psnrOf(const std::vector<cpu::Vec4>& a, const std::vector<cpu::Vec4>& b, bool encode) {
  double se = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    const cpu::Vec4 x = encode ? cpu::encodeSrgb(a[i], 1.0f) : a[i];
    const cpu::Vec4 y = encode ? cpu::encodeSrgb(b[i], 1.0f) : b[i];
    for (int c = 0; c < 3; ++c) {
      const double d = double(x[size_t(c)]) - double(y[size_t(c)]);
      se += d * d;
      ++n;
    }
  }
  const double mse = se / double(std::max<size_t>(n, 1));
  return mse <= 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(1.0 / mse);
}
}  // namespace

double psnrSrgb(const std::vector<cpu::Vec4>& a, const std::vector<cpu::Vec4>& b) { return psnrOf(a, b, true); }
double psnrUnit(const std::vector<cpu::Vec4>& a, const std::vector<cpu::Vec4>& b) { return psnrOf(a, b, false); }

}  // namespace luster::test

// ---- Helpers added for the behaviour / hard-case tests -------------------------------------------
namespace luster::test {

std::vector<int> objectIds(const SyntheticScene& sc, uint32_t W, uint32_t H, const float m[16]) {
  std::vector<int> ids(size_t(W) * H, kSkyId);
  const float sx = m[0], sy = -m[5];
  for (uint32_t y = 0; y < H; ++y) {
    for (uint32_t x = 0; x < W; ++x) {
      const float nx = (float(x) + 0.5f) / float(W) * 2.0f - 1.0f;
      const float ny = (float(y) + 0.5f) / float(H) * 2.0f - 1.0f;
      const float dir[3] = {nx / sx, -ny / sy, -1.0f};
      float best = std::numeric_limits<float>::infinity();
      int id = kSkyId;
      for (size_t k = 0; k < sc.spheres.size(); ++k) {
        const Sphere& s = sc.spheres[k];
        const float oc[3] = {-s.cx, -s.cy, -s.cz};
        const float a = dir[0] * dir[0] + dir[1] * dir[1] + dir[2] * dir[2];
        const float b = 2.0f * (oc[0] * dir[0] + oc[1] * dir[1] + oc[2] * dir[2]);
        const float c = oc[0] * oc[0] + oc[1] * oc[1] + oc[2] * oc[2] - s.r * s.r;
        const float disc = b * b - 4 * a * c;
        if (disc < 0) continue;
        const float t = (-b - std::sqrt(disc)) / (2 * a);
        if (t > 0 && t < best) {
          best = t;
          id = int(k);
        }
      }
      if (sc.floor && dir[1] < 0) {
        const float t = sc.floorY / dir[1];
        if (t > 0 && t < best) {
          best = t;
          id = kFloorId;
        }
      }
      if (sc.backWall) {
        const float t = sc.wallZ / dir[2];
        if (t > 0 && t < best) {
          best = t;
          id = kWallId;
        }
      }
      ids[size_t(y) * W + x] = id;
    }
  }
  return ids;
}

SyntheticScene scaledScene(const SyntheticScene& s, float k) {
  SyntheticScene o = s;
  for (Sphere& sp : o.spheres) {
    sp.cx *= k;
    sp.cy *= k;
    sp.cz *= k;
    sp.r *= k;
  }
  o.floorY *= k;
  o.wallZ *= k;
  for (float& l : o.light) l *= k;
  return o;
}

cpu::Frame planarFrame(uint32_t W, uint32_t H, float z) {
  cpu::Frame f;
  f.width = W;
  f.height = H;
  const size_t n = size_t(W) * H;
  f.depth.assign(n, 0.1f / z);  // projection(): reversed-Z infinite, near 0.1
  f.normal.assign(n, {0.0f, 0.0f, 1.0f});
  f.diffuse.resize(n);
  f.specular.resize(n);
  for (uint32_t y = 0; y < H; ++y) {
    for (uint32_t x = 0; x < W; ++x) {
      const size_t i = size_t(y) * W + x;
      // Integer hash -> values in [0.05, 1]: no two neighbours alike, so shifts are visible.
      uint32_t h = x * 73856093u ^ y * 19349663u;
      h ^= h >> 13;
      h *= 0x5bd1e995u;
      h ^= h >> 15;
      const float r = 0.05f + 0.95f * float(h & 1023u) / 1023.0f;
      const float g = 0.05f + 0.95f * float((h >> 10) & 1023u) / 1023.0f;
      f.diffuse[i] = {r, g, 0.5f, 1.0f};
      f.specular[i] = {g, 0.05f + 0.95f * float((h >> 20) & 1023u) / 1023.0f, r, 1.0f};
    }
  }
  return f;
}

cpu::Vec3 edgeOnNormal(const cpu::Settings& settings, uint32_t inputWidth, uint32_t x) {
  cpu::FrameConstants k;
  const char* why = nullptr;
  if (!cpu::deriveConstants(settings, inputWidth, k, &why)) return {0.0f, 0.0f, 0.0f};
  const float u = (float(x) + 0.5f) * k.rayScale + k.rayBias;
  const float inv = 1.0f / std::sqrt(1.0f + u * u);
  return {inv, 0.0f, u * inv};
}

float maxRadiance(const std::vector<cpu::Vec4>& layer) {
  float m = 0.0f;
  for (const cpu::Vec4& c : layer) {
    for (int k = 0; k < 3; ++k) {
      if (std::isfinite(c[size_t(k)])) m = std::max(m, c[size_t(k)]);
    }
  }
  return m;
}

}  // namespace luster::test
