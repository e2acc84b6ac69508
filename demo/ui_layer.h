// luster-demo viewer: the UI layer. Dear ImGui draws the control panel (and the anchor markers)
// once per frame into an offscreen image at the eye output size, in eye output pixels; the display
// pass (shaders/engine/present.frag) composites that image into each eye after the reprojection,
// shifted like the HUD crosshair (+hudShift px left, -hudShift right, demo/hud.h), so the panel
// appears at --hud-depth in every stereo view, the anaglyph included.
#pragma once

#include "window/present_pass.h"
#include "window/window.h"

#include <memory>
#include <string>

namespace luster::demo {

class UiLayer {
 public:
  /// Dear ImGui (input from `window` through the GLFW backend, drawing through the Vulkan backend
  /// into this layer's render pass) and the layer image: width x height (the eye size), RGBA8
  /// UNORM holding premultiplied display colour. Install the app's GLFW callbacks before: the GLFW
  /// backend chains them. Null with `error` set on failure.
  static std::unique_ptr<UiLayer> create(engine::Device& device, engine::Window& window, uint32_t width,
                                         uint32_t height, std::string& error);
  ~UiLayer();
  UiLayer(const UiLayer&) = delete;
  UiLayer& operator=(const UiLayer&) = delete;

  /// The composited image (SHADER_READ_ONLY_OPTIMAL after record()).
  const engine::Image& image() const { return image_; }

  /// Starts the ImGui frame in eye coordinates: the display size is the eye size and the cursor is
  /// mapped from the window into the layer (framebufferToEye with the HUD shift) through `shown`,
  /// the display parameters of the frame on screen (the one the user points at).
  void newFrame(const engine::PresentParams& shown);
  /// Records the layer (outside any render pass): cleared to transparent, then ImGui's draw data
  /// when `draw`; leaves the image SHADER_READ_ONLY_OPTIMAL for the display pass's fragment shader.
  void record(VkCommandBuffer cmd, bool draw);

 private:
  UiLayer() = default;
  engine::Device* device_ = nullptr;
  engine::Image image_{};
  VkRenderPass renderPass_ = VK_NULL_HANDLE;
  VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  bool context_ = false, glfwBackend_ = false, vulkanBackend_ = false;
};

}  // namespace luster::demo
