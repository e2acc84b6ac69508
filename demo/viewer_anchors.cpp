// luster-demo viewer: the artistic constraints on screen: anchors to constraints, their markers,
// the depth probes that decide their visibility, the click that places them, the file keys.
#include "viewer.h"

#include "hud.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace luster::demo {

bool cursorToOutput(GLFWwindow* w, const engine::PresentParams& pp, float& x, float& y) {
  double cx = 0, cy = 0;
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetCursorPos(w, &cx, &cy);
  glfwGetWindowSize(w, &ww, &wh);
  glfwGetFramebufferSize(w, &fw, &fh);
  return framebufferToEye(pp, float(cx) * float(fw) / float(ww), float(cy) * float(fh) / float(wh), false, x, y);
}

void constraintsOnScreen(const ConstraintSet& set, const Visibility& visibility, const glm::mat4& cameraWorld,
                         const glm::mat4& proj, const Options& o, std::vector<luster::Constraint>& active,
                         Probes& probes) {
  const auto& anchors = set.anchors();
  for (size_t i = 0; i < anchors.size(); ++i) {
    const ProjectedAnchor p = projectAnchor(anchors[i].position, cameraWorld, proj, o.width, o.height);
    if (!p.onScreen) continue;
    const bool known = i < visibility.size() && visibility[i].first == anchors[i].position;
    if (!known || visibility[i].second) active.push_back({p.x, p.y, anchors[i].strength, anchors[i].falloff});
    probes.emplace_back(int(i), p);
  }
}

void drawAnchorMarkers(const ViewerState& s, const Probes& probes, const std::vector<luster::Constraint>& active) {
  ImDrawList* dl = ImGui::GetForegroundDrawList();
  const auto& anchors = s.constraints.anchors();
  for (const auto& [i, probe] : probes) {
    const auto& p = probe;  // a structured binding cannot be captured by a lambda in C++17
    const bool on =
        std::any_of(active.begin(), active.end(), [&](const Constraint& c) { return c.x == p.x && c.y == p.y; });
    const ImU32 col = i == s.constraints.selected() ? IM_COL32(255, 220, 0, 255)
                      : on                          ? IM_COL32(255, 255, 255, 220)
                                                    : IM_COL32(120, 120, 120, 200);
    const float radius = 1.0f / std::sqrt(anchors[size_t(i)].falloff);  // output px, as the UI layer's
    dl->AddCircle(ImVec2(p.x, p.y), radius, col, 32, 1.5f);
    dl->AddCircleFilled(ImVec2(p.x, p.y), 3.0f, col);
  }
}

void recordDepthProbes(VkCommandBuffer cmd, engine::Image& depth, const Probes& probes, uint32_t ss, uint32_t guardBand,
                       const engine::Buffer& buffer) {
  engine::imageBarrier(cmd, depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                       VK_ACCESS_2_TRANSFER_READ_BIT);
  std::vector<VkBufferImageCopy> regions;
  for (size_t k = 0; k < probes.size(); ++k) {
    VkBufferImageCopy r{};
    r.bufferOffset = k * sizeof(float);
    r.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
    // Output pixel x is the centre view's column s (x + G) (the guard band's columns come first).
    r.imageOffset = {int32_t((probes[k].second.x + float(guardBand)) * float(ss)),
                     int32_t(probes[k].second.y * float(ss)), 0};
    r.imageExtent = {1, 1, 1};
    regions.push_back(r);
  }
  vkCmdCopyImageToBuffer(cmd, depth.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.buffer,
                         uint32_t(regions.size()), regions.data());
  engine::imageBarrier(cmd, depth, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                       VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
  engine::bufferBarrier(cmd, buffer.buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                        VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

void saveOrLoadConstraintsOnKey(ViewerState& s, std::string& error) {
  if (s.saveKey) {
    s.saveKey = false;
    s.say(saveConstraints(s.constraintsPath, s.constraints.anchors(), error)
              ? "saved " + std::to_string(s.constraints.anchors().size()) + " constraints to " + s.constraintsPath
              : error);
  }
  if (s.loadKey) {
    s.loadKey = false;
    std::vector<Anchor> loaded;
    if (loadConstraints(s.constraintsPath, loaded, error)) {
      s.constraints.replace(loaded);
      s.say("loaded " + std::to_string(loaded.size()) + " constraints (Ctrl+Z undoes)");
    } else {
      s.say("refused " + error + " (nothing changed)");
    }
  }
}

}  // namespace luster::demo
