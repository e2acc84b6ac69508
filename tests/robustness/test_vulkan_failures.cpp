// Vulkan failure paths: no device of the requested kind, a missing validation layer, a missing
// instance extension, a device without VK_KHR_push_descriptor, and host-allocation failure at
// every allocation luster::createContext makes (a failing VkAllocationCallbacks), each giving a
// clear error and leaving nothing allocated. Device loss cannot be forced on lavapipe (see
// docs/robustness.md).
#include "validated_device.h"
#include "vk/device.h"

#include <luster/passes.h>

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>

namespace {

namespace fs = std::filesystem;
using luster::engine::Device;
using luster::engine::DeviceOptions;
using luster::engine::DevicePreference;

/// Sets an environment variable for one scope, restoring the old value.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::optional<std::string>& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    if (value)
      ::setenv(name, value->c_str(), 1);
    else
      ::unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_)
      ::setenv(name_, old_->c_str(), 1);
    else
      ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

bool machineHasGpu() {
  DeviceOptions o;
  o.preference = DevicePreference::Gpu;
  std::string err;
  return Device::create(o, err) != nullptr;
}

TEST(RobustnessVulkan, NoGpuViaEnvironmentIsAClearError) {
  if (machineHasGpu()) GTEST_SKIP() << "this machine has a Vulkan GPU; the no-GPU path cannot be exercised";
  ScopedEnv env("LUSTER_DEVICE", std::string("gpu"));
  DeviceOptions o;  // Auto: follows LUSTER_DEVICE
  std::string err;
  auto dev = Device::create(o, err);
  EXPECT_FALSE(dev);
  EXPECT_NE(err.find("a GPU"), std::string::npos) << err;
  EXPECT_NE(err.find("devices seen"), std::string::npos) << err;
}

TEST(RobustnessVulkan, MissingValidationLayerIsAClearError) {
  const fs::path empty = fs::path(::testing::TempDir()) / "luster_no_layers";
  fs::create_directories(empty);
  // VK_LAYER_PATH replaces the loader's explicit-layer search path; VK_ADD_LAYER_PATH would add to it.
  ScopedEnv path("VK_LAYER_PATH", empty.string());
  ScopedEnv add("VK_ADD_LAYER_PATH", std::nullopt);
  ScopedEnv instance("VK_INSTANCE_LAYERS", std::nullopt);
  DeviceOptions o;
  o.preference = DevicePreference::Cpu;
  o.validation = true;
  o.requireValidation = true;
  std::string err;
  EXPECT_FALSE(Device::create(o, err));
  EXPECT_NE(err.find("VK_LAYER_KHRONOS_validation"), std::string::npos) << err;
  EXPECT_NE(err.find("not installed"), std::string::npos) << err;

  // Without requireValidation the same machine still gets a device (validation off, a warning).
  o.requireValidation = false;
  err.clear();
  auto dev = Device::create(o, err);
  ASSERT_TRUE(dev) << err;
  EXPECT_EQ(dev->validationErrorCount(), 0u);
}

TEST(RobustnessVulkan, MissingInstanceExtensionIsAClearError) {
  DeviceOptions o;
  o.preference = DevicePreference::Cpu;
  o.instanceExtensions = {"VK_LUSTER_no_such_extension"};
  std::string err;
  EXPECT_FALSE(Device::create(o, err));
  EXPECT_NE(err.find("VK_LUSTER_no_such_extension"), std::string::npos) << err;
  EXPECT_NE(err.find("not available"), std::string::npos) << err;
}

TEST(RobustnessVulkan, BadDevicePreferenceValueIsAClearError) {
  ScopedEnv env("LUSTER_DEVICE", std::string("tpu"));
  DeviceOptions o;
  std::string err;
  EXPECT_FALSE(Device::create(o, err));
  EXPECT_NE(err.find("'tpu'"), std::string::npos) << err;
}

// ---- host allocation failure inside luster::createContext

/// VkAllocationCallbacks that count live allocations and fail every allocation from the
/// failAt-th on (failAt < 0: never fail).
struct FailingAllocator {
  std::mutex mutex;
  std::map<void*, size_t> live;
  long calls = 0;
  long failAt = -1;
  long failures = 0;

  VkAllocationCallbacks callbacks() {
    VkAllocationCallbacks cb{};
    cb.pUserData = this;
    cb.pfnAllocation = &allocate;
    cb.pfnReallocation = &reallocate;
    cb.pfnFree = &release;
    return cb;
  }
  bool shouldFail() {
    const long n = calls++;
    if (failAt >= 0 && n >= failAt) {
      ++failures;
      return true;
    }
    return false;
  }
  static void* allocate(void* user, size_t size, size_t alignment, VkSystemAllocationScope) {
    auto* self = static_cast<FailingAllocator*>(user);
    std::lock_guard<std::mutex> lock(self->mutex);
    if (self->shouldFail()) return nullptr;
    if (alignment < sizeof(void*)) alignment = sizeof(void*);
    void* p = nullptr;
    if (::posix_memalign(&p, alignment, size ? size : 1) != 0) return nullptr;
    self->live[p] = size;
    return p;
  }
  static void* reallocate(void* user, void* original, size_t size, size_t alignment, VkSystemAllocationScope s) {
    auto* self = static_cast<FailingAllocator*>(user);
    if (!original) return allocate(user, size, alignment, s);
    if (size == 0) {
      release(user, original);
      return nullptr;
    }
    size_t old = 0;
    {
      std::lock_guard<std::mutex> lock(self->mutex);
      auto it = self->live.find(original);
      if (it == self->live.end()) return nullptr;
      old = it->second;
    }
    void* p = allocate(user, size, alignment, s);
    if (!p) return nullptr;  // the original stays valid, as the spec says
    std::memcpy(p, original, old < size ? old : size);
    release(user, original);
    return p;
  }
  static void release(void* user, void* memory) {
    if (!memory) return;
    auto* self = static_cast<FailingAllocator*>(user);
    std::lock_guard<std::mutex> lock(self->mutex);
    self->live.erase(memory);
    std::free(memory);
  }
};

struct Messages {
  int count = 0;
  std::string last;
  static void callback(luster::Result, const char* m, void* user) {
    auto* self = static_cast<Messages*>(user);
    ++self->count;
    self->last = m ? m : "";
  }
};

TEST(RobustnessVulkan, CreateContextSurvivesHostAllocationFailureAtEveryStep) {
  auto dev = luster::test::makeValidatedDevice();
  ASSERT_TRUE(dev);

  FailingAllocator alloc;
  const VkAllocationCallbacks cb = alloc.callbacks();
  luster::ContextDesc cd;
  cd.physicalDevice = dev->physicalDevice();
  cd.device = dev->device();
  cd.maxInputWidth = 64;
  cd.maxInputHeight = 64;
  cd.allocator = &cb;
  Messages msgs;
  cd.onMessage = &Messages::callback;
  cd.messageUser = &msgs;

  // How many allocations a successful creation makes.
  luster::Context* ctx = nullptr;
  ASSERT_EQ(luster::createContext(cd, &ctx), luster::Result::Success) << msgs.last;
  const long total = alloc.calls;
  luster::destroyContext(ctx);
  EXPECT_TRUE(alloc.live.empty()) << alloc.live.size() << " allocations left after destroyContext";
  ASSERT_GT(total, 0) << "the driver never used the allocation callbacks";

  int outOfMemory = 0, vulkanError = 0;
  for (long failAt = 0; failAt < total; ++failAt) {
    alloc.calls = 0;
    alloc.failures = 0;
    alloc.failAt = failAt;
    ctx = reinterpret_cast<luster::Context*>(uintptr_t(1));
    const luster::Result r = luster::createContext(cd, &ctx);
    SCOPED_TRACE("failing from allocation " + std::to_string(failAt) + " of " + std::to_string(total));
    if (alloc.failures == 0) {  // this run made fewer allocations than the first (e.g. a cache hit)
      ASSERT_EQ(r, luster::Result::Success);
      luster::destroyContext(ctx);
    } else {
      EXPECT_NE(r, luster::Result::Success);
      EXPECT_TRUE(r == luster::Result::OutOfDeviceMemory || r == luster::Result::VulkanError) << luster::toString(r);
      EXPECT_EQ(ctx, nullptr);
      outOfMemory += r == luster::Result::OutOfDeviceMemory;
      vulkanError += r == luster::Result::VulkanError;
    }
    EXPECT_TRUE(alloc.live.empty()) << alloc.live.size() << " allocations leaked";
    if (::testing::Test::HasFailure()) break;
  }
  std::printf("createContext: %ld allocation points failed in turn: %d OutOfDeviceMemory, %d VulkanError\n", total,
              outOfMemory, vulkanError);
  // Every run may have made fewer allocations than the first (cache hits); then no failure path ran.
  EXPECT_GT(outOfMemory + vulkanError, 0) << "no allocation failure reached createContext";
  // The layer reports each failed vkCreate* call as an error message naming the result; that is
  // expected here. Any other message (misuse on a failure path) fails the test.
  int oomReports = 0;
  for (const auto& m : dev->validationErrors()) {
    if (m.find("VK_ERROR_OUT_OF_HOST_MEMORY") != std::string::npos && m.size() < 64)
      ++oomReports;
    else
      ADD_FAILURE() << m;
  }
  std::printf("validation: %d out-of-host-memory reports, %zu other messages\n", oomReports,
              dev->validationErrors().size() - size_t(oomReports));

  // And the device still works for a normal context afterwards.
  alloc.failAt = -1;
  ASSERT_EQ(luster::createContext(cd, &ctx), luster::Result::Success) << msgs.last;
  luster::destroyContext(ctx);
}

TEST(RobustnessVulkan, DeviceWithoutPushDescriptorIsRefused) {
  // A raw lavapipe device with no extensions at all: createContext must refuse it, not crash.
  DeviceOptions o;
  o.preference = DevicePreference::Cpu;
  std::string err;
  auto dev = Device::create(o, err);
  ASSERT_TRUE(dev) << err;
  const float prio = 1.0f;
  VkDeviceQueueCreateInfo qi{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qi.queueFamilyIndex = dev->queueFamily();
  qi.queueCount = 1;
  qi.pQueuePriorities = &prio;
  VkDeviceCreateInfo ci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  ci.queueCreateInfoCount = 1;
  ci.pQueueCreateInfos = &qi;
  VkDevice bare = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateDevice(dev->physicalDevice(), &ci, nullptr, &bare), VK_SUCCESS);
  luster::ContextDesc cd;
  cd.physicalDevice = dev->physicalDevice();
  cd.device = bare;
  cd.maxInputWidth = 16;
  cd.maxInputHeight = 16;
  Messages msgs;
  cd.onMessage = &Messages::callback;
  cd.messageUser = &msgs;
  luster::Context* ctx = nullptr;
  EXPECT_EQ(luster::createContext(cd, &ctx), luster::Result::UnsupportedDevice);
  EXPECT_EQ(ctx, nullptr);
  EXPECT_NE(msgs.last.find("VK_KHR_push_descriptor"), std::string::npos) << msgs.last;
  vkDestroyDevice(bare, nullptr);
}

}  // namespace
