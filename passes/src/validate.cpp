// Argument validation: everything is checked before anything is created or recorded, and every
// failure names the field that is wrong.
#include "internal.h"

#include <cmath>
#include <initializer_list>

namespace luster {
namespace {

bool oneOf(VkFormat f, std::initializer_list<VkFormat> list) {
  for (VkFormat g : list) {
    if (f == g) return true;
  }
  return false;
}

bool finite(float v) { return std::isfinite(v); }

struct Checker {
  std::string& error;
  Result result = Result::Success;
  bool fail(Result r, const std::string& text) {
    if (result == Result::Success) {
      result = r;
      error = text;
    }
    return false;
  }
  bool require(bool ok, const std::string& text) { return ok || fail(Result::InvalidArgument, text); }
};

const char* formName(OutputForm f) {
  switch (f) {
    case OutputForm::Layers:
      return "Layers";
    case OutputForm::StereoPair:
      return "StereoPair";
    case OutputForm::SideBySide:
      return "SideBySide";
    case OutputForm::TopBottom:
      return "TopBottom";
    case OutputForm::Anaglyph:
      return "Anaglyph";
  }
  return "?";
}

void checkImage(Checker& c, const ImageRef& img, const char* name, VkFormat format, uint32_t w, uint32_t h) {
  if (!c.require(img.view != VK_NULL_HANDLE, std::string(name) + ".view is null")) return;
  c.require(img.format == format, std::string(name) + ".format does not match the format declared in ContextDesc");
  c.require(img.width == w && img.height == h, std::string(name) + " is " + std::to_string(img.width) + "x" +
                                                   std::to_string(img.height) + ", expected " + std::to_string(w) +
                                                   "x" + std::to_string(h));
}

}  // namespace

FrameInputs frameInputs(const Context& c, const DispatchDesc& d) {
  FrameInputs in;
  in.projection = d.projection;
  in.depthConvention = d.depthConvention;
  in.inputWidth = d.depth.width;
  in.inputHeight = d.depth.height;
  in.supersample = d.supersample;
  in.maxDisparityPx = c.desc.maxDisparityPx;
  in.stereo = d.stereo;
  in.normalFormat = c.desc.normalFormat;
  in.firstPerson = hasFirstPerson(d) ? &d.firstPerson : nullptr;
  return in;
}

bool validVariant(const VariantDesc& v, std::string& why) {
  if (v.mode != DibrMode::Fast && v.mode != DibrMode::Search && v.mode != DibrMode::Exact &&
      v.mode != DibrMode::CopyFloor) {
    why = ".mode is not a DibrMode value";
  } else if (v.mode == DibrMode::Search && (v.searchSteps < 1 || v.searchSteps > 64)) {
    why = ".searchSteps must be in 1..64";
  } else if (v.specularMode != SpecularMode::OnSurface && v.specularMode != SpecularMode::Microdisparity) {
    why = ".specularMode is not a SpecularMode value";
  } else if (uint32_t(v.form) > uint32_t(OutputForm::Anaglyph)) {
    why = ".form is not an OutputForm value";
  } else if (v.encoding != OutputEncoding::Linear && v.encoding != OutputEncoding::TonemappedSrgb) {
    why = ".encoding is not an OutputEncoding value";
  } else if (v.supersample != 1 && v.supersample != 2 && v.supersample != 4) {
    why = ".supersample must be 1, 2 or 4";
  } else {
    return true;
  }
  return false;
}

Result validateContextDesc(const ContextDesc& d, std::string& error) {
  Checker c{error};
  c.require(d.physicalDevice != VK_NULL_HANDLE, "ContextDesc.physicalDevice is null");
  c.require(d.device != VK_NULL_HANDLE, "ContextDesc.device is null");
  c.require(d.maxInputWidth >= 1 && d.maxInputWidth <= 16384, "ContextDesc.maxInputWidth must be in 1..16384");
  c.require(d.maxInputHeight >= 1 && d.maxInputHeight <= 16384, "ContextDesc.maxInputHeight must be in 1..16384");
  c.require(finite(d.maxDisparityPx) && d.maxDisparityPx >= 1.0f && d.maxDisparityPx <= 512.0f,
            "ContextDesc.maxDisparityPx must be finite and in [1, 512]");
  c.require(d.maxFramesInFlight >= 1 && d.maxFramesInFlight <= 16, "ContextDesc.maxFramesInFlight must be in 1..16");
  c.require(
      d.preparePixelsPerInvocation <= 8 && (d.preparePixelsPerInvocation & (d.preparePixelsPerInvocation - 1)) == 0,
      "ContextDesc.preparePixelsPerInvocation must be 0 (the library chooses), 1, 2, 4 or 8");
  c.require(d.variantCount <= 256, "ContextDesc.variantCount must be <= 256");
  c.require(d.variantCount == 0 || d.variants != nullptr, "ContextDesc.variants is null but variantCount > 0");
  if (c.result != Result::Success) return c.result;
  for (uint32_t i = 0; i < d.variantCount; ++i) {
    std::string why;
    if (!validVariant(d.variants[i], why))
      c.fail(Result::InvalidArgument, "ContextDesc.variants[" + std::to_string(i) + "]" + why);
  }
  if (c.result != Result::Success) return c.result;

  if (!oneOf(d.depthFormat, {VK_FORMAT_D32_SFLOAT, VK_FORMAT_D16_UNORM, VK_FORMAT_X8_D24_UNORM_PACK32,
                             VK_FORMAT_D24_UNORM_S8_UINT, VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_R32_SFLOAT})) {
    c.fail(Result::UnsupportedFormat, "ContextDesc.depthFormat is not one of the supported depth formats");
  }
  bool normalOk = false;
  switch (d.normalEncoding) {
    case NormalEncoding::Octahedral:
      normalOk = oneOf(d.normalFormat, {VK_FORMAT_R16G16_SNORM, VK_FORMAT_R16G16_SFLOAT, VK_FORMAT_R32G32_SFLOAT,
                                        VK_FORMAT_R8G8_SNORM});
      break;
    case NormalEncoding::XyzSigned:
      normalOk = oneOf(d.normalFormat, {VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT,
                                        VK_FORMAT_R16G16B16A16_SNORM, VK_FORMAT_R8G8B8A8_SNORM});
      break;
    case NormalEncoding::XyzUnorm:
      normalOk = oneOf(d.normalFormat,
                       {VK_FORMAT_A2B10G10R10_UNORM_PACK32, VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_R16G16B16A16_UNORM});
      break;
    default:
      return c.fail(Result::InvalidArgument, "ContextDesc.normalEncoding is not a NormalEncoding value"), c.result;
  }
  if (!normalOk) c.fail(Result::UnsupportedFormat, "ContextDesc.normalFormat is not supported for its normalEncoding");
  if (!oneOf(d.colorFormat,
             {VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_B10G11R11_UFLOAT_PACK32, VK_FORMAT_R32G32B32A32_SFLOAT})) {
    c.fail(Result::UnsupportedFormat, "ContextDesc.colorFormat is not one of the supported colour formats");
  }
  if (!oneOf(d.outputFormat, {VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R8G8B8A8_UNORM,
                              VK_FORMAT_B10G11R11_UFLOAT_PACK32})) {
    c.fail(Result::UnsupportedFormat, "ContextDesc.outputFormat is not one of the supported output formats");
  }
  if (!oneOf(d.roughnessFormat, {VK_FORMAT_UNDEFINED, VK_FORMAT_R8_UNORM, VK_FORMAT_R16_SFLOAT})) {
    c.fail(Result::UnsupportedFormat,
           "ContextDesc.roughnessFormat must be VK_FORMAT_UNDEFINED, R8_UNORM or R16_SFLOAT");
  }
  if (!oneOf(d.depthOutputFormat, {VK_FORMAT_UNDEFINED, VK_FORMAT_R32_SFLOAT})) {
    c.fail(Result::UnsupportedFormat,
           "ContextDesc.depthOutputFormat must be VK_FORMAT_UNDEFINED or R32_SFLOAT (depth formats cannot be "
           "storage images)");
  }
  if (!oneOf(d.firstPersonMaskFormat, {VK_FORMAT_UNDEFINED, VK_FORMAT_R8_UNORM})) {
    c.fail(Result::UnsupportedFormat, "ContextDesc.firstPersonMaskFormat must be VK_FORMAT_UNDEFINED or R8_UNORM");
  }
  if (c.result != Result::Success) return c.result;

  // The device must actually support what the passes do with each format.
  auto features = [&](VkFormat f) {
    VkFormatProperties p{};
    vkGetPhysicalDeviceFormatProperties(d.physicalDevice, f, &p);
    return p.optimalTilingFeatures;
  };
  if (!(features(d.depthFormat) & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT))
    c.fail(Result::UnsupportedFormat, "ContextDesc.depthFormat cannot be sampled on this device");
  if (!(features(d.normalFormat) & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT))
    c.fail(Result::UnsupportedFormat, "ContextDesc.normalFormat cannot be sampled on this device");
  if (!(features(d.colorFormat) & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT))
    c.fail(Result::UnsupportedFormat, "ContextDesc.colorFormat cannot be sampled with linear filtering on this device");
  if (!(features(d.outputFormat) & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT))
    c.fail(Result::UnsupportedFormat, "ContextDesc.outputFormat cannot be a storage image on this device");
  // The shaders declare their outputs without a format (one pipeline for every output format):
  // the format must allow that write (Vulkan 1.3 format features 2).
  VkFormatProperties3 props3{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3};
  VkFormatProperties2 props2{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_2, &props3};
  vkGetPhysicalDeviceFormatProperties2(d.physicalDevice, d.outputFormat, &props2);
  if (!(props3.optimalTilingFeatures & VK_FORMAT_FEATURE_2_STORAGE_WRITE_WITHOUT_FORMAT_BIT))
    c.fail(Result::UnsupportedFormat,
           "ContextDesc.outputFormat cannot be written without a format qualifier on this device "
           "(VK_FORMAT_FEATURE_2_STORAGE_WRITE_WITHOUT_FORMAT_BIT)");
  if (d.roughnessFormat != VK_FORMAT_UNDEFINED && !(features(d.roughnessFormat) & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT))
    c.fail(Result::UnsupportedFormat, "ContextDesc.roughnessFormat cannot be sampled on this device");
  if (d.depthOutputFormat != VK_FORMAT_UNDEFINED &&
      !(features(d.depthOutputFormat) & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT))
    c.fail(Result::UnsupportedFormat, "ContextDesc.depthOutputFormat cannot be a storage image on this device");
  if (d.firstPersonMaskFormat != VK_FORMAT_UNDEFINED &&
      !(features(d.firstPersonMaskFormat) & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT))
    c.fail(Result::UnsupportedFormat, "ContextDesc.firstPersonMaskFormat cannot be sampled on this device");
  return c.result;
}

Result validateDispatchDesc(const Context& ctx, const DispatchDesc& d, ValidatedDispatch& out, std::string& error) {
  Checker c{error};
  const ContextDesc& cd = ctx.desc;
  c.require(d.commandBuffer != VK_NULL_HANDLE, "DispatchDesc.commandBuffer is null");
  c.require(d.supersample == 1 || d.supersample == 2 || d.supersample == 4,
            "DispatchDesc.supersample must be 1, 2 or 4");
  if (c.result != Result::Success) return c.result;

  const uint32_t wi = d.depth.width, hi = d.depth.height;
  if (!c.require(wi >= 1 && hi >= 1, "DispatchDesc.depth has a zero size")) return c.result;
  const uint32_t guard = d.guardBand;
  if (!c.require(guard <= kMaxGuardBandPx, "DispatchDesc.guardBand is " + std::to_string(guard) +
                                               ", more than kMaxGuardBandPx (" + std::to_string(kMaxGuardBandPx) +
                                               ") output pixels"))
    return c.result;
  c.require(wi <= cd.maxInputWidth && hi <= cd.maxInputHeight,
            "DispatchDesc.depth is " + std::to_string(wi) + "x" + std::to_string(hi) +
                ", larger than the context's maxInputWidth x maxInputHeight (the input width includes the guard "
                "band: s * (W + 2 * guardBand))");
  c.require(wi % d.supersample == 0 && hi % d.supersample == 0,
            "the input size must be a multiple of DispatchDesc.supersample");
  checkImage(c, d.depth, "DispatchDesc.depth", cd.depthFormat, wi, hi);
  checkImage(c, d.normal, "DispatchDesc.normal", cd.normalFormat, wi, hi);
  checkImage(c, d.diffuse, "DispatchDesc.diffuse", cd.colorFormat, wi, hi);
  checkImage(c, d.specular, "DispatchDesc.specular", cd.colorFormat, wi, hi);
  if (d.roughness.view != VK_NULL_HANDLE) {  // optional
    if (c.require(cd.roughnessFormat != VK_FORMAT_UNDEFINED,
                  "DispatchDesc.roughness is given but ContextDesc.roughnessFormat is VK_FORMAT_UNDEFINED"))
      checkImage(c, d.roughness, "DispatchDesc.roughness", cd.roughnessFormat, wi, hi);
  }
  if (hasFirstPerson(d)) {  // optional; its rig is checked with the frame constants below
    if (c.require(cd.firstPersonMaskFormat != VK_FORMAT_UNDEFINED,
                  "DispatchDesc.firstPersonMask is given but ContextDesc.firstPersonMaskFormat is VK_FORMAT_UNDEFINED"))
      checkImage(c, d.firstPersonMask, "DispatchDesc.firstPersonMask", cd.firstPersonMaskFormat, wi, hi);
  }
  c.require(d.depthLayout == VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL ||
                d.depthLayout == VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL ||
                d.depthLayout == VK_IMAGE_LAYOUT_DEPTH_READ_ONLY_OPTIMAL ||
                d.depthLayout == VK_IMAGE_LAYOUT_READ_ONLY_OPTIMAL,
            "DispatchDesc.depthLayout must be a read-only layout");
  if (c.result != Result::Success) return c.result;

  if (uint32_t(d.form) > uint32_t(OutputForm::Anaglyph)) {
    return c.fail(Result::InvalidArgument, "DispatchDesc.form is not an OutputForm value"), c.result;
  }
  if (guard > 0) {
    // The eyes' width W comes from outputs[0]; the input must be s * (W + 2 G) wide.
    if (!c.require(d.outputs[0].view != VK_NULL_HANDLE, "DispatchDesc.outputs[0].view is null")) return c.result;
    const uint32_t eyeWidth = d.form == OutputForm::SideBySide ? d.outputs[0].width / 2 : d.outputs[0].width;
    const uint32_t expected = d.supersample * (eyeWidth + 2 * guard);
    if (!c.require(wi == expected && eyeWidth >= 1,
                   "DispatchDesc.depth is " + std::to_string(wi) +
                       " wide, but DispatchDesc.guardBand = " + std::to_string(guard) + " with supersample " +
                       std::to_string(d.supersample) + " and " + std::to_string(eyeWidth) +
                       "-wide eyes (outputs[0]) needs W_in = s * (W + 2 * guardBand) = " + std::to_string(expected)))
      return c.result;
  }
  const uint32_t w = wi / d.supersample - 2 * guard, h = hi / d.supersample;
  const uint32_t outCount = outputCount(d.form);
  uint32_t ow = 0, oh = 0;
  outputExtent(d.form, w, h, ow, oh);
  for (uint32_t i = 0; i < outCount; ++i) {
    const std::string name = "DispatchDesc.outputs[" + std::to_string(i) + "] (" + formName(d.form) + ")";
    checkImage(c, d.outputs[i], name.c_str(), cd.outputFormat, ow, oh);
  }
  const bool depthOutput = cd.depthOutputFormat != VK_FORMAT_UNDEFINED;
  for (uint32_t e = 0; e < 2; ++e) {
    const std::string name = std::string("DispatchDesc.depthOutputs[") + (e == 0 ? "0] (left)" : "1] (right)");
    const bool given = d.depthOutputs[e].view != VK_NULL_HANDLE;
    if (depthOutput) {
      if (c.require(given, name + " is missing but ContextDesc.depthOutputFormat declares depth outputs"))
        checkImage(c, d.depthOutputs[e], name.c_str(), cd.depthOutputFormat, w, h);
    } else {
      c.require(!given, name + " is given but ContextDesc.depthOutputFormat is VK_FORMAT_UNDEFINED");
    }
  }

  const float* m = d.projection;
  for (int i = 0; i < 16; ++i) c.require(finite(m[i]), "DispatchDesc.projection has a non-finite element");
  c.require(d.depthConvention == DepthConvention::ReversedZ || d.depthConvention == DepthConvention::Standard,
            "DispatchDesc.depthConvention is not a DepthConvention value");
  c.require(finite(d.stereo.interaxial) && d.stereo.interaxial >= 0.0f,
            "DispatchDesc.stereo.interaxial must be finite and >= 0");
  c.require(finite(d.stereo.zeroParallaxDistance) && d.stereo.zeroParallaxDistance > 0.0f,
            "DispatchDesc.stereo.zeroParallaxDistance must be finite and > 0");
  const MicrodisparitySettings& md = d.stereo.microdisparity;
  c.require(finite(md.wb) && md.wb >= 0.0f && md.wb <= kMaxShiftPx,
            "DispatchDesc.stereo.microdisparity.wb must be finite and in [0, kMaxShiftPx]");
  c.require(finite(md.cmax) && md.cmax > 0.0f, "DispatchDesc.stereo.microdisparity.cmax must be finite and > 0");
  c.require(finite(md.edgeThreshold) && md.edgeThreshold > 0.0f,
            "DispatchDesc.stereo.microdisparity.edgeThreshold must be finite and > 0");
  c.require(md.constraintCount <= kMaxConstraints,
            "DispatchDesc.stereo.microdisparity.constraintCount exceeds kMaxConstraints");
  c.require(md.constraintCount == 0 || md.constraints != nullptr,
            "DispatchDesc.stereo.microdisparity.constraints is null but constraintCount > 0");
  if (c.result != Result::Success) return c.result;
  for (uint32_t i = 0; i < md.constraintCount; ++i) {
    const Constraint& k = md.constraints[i];
    const std::string at = "DispatchDesc.stereo.microdisparity.constraints[" + std::to_string(i) + "]";
    c.require(finite(k.x) && finite(k.y), at + " has a non-finite position");
    c.require(finite(k.strength) && std::fabs(k.strength) <= kMaxConstraintStrength,
              at + ".strength must be finite with |h| <= kMaxConstraintStrength (16)");
    c.require(finite(k.falloff) && k.falloff > 0.0f, at + ".falloff (eps) must be finite and > 0");
  }
  c.require(d.mode == DibrMode::Fast || d.mode == DibrMode::Search || d.mode == DibrMode::Exact ||
                d.mode == DibrMode::CopyFloor,
            "DispatchDesc.mode is not a DibrMode value");
  c.require(d.mode != DibrMode::Search || (d.searchSteps >= 1 && d.searchSteps <= 64),
            "DispatchDesc.searchSteps must be in 1..64");
  c.require(d.specularMode == SpecularMode::OnSurface || d.specularMode == SpecularMode::Microdisparity,
            "DispatchDesc.specularMode is not a SpecularMode value");
  c.require(d.encoding == OutputEncoding::Linear || d.encoding == OutputEncoding::TonemappedSrgb,
            "DispatchDesc.encoding is not an OutputEncoding value");
  c.require(finite(d.exposure) && d.exposure > 0.0f, "DispatchDesc.exposure must be finite and > 0");
  c.require(d.debugMapsOffset % 256 == 0, "DispatchDesc.debugMapsOffset must be a multiple of 256");
  c.require(d.frameSlot < cd.maxFramesInFlight, "DispatchDesc.frameSlot must be < ContextDesc.maxFramesInFlight");
  if (c.result != Result::Success) return c.result;
  out.reproject = findReprojectPipeline(ctx, reprojectKey(variantOf(d), isIdentity(d), hasFirstPerson(d)));
  if (!out.reproject) {
    return c.fail(Result::InvalidArgument,
                  "the dispatch's variant (DispatchDesc mode, searchSteps, specularMode, form, encoding, supersample, "
                  "debugMaps) is not declared in ContextDesc.variants; declare it or call createVariants first"),
           c.result;
  }

  std::string why;
  if (!deriveFrameConstants(frameInputs(ctx, d), out.constants, why))
    c.fail(Result::InvalidArgument, "DispatchDesc." + why);
  return c.result;
}

}  // namespace luster
