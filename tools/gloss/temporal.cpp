// luster-gloss-study temporal: does the highlight shift w-bar jitter from frame to frame?
//
// The walkthrough is rendered by the performance path (Exact, microdisparity, library defaults)
// with the debug maps. For each pair of consecutive frames, every pixel p of the later frame is
// followed back to the earlier one through its depth and the two cameras (world position, then
// the earlier projection). It counts as a smoothly moving surface when it is not sky, w_e = 1 on
// its 3x3 neighbourhood in the later frame, and the four pixels around its earlier position hold
// the same surface (their depth within 1 % of the predicted depth, w_e = 1). Its change is
// |w-bar(later, p) - w-bar(earlier, p')| with p' bilinear, per eye, in output px (ss = 1). Pixels
// whose w-bar is 0 in both frames (no shift anywhere near) are left out of the statistics: they
// cannot jitter and would only dilute them.
#include "study.h"

#include "io/image_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace luster::gloss {
namespace {

struct Camera {
  glm::mat4 viewProj, invViewProj;
};

float bilinear(const std::vector<float>& m, int x0, int y0, float fx, float fy, uint32_t W) {
  auto at = [&](int xx, int yy) { return m[size_t(yy) * W + size_t(xx)]; };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
         fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
}

struct Sample {
  std::vector<float> depth, wbar[2], we, wc, w;
  Camera cam;
};

}  // namespace

int runTemporal(const Options& o) {
  const std::string scene = o.scenes.empty() ? std::string() : o.scenes[0];
  Session s;
  std::string error;
  if (!openSession(o, scene, s, error)) {
    std::fprintf(stderr, "luster-gloss-study: %s\n", error.c_str());
    return 1;
  }
  const uint32_t W = s.width, H = s.height;
  const size_t n = size_t(W) * H;
  engine::StereoSettings st;
  st.mode = DibrMode::Exact;
  st.specular = SpecularMode::Microdisparity;
  st.rig.microdisparity = o.microdisparity;
  const glm::mat4 proj = s.renderer->projection(s.path.yfov);  // the G-buffer's own
  auto capture = [&](int f, Sample& out) {
    const float t = float(f) / float(o.frames - 1);
    const glm::mat4 world = s.path.at(t).world();
    Frame fr;
    std::vector<float> rough, lum;
    if (!renderFrame(s, engine::Method::Performance, st, world, fr, error) ||
        !readCentre(s, out.depth, rough, lum, error))
      return false;
    const float* d = fr.debug.data();
    out.wbar[0].assign(d + debugPlaneOffset(DebugPlane::WbarLeft, W, H),
                       d + debugPlaneOffset(DebugPlane::WbarLeft, W, H) + n);
    out.wbar[1].assign(d + debugPlaneOffset(DebugPlane::WbarRight, W, H),
                       d + debugPlaneOffset(DebugPlane::WbarRight, W, H) + n);
    out.we.assign(d + debugPlaneOffset(DebugPlane::We, W, H), d + debugPlaneOffset(DebugPlane::We, W, H) + n);
    out.wc.assign(d + debugPlaneOffset(DebugPlane::Wc, W, H), d + debugPlaneOffset(DebugPlane::Wc, W, H) + n);
    out.w.assign(d + debugPlaneOffset(DebugPlane::W, W, H), d + debugPlaneOffset(DebugPlane::W, W, H) + n);
    out.cam.viewProj = proj * glm::inverse(world);
    out.cam.invViewProj = glm::inverse(out.cam.viewProj);
    return true;
  };
  std::vector<float> changes;
  size_t smoothPixels = 0;
  // Why the large changes happen: the pixel's own w_c changed (curvature from the normals), or an
  // edge (w_e = 0) lies within the warp map's reach along the row (w-bar is a min over 4 px).
  size_t large = 0, largeWc = 0, largeEdgeNear = 0;
  size_t byCause[4] = {0, 0, 0, 0};
  std::vector<size_t> byPair(size_t(std::max(o.frames, 1)), 0);
  std::vector<float> causeWhere(n * 3, 0.0f);  // causes.png: red toggled, green graded, blue ramp
  std::vector<float> where(n, 0.0f);           // large changes per pixel over the walkthrough (jitter.png)
  std::vector<float> firstFrame;
  size_t largeBefore = 0, worstCount = 0;
  int worstFrame = -1;
  engine::FloatImage worstA, worstB;
  Sample prev, cur;
  {  // the distance fade on the first frame, from 4 scene units (the default 4 z_c = 12 lies beyond the
     // default corridor's end), for docs/passes.md
    engine::StereoSettings fade = st;
    fade.rig.microdisparity.distanceFade = true;
    fade.rig.microdisparity.fadeDistance = 4.0f;
    Frame fr;
    if (renderFrame(s, engine::Method::Performance, fade, s.path.at(0.0f).world(), fr, error)) {
      std::filesystem::create_directories(o.out);
      writePlanePng(o.out + "/wz.png", fr, DebugPlane::Wz, W, H);
    }
  }
  if (!capture(0, prev)) {
    std::fprintf(stderr, "luster-gloss-study: %s\n", error.c_str());
    return 1;
  }
  firstFrame = prev.depth;
  for (int f = 1; f < o.frames; ++f) {
    if (!capture(f, cur)) {
      std::fprintf(stderr, "luster-gloss-study: %s\n", error.c_str());
      return 1;
    }
    for (uint32_t y = 1; y + 1 < H; ++y) {
      for (uint32_t x = 1; x + 1 < W; ++x) {
        const size_t i = size_t(y) * W + x;
        if (!(cur.depth[i] > 0.0f)) continue;
        bool flat = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) flat = flat && cur.we[size_t(int(y) + dy) * W + size_t(int(x) + dx)] == 1.0f;
        if (!flat) continue;
        // Pixel centre -> NDC (Vulkan: y down) -> world -> the earlier frame's pixel.
        const glm::vec4 clip((float(x) + 0.5f) / float(W) * 2.0f - 1.0f, (float(y) + 0.5f) / float(H) * 2.0f - 1.0f,
                             cur.depth[i], 1.0f);
        glm::vec4 wp = cur.cam.invViewProj * clip;
        wp /= wp.w;
        const glm::vec4 pc = prev.cam.viewProj * wp;
        if (!(pc.w > 0.0f)) continue;
        const float px = (pc.x / pc.w + 1.0f) * 0.5f * float(W) - 0.5f;
        const float py = (pc.y / pc.w + 1.0f) * 0.5f * float(H) - 0.5f;
        const float pd = pc.z / pc.w;
        const int x0 = int(std::floor(px)), y0 = int(std::floor(py));
        if (x0 < 0 || y0 < 0 || x0 + 1 >= int(W) || y0 + 1 >= int(H)) continue;
        bool same = true;
        for (int k = 0; k < 4; ++k) {
          const size_t j = size_t(y0 + k / 2) * W + size_t(x0 + k % 2);
          same = same && std::fabs(prev.depth[j] - pd) <= 0.01f * pd && prev.we[j] == 1.0f;
        }
        if (!same) continue;
        ++smoothPixels;
        const float fx = px - float(x0), fy = py - float(y0);
        for (int e = 0; e < 2; ++e) {
          const std::vector<float>& wb = prev.wbar[e];
          auto at = [&](int xx, int yy) { return wb[size_t(yy) * W + size_t(xx)]; };
          const float before = (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x0 + 1, y0)) +
                               fy * ((1 - fx) * at(x0, y0 + 1) + fx * at(x0 + 1, y0 + 1));
          const float now = cur.wbar[e][i];
          if (now == 0.0f && before == 0.0f) continue;
          changes.push_back(std::fabs(now - before));
          if (std::fabs(now - before) > 0.25f) {
            ++large;
            where[i] += 1.0f;
            const float wcBefore = (1 - fy) * ((1 - fx) * prev.wc[size_t(y0) * W + size_t(x0)] +
                                               fx * prev.wc[size_t(y0) * W + size_t(x0 + 1)]) +
                                   fy * ((1 - fx) * prev.wc[size_t(y0 + 1) * W + size_t(x0)] +
                                         fx * prev.wc[size_t(y0 + 1) * W + size_t(x0 + 1)]);
            const bool wcChanged = std::fabs(cur.wc[i] - wcBefore) > 0.25f;
            largeWc += wcChanged ? 1 : 0;
            // Cause, first match: the pixel's own w_c toggled (0 in one frame) or changed gradedly
            // (both frames > 0), or w-bar is limited by a neighbour's w in one of the frames (the
            // gather's ramp beside a crease or an edge), or neither.
            const float wBefore = bilinear(prev.w, x0, y0, fx, fy, W), wNow = cur.w[i];
            const float wbBefore = std::fabs(before), wbNow = std::fabs(now);
            size_t cause = 3;
            if (wcChanged)
              cause = std::min(cur.wc[i], wcBefore) < 0.05f ? 0 : 1;
            else if (wbNow < wNow - 0.05f || wbBefore < wBefore - 0.05f)
              cause = 2;
            ++byCause[cause];
            causeWhere[i * 3 + std::min<size_t>(cause, 2)] += 1.0f;
            ++byPair[size_t(f)];
            bool edge = false;
            for (int dx = -4; dx <= 4; ++dx) {
              const int xx = std::min(std::max(int(x) + dx, 0), int(W) - 1);
              edge = edge || cur.we[size_t(y) * W + size_t(xx)] == 0.0f;
            }
            largeEdgeNear += edge ? 1 : 0;
          }
        }
      }
    }
    // The pair with the most large changes: its two w_c maps and where it changed (worst_*.png).
    if (large - largeBefore > worstCount) {
      worstCount = large - largeBefore;
      worstFrame = f;
      worstA = {W, H, 3, std::vector<float>(n * 3)};
      worstB = worstA;
      for (size_t i = 0; i < n; ++i)
        for (size_t c = 0; c < 3; ++c) {
          worstA.pixels[i * 3 + c] = prev.wc[i];
          worstB.pixels[i * 3 + c] = cur.wc[i];
        }
    }
    largeBefore = large;
    std::swap(prev, cur);
  }
  closeSession(s);
  {
    engine::FloatImage img{W, H, 3, std::vector<float>(n * 3, 0.0f)};
    float most = 1.0f;
    for (float v : where) most = std::max(most, v);
    for (size_t i = 0; i < n; ++i) {
      img.pixels[i * 3] = std::sqrt(where[i] / most);
      img.pixels[i * 3 + 1] = img.pixels[i * 3 + 2] = firstFrame[i] > 0.0f ? 0.15f : 0.0f;
    }
    std::filesystem::create_directories(o.out);
    std::string werr;
    if (worstFrame > 0 && engine::writePngDirect(o.out + "/worst_wc_before.png", worstA, werr) &&
        engine::writePngDirect(o.out + "/worst_wc_after.png", worstB, werr))
      std::printf("frames %d -> %d have the most large changes (%zu): worst_wc_before.png, worst_wc_after.png\n",
                  worstFrame - 1, worstFrame, worstCount);
    engine::FloatImage causes{W, H, 3, causeWhere};
    for (float& v : causes.pixels) v = std::min(1.0f, std::sqrt(v / 4.0f));
    engine::writePngDirect(o.out + "/causes.png", causes, werr);
    if (engine::writePngDirect(o.out + "/jitter.png", img, werr))
      std::printf("wrote %s/jitter.png (red: where w-bar changed by > 0.25 px, over the walkthrough)\n", o.out.c_str());
  }
  if (changes.empty()) {
    std::fprintf(stderr, "luster-gloss-study: no smoothly moving surface with a highlight shift was found\n");
    return 1;
  }
  double sum = 0.0;
  for (float c : changes) sum += double(c);
  std::sort(changes.begin(), changes.end());
  const auto pct = [&](double p) { return changes[std::min(changes.size() - 1, size_t(p * double(changes.size())))]; };
  std::printf("temporal: %d frames at %ux%u, %zu smooth pixel pairs, %zu eye samples with a shift\n", o.frames, W, H,
              smoothPixels, changes.size());
  std::printf("|w-bar(t+1) - w-bar(t)| output px: mean %.4f, p50 %.4f, p90 %.4f, p99 %.4f, p99.9 %.4f, max %.4f\n",
              sum / double(changes.size()), double(pct(0.5)), double(pct(0.9)), double(pct(0.99)), double(pct(0.999)),
              double(changes.back()));
  std::printf(
      "changes > 0.25 px: %zu (%.2f %%); of them the pixel's own w_c changed by > 0.25: %.1f %%, an edge "
      "(w_e = 0) within 4 px along the row: %.1f %%\n",
      large, 100.0 * double(large) / double(changes.size()),
      100.0 * double(largeWc) / double(std::max<size_t>(large, 1)),
      100.0 * double(largeEdgeNear) / double(std::max<size_t>(large, 1)));
  const double lg = double(std::max<size_t>(large, 1));
  std::printf(
      "cause of the changes > 0.25 px: own w_c toggled (0 in one frame) %.1f %%, own w_c changed gradedly %.1f "
      "%%, w-bar limited by a neighbour's w (ramp beside a crease or edge) %.1f %%, other (own w_c changed by < 0.25, "
      "w by up to w_b times that) "
      "%.1f %%\n",
      100.0 * double(byCause[0]) / lg, 100.0 * double(byCause[1]) / lg, 100.0 * double(byCause[2]) / lg,
      100.0 * double(byCause[3]) / lg);
  std::vector<size_t> order;  // frame pair (f - 1 -> f) by its count of large changes
  for (size_t k = 1; k < byPair.size(); ++k) order.push_back(k);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return byPair[a] > byPair[b]; });
  std::printf("frame pairs with the most changes > 0.25 px:");
  for (size_t k = 0; k < std::min<size_t>(5, order.size()); ++k)
    std::printf("%s %zu->%zu %.1f %%", k ? "," : "", order[k] - 1, order[k], 100.0 * double(byPair[order[k]]) / lg);
  std::printf("\n");
  return 0;
}

}  // namespace luster::gloss
