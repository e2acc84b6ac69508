// luster-demo viewer: the frame loop. Per frame, one command buffer holds the stereo frame
// (StereoRenderer::record), the display pass, the UI and, when asked, the screenshot copy; the
// window waits on the fence before presenting, so every read-back below sees finished work.
#include "viewer.h"

#include "io/image_io.h"
#include "scene/scene_description.h"
#include "window/window.h"

#include "luster_shared.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace luster::demo {
namespace {

constexpr float kZnear = 0.05f;  // StereoRenderer's near plane (perspectiveReversedZ in record())

ViewerState* gState = nullptr;  // GLFW callbacks carry no user data of ours (the window owns the pointer)
double gScroll = 0.0;

void onKey(GLFWwindow*, int key, int, int action, int mods) {
  if ((action == GLFW_PRESS || action == GLFW_REPEAT) && !ImGui::GetIO().WantCaptureKeyboard) handleKey(*gState, key, mods);
}
void onScroll(GLFWwindow*, double, double dy) { gScroll += dy; }


/// Window cursor to output pixel of the cyclopean view (eye views are taken as cyclopean: the
/// click lands within the disparity of the intended point, which the depth read-back absorbs).
bool cursorToOutput(GLFWwindow* w, const engine::PresentParams& pp, engine::DisplayView view, uint32_t ss,
                    float& x, float& y) {
  double cx = 0, cy = 0;
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetCursorPos(w, &cx, &cy);
  glfwGetWindowSize(w, &ww, &wh);
  glfwGetFramebufferSize(w, &fw, &fh);
  x = (float(cx) * float(fw) / float(ww) - pp.offsetX) / pp.scale;
  y = (float(cy) * float(fh) / float(wh) - pp.offsetY) / pp.scale;
  if (view == engine::DisplayView::SideBySide && x >= float(pp.outW)) x -= float(pp.outW);
  if (view == engine::DisplayView::TopBottom && y >= float(pp.outH)) y -= float(pp.outH);
  if (view == engine::DisplayView::Map) x /= float(ss), y /= float(ss);
  return x >= 0 && y >= 0 && x < float(pp.outW) && y < float(pp.outH);
}

/// Output pixel to window (for drawing the anchor markers); the left/top copy of a stereo layout.
ImVec2 outputToWindow(const engine::PresentParams& pp, engine::DisplayView view, uint32_t ss, float x, float y,
                      float dx, float dy) {
  if (view == engine::DisplayView::Map) x *= float(ss), y *= float(ss);
  return ImVec2(pp.offsetX + (x + dx) * pp.scale, pp.offsetY + (y + dy) * pp.scale);
}

struct Resources {
  engine::Device* dev = nullptr;
  engine::Buffer maps{}, probes{};
  uint32_t mapsSs = 0;
  ~Resources() {
    if (maps.buffer) engine::destroyBuffer(*dev, maps);
    if (probes.buffer) engine::destroyBuffer(*dev, probes);
  }
};

}  // namespace

int runViewer(const Options& o) {
  std::string error;
  engine::Scene scene;
  engine::CameraPath path;
  auto fail = [&](const std::string& why) {
    std::fprintf(stderr, "luster-demo: %s\n", why.c_str());
    return 1;
  };
  if (!engine::loadAnyScene(o.scene, scene, path, error)) return fail(error);
  if (!engine::Window::initGlfw(error)) return fail(error);
  struct GlfwGuard { ~GlfwGuard() { engine::Window::terminateGlfw(); } } glfwGuard;

  ViewerState s;
  gState = &s;
  s.view = engine::DisplayView(o.view);
  s.mapPlane = o.mapPlane;
  s.stereo = o.stereo;
  s.exposure = o.exposure;
  s.ui = o.ui;
  s.freeWalk = o.freeWalk;
  s.paused = o.paused;
  s.walkFrames = std::max(1, o.frames);
  s.twoView = o.method != engine::Method::Performance;
  s.highlight = o.method == engine::Method::TwoViewPhysical     ? Highlight::Physical
                : o.method == engine::Method::TwoViewOnSurface ? Highlight::OnSurface
                : o.method == engine::Method::Performance && o.stereo.specular == SpecularMode::OnSurface
                    ? Highlight::OnSurface
                    : Highlight::Microdisparity;
  s.moveSpeed = std::max(0.5f, 0.15f * glm::length(scene.boundsMax - scene.boundsMin));
  s.camera.lookFrom(path.at(0.0f).world());
  s.constraintsPath = o.constraints.empty() ? defaultConstraintsPath(o.scene) : o.constraints;
  if (std::filesystem::exists(s.constraintsPath)) {
    std::vector<Anchor> loaded;
    if (!loadConstraints(s.constraintsPath, loaded, error)) {
      if (!o.constraints.empty()) return fail("refused " + error);  // asked for explicitly: do not go on without it
      s.say("refused " + error);
    } else {
      s.constraints.replace(loaded);
      s.say("loaded " + std::to_string(loaded.size()) + " constraints from " + s.constraintsPath);
    }
  }

  engine::DeviceOptions dopt;
  dopt.preference = o.device;
  dopt.instanceExtensions = engine::Window::requiredInstanceExtensions();
  dopt.swapchain = true;
  auto dev = engine::Device::create(dopt, error);
  if (!dev) return fail(error);
  auto renderer = engine::StereoRenderer::create(*dev, scene, o.width, o.height, error);
  if (!renderer) return fail(error);
  uint32_t cw = 0, ch = 0;
  engine::canvasSize(s.view, o.width, o.height, o.width, o.height, cw, ch);
  while (cw > 1920 || ch > 1200) cw /= 2, ch /= 2;  // a window that fits a common screen
  engine::WindowDesc wd;
  wd.title = "Luster - " + scene.name;
  wd.width = int(cw);
  wd.height = int(ch);
  wd.vsync = o.vsync;
  auto window = engine::Window::create(*dev, wd, error);
  if (!window) return fail(error);
  auto present = engine::PresentPass::create(*dev, window->renderPass(), error);
  if (!present) return fail(error);
  Resources res;
  res.dev = dev.get();
  res.probes = engine::createBuffer(*dev, (kMaxConstraints + 1) * sizeof(float), VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);

  // Dear ImGui: our callbacks first, so that the GLFW backend chains them.
  glfwSetKeyCallback(window->glfw(), onKey);
  glfwSetScrollCallback(window->glfw(), onScroll);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the binary
  ImGui::StyleColorsDark();
  VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
  dpi.maxSets = 8;
  dpi.poolSizeCount = 1;
  dpi.pPoolSizes = &poolSize;
  VkDescriptorPool imguiPool = VK_NULL_HANDLE;
  vkCreateDescriptorPool(dev->device(), &dpi, nullptr, &imguiPool);
  ImGui_ImplGlfw_InitForVulkan(window->glfw(), true);
  ImGui_ImplVulkan_InitInfo ii{};
  ii.Instance = dev->instance();
  ii.PhysicalDevice = dev->physicalDevice();
  ii.Device = dev->device();
  ii.QueueFamily = dev->queueFamily();
  ii.Queue = dev->queue();
  ii.DescriptorPool = imguiPool;
  ii.MinImageCount = window->minImageCount();
  ii.ImageCount = std::max(window->imageCount(), window->minImageCount());
  ii.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
  ImGui_ImplVulkan_Init(&ii, window->renderPass());
  dev->submitAndWait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
  ImGui_ImplVulkan_DestroyFontUploadObjects();

  FrameStats stats;
  std::vector<std::pair<glm::vec3, bool>> visibility;  // per anchor, from the previous frame's depth probes
  uint32_t presented = 0;
  int status = 0, shotCount = 0;
  bool rmb = false;
  double lastX = 0, lastY = 0, lastTime = glfwGetTime();
  engine::PresentParams pp;
  while (!glfwWindowShouldClose(window->glfw()) && !s.quit && status == 0) {
    glfwPollEvents();
    const double now = glfwGetTime();
    const float dt = float(std::min(0.1, now - lastTime));
    stats.loopMs = 0.9 * stats.loopMs + 0.1 * (now - lastTime) * 1000.0;
    lastTime = now;
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();
    GLFWwindow* gw = window->glfw();
    const uint32_t ss = s.stereo.supersample;
    const glm::mat4 walkPose = path.at(s.walkFrames == 1 ? 0.0f : float(s.walkFrame) / float(s.walkFrames - 1)).world();

    // Walking: WASD/QE or a right-button drag leaves the walkthrough at the current pose.
    if (!io.WantCaptureKeyboard) {
      glm::vec3 move(0.0f);
      const glm::vec3 f = s.camera.forward(), r = glm::normalize(glm::cross(f, glm::vec3(0, 1, 0)));
      if (glfwGetKey(gw, GLFW_KEY_W) == GLFW_PRESS) move += f;
      if (glfwGetKey(gw, GLFW_KEY_S) == GLFW_PRESS) move -= f;
      if (glfwGetKey(gw, GLFW_KEY_D) == GLFW_PRESS) move += r;
      if (glfwGetKey(gw, GLFW_KEY_A) == GLFW_PRESS) move -= r;
      if (glfwGetKey(gw, GLFW_KEY_E) == GLFW_PRESS) move.y += 1.0f;
      if (glfwGetKey(gw, GLFW_KEY_Q) == GLFW_PRESS) move.y -= 1.0f;
      if (glm::length(move) > 0.0f) {
        if (!s.freeWalk) s.camera.lookFrom(walkPose), s.freeWalk = true;
        const bool fast = glfwGetKey(gw, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS;
        s.camera.position += glm::normalize(move) * s.moveSpeed * (fast ? 4.0f : 1.0f) * dt;
      }
    }
    double cx = 0, cy = 0;
    glfwGetCursorPos(gw, &cx, &cy);
    const bool rmbNow = glfwGetMouseButton(gw, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS && !io.WantCaptureMouse;
    if (rmbNow && rmb) {
      if (!s.freeWalk) s.camera.lookFrom(walkPose), s.freeWalk = true;
      s.camera.yaw += float(cx - lastX) * 0.003f;
      s.camera.pitch = std::clamp(s.camera.pitch - float(cy - lastY) * 0.003f, -1.5f, 1.5f);
    }
    rmb = rmbNow, lastX = cx, lastY = cy;
    if (!s.freeWalk) s.camera.lookFrom(walkPose);  // F then starts walking from here
    const glm::mat4 cameraWorld = s.freeWalk ? s.camera.world() : walkPose;
    const glm::mat4 proj = engine::perspectiveReversedZ(path.yfov, float(o.width) / float(o.height), kZnear);
    if (gScroll != 0.0 && !io.WantCaptureMouse) s.constraints.changeStrength(float(gScroll) * 0.25f);
    gScroll = 0.0;

    // Anchors to this frame's constraints (occlusion from the last frame's probes: one frame late
    // while the camera moves, exact when it stands still).
    std::vector<luster::Constraint> active;
    std::vector<std::pair<int, ProjectedAnchor>> probes;
    const auto& anchors = s.constraints.anchors();
    for (size_t i = 0; i < anchors.size(); ++i) {
      const ProjectedAnchor p = projectAnchor(anchors[i].position, cameraWorld, proj, o.width, o.height);
      if (!p.onScreen) continue;
      const bool known = i < visibility.size() && visibility[i].first == anchors[i].position;
      if (!known || visibility[i].second) active.push_back({p.x, p.y, anchors[i].strength, anchors[i].falloff});
      probes.emplace_back(int(i), p);
    }
    stats.activeConstraints = active.size();
    const bool perf = !s.twoView;
    engine::StereoSettings st = s.stereo;
    st.specular = s.highlight == Highlight::OnSurface ? SpecularMode::OnSurface : SpecularMode::Microdisparity;
    st.microdisparity.constraints = active.data();
    st.microdisparity.constraintCount = uint32_t(active.size());
    const bool wantMaps = s.view == engine::DisplayView::Map && perf;
    if (wantMaps && res.mapsSs != ss) {  // the planes are at the supersampled input size
      vkDeviceWaitIdle(dev->device());
      if (res.maps.buffer) engine::destroyBuffer(*dev, res.maps);
      res.maps = engine::createBuffer(*dev, debugMapsSize(o.width * ss, o.height * ss), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false);
      res.mapsSs = ss;
    }
    const engine::Image* layers[4] = {&renderer->layer(0), &renderer->layer(1), &renderer->layer(2), &renderer->layer(3)};
    present->setInputs(layers, res.maps.buffer, res.maps.size);
    st.debugMaps = wantMaps ? res.maps.buffer : VK_NULL_HANDLE;

    // Display parameters and the on-screen markers.
    const VkExtent2D ext = window->extent();
    pp.view = int(s.view);
    pp.plane = s.mapPlane;
    pp.outW = int(o.width), pp.outH = int(o.height);
    pp.inW = int(o.width * ss), pp.inH = int(o.height * ss);
    pp.hasMaps = wantMaps ? 1 : 0;
    pp.exposure = s.exposure;
    pp.shiftScale = kMaxShiftPx * float(ss);
    engine::canvasSize(s.view, o.width, o.height, o.width * ss, o.height * ss, cw, ch);
    engine::letterbox(cw, ch, ext.width, ext.height, pp);
    bool pick = false;
    float pickX = 0, pickY = 0;
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.WantCaptureMouse)
      pick = cursorToOutput(gw, pp, s.view, ss, pickX, pickY);
    if (int(presented) == o.clickAt && o.clickX < float(o.width) && o.clickY < float(o.height))
      pick = true, pickX = o.clickX, pickY = o.clickY;
    if (s.ui) {
      drawPanel(s, stats, dev->name());
      ImDrawList* dl = ImGui::GetForegroundDrawList();
      for (const auto& [i, probe] : probes) {
        const auto& p = probe;  // a structured binding cannot be captured by a lambda in C++17
        const bool on = std::any_of(active.begin(), active.end(), [&](const Constraint& c) { return c.x == p.x && c.y == p.y; });
        const ImU32 col = i == s.constraints.selected() ? IM_COL32(255, 220, 0, 255) : on ? IM_COL32(255, 255, 255, 220) : IM_COL32(120, 120, 120, 200);
        const float radius = 1.0f / std::sqrt(anchors[size_t(i)].falloff) * pp.scale * (s.view == engine::DisplayView::Map ? float(ss) : 1.0f);
        const bool two = s.view == engine::DisplayView::SideBySide || s.view == engine::DisplayView::TopBottom;
        for (int k = 0; k < (two ? 2 : 1); ++k) {
          const ImVec2 c = outputToWindow(pp, s.view, ss, p.x, p.y, s.view == engine::DisplayView::SideBySide ? float(k * pp.outW) : 0.0f,
                                          s.view == engine::DisplayView::TopBottom ? float(k * pp.outH) : 0.0f);
          dl->AddCircle(c, radius, col, 32, 1.5f);
          dl->AddCircleFilled(c, 3.0f, col);
        }
      }
    }
    ImGui::Render();

    // The frame.
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    if (!window->beginFrame(cmd, error)) {
      if (!error.empty()) status = 1;
      continue;  // skipped (swapchain rebuilt): the walkthrough does not advance
    }
    const bool lastFrame = o.quitAfter > 0 && presented + 1 >= uint32_t(o.quitAfter);
    const bool shot = (s.screenshotKey || (lastFrame && !o.screenshot.empty())) && window->canScreenshot();
    if (res.maps.buffer) engine::bufferBarrier(cmd, res.maps.buffer, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT,
                                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    if (!renderer->record(cmd, s.method(), cameraWorld, path.yfov, st, error)) status = 1;
    if (res.maps.buffer) engine::bufferBarrier(cmd, res.maps.buffer, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                       VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
    // Depth probes at the anchors' pixels (performance path: the cyclopean depth of this frame).
    const bool doProbe = perf && !probes.empty();
    if (doProbe) {
      engine::Image& depth = renderer->cyclopean(ss).depth;
      engine::imageBarrier(cmd, depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                           VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
                           VK_ACCESS_2_TRANSFER_READ_BIT);
      std::vector<VkBufferImageCopy> regions;
      for (size_t k = 0; k < probes.size(); ++k) {
        VkBufferImageCopy r{};
        r.bufferOffset = k * sizeof(float);
        r.imageSubresource = {VK_IMAGE_ASPECT_DEPTH_BIT, 0, 0, 1};
        r.imageOffset = {int32_t(probes[k].second.x * float(ss)), int32_t(probes[k].second.y * float(ss)), 0};
        r.imageExtent = {1, 1, 1};
        regions.push_back(r);
      }
      vkCmdCopyImageToBuffer(cmd, depth.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, res.probes.buffer, uint32_t(regions.size()), regions.data());
      engine::imageBarrier(cmd, depth, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                           VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                           VK_ACCESS_2_SHADER_SAMPLED_READ_BIT | VK_ACCESS_2_TRANSFER_READ_BIT);
      engine::bufferBarrier(cmd, res.probes.buffer, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                    VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    }
    window->beginRenderPass(cmd, VkClearColorValue{{0.0f, 0.0f, 0.0f, 1.0f}});
    present->record(cmd, window->extent(), pp);
    if (s.ui) ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
    vkCmdEndRenderPass(cmd);
    if (shot) window->recordScreenshotCopy(cmd);
    const double ms = window->endFrame(error);
    if (ms < 0.0 || status != 0) {
      status = 1;
      break;
    }
    ++presented;
    stats.frameMs = presented == 1 ? ms : 0.9 * stats.frameMs + 0.1 * ms;
    stats.havePasses = renderer->passTimes(stats.passes);

    // Read-backs of the finished frame.
    if (doProbe) {
      visibility.assign(anchors.size(), {glm::vec3(NAN), true});
      const float* d = static_cast<const float*>(res.probes.mapped);
      for (size_t k = 0; k < probes.size(); ++k)
        visibility[size_t(probes[k].first)] = {anchors[size_t(probes[k].first)].position, anchorVisible(probes[k].second, d[k], kZnear)};
    } else {
      visibility.clear();
    }
    if (pick) {
      // Select an anchor near the click; otherwise read the cyclopean depth and place one there.
      int nearest = -1;
      for (const auto& [i, p] : probes)
        if (std::hypot(p.x - pickX, p.y - pickY) < 10.0f) nearest = i;
      if (nearest >= 0) {
        s.constraints.select(nearest);
      } else {
        if (!perf) {  // the references keep no cyclopean G-buffer: render one for the pick
          engine::StereoSettings ps = st;
          ps.debugMaps = VK_NULL_HANDLE;
          dev->submitAndWait([&](VkCommandBuffer c) { renderer->record(c, engine::Method::Performance, cameraWorld, path.yfov, ps, error); });
        }
        engine::Image& depth = renderer->cyclopean(ss).depth;
        std::vector<uint8_t> bytes;
        const uint32_t px = std::min(uint32_t(pickX * float(ss)), depth.width - 1), py = std::min(uint32_t(pickY * float(ss)), depth.height - 1);
        if (engine::readbackImage(*dev, depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bytes)) {
          float z = 0;
          std::memcpy(&z, &bytes[(size_t(py) * depth.width + px) * 4], 4);
          const float ox = (float(px) + 0.5f) / float(ss), oy = (float(py) + 0.5f) / float(ss);
          if (!(z > 0.0f)) {
            s.say("no surface under the cursor (sky)");
          } else if (!s.constraints.add({unprojectPixel(ox, oy, z, cameraWorld, proj, o.width, o.height), 1.0f, 1e-3f})) {
            s.say("at most 256 constraints");
          }
        }
      }
    }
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
    if (shot) {
      std::vector<uint8_t> rgba;
      uint32_t w = 0, h = 0;
      window->screenshot(rgba, w, h);
      engine::FloatImage img{w, h, 3, std::vector<float>(size_t(w) * h * 3)};
      for (size_t i = 0; i < size_t(w) * h; ++i)
        for (int c = 0; c < 3; ++c) img.pixels[i * 3 + size_t(c)] = float(rgba[i * 4 + size_t(c)]) / 255.0f;
      char name[64];
      std::snprintf(name, sizeof(name), "luster-shot-%03d.png", shotCount++);
      const std::string file = s.screenshotKey || o.screenshot.empty() ? std::string(name) : o.screenshot;
      s.screenshotKey = false;
      if (!engine::writePngDirect(file, img, error)) status = 1;
      else s.say("screenshot " + file + " (" + std::to_string(w) + "x" + std::to_string(h) + ")");
    } else if (s.screenshotKey) {
      s.screenshotKey = false;
      s.say("this swapchain does not allow screenshots (no TRANSFER_SRC)");
    }

    // Walkthrough, pause / step, automation.
    if (!s.freeWalk && (!s.paused || s.stepOnce)) s.walkFrame = (s.walkFrame + 1) % s.walkFrames;
    s.stepOnce = false;
    if (o.viewCycle > 0 && presented % uint32_t(o.viewCycle) == 0) nextViewInCycle(s);
    if (o.resizeAt >= 0 && presented == uint32_t(o.resizeAt) + 1)
      glfwSetWindowSize(gw, int(o.resizeWidth), int(o.resizeHeight));
    if (lastFrame) break;
  }
  if (o.quitAfter > 0 && status == 0 && !o.screenshot.empty() && !window->canScreenshot()) {
    std::fprintf(stderr, "luster-demo: the swapchain does not allow TRANSFER_SRC: no screenshot\n");
    status = 1;
  }
  if (o.saveAtExit && status == 0) {
    if (saveConstraints(s.constraintsPath, s.constraints.anchors(), error)) s.say("saved " + std::to_string(s.constraints.anchors().size()) + " constraints to " + s.constraintsPath);
    else status = 1;
  }
  vkDeviceWaitIdle(dev->device());
  ImGui_ImplVulkan_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  vkDestroyDescriptorPool(dev->device(), imguiPool, nullptr);
  const VkExtent2D ext = window->extent();
  std::printf("luster-demo: presented %u frames, %u swapchain recreations, final window %ux%u\n", presented,
              window->recreations(), ext.width, ext.height);
  if (status != 0 && !error.empty()) std::fprintf(stderr, "luster-demo: %s\n", error.c_str());
  present.reset();
  window.reset();
  renderer.reset();
  if (dev->validationErrorCount() > 0) {
    std::fprintf(stderr, "luster-demo: %u validation errors\n", dev->validationErrorCount());
    status = status ? status : 3;
  }
  return status;
}

}  // namespace luster::demo
