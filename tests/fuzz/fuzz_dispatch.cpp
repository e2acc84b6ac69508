// Fuzz target: luster::validateDispatch on a DispatchDesc built from the fuzz bytes, against two
// real contexts created once on a lavapipe device in LLVMFuzzerInitialize (the defaults at
// 64x64, and R32 depth / XyzSigned normals / B10G11R11 colour / RGBA8 output at 512x256).
// Image views, the command buffer and the debug buffer are fake non-null handles: validation
// never dereferences them (nothing is recorded). Floats come raw from the bytes, so NaN, Inf,
// denormals and huge values all occur; enums take any 32-bit value.
// Oracles: (1) no crash/UB; (2) a rejected description calls the message callback with a
// non-empty message naming a DispatchDesc field; (3) an accepted one satisfies the documented
// contract, and the frame constants derived from it (passes/src/frame_constants.cpp) are finite,
// i.e. the shaders would never see Inf/NaN constants from an accepted description.
#include "fuzz_common.h"
#include "vk/device.h"

#include "../../passes/src/internal.h"

#include <luster/passes.h>

#include <memory>
#include <string>

namespace {

struct Messages {
  int count = 0;
  std::string last;
};

void onMessage(luster::Result, const char* message, void* user) {
  auto* m = static_cast<Messages*>(user);
  ++m->count;
  m->last = message ? message : "";
}

struct State {
  std::unique_ptr<luster::engine::Device> device;
  luster::Context* ctx[2] = {nullptr, nullptr};
  luster::ContextDesc desc[2];
  Messages messages;
  ~State() {
    for (luster::Context* c : ctx) luster::destroyContext(c);
  }
};

State& state() {
  static State s;
  return s;
}

template <typename H>
H fakeHandle(uint32_t n) {
  // Non-dispatchable handles are uint64_t on 64-bit (pointers); dispatchable ones are pointers.
  return reinterpret_cast<H>(uintptr_t(0x10000) + uintptr_t(n) * 0x100);
}

const VkFormat kFormats[] = {VK_FORMAT_UNDEFINED,
                             VK_FORMAT_D32_SFLOAT,
                             VK_FORMAT_R32_SFLOAT,
                             VK_FORMAT_R16G16_SNORM,
                             VK_FORMAT_R32G32B32A32_SFLOAT,
                             VK_FORMAT_R16G16B16A16_SFLOAT,
                             VK_FORMAT_B10G11R11_UFLOAT_PACK32,
                             VK_FORMAT_R8G8B8A8_UNORM};

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  State& s = state();
  luster::engine::DeviceOptions o;
  o.preference = luster::engine::DevicePreference::Cpu;
  std::string error;
  s.device = luster::engine::Device::create(o, error);
  if (!s.device) {
    std::fprintf(stderr, "fuzz_dispatch: no lavapipe device: %s\n", error.c_str());
    std::abort();
  }
  for (int i = 0; i < 2; ++i) {
    luster::ContextDesc& cd = s.desc[i];
    cd.physicalDevice = s.device->physicalDevice();
    cd.device = s.device->device();
    cd.onMessage = &onMessage;
    cd.messageUser = &s.messages;
    if (i == 0) {
      cd.maxInputWidth = 64;
      cd.maxInputHeight = 64;
    } else {
      cd.maxInputWidth = 512;
      cd.maxInputHeight = 256;
      cd.depthFormat = VK_FORMAT_R32_SFLOAT;
      cd.normalFormat = VK_FORMAT_R32G32B32A32_SFLOAT;
      cd.normalEncoding = luster::NormalEncoding::XyzSigned;
      cd.colorFormat = VK_FORMAT_B10G11R11_UFLOAT_PACK32;
      cd.outputFormat = VK_FORMAT_R8G8B8A8_UNORM;
      cd.maxDisparityPx = 512.0f;
    }
    const luster::Result r = luster::createContext(cd, &s.ctx[i]);
    if (r != luster::Result::Success) {
      std::fprintf(stderr, "fuzz_dispatch: createContext failed: %s: %s\n", luster::toString(r),
                   s.messages.last.c_str());
      std::abort();
    }
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace luster;
  State& s = state();
  fuzz::ByteReader in(data, size);
  const uint8_t flags = in.byte();
  const int which = flags & 1;
  const ContextDesc& cd = s.desc[which];

  DispatchDesc d;
  // Mostly plausible sizes (so deep checks are reached), sometimes raw.
  auto size16 = [&](uint32_t max) {
    const uint32_t v = in.get<uint16_t>();
    return (flags & 2) ? v : v % (max + 2);
  };
  d.commandBuffer = (flags & 4) ? VK_NULL_HANDLE : fakeHandle<VkCommandBuffer>(1);
  d.supersample = (flags & 8) ? in.u32() : 1u + (in.byte() & 1);
  ImageRef* images[8] = {&d.depth,      &d.normal,     &d.diffuse,    &d.specular,
                         &d.outputs[0], &d.outputs[1], &d.outputs[2], &d.outputs[3]};
  const VkFormat declared[8] = {cd.depthFormat,  cd.normalFormat, cd.colorFormat,  cd.colorFormat,
                                cd.outputFormat, cd.outputFormat, cd.outputFormat, cd.outputFormat};
  d.form = static_cast<OutputForm>((flags & 16) ? in.u32() : in.byte() % 5u);
  const uint32_t w = size16(cd.maxInputWidth), h = size16(cd.maxInputHeight);
  for (int i = 0; i < 8; ++i) {
    const uint8_t b = in.byte();
    ImageRef& img = *images[i];
    img.view = (b & 1) ? VK_NULL_HANDLE : fakeHandle<VkImageView>(2 + i);
    img.format = (b & 2) ? kFormats[(b >> 2) % 8] : declared[i];
    if (b & 0x20) {
      img.width = size16(2 * cd.maxInputWidth);
      img.height = size16(2 * cd.maxInputHeight);
    } else if (i < 4) {
      img.width = w;
      img.height = h;
    } else {  // the output size the form asks for
      const uint32_t ss = d.supersample == 2 ? 2 : 1;
      img.width = (w / ss) * (d.form == OutputForm::SideBySide ? 2 : 1);
      img.height = (h / ss) * (d.form == OutputForm::TopBottom ? 2 : 1);
    }
  }
  // Any value VkImageLayout can hold (C++: its range is 0..0x7FFFFFFF, set by VK_IMAGE_LAYOUT_MAX_ENUM;
  // a larger one would be UB in the harness itself, which UBSan's -fsanitize=enum reported once).
  d.depthLayout = static_cast<VkImageLayout>(in.byte() < 200 ? uint32_t(VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL)
                                                             : in.u32() & 0x7fffffffu);
  // A valid perspective projection (reversed or standard Z) with fuzzed elements on top.
  const float fy = 1.0f + float(in.byte()) / 16.0f, n = 0.01f + float(in.byte()) / 64.0f;
  d.depthConvention = static_cast<DepthConvention>((flags & 32) ? in.u32() : (in.byte() & 1));
  float* m = d.projection;
  m[0] = fy;
  m[5] = -fy;
  m[11] = -1.0f;
  if (d.depthConvention == DepthConvention::Standard) {
    m[10] = -1.0f;
    m[14] = -n;
  } else {
    m[14] = n;
  }
  for (uint32_t k = in.byte() % 6; k > 0; --k) {
    const uint8_t at = in.byte();
    m[at % 16] = in.f32();
  }
  d.stereo.interaxial = (flags & 64) ? in.f32() : float(in.byte()) / 256.0f;
  d.stereo.zeroParallaxDistance = (flags & 64) ? in.f32() : 0.1f + float(in.byte());
  MicrodisparitySettings& md = d.stereo.microdisparity;
  const uint8_t mdFlags = in.byte();
  if (mdFlags & 1) md.wb = in.f32();
  if (mdFlags & 2) md.cmax = in.f32();
  if (mdFlags & 4) md.edgeThreshold = in.f32();
  Constraint constraints[kMaxConstraints + 8];
  md.constraintCount = (mdFlags & 8) ? in.u32() : in.byte() % 12u;
  const uint32_t stored = md.constraintCount < kMaxConstraints + 8 ? md.constraintCount : kMaxConstraints + 8;
  for (uint32_t i = 0; i < stored && in.remaining() > 0; ++i) {
    constraints[i].x = in.f32();
    constraints[i].y = in.f32();
    constraints[i].strength = in.f32();
    constraints[i].falloff = in.f32();
  }
  // A count larger than the array is only ever rejected (count > kMaxConstraints): never read.
  md.constraints = (mdFlags & 16) ? nullptr : constraints;
  d.mode = static_cast<DibrMode>((mdFlags & 32) ? in.u32() : in.byte() % 4u);
  d.searchSteps = in.byte();
  d.specularMode = static_cast<SpecularMode>((mdFlags & 64) ? in.u32() : in.byte() & 1);
  d.encoding = static_cast<OutputEncoding>((mdFlags & 128) ? in.u32() : in.byte() & 1);
  if (in.byte() & 1) d.exposure = in.f32();
  const uint8_t dbg = in.byte();
  if (dbg & 1) {
    d.debugMaps = fakeHandle<VkBuffer>(20);
    d.debugMapsOffset = (dbg & 2) ? in.get<uint64_t>() : 256u * (dbg >> 2);
  }
  if (dbg & 0x80) {
    d.timestamps = fakeHandle<VkQueryPool>(21);
    d.firstTimestamp = in.u32();
  }

  s.messages = Messages{};
  const Result r = validateDispatch(s.ctx[which], d);
  fuzz::countResult(r == Result::Success, s.messages.last);
  if (r != Result::Success) {
    LUSTER_FUZZ_CHECK(s.messages.count == 1);
    LUSTER_FUZZ_CHECK(s.messages.last.find("DispatchDesc") != std::string::npos ||
                      s.messages.last.find("input size") != std::string::npos);
    return 0;
  }
  LUSTER_FUZZ_CHECK(s.messages.count == 0);
  LUSTER_FUZZ_CHECK(d.commandBuffer != VK_NULL_HANDLE);
  LUSTER_FUZZ_CHECK(d.supersample == 1 || d.supersample == 2);
  LUSTER_FUZZ_CHECK(d.depth.width >= 1 && d.depth.width <= cd.maxInputWidth);
  LUSTER_FUZZ_CHECK(d.depth.height >= 1 && d.depth.height <= cd.maxInputHeight);
  LUSTER_FUZZ_CHECK(md.constraintCount <= kMaxConstraints);
  LUSTER_FUZZ_CHECK(std::isfinite(d.stereo.interaxial) && d.stereo.interaxial >= 0.0f);
  LUSTER_FUZZ_CHECK(std::isfinite(d.stereo.zeroParallaxDistance) && d.stereo.zeroParallaxDistance > 0.0f);
  shader::LusterPrepareParams p{};
  std::string why;
  LUSTER_FUZZ_CHECK(deriveFrameConstants(frameInputs(*s.ctx[which], d), p, why));
  const float constants[] = {p.qScale, p.qBias, p.qFar,           p.dispScale,     p.qZeroParallax, p.maxDisparity,
                             p.wb,     p.cmax,  p.curvatureScale, p.edgeThreshold, p.wMax,          p.outputPerInput};
  for (float c : constants) {
    if (!std::isfinite(c)) {
      std::fprintf(stderr,
                   "accepted description with non-finite frame constants: qScale %g qBias %g qFar %g "
                   "dispScale %g qZeroParallax %g (interaxial %g, z_c %g, m[0] %g, m[14] %g)\n",
                   p.qScale, p.qBias, p.qFar, p.dispScale, p.qZeroParallax, d.stereo.interaxial,
                   d.stereo.zeroParallaxDistance, m[0], m[14]);
      fuzz::invariantFailed("std::isfinite(frame constant)");
    }
  }
  return 0;
}
