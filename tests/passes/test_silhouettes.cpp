// Silhouettes and thin geometry after reprojection, on the GPU and the CPU reference (GPU = CPU is
// checked here too): no colour blended across a depth discontinuity (no ghost contour beside a
// silhouette) except by coverage inside the pixel that holds the silhouette, thin rods keep their
// contrast, and disocclusions are filled with the background's own texture. Synthetic
// fronto-parallel layers, so every expected value is known exactly.
//
// Tolerances:
//   * "no ghost": a background pixel may exceed the background by at most one 8-bit quantisation
//     step (1/255); the fetches copy background texels, so the true excess is 0 up to rounding.
//   * rod contrast: >= 80 % of the reference's (the two-view render draws the rod at full contrast).
//   * hole texture: 1e-5 absolute, a few float ulps of the two-texel blend of values <= 1.
//   * GPU vs CPU: images >= 50 dB (as test_gpu_vs_cpu; a tie flipped by fp32 rounding moves a
//     sample by < 1 px).
#include "gpu_fixture.h"
#include "synthetic.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace luster::test {
namespace {

constexpr uint32_t kW = 96, kH = 32;
constexpr float kQuantum = 1.0f / 255.0f;

struct Texel {
  float z;         // view distance
  float diffuse;   // grey level
  float specular;  // grey level
};

// A frame of fronto-parallel layers (normal (0,0,1)), texel by texel.
cpu::Frame layeredFrame(const std::function<Texel(uint32_t x, uint32_t y)>& at) {
  cpu::Frame f;
  f.width = kW;
  f.height = kH;
  const size_t n = size_t(kW) * kH;
  f.depth.resize(n);
  f.normal.assign(n, {0.0f, 0.0f, 1.0f});
  f.diffuse.resize(n);
  f.specular.resize(n);
  for (uint32_t y = 0; y < kH; ++y) {
    for (uint32_t x = 0; x < kW; ++x) {
      const Texel t = at(x, y);
      const size_t i = size_t(y) * kW + x;
      f.depth[i] = 0.1f / t.z;  // projection(): reversed-Z infinite, near 0.1
      f.diffuse[i] = {t.diffuse, t.diffuse, t.diffuse, 1.0f};
      f.specular[i] = {t.specular, t.specular, t.specular, 1.0f};
    }
  }
  return f;
}

// A narrow field of view (f_px = 168 input px) so the disparity step between the layers is about
// 10 px, as at the default rig on a full-size frame.
cpu::Settings layeredSettings(DibrMode mode) {
  float proj[16];
  projection(0.9f, 1.0f, proj);
  proj[0] = 3.5f;
  cpu::Settings s = defaultSettings(proj);
  s.stereo.interaxial = 0.3f;
  s.mode = mode;
  s.searchSteps = 8;
  return s;
}

struct Outputs {
  cpu::Maps maps;
  cpu::StereoResult ref;
  engine::GpuFrameResult gpu;
  // Diffuse left, diffuse right, specular left, specular right: CPU and GPU.
  const std::vector<cpu::Vec4>& cpuImage(int i) const {
    const std::vector<cpu::Vec4>* img[4] = {&ref.diffuseLeft, &ref.diffuseRight, &ref.specularLeft, &ref.specularRight};
    return *img[i];
  }
  float d(uint32_t x, uint32_t y) const { return maps.disparity[size_t(y) * kW + x]; }
};

const char* modeName(DibrMode m) { return m == DibrMode::Fast ? "fast" : m == DibrMode::Search ? "search8" : "exact"; }

class Silhouettes : public GpuTest {
 protected:
  Outputs runBoth(const cpu::Frame& f, const cpu::Settings& s) {
    Outputs r;
    const char* why = nullptr;
    EXPECT_TRUE(cpu::run(f, s, r.maps, r.ref, &why)) << (why ? why : "");
    std::string error;
    EXPECT_EQ(runner().run(f, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, true, r.gpu, error), Result::Success)
        << error;
    for (int i = 0; i < 4 && r.gpu.outputs.size() == 4; ++i) {
      const double db = psnrSrgb(r.gpu.outputs[size_t(i)], r.cpuImage(i));
      EXPECT_GE(db, 50.0) << modeName(s.mode) << " output " << i << ": GPU vs CPU " << db << " dB";
    }
    return r;
  }
};

// Eye interval [lo, hi] covered by the centre texels [p, q] of one layer at disparity d, eye g:
// each texel keeps its own one-pixel footprint around x + g d.
struct Span {
  float lo, hi;
};
Span eyeSpan(int p, int q, float d, int g) { return {float(p) + float(g) * d - 0.5f, float(q) + float(g) * d + 0.5f}; }
float distanceOutside(float x, Span s) { return std::max(s.lo - x, x - s.hi); }

TEST_F(Silhouettes, BrightSquareLeavesNoGhostInTheBackground) {
  // A bright square (diffuse 0.95, specular 0.5) over a dark wall (0.05, specular 0). Depths vary by
  // row so that the sub-pixel phase of both layers' disparities sweeps through all cases.
  const int p = 30, q = 59, top = 6, bottom = 25;
  auto inSquare = [&](uint32_t x, uint32_t y) {
    return int(x) >= p && int(x) <= q && int(y) >= top && int(y) <= bottom;
  };
  const cpu::Frame f = layeredFrame([&](uint32_t x, uint32_t y) {
    return inSquare(x, y) ? Texel{2.0f + 0.031f * float(y), 0.95f, 0.5f} : Texel{9.0f + 0.17f * float(y), 0.05f, 0.0f};
  });
  for (DibrMode mode : {DibrMode::Fast, DibrMode::Search, DibrMode::Exact}) {
    const Outputs r = runBoth(f, layeredSettings(mode));
    ASSERT_EQ(r.gpu.outputs.size(), 4u);
    size_t checked = 0, inside = 0;
    for (int img = 0; img < 4; ++img) {
      const int g = img % 2 == 0 ? +1 : -1;
      const float background = img < 2 ? 0.05f : 0.0f, foreground = img < 2 ? 0.95f : 0.5f;
      for (const auto* out : {&r.cpuImage(img), &r.gpu.outputs[size_t(img)]}) {
        const char* who = out == &r.cpuImage(img) ? "cpu" : "gpu";
        for (uint32_t y = 0; y < kH; ++y) {
          const bool hasSquare = int(y) >= top && int(y) <= bottom;
          const Span s = eyeSpan(p, q, hasSquare ? r.d(uint32_t(p), y) : 0.0f, g);
          for (uint32_t x = 0; x < kW; ++x) {
            const float v = (*out)[size_t(y) * kW + x][0];
            const float outside = hasSquare ? distanceOutside(float(x), s) : 1e9f;
            if (outside > 1.0f) {
              ++checked;
              ASSERT_LE(v, background + kQuantum) << who << " " << modeName(mode) << " image " << img << " at (" << x
                                                  << ", " << y << "): " << outside << " px from the silhouette";
            } else if (img < 2 && outside < -1.0f) {
              // Inside the silhouette the square itself (the test must see the square to mean anything).
              ++inside;
              ASSERT_NEAR(v, foreground, 1e-5f) << who << " " << modeName(mode) << " at (" << x << ", " << y << ")";
            }
          }
        }
      }
    }
    EXPECT_GT(inside, 1000u) << "the square must be reprojected";
    EXPECT_GT(checked, 4000u);
  }
}

TEST_F(Silhouettes, ExactBlendsTheSilhouettePixelByCoverage) {
  // The bright square over the dark wall again. Against a box-filtered (anti-aliased) render the
  // pixel that holds a silhouette is partly each surface: exact mode, when the pixel's centre is on
  // the nearer surface, blends the wall's own edge texel in by the share of the pixel beyond the
  // silhouette (the square's footprint ends half a texel past its last texel). Every other pixel
  // keeps one surface (the test above: nothing > 1 px off the silhouette changes).
  const int p = 30, q = 59, top = 6, bottom = 25;
  const cpu::Frame f = layeredFrame([&](uint32_t x, uint32_t y) {
    const bool square = int(x) >= p && int(x) <= q && int(y) >= top && int(y) <= bottom;
    return square ? Texel{2.0f + 0.031f * float(y), 0.95f, 0.5f} : Texel{9.0f + 0.17f * float(y), 0.05f, 0.0f};
  });
  const Outputs r = runBoth(f, layeredSettings(DibrMode::Exact));
  ASSERT_EQ(r.gpu.outputs.size(), 4u);
  size_t blended = 0;
  for (int img = 0; img < 4; ++img) {
    const int g = img % 2 == 0 ? +1 : -1;
    const float background = img < 2 ? 0.05f : 0.0f, foreground = img < 2 ? 0.95f : 0.5f;
    for (const auto* out : {&r.cpuImage(img), &r.gpu.outputs[size_t(img)]}) {
      for (uint32_t y = uint32_t(top); y <= uint32_t(bottom); ++y) {
        const Span s = eyeSpan(p, q, r.d(uint32_t(p), y), g);
        // Each silhouette: the pixel x holding it, the square's share of that pixel.
        for (const bool left : {true, false}) {
          const float e = left ? s.lo : s.hi;
          const int x = int(std::floor(e + 0.5f));
          const float share = left ? float(x) + 0.5f - e : e - (float(x) - 0.5f);
          if (share < 0.5f + 1e-3f || share > 1.0f - 1e-3f) continue;  // centre off the square, or a tie
          const float v = (*out)[size_t(y) * kW + size_t(x)][0];
          // 1e-4: the share comes from the disparity map (fp32 rounding of d, a few ulps of 100 px).
          EXPECT_NEAR(v, share * foreground + (1.0f - share) * background, 1e-4f)
              << "image " << img << " row " << y << (left ? " left" : " right") << " edge, share " << share;
          ++blended;
        }
      }
    }
  }
  EXPECT_GT(blended, 50u) << "the rows' sub-pixel phases must put many silhouettes inside a pixel";
}

TEST_F(Silhouettes, ThinRodsKeepTheirContrastInExactMode) {
  // A 1-px and a 2-px dark rod (0.1) in front of a bright wall (0.9); the two-view reference draws
  // them at full contrast (0.8). The rod depth varies by row: every sub-pixel position occurs.
  const cpu::Frame f = layeredFrame([&](uint32_t x, uint32_t y) {
    const bool rod = x == 30 || x == 60 || x == 61;
    return rod ? Texel{2.0f + 0.047f * float(y), 0.1f, 0.0f} : Texel{9.0f, 0.9f, 0.0f};
  });
  const Outputs r = runBoth(f, layeredSettings(DibrMode::Exact));
  ASSERT_EQ(r.gpu.outputs.size(), 4u);
  const float wall = 0.9f, rod = 0.1f;
  for (int img = 0; img < 2; ++img) {
    const int g = img == 0 ? +1 : -1;
    for (const auto* out : {&r.cpuImage(img), &r.gpu.outputs[size_t(img)]}) {
      for (uint32_t y = 0; y < kH; ++y) {
        for (const auto& [p, q] : {std::pair<int, int>{30, 30}, std::pair<int, int>{60, 61}}) {
          const Span s = eyeSpan(p, q, r.d(uint32_t(p), y), g);
          float darkest = wall;
          int darkPixels = 0;
          for (uint32_t x = 0; x < kW; ++x) {
            const float v = (*out)[size_t(y) * kW + x][0];
            const float outside = distanceOutside(float(x), s);
            if (outside <= 1.0f) {
              darkest = std::min(darkest, v);
              darkPixels += v < 0.5f * (wall + rod) ? 1 : 0;
            }
          }
          const float contrast = (wall - darkest) / (wall - rod);
          EXPECT_GE(contrast, 0.8f) << "eye " << g << " rod of width " << q - p + 1 << " row " << y;
          // Width kept too: a one-pixel footprint per texel, so as many dark pixels as texels (+1 at a tie).
          EXPECT_GE(darkPixels, q - p + 1) << "eye " << g << " row " << y;
          EXPECT_LE(darkPixels, q - p + 2) << "eye " << g << " row " << y;
        }
      }
    }
  }
}

// An even stripe pattern of period 8 about the square's edges (p - 1/2 and q + 1/2): its
// continuation behind the square is its mirror image about those edges, so a fill that continues
// the background's texture must reproduce it exactly.
float stripe(int x, int p) {
  const float levels[4] = {0.5f, 0.35f, 0.2f, 0.1f};  // at |u| = 1/2, 3/2, 5/2, 7/2
  float u = std::fmod(float(x) - float(p) + 0.5f, 8.0f);
  if (u < -4.0f) u += 8.0f;
  if (u >= 4.0f) u -= 8.0f;
  return levels[int(std::fabs(u))];
}
float stripeAt(float s, int p) {  // the pattern as a row fetch sees it: linear between texels
  const int i = int(std::floor(s));
  const float t = s - float(i);
  return stripe(i, p) + (stripe(i + 1, p) - stripe(i, p)) * t;
}

TEST_F(Silhouettes, DisocclusionsAreFilledWithTheBackgroundsTexture) {
  const int p = 40, q = 71;  // 32 px wide: both edges are symmetry axes of the period-8 stripes
  const cpu::Frame f = layeredFrame([&](uint32_t x, uint32_t y) {
    const bool square = int(x) >= p && int(x) <= q;
    return square ? Texel{2.0f + 0.031f * float(y), 0.95f, 0.0f}
                  : Texel{9.0f + 0.17f * float(y), stripe(int(x), p), 0.0f};
  });
  for (DibrMode mode : {DibrMode::Fast, DibrMode::Search, DibrMode::Exact}) {
    const Outputs r = runBoth(f, layeredSettings(mode));
    ASSERT_EQ(r.gpu.outputs.size(), 4u);
    size_t filled = 0, continued = 0;
    for (int img = 0; img < 2; ++img) {
      const int g = img == 0 ? +1 : -1;
      for (const auto* out : {&r.cpuImage(img), &r.gpu.outputs[size_t(img)]}) {
        for (uint32_t y = 0; y < kH; ++y) {
          // The left eye's hole opens left of the square, the right eye's right of it: between the
          // background's visible end and the square's silhouette.
          const float dBg = r.d(0, y), dFg = r.d(uint32_t(p), y);
          const int edge = g > 0 ? p - 1 : q + 1;  // the background's last visible texel
          // The hole (lo, hi): from the far side of that texel's footprint to the square's footprint.
          const float bgEnd = float(edge) + float(g) * (dBg + 0.5f);
          const float fgEnd = float(g > 0 ? p : q) + float(g) * (dFg - 0.5f);
          const float lo = g > 0 ? bgEnd : fgEnd + 1.0f,
                      hi = g > 0 ? fgEnd - 1.0f : bgEnd;  // >= 1 px off the silhouette
          float vMin = 1.0f, vMax = 0.0f;
          for (uint32_t x = 0; x < kW; ++x) {
            const float fx = float(x);
            if (fx <= lo || fx >= hi) continue;
            const float v = (*out)[size_t(y) * kW + x][0];
            ++filled;
            vMin = std::min(vMin, v);
            vMax = std::max(vMax, v);
            // Background only, in every mode: never brighter than the brightest stripe.
            ASSERT_LE(v, 0.5f + 1e-5f) << modeName(mode) << " eye " << g << " at (" << x << ", " << y << ")";
            // The mirror's source, and whether it lies inside the stretch exact scans for this pixel
            // (every source the foreground's mapping can reach, x - g*d_fg, and beyond it towards the
            // background): past it the fill stops and repeats the last scanned texel.
            const float t = std::fabs(fx - (float(edge) + float(g) * dBg));
            const float mirrored = float(edge) - float(g) * std::max(t - 1.0f, 0.0f);
            const bool scanned = g > 0 ? mirrored >= fx - dFg : mirrored <= fx + dFg;
            if (mode == DibrMode::Exact && scanned) {
              // The hidden background's continuation: the source the background's mapping reaches.
              const float expected = stripeAt(fx - float(g) * dBg, p);
              ASSERT_NEAR(v, expected, 1e-5f) << "exact eye " << g << " at (" << x << ", " << y << ")";
              ++continued;
            }
          }
          // Texture, not one smeared colour: the stripes' contrast survives across the hole.
          EXPECT_GE(vMax - vMin, 0.2f) << modeName(mode) << " eye " << g << " row " << y;
        }
      }
    }
    EXPECT_GT(filled, 500u) << "the holes must be wide enough for this test to mean something";
    if (mode == DibrMode::Exact) {
      EXPECT_GT(continued, filled / 4) << "the hole's near half continues the background exactly";
    }
  }
}

TEST_F(Silhouettes, AHoleWiderThanTheGapBehindItNeverShowsTheObjectBeyond) {
  // Two bright squares (0.95) with a 4-texel gap of striped wall (<= 0.5) between them. In the left
  // eye the gap's wall lies behind the left square and the hole between the squares is mirrored
  // from the gap's end texel at about the disparity step (10 px) from it: farther than the gap is
  // wide. The fill stops at the gap's end (the discontinuity the scan passed, or the end of the
  // window it scanned) and repeats that texel: only wall texels, never a square's colour.
  const int p1 = 30, q1 = 45, p2 = 50, q2 = 70;
  const cpu::Frame f = layeredFrame([&](uint32_t x, uint32_t y) {
    const bool square = (int(x) >= p1 && int(x) <= q1) || (int(x) >= p2 && int(x) <= q2);
    return square ? Texel{2.0f + 0.031f * float(y), 0.95f, 0.0f}
                  : Texel{9.0f + 0.17f * float(y), stripe(int(x), p2), 0.0f};
  });
  const Outputs r = runBoth(f, layeredSettings(DibrMode::Exact));
  ASSERT_EQ(r.gpu.outputs.size(), 4u);
  size_t filled = 0;
  for (const auto* out : {&r.cpuImage(0), &r.gpu.outputs.front()}) {
    for (uint32_t y = 0; y < kH; ++y) {
      // The hole: the whole gap is behind the left square in this eye, so the eye sees between the
      // squares' footprints what no centre pixel shows (1 px off each silhouette).
      const float dFg = r.d(uint32_t(p2), y);
      const float lo = float(q1) + dFg + 1.5f, hi = float(p2) + dFg - 1.5f;
      for (uint32_t x = 0; x < kW; ++x) {
        if (float(x) <= lo || float(x) >= hi) continue;
        const float v = (*out)[size_t(y) * kW + x][0];
        ASSERT_LE(v, 0.5f + 1e-5f) << "a square's colour in the hole at (" << x << ", " << y << ")";
        ++filled;
      }
    }
  }
  EXPECT_GT(filled, 100u) << "the hole must be a few pixels wide in every row";
}

TEST_F(Silhouettes, AThinObjectBesideAHoleIsMirroredThenTheWallBehindIt) {
  // A bright square (0.95) with a dark rod (0.05, two texels, a middle depth) against each side and
  // a wall (0.5) behind both. In each eye the hole beside the square is mirrored from the rod's
  // end texel: the rod's two texels, then, across the step down to the wall, the wall; the rod's
  // texel is never repeated over the rest of the hole (a dark streak the width of the hole beside
  // every silhouette a thin object touches). Checked where the mirror stays inside the scanned
  // stretch and has passed the rod and the one blended texel after it.
  const int p = 40, q = 55;
  const cpu::Frame f = layeredFrame([&](uint32_t x, uint32_t y) {
    const int i = int(x);
    if (i >= p && i <= q) return Texel{2.0f + 0.031f * float(y), 0.95f, 0.0f};
    if (i == p - 2 || i == p - 1 || i == q + 1 || i == q + 2) return Texel{4.5f + 0.05f * float(y), 0.05f, 0.0f};
    return Texel{9.0f + 0.17f * float(y), 0.5f, 0.0f};
  });
  // Twice the interaxial of the other tests: the square-to-rod step (about 10-14 px) is then wide
  // enough that the mirror passes the rod inside the scanned stretch in every row.
  cpu::Settings settings = layeredSettings(DibrMode::Exact);
  settings.stereo.interaxial *= 2.0f;
  const Outputs r = runBoth(f, settings);
  ASSERT_EQ(r.gpu.outputs.size(), 4u);
  size_t checked = 0;
  for (int img = 0; img < 2; ++img) {
    const int g = img == 0 ? +1 : -1;
    const int rodEnd = g > 0 ? p - 1 : q + 1;  // the rod's texel against the square
    for (const auto* out : {&r.cpuImage(img), &r.gpu.outputs[size_t(img)]}) {
      for (uint32_t y = 0; y < kH; ++y) {
        const float dSq = r.d(uint32_t(p), y), dRod = r.d(uint32_t(rodEnd), y);
        ASSERT_GE(dSq - dRod, 1.0f) << "the rod must be a discontinuity from the square";
        ASSERT_GE(dRod - r.d(0, y), 1.0f) << "the wall must be a discontinuity from the rod";
        const float fillPos = float(rodEnd) + float(g) * dRod;  // the rod end's eye position
        const float squareEdge = float(g > 0 ? p : q) + float(g) * dSq - 0.5f * float(g);
        for (uint32_t x = 0; x < kW; ++x) {
          const float fx = float(x), dist = float(g) * (fx - fillPos);
          const float mirrored = float(rodEnd) - float(g) * (dist - 1.0f);
          const bool pastRod = dist >= 3.0f + 1e-3f;                // beyond the rod and its blend
          const bool inHole = float(g) * (squareEdge - fx) > 1.0f;  // not the silhouette pixel
          const bool scanned = g > 0 ? mirrored >= fx - dSq : mirrored <= fx + dSq;
          if (!pastRod || !inHole || !scanned) continue;
          const float v = (*out)[size_t(y) * kW + x][0];
          ASSERT_NEAR(v, 0.5f, 1e-5f) << "eye " << g << " at (" << x << ", " << y << "): the wall, not the rod";
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 4u * kH) << "the holes must reach past the rod in every row for this test to mean something";
}

TEST_F(Silhouettes, AHoleNeverCopiesARodJustInFrontOfTheWall) {
  // A bright square (0.95) on a wall (0.5), and near it on the wall a dark rod (0.05) whose disparity
  // is only about 0.6 px above the wall's: below the stretch limit, so the selection treats it as
  // the wall's surface, but it is another object. The hole beside the square mirrors the wall
  // strip between the square and the rod and must stop at the rod (LUSTER_MIRROR_STEP_PX), not
  // copy it into the hole: a dark hook that the other eye does not see. Left of the square a
  // one-texel rod, right of it a two-texel rod (the far edge of a wide rod is no step).
  const int p = 40, q = 55, rodL = p - 5, rodR0 = q + 5, rodR1 = q + 6;
  auto wallZ = [](uint32_t y) { return 9.0f + 0.17f * float(y); };
  const cpu::Frame f = layeredFrame([&](uint32_t x, uint32_t y) {
    const int i = int(x);
    if (i >= p && i <= q) return Texel{2.0f + 0.031f * float(y), 0.95f, 0.0f};
    // 1/z 0.011 above the wall's: about 0.6 px of disparity at the doubled interaxial below.
    if (i == rodL || i == rodR0 || i == rodR1) return Texel{1.0f / (1.0f / wallZ(y) + 0.011f), 0.05f, 0.0f};
    return Texel{wallZ(y), 0.5f, 0.0f};
  });
  cpu::Settings settings = layeredSettings(DibrMode::Exact);
  settings.stereo.interaxial *= 2.0f;  // a hole of about 20 px: the mirror reaches past the rods
  const Outputs r = runBoth(f, settings);
  ASSERT_EQ(r.gpu.outputs.size(), 4u);
  size_t pastRod = 0;
  for (int img = 0; img < 2; ++img) {
    const int g = img == 0 ? +1 : -1;
    const int wallEnd = g > 0 ? p - 1 : q + 1, rod = g > 0 ? rodL : rodR0;  // rod: its texel nearest the square
    for (const auto* out : {&r.cpuImage(img), &r.gpu.outputs[size_t(img)]}) {
      for (uint32_t y = 0; y < kH; ++y) {
        const float dWall = r.d(uint32_t(wallEnd), y), dRod = r.d(uint32_t(rod), y), dSq = r.d(uint32_t(p), y);
        ASSERT_GT(dRod - dWall, 0.4f) << "the rod must be a step of more than LUSTER_MIRROR_STEP_PX";
        ASSERT_LT(dRod - dWall, 0.9f) << "the rod must be below the stretch limit";
        const float fillPos = float(wallEnd) + float(g) * dWall;  // the wall end's eye position
        const float squareEdge = float(g > 0 ? p : q) + float(g) * dSq - 0.5f * float(g);
        for (uint32_t x = 0; x < kW; ++x) {
          const float fx = float(x), dist = float(g) * (fx - fillPos);
          const bool inHole = dist > 0.0f && float(g) * (squareEdge - fx) > 1.0f;  // not the silhouette pixel
          if (!inHole) continue;
          // Where the mirror without the stop would read the rod or beyond it (clamped to the
          // scanned window, whose end lies about dSq before x).
          const float mirrored = float(wallEnd) - float(g) * std::max(dist - 1.0f, 0.0f);
          const float windowEnd = fx - float(g) * dSq;
          const bool reachesRod = g > 0 ? mirrored < float(rod) + 1.0f && windowEnd < float(rod) + 1.0f
                                        : mirrored > float(rod) - 1.0f && windowEnd > float(rod) - 1.0f;
          pastRod += reachesRod ? 1u : 0u;
          const float v = (*out)[size_t(y) * kW + x][0];
          ASSERT_NEAR(v, 0.5f, 1e-5f) << "eye " << g << " at (" << x << ", " << y << "): the wall, not the rod";
        }
      }
    }
  }
  EXPECT_GT(pastRod, 4u * kH) << "the holes must reach past the rods for this test to mean something";
}

}  // namespace
}  // namespace luster::test
