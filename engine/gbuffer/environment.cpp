// Luster engine: the HDR environment, CPU side (see environment.h).
#include "gbuffer/environment.h"

#include "engine/engine_shared.h"
#include "io/file_bytes.h"
#include "io/image_io.h"
#include "io/radiance_check.h"

#include <stb/stb_image.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>

namespace luster::engine {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kDeg = kPi / 180.0f;

glm::vec3 directionAt(float azimuthDeg, float elevationDeg) {
  // Azimuth 0 = -Z (the front, towards which a default camera looks), +90 = +X.
  const float a = azimuthDeg * kDeg, e = elevationDeg * kDeg;
  return {std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a)};
}

struct Softbox {
  glm::vec3 centre;    // unit direction
  float halfW, halfH;  // angular half sizes, radians
  glm::vec3 radiance;
};

// Coverage in [0,1] of a rectangular softbox at d, with a one-texel soft edge (no aliasing).
float softboxCoverage(const Softbox& b, const glm::vec3& d, float texel) {
  const float c = glm::dot(d, b.centre);
  if (c <= 0.0f) return 0.0f;
  glm::vec3 right = glm::cross(b.centre, glm::vec3(0.0f, 1.0f, 0.0f));
  right = glm::length(right) > 1e-4f ? glm::normalize(right) : glm::vec3(1.0f, 0.0f, 0.0f);
  const glm::vec3 up = glm::cross(right, b.centre);
  const float x = std::atan2(glm::dot(d, right), c), y = std::atan2(glm::dot(d, up), c);
  const float cx = glm::clamp((b.halfW - std::abs(x)) / texel + 0.5f, 0.0f, 1.0f);
  const float cy = glm::clamp((b.halfH - std::abs(y)) / texel + 0.5f, 0.0f, 1.0f);
  return cx * cy;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
  return ext;
}

}  // namespace

EnvironmentImage makeStudioEnvironment(uint32_t width) {
  EnvironmentImage env;
  env.width = width;
  env.height = width / 2;
  env.texels.resize(size_t(env.width) * env.height);
  const float texel = 2.0f * kPi / float(width);
  const Softbox boxes[3] = {
      {directionAt(-140.0f, 30.0f), 16.0f * kDeg, 10.0f * kDeg, glm::vec3(8.0f, 7.7f, 7.4f)},  // key
      {directionAt(120.0f, 12.0f), 9.0f * kDeg, 16.0f * kDeg, glm::vec3(2.6f, 2.7f, 2.9f)},    // fill
      {directionAt(0.0f, 60.0f), 30.0f * kDeg, 5.0f * kDeg, glm::vec3(5.0f)},                  // strip
  };
  const glm::vec3 sun = directionAt(-160.0f, 50.0f);
  const float sunRadius = 1.5f * kDeg;
  const glm::vec3 sunRadiance(450.0f, 410.0f, 350.0f);
  for (uint32_t y = 0; y < env.height; ++y)
    for (uint32_t x = 0; x < env.width; ++x) {
      const glm::vec3 d = shader::luster_eng_equirect_dir(
          glm::vec2((float(x) + 0.5f) / float(env.width), (float(y) + 0.5f) / float(env.height)));
      glm::vec3 c;
      if (d.y >= 0.0f) {  // the studio's backdrop: bright at the horizon, darker overhead
        const float t = std::pow(d.y, 0.6f);
        c = glm::mix(glm::vec3(0.28f, 0.29f, 0.31f), glm::vec3(0.07f, 0.08f, 0.11f), t);
      } else {  // a warm grey floor, brightest towards the horizon
        const float t = std::pow(-d.y, 0.5f);
        c = glm::mix(glm::vec3(0.16f, 0.15f, 0.13f), glm::vec3(0.05f, 0.045f, 0.04f), t);
      }
      for (const Softbox& b : boxes) c = glm::mix(c, b.radiance, softboxCoverage(b, d, texel));
      const float angle = std::acos(glm::clamp(glm::dot(d, sun), -1.0f, 1.0f));
      c = glm::mix(c, sunRadiance, glm::clamp((sunRadius - angle) / texel + 0.5f, 0.0f, 1.0f));
      env.texels[size_t(y) * env.width + x] = c;
    }
  return env;
}

EnvironmentImage makeUniformEnvironment(const glm::vec3& value, uint32_t width) {
  EnvironmentImage env;
  env.width = width;
  env.height = width / 2;
  env.texels.assign(size_t(env.width) * env.height, value);
  return env;
}

EnvironmentImage halveEnvironment(const EnvironmentImage& env) {
  EnvironmentImage h;
  h.width = std::max(env.width / 2, 1u);
  h.height = std::max(env.height / 2, 1u);
  h.texels.resize(size_t(h.width) * h.height);
  for (uint32_t y = 0; y < h.height; ++y)
    for (uint32_t x = 0; x < h.width; ++x) {
      const uint32_t x0 = std::min(2 * x, env.width - 1), x1 = std::min(2 * x + 1, env.width - 1);
      const uint32_t y0 = std::min(2 * y, env.height - 1), y1 = std::min(2 * y + 1, env.height - 1);
      h.texels[size_t(y) * h.width + x] = 0.25f * (env.at(x0, y0) + env.at(x1, y0) + env.at(x0, y1) + env.at(x1, y1));
    }
  return h;
}

namespace {

bool equirectangularShape(const std::string& path, uint64_t width, uint64_t height, std::string& error) {
  if (width < 8 || width != 2 * height) {
    error = path + ": an equirectangular environment must be 2:1 and at least 8x4 pixels, this one is " +
            std::to_string(width) + "x" + std::to_string(height);
    return false;
  }
  return true;
}

}  // namespace

bool loadEnvironmentFile(const std::string& path, EnvironmentImage& out, std::string& error) {
  const std::string ext = lowerExtension(path);
  if (ext != ".hdr" && ext != ".exr") {
    error = path + ": not an environment image (expected an equirectangular .hdr or .exr)";
    return false;
  }
  if (!std::filesystem::exists(path)) {
    error = path + ": environment file not found";
    return false;
  }
  EnvironmentImage env;
  if (ext == ".hdr") {
    // The whole file, checked before stb decodes it: stb allocates from the header alone and its
    // run-length decoder loops forever on a file cut off inside a scanline (radiance_check.h).
    std::vector<uint8_t> bytes;
    std::string why;
    RadianceHeader header;
    if (!readImageBytes(path, bytes, why) || !checkRadianceFile(bytes.data(), bytes.size(), header, why)) {
      error = path + ": not a readable Radiance .hdr image (the file " + why + ")";
      return false;
    }
    if (!equirectangularShape(path, header.width, header.height, error)) return false;  // before any pixel
    int w = 0, h = 0, n = 0;
    std::unique_ptr<float, void (*)(void*)> data(stbi_loadf_from_memory(bytes.data(), int(bytes.size()), &w, &h, &n, 3),
                                                 stbi_image_free);
    if (!data) {
      error = path + ": not a readable Radiance .hdr image (" + std::string(stbi_failure_reason()) + ")";
      return false;
    }
    env.width = uint32_t(w);
    env.height = uint32_t(h);
    env.texels.resize(size_t(w) * size_t(h));
    for (size_t i = 0; i < env.texels.size(); ++i)
      env.texels[i] = glm::vec3(data.get()[3 * i], data.get()[3 * i + 1], data.get()[3 * i + 2]);
  } else {
    FloatImage img;
    std::string why;
    if (!readExr(path, img, why)) {
      error = path + ": not a readable EXR image (" + why + ")";
      return false;
    }
    env.width = img.width;
    env.height = img.height;
    env.texels.resize(size_t(img.width) * img.height);
    for (uint32_t y = 0; y < img.height; ++y)
      for (uint32_t x = 0; x < img.width; ++x) {
        glm::vec3 c;
        for (uint32_t k = 0; k < 3; ++k) c[int(k)] = img.at(x, y, std::min(k, img.channels - 1));
        env.texels[size_t(y) * img.width + x] = c;
      }
  }
  if (!equirectangularShape(path, env.width, env.height, error)) return false;
  for (size_t i = 0; i < env.texels.size(); ++i) {
    glm::vec3& c = env.texels[i];
    for (int k = 0; k < 3; ++k) {
      if (!std::isfinite(c[k]) || c[k] < 0.0f) {
        error = path + ": texel (" + std::to_string(i % env.width) + ", " + std::to_string(i / env.width) + ") is " +
                (std::isnan(c[k])   ? "NaN"
                 : std::isinf(c[k]) ? "infinite"
                                    : "negative") +
                ": an environment must hold finite radiance >= 0";
        return false;
      }
      c[k] = std::min(c[k], kMaxRadiance);
    }
  }
  while (env.width > kMaxSourceWidth) env = halveEnvironment(env);
  out = std::move(env);
  return true;
}

bool loadEnvironment(const EnvironmentSettings& settings, EnvironmentImage& out, std::string& error) {
  if (settings.file.empty()) {
    out = makeStudioEnvironment();
    return true;
  }
  return loadEnvironmentFile(settings.file, out, error);
}

void projectIrradianceSh(const EnvironmentImage& source, glm::vec4 sh[9]) {
  EnvironmentImage env = source;
  while (env.width > 128) env = halveEnvironment(env);
  glm::vec3 c[9] = {};
  const float dPhi = 2.0f * kPi / float(env.width), dTheta = kPi / float(env.height);
  for (uint32_t y = 0; y < env.height; ++y) {
    const float v = (float(y) + 0.5f) / float(env.height);
    const float omega = dPhi * dTheta * std::sin(v * kPi);
    for (uint32_t x = 0; x < env.width; ++x) {
      const glm::vec3 d = shader::luster_eng_equirect_dir(glm::vec2((float(x) + 0.5f) / float(env.width), v));
      for (int i = 0; i < 9; ++i) c[i] += env.at(x, y) * (shader::luster_eng_sh_basis(i, d) * omega);
    }
  }
  for (int i = 0; i < 9; ++i) sh[i] = glm::vec4(c[i] * shader::luster_eng_sh_cosine(i), 0.0f);
}

}  // namespace luster::engine
