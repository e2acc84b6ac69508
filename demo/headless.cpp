// luster-demo --headless: the walkthrough, offscreen, through engine::StereoRenderer.
#include "options.h"

#include "gbuffer/environment.h"
#include "io/image_io.h"
#include "scene/scene_description.h"

#include <luster/reference.h>

#include <luster/display.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace luster::demo {
namespace {

using engine::FloatImage;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = p * double(v.size() - 1);
  const size_t lo = size_t(pos), hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - double(lo));
}

/// Composite L = D + S and R likewise from the four RGBA layers.
void composite(const std::vector<float> layers[4], uint32_t w, uint32_t h, FloatImage& left, FloatImage& right) {
  left = {w, h, 4, std::vector<float>(size_t(w) * h * 4)};
  right = left;
  for (size_t i = 0; i < size_t(w) * h; ++i) {
    for (int c = 0; c < 3; ++c) {
      left.pixels[i * 4 + size_t(c)] = layers[0][i * 4 + size_t(c)] + layers[2][i * 4 + size_t(c)];
      right.pixels[i * 4 + size_t(c)] = layers[1][i * 4 + size_t(c)] + layers[3][i * 4 + size_t(c)];
    }
    left.pixels[i * 4 + 3] = layers[0][i * 4 + 3];
    right.pixels[i * 4 + 3] = layers[1][i * 4 + 3];
  }
}

FloatImage sideBySide(const FloatImage& l, const FloatImage& r) {
  FloatImage o{l.width * 2, l.height, 4, std::vector<float>(size_t(l.width) * 2 * l.height * 4)};
  for (uint32_t y = 0; y < l.height; ++y) {
    std::copy_n(&l.pixels[size_t(y) * l.width * 4], l.width * 4, &o.pixels[size_t(y) * o.width * 4]);
    std::copy_n(&r.pixels[size_t(y) * r.width * 4], r.width * 4, &o.pixels[(size_t(y) * o.width + l.width) * 4]);
  }
  return o;
}

bool dumpLastFrame(engine::Device& dev, engine::StereoRenderer& r, const Options& o, const engine::Buffer& debug,
                   std::string& error) {
  const fs::path dir = o.dump;
  engine::GBufferTargets& t = r.cyclopean(o.stereo.supersample, o.stereo.guardBandPx);
  const uint32_t w = t.width, h = t.height;
  const char* targetNames[4] = {"depth", "normal", "diffuse", "specular"};
  const engine::Image* images[4] = {&t.depth, &t.normal, &t.diffuse, &t.specular};
  FloatImage decoded[4];
  for (int i = 0; i < 4; ++i) {
    std::vector<uint8_t> bytes;
    if (!readbackImage(dev, *images[i], VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bytes) ||
        !decodeToRgba(images[i]->format, w, h, bytes, decoded[i], error)) {
      if (error.empty()) error = "reading back the G-buffer failed.";
      return false;
    }
  }
  // Float EXRs of every target, plus display previews: depth scaled by its maximum (near = white,
  // sky = black), normals as n * 0.5 + 0.5 (sky black), the layers tonemapped, and their sum.
  std::vector<float> depth(size_t(w) * h);
  for (size_t k = 0; k < depth.size(); ++k) depth[k] = decoded[0].pixels[k * 4];
  const float dmax = std::max(1e-9f, *std::max_element(depth.begin(), depth.end()));
  FloatImage depthPreview{w, h, 1, depth}, normalPreview{w, h, 3, {}}, rgb[4], composite{w, h, 3, {}};
  for (size_t k = 0; k < depth.size(); ++k) depthPreview.pixels[k] = depth[k] / dmax;
  for (int i = 1; i < 4; ++i) {
    rgb[i] = {w, h, 3, {}};
    for (size_t k = 0; k < depth.size(); ++k)
      for (int c = 0; c < 3; ++c) rgb[i].pixels.push_back(decoded[i].pixels[k * 4 + size_t(c)]);
  }
  for (size_t k = 0; k < rgb[1].pixels.size(); ++k) {
    normalPreview.pixels.push_back(depth[k / 3] == 0.0f ? 0.0f : rgb[1].pixels[k] * 0.5f + 0.5f);
    composite.pixels.push_back(rgb[2].pixels[k] + rgb[3].pixels[k]);
  }
  if (!engine::writeExrMap((dir / "depth.exr").string(), w, h, depth, error)) return false;
  for (int i = 1; i < 4; ++i) {
    if (!writeExr((dir / (std::string(targetNames[i]) + ".exr")).string(), rgb[i], error)) return false;
  }
  if (!writePngDirect((dir / "depth_preview.png").string(), depthPreview, error) ||
      !writePngDirect((dir / "normal_preview.png").string(), normalPreview, error) ||
      !writePngTonemapped((dir / "diffuse_preview.png").string(), rgb[2], o.exposure, error) ||
      !writePngTonemapped((dir / "specular_preview.png").string(), rgb[3], o.exposure, error) ||
      !writePngTonemapped((dir / "composite_preview.png").string(), composite, o.exposure, error)) {
    return false;
  }
  {  // the roughness target (R8_UNORM): what the glossiness term w_g reads with --gloss
    std::vector<uint8_t> bytes;
    if (!readbackImage(dev, t.roughness, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bytes) ||
        bytes.size() < depth.size()) {
      error = "reading back the G-buffer's roughness target failed.";
      return false;
    }
    std::vector<float> rough(depth.size());
    for (size_t k = 0; k < rough.size(); ++k) rough[k] = float(bytes[k]) / 255.0f;
    if (!engine::writeExrMap((dir / "roughness.exr").string(), w, h, rough, error)) return false;
  }
  if (!debug.mapped) return true;  // the maps exist for the performance path only
  const float* base = static_cast<const float*>(debug.mapped);
  for (int k = 0; k < kMapCount; ++k) {  // the viewer's maps: w_c .. hole_R, w_g, w_z
    const float* plane = base + debugPlaneOffset(kMapPlanes[k], w, h);
    std::vector<float> v(plane, plane + size_t(w) * h);
    if (!engine::writeExrMap((dir / (std::string(kMapNames[k]) + ".exr")).string(), w, h, v, error)) return false;
  }
  return true;
}

std::string shortNumber(float v) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.6g", double(v));
  return b;
}

}  // namespace

int runHeadless(const Options& o) {
  std::string error;
  engine::Scene scene;
  engine::CameraPath path;
  std::vector<std::string> warnings;
  if (!engine::loadAnyScene(o.scene, scene, path, error, &warnings)) {  // before anything is written
    std::fprintf(stderr, "luster-demo: %s\n", error.c_str());
    return 1;
  }
  if (!o.environment.empty()) {
    engine::setEnvironmentFile(scene, o.environment);
    engine::EnvironmentImage check;  // refused before anything is written
    if (!engine::loadEnvironmentFile(o.environment, check, error)) {
      std::fprintf(stderr, "luster-demo: %s\n", error.c_str());
      return 1;
    }
  }
  const size_t warningCount = engine::printSceneWarnings("luster-demo", warnings);
  engine::DeviceOptions dopt;
  dopt.preference = o.device;
  auto dev = engine::Device::create(dopt, error);
  if (!dev) {
    std::fprintf(stderr, "luster-demo: %s\n", error.c_str());
    return 1;
  }
  auto renderer = engine::StereoRenderer::create(*dev, scene, o.width, o.height, error, o.stereo.guardBandPx);
  if (!renderer) {
    std::fprintf(stderr, "luster-demo: %s\n", error.c_str());
    return 1;
  }
  std::error_code ec;
  for (const std::string& dir : {o.out, o.dump}) {
    if (!dir.empty() && (fs::create_directories(dir, ec), ec)) {
      std::fprintf(stderr, "luster-demo: cannot create %s: %s\n", dir.c_str(), ec.message().c_str());
      return 1;
    }
  }
  std::printf("luster-demo: %s (%zu triangles, %zu loader warnings) on %s, %ux%u per eye, %d frames -> %s\n",
              scene.name.c_str(), scene.triangleCount(), warningCount, dev->name().c_str(), o.width, o.height, o.frames,
              o.out.c_str());

  engine::Buffer debug{};
  const bool perf = o.method == engine::Method::Performance;
  if (!o.dump.empty() && perf) {
    const uint32_t ss = o.stereo.supersample;
    // With a guard band the maps keep the input's planes: s (W + 2G) x s H.
    debug = engine::createBuffer(*dev, debugMapsSize((o.width + 2 * o.stereo.guardBandPx) * ss, o.height * ss),
                                 VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  }
  // The rig: each frame's depth (copied in its command buffer) sets the next frame's rig; frame 0's
  // comes from a G-buffer of its own view rendered first (auto only).
  auto rig = engine::RigController::create(*dev, o.width * o.stereo.supersample, o.rig.mode, o.rig.budget, o.stereo.rig,
                                           error);
  if (!rig) {
    std::fprintf(stderr, "luster-demo: %s\n", error.c_str());
    return 1;
  }
  const float hfov = engine::horizontalFov(path.yfov, o.width, o.height);
  // The rig measures what the eyes show: with a guard band, the middle of the wider centre view.
  const uint32_t eyeColumns = o.width * o.stereo.supersample;
  std::vector<engine::RigFrameRecord> rigFrames;
  std::vector<double> frameMs, passMs, rigMs;
  int status = 0;
  if (o.rig.mode == engine::RigMode::Auto && o.frames > 0) {
    bool recorded = true;
    const double wall = dev->submitAndWait([&](VkCommandBuffer cmd) {
      recorded =
          renderer->record(cmd, engine::Method::OneViewGBuffer, path.at(0.0f).world(), path.yfov, o.stereo, error);
      rig->record(cmd, renderer->lastDepth(), renderer->lastFirstPersonMask(), eyeColumns);
    });
    if (!recorded || wall < 0.0) {
      std::fprintf(stderr, "luster-demo: %s\n", error.empty() ? "the rig's first measurement failed." : error.c_str());
      return 1;
    }
    rig->prime(renderer->nearPlane(), hfov);
  }
  for (int f = 0; f < o.frames && status == 0; ++f) {
    const bool last = f == o.frames - 1;
    const float t = o.frames == 1 ? o.t : float(f) / float(o.frames - 1);
    const glm::mat4 world = path.at(t).world();
    engine::StereoSettings s = o.stereo;
    s.rig = rig->rig();
    s.debugMaps = last ? debug.buffer : VK_NULL_HANDLE;
    s.roughnessTarget = last && !o.dump.empty();  // dumped as roughness.exr
    bool recorded = true;
    const double wall = dev->submitAndWait([&](VkCommandBuffer cmd) {
      recorded = renderer->record(cmd, o.method, world, path.yfov, s, error);
      if (recorded) rig->record(cmd, renderer->lastDepth(), renderer->lastFirstPersonMask(), eyeColumns);
    });
    if (!recorded || wall < 0.0) {
      if (error.empty()) error = "the frame's submit failed.";
      status = 1;
      break;
    }
    frameMs.push_back(wall);
    const engine::RigValues used = rig->state().values;
    const auto rigStart = std::chrono::steady_clock::now();
    rig->update(renderer->nearPlane(), hfov);  // this frame's depth -> the next frame's rig
    rigMs.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - rigStart).count());
    rigFrames.push_back(engine::frameRecord(used, rig->state().range, o.width, hfov));
    engine::PassTimes pt;
    if (renderer->passTimes(pt)) passMs.push_back(pt.total);
    if (!(last || f % o.pngEvery == 0)) continue;

    std::vector<float> layers[4];
    if (!renderer->readLayers(layers)) {
      error = "reading back the stereo layers failed.";
      status = 1;
      break;
    }
    FloatImage left, right;
    composite(layers, o.width, o.height, left, right);
    // The HUD after the reprojection, at its own depth (demo/hud.h): never reprojected.
    if (o.hud.enabled) {
      const float shift = hudShiftPx(renderer->projection(path.yfov)[0][0], o.width, s.rig.interaxial,
                                     s.rig.zeroParallaxDistance, hudDepthOf(o.hud, s.rig.zeroParallaxDistance));
      drawHudCrosshair(left, right, shift);
    }
    char stem[64];
    std::snprintf(stem, sizeof(stem), "frame_%04d_", f);
    const std::string base = (fs::path(o.out) / stem).string();
    bool ok = engine::writePngDirect(base + "anaglyph.png", engine::anaglyphSrgb(left, right, o.exposure), error) &&
              engine::writePngTonemapped(base + "sbs.png", sideBySide(left, right), o.exposure, error);
    if (ok && last) {
      const std::string dir = fs::path(o.out).string() + "/";
      ok = engine::writePngTonemapped(dir + "left.png", left, o.exposure, error) &&
           engine::writePngTonemapped(dir + "right.png", right, o.exposure, error) &&
           engine::writeExr(dir + "left.exr", left, error) && engine::writeExr(dir + "right.exr", right, error);
      if (ok && !o.dump.empty()) ok = dumpLastFrame(*dev, *renderer, o, debug, error);
    }
    if (!ok) status = 1;
    std::printf("\r  frame %d/%d  %.1f ms", f + 1, o.frames, wall);
    std::fflush(stdout);
  }
  std::printf("\n");
  if (status == 0) {
    char summary[1200];
    std::snprintf(summary, sizeof(summary),
                  "%s on %s, %ux%u per eye, %zu frames: frame wall ms (G-buffer + stereo passes, submit+wait) "
                  "median %.2f p10 %.2f p90 %.2f; luster::passes GPU ms median %.2f; %zu loader warnings\n%s; "
                  "measurement on the host %.3f ms median\n",
                  scene.name.c_str(), dev->name().c_str(), o.width, o.height, frameMs.size(), percentile(frameMs, 0.5),
                  percentile(frameMs, 0.1), percentile(frameMs, 0.9), percentile(passMs, 0.5), warningCount,
                  engine::rigSummary(o.rig, rigFrames).c_str(), percentile(rigMs, 0.5));
    std::string json = "{\n  \"device\": \"" + dev->name() + "\",\n  \"scene\": \"" + scene.name + "\",\n";
    json += "  \"width\": " + std::to_string(o.width) + ",\n  \"height\": " + std::to_string(o.height) + ",\n";
    json += "  \"guard_band_px\": " + std::to_string(o.stereo.guardBandPx) + ",\n";
    json += "  \"frames\": " + std::to_string(frameMs.size()) +
            ",\n  \"frame_ms\": {\"median\": " + std::to_string(percentile(frameMs, 0.5)) +
            ", \"p10\": " + std::to_string(percentile(frameMs, 0.1)) +
            ", \"p90\": " + std::to_string(percentile(frameMs, 0.9)) +
            "},\n  \"passes_ms_median\": " + std::to_string(percentile(passMs, 0.5)) +
            ",\n  \"near_plane\": " + shortNumber(renderer->nearPlane()) +
            ",\n  \"rig\": " + engine::rigJson(o.rig, rigFrames, "  ") + "\n}\n";
    std::fputs(summary, stdout);
    if (!engine::writeTextAtomic((fs::path(o.out) / "frametimes.json").string(), json, error) ||
        !engine::writeTextAtomic((fs::path(o.out) / "summary.txt").string(), summary, error)) {
      status = 1;
    }
  }
  if (debug.buffer) engine::destroyBuffer(*dev, debug);
  if (status != 0) std::fprintf(stderr, "luster-demo: %s\n", error.c_str());
  if (dev->validationErrorCount() > 0) {
    std::fprintf(stderr, "luster-demo: %u validation errors\n", dev->validationErrorCount());
    status = status ? status : 3;
  }
  return status;
}

}  // namespace luster::demo
