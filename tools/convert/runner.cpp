// luster-convert: one prepared set run on the CPU reference or the GPU library.
#include "convert.h"

#include <algorithm>
#include <chrono>

namespace luster::convert {

const char* const kMapNames[8] = {"w_c", "w_e", "w_a", "w", "wbar_L", "wbar_R", "hole_L", "hole_R"};

double RunResult::holePercent() const {
  double sum = 0.0;
  for (const auto* eye : {&left, &right})
    for (const cpu::Vec4& p : *eye) sum += 1.0 - double(p[3]);
  const size_t n = left.size() + right.size();
  return n ? 100.0 * sum / double(n) : 0.0;
}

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

}  // namespace luster::convert
