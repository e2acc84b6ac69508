#include "example.h"

#include "layers.h"
#include "png16.h"

#include <io/image_io.h>
#include <luster/display.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

namespace luster::convert {

namespace {

struct V {
  double x, y, z;
};
V operator+(V a, V b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
V operator-(V a, V b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
V operator*(V a, double s) { return {a.x * s, a.y * s, a.z * s}; }
double dot(V a, V b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V norm(V a) { return a * (1.0 / std::sqrt(dot(a, a))); }

}  // namespace

bool writeExample(const std::string& dir, std::string& error) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) {
    error = "Could not create " + dir + ": " + ec.message();
    return false;
  }
  const uint32_t W = 192, H = 128;
  const double nearZ = 1.0, farZ = 8.0, wallZ = 6.0;
  const double tx = std::tan(0.5 * 60.0 * 3.14159265358979323846 / 180.0), ty = tx * H / W;
  struct Sphere {
    V c;
    double r;
    V albedo;
  } spheres[2] = {{{-0.35, -0.05, -3.2}, 0.9, {0.75, 0.18, 0.12}}, {{1.25, -0.35, -2.5}, 0.4, {0.15, 0.35, 0.8}}};
  const V light{2.0, 3.0, 1.0};
  std::vector<float> diffuse(size_t(W) * H * 3), specular(size_t(W) * H * 3), normals(size_t(W) * H * 3);
  std::vector<uint16_t> depth(size_t(W) * H);
  // The same scene as a renderer's multi-layer EXR (Blender's pass names, linear, metric depth,
  // world-space normals of a camera turned by kYaw about the world's y axis).
  const double kYaw = 25.0 * 3.14159265358979323846 / 180.0, cy = std::cos(kYaw), sy = std::sin(kYaw);
  const auto toWorld = [&](V n) { return V{cy * n.x + sy * n.z, n.y, -sy * n.x + cy * n.z}; };
  std::vector<NamedChannel> layers;
  const char* kPasses[][2] = {{"DiffCol", "RGB"},  {"DiffDir", "RGB"},  {"DiffInd", "RGB"}, {"GlossCol", "RGB"},
                              {"GlossDir", "RGB"}, {"GlossInd", "RGB"}, {"Emit", "RGB"},    {"Normal", "XYZ"},
                              {"Combined", "RGB"}, {"Depth", "Z"}};
  for (const auto& p : kPasses)
    for (const char* c = p[1]; *c; ++c)
      layers.push_back({std::string("ViewLayer.") + p[0] + "." + *c, std::vector<float>(size_t(W) * H, 0.0f)});
  auto layer = [&](size_t pass, size_t comp) -> std::vector<float>& { return layers[pass * 3 + comp].values; };
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 0; x < W; ++x) {
      const V d{((x + 0.5) / W * 2.0 - 1.0) * tx, (1.0 - (y + 0.5) / H * 2.0) * ty, -1.0};  // z_view = -1 per unit t
      double t = wallZ;  // the wall at distance 6 (planar depth t since d.z = -1)
      V n{0, 0, 1}, albedo{0.6, 0.6, 0.55};
      double shin = 40.0, ks = 0.15;
      const V p0 = d * t;
      if ((int(std::floor(p0.x * 2.0)) + int(std::floor(p0.y * 2.0))) & 1) albedo = {0.35, 0.38, 0.42};
      for (const Sphere& s : spheres) {
        const double b = dot(d, s.c), c = dot(s.c, s.c) - s.r * s.r, a = dot(d, d);
        const double disc = b * b - a * c;
        if (disc < 0) continue;
        const double ts = (b - std::sqrt(disc)) / a;
        if (ts > 0 && ts < t) {
          t = ts;
          n = norm(d * ts - s.c);
          albedo = s.albedo;
          shin = 250.0;
          ks = 1.6;
        }
      }
      const V p = d * t;
      const V l = norm(light - p), v = norm(p * -1.0), h = norm(l + v);
      const double ndl = std::max(0.0, dot(n, l));
      const size_t i = size_t(y) * W + x;
      const double spec = ndl > 0 ? ks * std::pow(std::max(0.0, dot(n, h)), shin) : 0.0;
      const double dr[3] = {albedo.x, albedo.y, albedo.z};
      for (int c = 0; c < 3; ++c) {
        diffuse[i * 3 + size_t(c)] = display::luster_srgb_encode(float(dr[c] * (0.85 * ndl + 0.12)));
        specular[i * 3 + size_t(c)] = float(spec);
      }
      const V nw = toWorld(n);
      for (size_t c = 0; c < 3; ++c) {
        layer(0, c)[i] = float(dr[c]);                                 // DiffCol: albedo
        layer(1, c)[i] = float(0.85 * ndl);                            // DiffDir
        layer(2, c)[i] = 0.12f;                                        // DiffInd: ambient
        layer(3, c)[i] = float(std::min(ks, 1.0));                     // GlossCol
        layer(4, c)[i] = float(spec / std::min(ks, 1.0));              // GlossDir
        layer(7, c)[i] = float(c == 0 ? nw.x : c == 1 ? nw.y : nw.z);  // Normal (world)
        layer(8, c)[i] = float(dr[c] * (0.85 * ndl + 0.12) + spec);    // Combined
      }
      layers.back().values[i] = float(t);  // Depth.Z: planar view distance
      normals[i * 3 + 0] = float(n.x * 0.5 + 0.5);
      normals[i * 3 + 1] = float(n.y * 0.5 + 0.5);
      normals[i * 3 + 2] = float(n.z * 0.5 + 0.5);
      depth[i] = uint16_t(std::lround(std::clamp((t - nearZ) / (farZ - nearZ), 0.0, 1.0) * 65535.0));
    }
  const std::string base = (std::filesystem::path(dir) / "").string();
  engine::FloatImage im;
  im.width = W;
  im.height = H;
  im.channels = 3;
  im.pixels = diffuse;
  if (!engine::writePngDirect(base + "diffuse.png", im, error)) return false;
  im.pixels = specular;
  if (!engine::writeExr(base + "specular.exr", im, error)) return false;
  if (!engine::writePngTonemapped(base + "specular_preview.png", im, 1.0f, error)) return false;  // for the docs
  im.pixels = normals;
  if (!engine::writePngDirect(base + "normals.png", im, error)) return false;
  if (!writePng16(base + "depth.png", W, H, 1, depth, error)) return false;
  // world_to_view = the inverse rotation (the camera sits at the world origin).
  const std::array<float, 16> worldToView = {float(cy), 0, float(-sy), 0, 0, 1, 0, 0,
                                             float(sy), 0, float(cy),  0, 0, 0, 0, 1};
  if (!writeLayersExr(base + "scene.exr", W, H, layers, nullptr, error)) return false;
  std::ostringstream json;
  json << "{\n  \"world_to_view\": [";
  for (int r = 0; r < 4; ++r) {
    json << (r ? ",\n                    [" : "[");
    for (int c = 0; c < 4; ++c) json << (c ? ", " : "") << worldToView[size_t(r) * 4 + size_t(c)];
    json << "]";
  }
  json << "],\n  \"hfov_deg\": 60\n}\n";
  return engine::writeTextAtomic(base + "camera.json", json.str(), error);
}

}  // namespace luster::convert
