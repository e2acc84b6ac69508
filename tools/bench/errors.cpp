// The error pass of luster-bench. On each error frame f (spread over the walkthrough) and on the
// frame before it (for the temporal error), every reference is rendered and read back; then every
// method (the references compared with their own default reference, too) is rendered and compared:
//   * against its default reference, the 4x4 anti-aliased two-view reference of its highlight
//     model (`<reference>-aa`): composite/layer PSNR and SSIM, highlight PSNR, holes, the region
//     PSNRs (regions.h: edge band, disocclusion, thin, highlight, interior), the ghost count, and
//     the temporal error (frame f-1 -> f against the reference's f-1 -> f, same eye);
//   * against the 1-spp reference (`error.aliased`), so that both readings are visible.
// The regions come from the reference eye's geometry: each eye's 4x4 G-buffer depth reduced to
// nearest / farthest per output pixel (metrics::reduceDepth), and for disocclusions the centre
// view's 1x depth (the cyclopean G-buffer, rendered for the purpose).
#include "errors_detail.h"

#include "io/image_io.h"
#include "metrics/metrics.h"
#include "metrics/regions.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>

namespace fs = std::filesystem;

namespace luster::bench {
namespace {

using metrics::Mask;

/// The regions of one reference eye on one frame (geometry only; the highlight mask is per reference).
struct EyeRegions {
  Mask band, disocclusion, thin;
  std::vector<int32_t> ghostSources;
  size_t bandCount = 0;
};

bool readDepthQ(engine::Device& dev, const engine::Image& depth, float znear, std::vector<float>& q,
                std::string& error) {
  std::vector<uint8_t> bytes;
  if (!readbackImage(dev, depth, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, bytes)) {
    error = "reading back a depth target failed";
    return false;
  }
  const size_t n = size_t(depth.width) * depth.height;
  if (bytes.size() < n * sizeof(float)) {
    error = "depth readback is smaller than the image";
    return false;
  }
  q.resize(n);
  std::memcpy(q.data(), bytes.data(), n * sizeof(float));
  // Reversed-Z depth is near / distance: q = 1 / distance (0 for the sky).
  for (float& v : q) v /= znear;
  return true;
}

// The regions of the left reference eye over its image (dimmed): edge band red, disocclusion blue,
// thin structures green (drawn in that order, so a rod in the band shows green).
void writeRegionImage(const fs::path& path, metrics::ImageView display, const Mask& band, const Mask& disocclusion,
                      const Mask& thin) {
  engine::FloatImage img{display.width, display.height, 3, std::vector<float>(display.size() * 3)};
  for (size_t i = 0; i < display.size(); ++i) {
    std::array<float, 3> c{};
    for (size_t k = 0; k < 3; ++k) c[k] = 0.35f * display.pixels[i][k];
    if (band[i]) c = {0.9f, 0.15f, 0.1f};
    if (disocclusion[i]) c = {0.15f, 0.35f, 1.0f};
    if (thin[i]) c = {0.1f, 0.9f, 0.2f};
    std::copy(c.begin(), c.end(), img.pixels.begin() + std::ptrdiff_t(i * 3));
  }
  std::string ignored;  // an illustration: a failed write does not fail the benchmark
  engine::writePngDirect(path.string(), img, ignored);
}

}  // namespace

bool measureErrors(const Options& o, engine::Device& dev, engine::StereoRenderer& renderer,
                   const engine::CameraPath& path, Report& report, std::string& error) {
  const uint32_t W = o.width, H = o.height;
  auto findMethod = [&](const std::string& name) -> const MethodResult* {
    for (const MethodResult& m : report.methods) {
      if (m.spec.name == name) return &m;
    }
    return nullptr;
  };
  // Default and aliased reference of every method (see file comment).
  std::map<std::string, std::pair<std::string, std::string>> refOf;  // name -> (default, aliased)
  for (const MethodResult& m : report.methods) {
    const std::string own = m.spec.isReference ? m.spec.name : m.spec.reference;
    const bool aa = m.spec.isReference && m.spec.settings.supersample == 4;
    const std::string def = !aa && findMethod(own + "-aa") ? own + "-aa" : own;
    refOf[m.spec.name] = {def, aa ? std::string() : own};
  }
  const glm::mat4 proj = renderer.projection(path.yfov);
  auto modelOf = [&](int f) {  // the disparity of frame f's rig
    const engine::StereoRig rig = rigOfFrame(o, report, f);
    metrics::DisparityModel model;
    model.scale = proj[0][0] * float(W) * 0.5f * rig.interaxial * 0.5f;
    model.qZeroParallax = 1.0f / rig.zeroParallaxDistance;
    return model;
  };
  const float znear = renderer.nearPlane();

  auto render = [&](MethodResult& m, int frame, VkBuffer debug, bool layers) {
    const float t = o.frames == 1 ? 0.0f : float(frame) / float(o.frames - 1);
    const glm::mat4 world = path.at(t).world();
    const engine::StereoSettings s = settingsOfFrame(o, report, frame, m.spec.settings, debug, layers);
    bool ok = true;
    const double wall = dev.submitAndWait(
        [&](VkCommandBuffer cmd) { ok = renderer.record(cmd, m.spec.method, world, path.yfov, s, error); });
    return ok && wall >= 0.0 ? wall : -1.0;
  };
  // Renders m at `world` and reads its images back into l (composites only for the baseline).
  auto renderRead = [&](MethodResult& m, int frame, VkBuffer debug, Layers& l) {
    const bool baseline = m.spec.role == "baseline";
    l.w = W;
    l.h = H;
    const double wall = render(m, frame, debug, !baseline);
    if (wall < 0.0 || !renderer.readLayers(l.data)) return -1.0;
    if (baseline) {
      l.buildFromComposites();
    } else {
      l.build();
    }
    l.buildDisplay();
    l.aa = m.spec.isReference && m.spec.settings.supersample == 4;
    return wall;
  };

  const std::vector<int> errorFrames = spreadFrames(o.frames, o.errorFrames);
  const int imageFrame = o.imageFrame >= 0 ? o.imageFrame : errorFrames[errorFrames.size() / 2];
  // The performance path's inputs: up to 2(W + 2G) x 2H with a guard band G.
  engine::Buffer debug =
      createBuffer(dev, debugMapsSize(2 * (W + 2 * o.guardBandPx), 2 * H), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true);
  Samples samples;
  const fs::path dir = fs::path(o.out) / "images";
  fs::create_directories(dir);
  for (int f : errorFrames) {
    const metrics::DisparityModel model = modelOf(f);
    // The frame before (after, for frame 0) for the temporal error; none in a 1-frame run.
    const int prev = f > 0 ? f - 1 : (o.frames > 1 ? 1 : -1);
    std::map<std::string, Layers> refs, refsPrev;
    EyeRegions regions[2];
    bool haveRegions = false;
    // The centre view's depth for the disocclusion test (the cyclopean 1x G-buffer, band-less: the
    // regions are the same with and without a guard band, which the band's eyes then fill).
    std::vector<float> centreQ;
    for (const MethodResult& one : report.methods) {
      if (one.spec.method != engine::Method::OneViewGBuffer) continue;
      MethodResult m = one;
      m.spec.settings.guardBandPx = 0;
      if (render(m, f, VK_NULL_HANDLE, false) < 0.0 ||
          !readDepthQ(dev, renderer.cyclopean(1).depth, znear, centreQ, error))
        return false;
      break;
    }
    for (MethodResult& m : report.methods) {
      if (!m.spec.isReference) continue;
      std::printf("\r  errors frame %d  %-36s", f, m.spec.name.c_str());
      std::fflush(stdout);
      const double wall = renderRead(m, f, VK_NULL_HANDLE, refs[m.spec.name]);
      if (wall < 0.0) return false;
      if (!m.spec.timed) m.frameMs.push_back(wall);
      const uint32_t ss = m.spec.settings.supersample;
      if (ss == 4 && !haveRegions && !centreQ.empty()) {
        // Every two-view reference renders the same eye geometry: the regions come from the first.
        for (int e = 0; e < 2; ++e) {
          std::vector<float> q;
          if (!readDepthQ(dev, renderer.eyeTargets(e, ss).depth, znear, q, error)) return false;
          const metrics::RegionDepth d = metrics::reduceDepth(q, W, H, ss);
          EyeRegions& r = regions[e];
          r.band = metrics::edgeBandMask(d);
          r.disocclusion = metrics::disocclusionMask(d, centreQ, model, e == 0 ? 1 : -1);
          r.thin = metrics::thinMask(d);
          r.ghostSources = metrics::ghostSources(d, model);
          r.bandCount = metrics::maskCount(r.band);
        }
        haveRegions = true;
        if (f == imageFrame)
          writeRegionImage(dir / "regions_L.png", refs[m.spec.name].disp(0), regions[0].band, regions[0].disocclusion,
                           regions[0].thin);
      }
      if (prev >= 0 && renderRead(m, prev, VK_NULL_HANDLE, refsPrev[m.spec.name]) < 0.0) return false;
    }
    for (MethodResult& m : report.methods) {
      if (m.spec.role == "component") continue;
      std::printf("\r  errors frame %d  %-36s", f, m.spec.name.c_str());
      std::fflush(stdout);
      const bool micro =
          !m.spec.isReference && m.spec.role != "baseline" && m.spec.settings.specular == SpecularMode::Microdisparity;
      const auto& [defName, aliasedName] = refOf[m.spec.name];
      const Layers& ref = refs[defName];
      Layers own, ownPrev;
      const Layers* l = &own;
      const Layers* lPrev = &ownPrev;
      if (m.spec.isReference) {
        l = &refs[m.spec.name];
        lPrev = &refsPrev[m.spec.name];
      } else {
        // The frame before first, so that the cyclopean G-buffer read below is frame f's.
        if (prev >= 0 && renderRead(m, prev, VK_NULL_HANDLE, ownPrev) < 0.0) return false;
        if (renderRead(m, f, micro ? debug.buffer : VK_NULL_HANDLE, own) < 0.0) return false;
      }
      auto& smp = samples[m.spec.name];
      const Layers* phys =
          refs.count("two-view-physical-aa") ? &refs["two-view-physical-aa"] : &refs["two-view-physical"];
      const bool regional = haveRegions && ref.aa;
      for (int e = 0; e < 2; ++e) {
        addLayerErrors(smp, "", *l, ref, e, m.spec.role == "baseline");
        smp["physical"].push_back(metrics::psnrSrgb(l->comp(e), phys->comp(e)));
        if (!aliasedName.empty()) addLayerErrors(smp, "aliased.", *l, refs[aliasedName], e, m.spec.role == "baseline");
        if (regional) {
          const EyeRegions& r = regions[e];
          const Mask highlight = metrics::highlightMask(ref.view(2 + e));
          const size_t n = size_t(W) * H;
          const Mask interior = metrics::complementOf({&r.band, &r.disocclusion, &r.thin, &highlight}, n);
          const std::vector<float> err = metrics::squaredErrorMap(l->disp(e), ref.disp(e));
          const std::pair<const char*, const Mask*> named[] = {{"edge_band", &r.band},
                                                               {"disocclusion", &r.disocclusion},
                                                               {"thin", &r.thin},
                                                               {"highlight", &highlight},
                                                               {"interior", &interior}};
          const std::string eye = e == 0 ? "left." : "right.";
          for (const auto& [name, mask] : named) {
            smp[std::string("region.") + name].push_back(metrics::psnrOverMask(err, *mask));
            smp[std::string("percent.") + name].push_back(100.0 * double(metrics::maskCount(*mask)) / double(n));
            smp[eye + name + "_psnr_db"].push_back(smp[std::string("region.") + name].back());
          }
          const metrics::Mask ghostPixels = metrics::ghostMask(l->disp(e), ref.disp(e), r.ghostSources);
          const size_t ghosts = metrics::maskCount(ghostPixels);
          if (ghosts > 0 && f == imageFrame && !m.spec.isReference)
            writeGhostCrop(dir, m.spec.name, e, l->disp(e), ref.disp(e), ghostPixels);
          smp["ghosts"].push_back(r.bandCount ? 1000.0 * double(ghosts) / double(r.bandCount) : 0.0);
          smp[eye + "ghosts_per_1000_edge_px"].push_back(smp["ghosts"].back());
          if (e == 0 && f == imageFrame && !m.spec.isReference) {
            // A crop of the worst silhouette: the window of most edge-band error (left eye).
            const uint32_t size = std::min<uint32_t>(64, std::min(W, H));
            const metrics::Window win = metrics::worstWindow(err, r.band, W, H, size);
            std::string ignored;
            engine::writePngDirect((dir / (m.spec.name + "_crop_L.png")).string(),
                                   metrics::cropStrip(l->disp(0), ref.disp(0), win, 4), ignored);
          }
        }
        if (prev >= 0 && ref.aa && refsPrev.count(defName)) {
          const metrics::TemporalError t =
              metrics::temporalError(lPrev->disp(e), l->disp(e), refsPrev[defName].disp(e), ref.disp(e));
          smp["temporal_psnr"].push_back(t.psnr);
          smp["temporal_unstable"].push_back(t.unstableFraction);
          const std::string eye = e == 0 ? "left." : "right.";
          smp[eye + "temporal_psnr_db"].push_back(t.psnr);
          // The same over the highlights (the reference's in either frame): does a highlight model
          // make them flicker? (The baseline has no specular layer of its own; its reference's is used.)
          Mask hl = metrics::highlightMask(ref.view(2 + e));
          const Mask hlPrev = metrics::highlightMask(refsPrev[defName].view(2 + e));
          for (size_t i = 0; i < hl.size(); ++i) hl[i] = uint8_t(hl[i] | hlPrev[i]);
          const metrics::TemporalError th =
              metrics::temporalError(lPrev->disp(e), l->disp(e), refsPrev[defName].disp(e), ref.disp(e), 0.1f, &hl);
          smp["temporal_highlight_psnr"].push_back(th.psnr);
          smp["temporal_highlight_unstable"].push_back(th.unstableFraction);
        }
      }
      if (micro && !addShiftStats(dev, renderer, m, debug, smp, error)) return false;
      if (f == imageFrame) writeImages(dir, m.spec.name, *l, ref);
    }
  }
  std::printf("\n");
  destroyBuffer(dev, debug);
  summarize(samples, refOf, report);
  return true;
}

}  // namespace luster::bench
