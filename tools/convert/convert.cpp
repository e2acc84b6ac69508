#include "convert.h"

#include <luster/display.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace luster::convert {

namespace fs = std::filesystem;

const char* const kMapNames[8] = {"w_c", "w_e", "w_a", "w", "wbar_L", "wbar_R", "hole_L", "hole_R"};

std::string Runner::deviceName() const {
  if (cpu_) return "CPU reference";
  if (device_) return device_->name();
  return "Vulkan device (not created)";
}

bool Runner::run(const PreparedSet& set, bool maps, RunResult& out, std::string& error) {
  const cpu::Frame& f = set.frame;
  const size_t n = size_t(f.width) * f.height;
  out = RunResult{};
  const auto t0 = std::chrono::steady_clock::now();
  if (cpu_) {
    cpu::Maps m;
    cpu::StereoResult r;
    const char* why = nullptr;
    if (!cpu::run(f, set.settings, m, r, &why)) {
      error = std::string("the CPU reference refused the frame: ") + (why ? why : "unknown reason");
      return false;
    }
    out.width = r.width;
    out.height = r.height;
    out.left.resize(n);
    out.right.resize(n);
    for (size_t i = 0; i < n; ++i) {
      out.left[i] = cpu::composite(r.diffuseLeft[i], r.specularLeft[i]);
      out.right[i] = cpu::composite(r.diffuseRight[i], r.specularRight[i]);
    }
    if (maps) out.maps = {m.wc, m.we, m.wa, m.w, m.wbarLeft, m.wbarRight, r.holeLeft, r.holeRight};
  } else {
    if (!device_) {
      if (!deviceError_.empty()) {
        error = deviceError_;
        return false;
      }
      owned_ = engine::Device::create(engine::DeviceOptions{}, deviceError_);
      if (!owned_) {
        deviceError_ = "no usable Vulkan device (" + deviceError_ + "); use --cpu for the CPU reference.";
        error = deviceError_;
        return false;
      }
      device_ = owned_.get();
    }
    if (!runner_ || f.width > runnerW_ || f.height > runnerH_) {
      runner_.reset();
      runnerW_ = std::max(runnerW_, f.width);
      runnerH_ = std::max(runnerH_, f.height);
      runner_ = engine::FrameRunner::create(*device_, runnerW_, runnerH_, set.settings.maxDisparityPx, error);
      if (!runner_) {
        runnerW_ = runnerH_ = 0;
        return false;
      }
    }
    engine::GpuFrameResult g;
    std::string why;
    if (runner_->run(f, set.settings, OutputForm::StereoPair, OutputEncoding::Linear, 1.0f, maps, g, why) !=
        Result::Success) {
      error = "the GPU library refused the frame: " + why;
      return false;
    }
    out.width = g.width;
    out.height = g.height;
    out.left = std::move(g.outputs[0]);
    out.right = std::move(g.outputs[1]);
    if (maps) {
      out.maps.resize(8);
      for (size_t p = 0; p < 8; ++p)
        out.maps[p].assign(g.debug.begin() + long(p * n), g.debug.begin() + long((p + 1) * n));
    }
  }
  out.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return true;
}

namespace {

engine::FloatImage rgbaImage(uint32_t w, uint32_t h, const std::vector<cpu::Vec4>& px) {
  engine::FloatImage im;
  im.width = w;
  im.height = h;
  im.channels = 4;
  im.pixels.resize(px.size() * 4);
  for (size_t i = 0; i < px.size(); ++i)
    for (size_t c = 0; c < 4; ++c) im.pixels[i * 4 + c] = px[i][c];
  return im;
}

/// A display preview of a map: weights and holes as grey [0,1]; w_a / max; signed shifts mid-grey.
engine::FloatImage mapPreview(uint32_t w, uint32_t h, const std::vector<float>& v, size_t index) {
  engine::FloatImage im;
  im.width = w;
  im.height = h;
  im.channels = 1;
  im.pixels.resize(v.size());
  float scale = 1.0f, bias = 0.0f;
  if (index == 2) scale = 1.0f / std::max(1.0f, *std::max_element(v.begin(), v.end()));
  if (index >= 3 && index <= 5) {
    scale = 0.5f / kMaxShiftPx;
    bias = 0.5f;
  }
  for (size_t i = 0; i < v.size(); ++i) im.pixels[i] = std::clamp(v[i] * scale + bias, 0.0f, 1.0f);
  return im;
}

}  // namespace

bool writeOutputs(const std::string& dir, const RunResult& r, float exposure, bool dump, bool previews,
                  std::string& error) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    error = "Could not create the output folder " + dir + (ec ? ": " + ec.message() : "") + ".";
    return false;
  }
  const uint32_t W = r.width, H = r.height;
  const std::string base = (fs::path(dir) / "").string();
  const engine::FloatImage L = rgbaImage(W, H, r.left), R = rgbaImage(W, H, r.right);
  if (!engine::writeExr(base + "left.exr", L, error) || !engine::writeExr(base + "right.exr", R, error) ||
      !engine::writePngTonemapped(base + "left.png", L, exposure, error) ||
      !engine::writePngTonemapped(base + "right.png", R, exposure, error))
    return false;
  engine::FloatImage sbs;
  sbs.width = 2 * W;
  sbs.height = H;
  sbs.channels = 4;
  sbs.pixels.resize(size_t(2) * W * H * 4);
  for (uint32_t y = 0; y < H; ++y)
    for (uint32_t x = 0; x < W; ++x)
      for (uint32_t c = 0; c < 4; ++c) {
        sbs.pixels[(size_t(y) * 2 * W + x) * 4 + c] = L.at(x, y, c);
        sbs.pixels[(size_t(y) * 2 * W + W + x) * 4 + c] = R.at(x, y, c);
      }
  if (!engine::writePngTonemapped(base + "sbs.png", sbs, exposure, error)) return false;
  // Anaglyph as the library's TonemappedSrgb anaglyph form: Dubois on tonemapped colours, then sRGB.
  engine::FloatImage eyes[2];
  for (int e = 0; e < 2; ++e) {
    const auto& src = e == 0 ? r.left : r.right;
    eyes[e] = {W, H, 4, std::vector<float>(size_t(W) * H * 4)};
    for (size_t i = 0; i < size_t(W) * H; ++i) std::copy(src[i].begin(), src[i].end(), &eyes[e].pixels[i * 4]);
  }
  const engine::FloatImage ana = engine::anaglyphSrgb(eyes[0], eyes[1], exposure);
  if (!engine::writePngDirect(base + "anaglyph.png", ana, error)) return false;
  if (dump) {
    for (size_t p = 0; p < 8 && p < r.maps.size(); ++p) {
      if (!engine::writeExrMap(base + kMapNames[p] + ".exr", W, H, r.maps[p], error)) return false;
      if (previews &&
          !engine::writePngDirect(base + "preview_" + kMapNames[p] + ".png", mapPreview(W, H, r.maps[p], p), error))
        return false;
    }
  }
  return true;
}

namespace {

std::string fmtMs(double ms) {
  std::ostringstream s;
  s << std::lround(ms) << " ms";
  return s.str();
}

/// Validates, runs and writes one set. false: `error` says why (nothing written unless the
/// failure is in writing itself).
bool convertSet(const Options& o, const std::vector<Constraint>& constraints, const InputSet& in,
                const std::string& outDir, Runner& runner, PreparedSet& set, RunResult& result, std::string& error) {
  if (!prepareSet(o, constraints, in, set, error)) return false;
  if (!runner.run(set, o.dump, result, error)) return false;
  return writeOutputs(outDir, result, o.exposure, o.dump, o.dumpPreviews, error);
}

std::string describe(const PreparedSet& set) {
  std::ostringstream s;
  s << set.frame.width << "x" << set.frame.height << ", f_px " << set.camera.fPx << ", interaxial "
    << set.camera.interaxial << ", zero parallax " << set.camera.zeroParallax << ", largest disparity "
    << set.camera.maxAbsDisparityPx << " px";
  return s.str();
}

}  // namespace

int runSingle(const Options& o, const std::vector<Constraint>& constraints, Runner& runner) {
  PreparedSet set;
  RunResult result;
  std::string error;
  const InputSet in{o.diffuse, o.specular, o.depth, o.normals};
  if (!convertSet(o, constraints, in, o.out, runner, set, result, error)) {
    std::fprintf(stderr, "luster-convert: error: %s\n", error.c_str());
    return 1;
  }
  std::printf("luster-convert: %s; %s on %s -> %s\n", describe(set).c_str(), fmtMs(result.ms).c_str(),
              runner.deviceName().c_str(), o.out.c_str());
  return 0;
}

int runBatch(const Options& o, const std::vector<Constraint>& constraints, Runner& runner) {
  std::ifstream list(o.batch);
  if (!list) {
    std::fprintf(stderr, "luster-convert: error: cannot open the batch list %s.\n", o.batch.c_str());
    return 1;
  }
  struct Entry {
    int line = 0;
    std::vector<std::string> paths;
  };
  std::vector<Entry> entries;
  std::string text;
  for (int lineNo = 1; std::getline(list, text); ++lineNo) {
    const size_t hash = text.find('#');
    if (hash != std::string::npos) text.erase(hash);
    std::istringstream words(text);
    Entry e;
    e.line = lineNo;
    for (std::string w; words >> w;) e.paths.push_back(w);
    if (!e.paths.empty()) entries.push_back(std::move(e));
  }
  if (entries.empty()) {
    std::fprintf(stderr, "luster-convert: error: the batch list %s holds no input sets.\n", o.batch.c_str());
    return 1;
  }
  const fs::path listDir = fs::path(o.batch).parent_path();
  auto resolve = [&](const std::string& p) { return fs::path(p).is_absolute() ? p : (listDir / p).string(); };
  const size_t total = entries.size();
  std::vector<std::string> failures;
  for (size_t k = 0; k < total; ++k) {
    const Entry& e = entries[k];
    const std::string stem = fs::path(e.paths[0]).stem().string();
    const std::string name = std::to_string(k + 1) + "_" + (stem.empty() ? "set" : stem);
    std::printf("[%zu/%zu] %s ... ", k + 1, total, name.c_str());
    std::fflush(stdout);
    std::string error;
    PreparedSet set;
    RunResult result;
    const auto t0 = std::chrono::steady_clock::now();
    bool ok = false;
    if (e.paths.size() != 3 && e.paths.size() != 4) {
      error = o.batch + " line " + std::to_string(e.line) +
              ": expected 3 or 4 file names (diffuse specular depth [normals]), got " + std::to_string(e.paths.size()) +
              ".";
    } else {
      const InputSet in{resolve(e.paths[0]), resolve(e.paths[1]), resolve(e.paths[2]),
                        e.paths.size() == 4 ? resolve(e.paths[3]) : std::string()};
      ok = convertSet(o, constraints, in, (fs::path(o.out) / name).string(), runner, set, result, error);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (ok) {
      std::printf("ok (%s)\n", fmtMs(ms).c_str());
    } else {
      std::printf("FAILED: %s\n", error.c_str());
      failures.push_back(name + ": " + error);
    }
    std::fflush(stdout);
  }
  std::printf("batch: %zu of %zu sets converted, %zu failed\n", total - failures.size(), total, failures.size());
  for (const std::string& f : failures) std::printf("  failed %s\n", f.c_str());
  if (!failures.empty()) {
    std::fprintf(stderr, "luster-convert: error: %zu of %zu sets failed:\n", failures.size(), total);
    for (const std::string& f : failures) std::fprintf(stderr, "  %s\n", f.c_str());
    return 1;
  }
  return 0;
}

}  // namespace luster::convert
