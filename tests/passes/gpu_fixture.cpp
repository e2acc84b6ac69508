#include "gpu_fixture.h"

#include "synthetic.h"
#include "validated_device.h"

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
