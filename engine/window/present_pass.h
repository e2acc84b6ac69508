// Luster engine: the viewer's display pass. A full-screen triangle inside the window's render
// pass that composes the displayed image from the stereo renderer's four layers (anaglyph,
// side-by-side, top-bottom, one eye) or shows one plane of the library's debug maps, with a UI
// layer composited into each eye.
#pragma once

#include "engine/engine_shared.h"
#include "vk/device.h"

#include <memory>
#include <string>

namespace luster::engine {

enum class DisplayView : int { Anaglyph = 0, SideBySide = 1, TopBottom = 2, Left = 3, Right = 4, Map = 5 };

/// The display pass's push constants (engine_shared.h, shared with present.frag) with defaults.
struct PresentParams : shader::LusterEngPresentParams {
  PresentParams() : shader::LusterEngPresentParams{0, 0, 0, 0, 0, 0, 0, 1.0f, 0.0f, 0.0f, 1.0f, 4.0f, 0, 0.0f, 0, 0} {}
};
static_assert(sizeof(PresentParams) == 64, "16 scalars, no padding, as std430 lays them out");

/// The canvas a view draws (before letterboxing into the window).
inline void canvasSize(DisplayView v, uint32_t outW, uint32_t outH, uint32_t inW, uint32_t inH, uint32_t& w,
                       uint32_t& h) {
  w = v == DisplayView::SideBySide ? 2 * outW : v == DisplayView::Map ? inW : outW;
  h = v == DisplayView::TopBottom ? 2 * outH : v == DisplayView::Map ? inH : outH;
}

/// Fits a canvas into a framebuffer: the largest scale that shows all of it, centred. An exact
/// fit keeps scale 1 so that window pixels are canvas pixels (screenshots equal headless PNGs).
inline void letterbox(uint32_t canvasW, uint32_t canvasH, uint32_t fbW, uint32_t fbH, PresentParams& p) {
  const float sx = float(fbW) / float(canvasW), sy = float(fbH) / float(canvasH);
  p.scale = sx < sy ? sx : sy;
  p.offsetX = 0.5f * (float(fbW) - p.scale * float(canvasW));
  p.offsetY = 0.5f * (float(fbH) - p.scale * float(canvasH));
}

class PresentPass {
 public:
  static std::unique_ptr<PresentPass> create(Device& device, VkRenderPass renderPass, std::string& error);
  ~PresentPass();
  PresentPass(const PresentPass&) = delete;
  PresentPass& operator=(const PresentPass&) = delete;

  /// Points the descriptor set at the layers (GENERAL layout), the debug-map buffer (may be null)
  /// and the UI layer `ui` (RGBA, premultiplied display colour at the eye size, sampled bilinear
  /// in SHADER_READ_ONLY_OPTIMAL layout, transparent outside; drawn where params.ui is 1). Call only
  /// while no submitted frame uses the set (the viewer waits every frame).
  void setInputs(const Image* const layers[4], VkBuffer maps, VkDeviceSize mapsBytes, const Image& ui);
  /// Records the draw; the render pass must be active. Sets viewport and scissor to `extent`.
  void record(VkCommandBuffer cmd, VkExtent2D extent, const PresentParams& params);

 private:
  PresentPass() = default;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace luster::engine
