#include "gpu_fixture.h"

#include "synthetic.h"
#include "validated_device.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace luster::test {

std::unique_ptr<engine::Device> GpuTest::device_;
std::unique_ptr<engine::FrameRunner> GpuTest::runner_;
std::string GpuTest::error_;

void GpuTest::SetUpTestSuite() {
  if (device_) return;
  engine::DeviceOptions o;
  o.validation = true;
  o.requireValidation = true;
  device_ = engine::Device::create(o, error_);
  if (device_) runner_ = engine::FrameRunner::create(*device_, 512, 512, 128.0f, error_);
}

void GpuTest::TearDownTestSuite() {
  runner_.reset();
  device_.reset();
}

void GpuTest::SetUp() {
  ASSERT_TRUE(device_ != nullptr) << "no validated Vulkan device: " << error_;
  ASSERT_TRUE(runner_ != nullptr) << error_;
  errorsBefore_ = device_->validationErrorCount();
}

void GpuTest::TearDown() {
  if (device_) expectNoValidationErrors(*device_, errorsBefore_);
}

engine::FrameRunner& GpuTest::runner() { return *runner_; }

void GpuTest::runCpuAndGpu(const cpu::Frame& frame, const cpu::Settings& s, cpu::Maps& maps, cpu::StereoResult& ref,
                           engine::GpuFrameResult& gpu) {
  const char* why = nullptr;
  ASSERT_TRUE(cpu::run(frame, s, maps, ref, &why)) << why;
  std::string error;
  ASSERT_EQ(runner().run(frame, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, true, gpu, error), Result::Success)
      << error;
}

void expectDebugPlanesMatch(const engine::GpuFrameResult& gpu,
                            std::initializer_list<std::pair<DebugPlane, const std::vector<float>*>> planes, uint32_t W,
                            uint32_t H, float tolerance) {
  const size_t n = size_t(W) * H;
  for (const auto& [plane, cpuPlane] : planes) {
    ASSERT_GE(cpuPlane->size(), n);
    const float* g = gpu.debug.data() + debugPlaneOffset(plane, W, H);
    float worst = 0.0f;
    for (size_t i = 0; i < n; ++i) worst = std::max(worst, std::fabs(g[i] - (*cpuPlane)[i]));
    EXPECT_LE(worst, tolerance) << "plane " << uint32_t(plane);
  }
}

void expectLayersMatchCpu(const engine::GpuFrameResult& gpu, const cpu::StereoResult& ref) {
  ASSERT_GE(gpu.outputs.size(), 4u);
  const std::vector<cpu::Vec4>* cpuImages[4] = {&ref.diffuseLeft, &ref.diffuseRight, &ref.specularLeft,
                                                &ref.specularRight};
  for (int i = 0; i < 4; ++i) {
    const double db = psnrSrgb(gpu.outputs[size_t(i)], *cpuImages[i]);
    EXPECT_GE(db, 50.0) << "output " << i << " PSNR " << db << " dB";
  }
}

}  // namespace luster::test
