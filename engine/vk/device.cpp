// Luster engine: Vulkan 1.3 device creation, validation message capture, immediate submits.
#include "vk/device.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace luster::engine {

namespace {

const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool envFlag(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && std::strcmp(v, "0") != 0 && v[0] != '\0';
}

bool hasInstanceLayer(const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceLayerProperties(&count, nullptr);
  std::vector<VkLayerProperties> layers(count);
  vkEnumerateInstanceLayerProperties(&count, layers.data());
  for (const auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

bool hasInstanceExtension(const char* layer, const char* name) {
  uint32_t count = 0;
  vkEnumerateInstanceExtensionProperties(layer, &count, nullptr);
  std::vector<VkExtensionProperties> exts(count);
  vkEnumerateInstanceExtensionProperties(layer, &count, exts.data());
  for (const auto& e : exts)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

bool hasDeviceExtension(VkPhysicalDevice pd, const char* name) {
  uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> exts(count);
  vkEnumerateDeviceExtensionProperties(pd, nullptr, &count, exts.data());
  for (const auto& e : exts)
    if (std::strcmp(e.extensionName, name) == 0) return true;
  return false;
}

bool isGpuType(VkPhysicalDeviceType t) {
  return t == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU || t == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU ||
         t == VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU;
}

}  // namespace

struct Device::Impl {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t family = 0;
  VkPhysicalDeviceProperties props{};
  VkPhysicalDeviceMemoryProperties memProps{};
  VkCommandPool pool = VK_NULL_HANDLE;
  VkFence fence = VK_NULL_HANDLE;
  std::vector<std::string> errors;

  static VKAPI_ATTR VkBool32 VKAPI_CALL callback(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                 VkDebugUtilsMessageTypeFlagsEXT,
                                                 const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* self = static_cast<Impl*>(user);
    const char* msg = data && data->pMessage ? data->pMessage : "(no message)";
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) {
      self->errors.emplace_back(msg);
      std::fprintf(stderr, "[vulkan error] %s\n", msg);
    } else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT) {
      std::fprintf(stderr, "[vulkan warning] %s\n", msg);
    }
    return VK_FALSE;  // never abort the call: the test decides from the count
  }

  ~Impl() {
    if (device) {
      vkDeviceWaitIdle(device);
      if (fence) vkDestroyFence(device, fence, nullptr);
      if (pool) vkDestroyCommandPool(device, pool, nullptr);
      vkDestroyDevice(device, nullptr);
    }
    if (messenger) {
      auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
      if (destroy) destroy(instance, messenger, nullptr);
    }
    if (instance) vkDestroyInstance(instance, nullptr);
  }
};

std::unique_ptr<Device> Device::create(const DeviceOptions& options, std::string& error) {
  std::unique_ptr<Device> dev(new Device());
  dev->impl_ = std::make_unique<Impl>();
  Impl& d = *dev->impl_;

  // ---- preference: the explicit option wins, then LUSTER_DEVICE, then Auto.
  DevicePreference pref = options.preference;
  if (pref == DevicePreference::Auto) {
    if (const char* env = std::getenv("LUSTER_DEVICE")) {
      if (std::strcmp(env, "cpu") == 0)
        pref = DevicePreference::Cpu;
      else if (std::strcmp(env, "gpu") == 0)
        pref = DevicePreference::Gpu;
      else if (env[0] != '\0' && std::strcmp(env, "auto") != 0) {
        error = std::string("LUSTER_DEVICE must be 'cpu', 'gpu' or 'auto', not '") + env + "'.";
        return nullptr;
      }
    }
  }

  uint32_t loaderVersion = 0;
  if (vkEnumerateInstanceVersion(&loaderVersion) != VK_SUCCESS || loaderVersion < VK_API_VERSION_1_3) {
    error = "The Vulkan loader does not support Vulkan 1.3.";
    return nullptr;
  }

  // ---- instance
  const bool validation = options.validation || envFlag("LUSTER_VALIDATION");
  bool layerOn = false;
  if (validation) {
    if (hasInstanceLayer(kValidationLayer)) {
      layerOn = true;
    } else if (options.requireValidation) {
      error = "Validation was required but the layer VK_LAYER_KHRONOS_validation is not installed.";
      return nullptr;
    } else {
      std::fprintf(stderr, "luster: VK_LAYER_KHRONOS_validation not found, running without validation\n");
    }
  }
  std::vector<const char*> instExts = options.instanceExtensions;
  const bool debugUtils = hasInstanceExtension(nullptr, VK_EXT_DEBUG_UTILS_EXTENSION_NAME) ||
                          (layerOn && hasInstanceExtension(kValidationLayer, VK_EXT_DEBUG_UTILS_EXTENSION_NAME));
  if (layerOn && !debugUtils) {
    error = "The validation layer is present but VK_EXT_debug_utils is not, so errors cannot be counted.";
    return nullptr;
  }
  if (layerOn) instExts.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  const bool validationFeatures =
      layerOn && hasInstanceExtension(kValidationLayer, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
  if (validationFeatures) instExts.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
  for (const char* e : options.instanceExtensions) {
    if (!hasInstanceExtension(nullptr, e)) {
      error = std::string("The instance extension ") + e + " is not available.";
      return nullptr;
    }
  }

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "luster";
  app.pEngineName = "luster-engine";
  app.apiVersion = VK_API_VERSION_1_3;

  VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messengerInfo.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                              VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messengerInfo.pfnUserCallback = &Impl::callback;
  messengerInfo.pUserData = &d;

  // Synchronization validation is off by default in the layer; it is what catches missing barriers.
  VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;

  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pApplicationInfo = &app;
  ici.enabledExtensionCount = static_cast<uint32_t>(instExts.size());
  ici.ppEnabledExtensionNames = instExts.data();
  if (layerOn) {
    ici.enabledLayerCount = 1;
    ici.ppEnabledLayerNames = &kValidationLayer;
    // The messenger in pNext also catches messages from vkCreateInstance itself.
    messengerInfo.pNext = validationFeatures ? &features : nullptr;
    ici.pNext = &messengerInfo;
  }
  if (VkResult r = vkCreateInstance(&ici, nullptr, &d.instance); r != VK_SUCCESS) {
    d.instance = VK_NULL_HANDLE;
    error = "vkCreateInstance failed (VkResult " + std::to_string(r) + "): no usable Vulkan 1.3 driver.";
    return nullptr;
  }
  if (layerOn) {
    auto createMessenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(d.instance, "vkCreateDebugUtilsMessengerEXT"));
    messengerInfo.pNext = nullptr;
    if (!createMessenger || createMessenger(d.instance, &messengerInfo, nullptr, &d.messenger) != VK_SUCCESS) {
      error = "Could not create the debug-utils messenger for validation messages.";
      return nullptr;
    }
  }

  // ---- physical device: Vulkan 1.3, push descriptors, one graphics+compute queue, the preference
  uint32_t count = 0;
  vkEnumeratePhysicalDevices(d.instance, &count, nullptr);
  std::vector<VkPhysicalDevice> pds(count);
  vkEnumeratePhysicalDevices(d.instance, &count, pds.data());
  VkPhysicalDevice best = VK_NULL_HANDLE, cpu = VK_NULL_HANDLE;
  uint32_t bestFamily = 0, cpuFamily = 0;
  std::string seen;
  for (VkPhysicalDevice pd : pds) {
    VkPhysicalDeviceProperties p;
    vkGetPhysicalDeviceProperties(pd, &p);
    seen += std::string(seen.empty() ? "" : ", ") + p.deviceName;
    if (p.apiVersion < VK_API_VERSION_1_3) continue;
    if (!hasDeviceExtension(pd, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME)) continue;
    if (options.swapchain && !hasDeviceExtension(pd, VK_KHR_SWAPCHAIN_EXTENSION_NAME)) continue;
    uint32_t qc = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &qc, nullptr);
    std::vector<VkQueueFamilyProperties> qf(qc);
    vkGetPhysicalDeviceQueueFamilyProperties(pd, &qc, qf.data());
    uint32_t family = UINT32_MAX;
    for (uint32_t i = 0; i < qc; ++i) {
      const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
      if ((qf[i].queueFlags & need) == need) {
        family = i;
        break;
      }
    }
    if (family == UINT32_MAX) continue;
    if (p.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU) {
      if (!cpu) {
        cpu = pd;
        cpuFamily = family;
      }
    } else if (isGpuType(p.deviceType)) {
      // Prefer a discrete GPU over an integrated or virtual one.
      if (!best || p.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) {
        VkPhysicalDeviceProperties bp{};
        if (best) vkGetPhysicalDeviceProperties(best, &bp);
        if (!best || bp.deviceType != VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU) {
          best = pd;
          bestFamily = family;
        }
      }
    }
  }
  // Cpu: lavapipe; Gpu: the best GPU (none is an error below); Auto: the best GPU, else lavapipe.
  const bool useGpu = pref == DevicePreference::Gpu || (pref == DevicePreference::Auto && best != VK_NULL_HANDLE);
  d.physical = useGpu ? best : cpu;
  d.family = useGpu ? bestFamily : cpuFamily;
  if (!d.physical) {
    const char* want = pref == DevicePreference::Cpu   ? "a CPU (lavapipe) device"
                       : pref == DevicePreference::Gpu ? "a GPU"
                                                       : "any device";
    error = std::string("No Vulkan 1.3 device with VK_KHR_push_descriptor") +
            (options.swapchain ? " and VK_KHR_swapchain" : "") + " matches the request for " + want +
            " (devices seen: " + (seen.empty() ? "none" : seen) + ").";
    return nullptr;
  }
  vkGetPhysicalDeviceProperties(d.physical, &d.props);
  vkGetPhysicalDeviceMemoryProperties(d.physical, &d.memProps);

  // ---- features: check, then enable exactly what the engine and the pass library use
  VkPhysicalDeviceVulkan13Features have13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceFeatures2 have{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  have.pNext = &have13;
  vkGetPhysicalDeviceFeatures2(d.physical, &have);
  if (!have13.synchronization2 || !have13.dynamicRendering || !have13.maintenance4) {
    error = std::string("The device ") + d.props.deviceName +
            " lacks a required Vulkan 1.3 feature (synchronization2, dynamicRendering, maintenance4).";
    return nullptr;
  }
  VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  f13.synchronization2 = VK_TRUE;
  f13.dynamicRendering = VK_TRUE;
  f13.maintenance4 = VK_TRUE;
  VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  f2.pNext = &f13;
  // Anisotropic filtering for the scene textures where present (lavapipe has it).
  f2.features.samplerAnisotropy = have.features.samplerAnisotropy;
  // luster::passes writes its outputs through storage images declared without a format.
  if (!have.features.shaderStorageImageWriteWithoutFormat) {
    error = std::string("The device ") + d.props.deviceName + " lacks shaderStorageImageWriteWithoutFormat.";
    return nullptr;
  }
  f2.features.shaderStorageImageWriteWithoutFormat = VK_TRUE;

  std::vector<const char*> devExts = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
  if (options.swapchain) devExts.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = d.family;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.pNext = &f2;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = static_cast<uint32_t>(devExts.size());
  dci.ppEnabledExtensionNames = devExts.data();
  if (VkResult r = vkCreateDevice(d.physical, &dci, nullptr, &d.device); r != VK_SUCCESS) {
    d.device = VK_NULL_HANDLE;
    error = std::string("vkCreateDevice failed on ") + d.props.deviceName + " (VkResult " + std::to_string(r) + ").";
    return nullptr;
  }
  vkGetDeviceQueue(d.device, d.family, 0, &d.queue);

  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT | VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pci.queueFamilyIndex = d.family;
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  if (vkCreateCommandPool(d.device, &pci, nullptr, &d.pool) != VK_SUCCESS ||
      vkCreateFence(d.device, &fci, nullptr, &d.fence) != VK_SUCCESS) {
    error = "Could not create the command pool or fence.";
    return nullptr;
  }
  return dev;
}

Device::~Device() = default;

VkInstance Device::instance() const { return impl_->instance; }
VkPhysicalDevice Device::physicalDevice() const { return impl_->physical; }
VkDevice Device::device() const { return impl_->device; }
VkQueue Device::queue() const { return impl_->queue; }
uint32_t Device::queueFamily() const { return impl_->family; }
const VkPhysicalDeviceProperties& Device::properties() const { return impl_->props; }
std::string Device::name() const { return impl_->props.deviceName; }
bool Device::isCpu() const { return impl_->props.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU; }
uint32_t Device::validationErrorCount() const { return static_cast<uint32_t>(impl_->errors.size()); }
const std::vector<std::string>& Device::validationErrors() const { return impl_->errors; }

double Device::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
  Impl& d = *impl_;
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = d.pool;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  if (vkAllocateCommandBuffers(d.device, &ai, &cmd) != VK_SUCCESS) return -1.0;
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkBeginCommandBuffer(cmd, &bi);
  record(cmd);
  double ms = -1.0;
  if (vkEndCommandBuffer(cmd) == VK_SUCCESS) {
    VkCommandBufferSubmitInfo cbi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cbi.commandBuffer = cmd;
    VkSubmitInfo2 si{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    si.commandBufferInfoCount = 1;
    si.pCommandBufferInfos = &cbi;
    // Wall time around submit + wait: on lavapipe, timestamps around raster work are unreliable
    // (docs/benchmark.md, "Per-pass split on lavapipe").
    const auto t0 = std::chrono::steady_clock::now();
    if (vkQueueSubmit2(d.queue, 1, &si, d.fence) == VK_SUCCESS &&
        vkWaitForFences(d.device, 1, &d.fence, VK_TRUE, UINT64_MAX) == VK_SUCCESS) {
      ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
    vkResetFences(d.device, 1, &d.fence);
  }
  vkFreeCommandBuffers(d.device, d.pool, 1, &cmd);
  return ms;
}

uint32_t Device::findMemoryType(uint32_t typeBits, VkMemoryPropertyFlags flags) const {
  const auto& m = impl_->memProps;
  for (uint32_t i = 0; i < m.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (m.memoryTypes[i].propertyFlags & flags) == flags) return i;
  return UINT32_MAX;
}

}  // namespace luster::engine
