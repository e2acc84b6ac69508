// Behaviour of the GPU passes (through engine::FrameRunner, exact float inputs) on the properties
// the CPU reference tests establish, plus the output forms and encodings.
//
// Tolerances:
//   * exact (==) where the arithmetic is exact on any IEEE implementation: b = 0 gives d = 0,
//     source = x, and a linear filter exactly at a texel centre returns the texel (weight 1, 0).
//   * 1e-4 px for shifts (fp32, values <= 8 px, the same bound test_gpu_vs_cpu uses).
//   * 1e-5 px fold tolerance: rounding of fl(w + i) (see reference_behaviour_fixture.h).
//   * output forms vs the GPU's own StereoPair: 1e-5 (same shader maths, another specialization);
//     vs the CPU reference: >= 50 dB PSNR (test_gpu_vs_cpu's bound);
//     sRGB vs the ACES fit + sRGB curve of the linear result, written out here in double
//     (independently of the shared luster_tonemap / luster_srgb_encode that both the shader and
//     cpu::encodeSrgb use): 1e-3 (a quarter of an 8-bit step; fp32 pow/exp ulps are ~1e-6).
//     That double version against hand-computed values: 1e-12 for exact fractions, 1e-7 (1e-8)
//     for values written to 7 (8) digits.
#include "gpu_fixture.h"
#include "synthetic.h"

#include <algorithm>
#include <cmath>

namespace luster::test {
namespace {

// Exposure, the ACES filmic fit (Narkowicz 2015) and the sRGB curve from their published
// formulas, in double: the expected display values of OutputEncoding::TonemappedSrgb.
double acesFit(double x) {
  x = std::max(x, 0.0);
  return std::clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}
double srgbCurve(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
cpu::Vec4 tonemappedSrgb(const cpu::Vec4& linear, float exposure) {
  cpu::Vec4 out;
  for (size_t c = 0; c < 3; ++c) out[c] = float(srgbCurve(acesFit(double(linear[c]) * double(exposure))));
  out[3] = linear[3];  // alpha (1 - hole) is not encoded
  return out;
}

TEST(TonemapFormulas, MatchHandComputedValues) {
  // ACES: x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14), worked by hand.
  EXPECT_EQ(acesFit(0.0), 0.0);
  EXPECT_NEAR(acesFit(0.18), 0.086724 / 0.324932, 1e-12);  // 0.18 * 0.4818 / (0.18 * 1.0274 + 0.14)
  EXPECT_NEAR(acesFit(1.0), 2.54 / 3.16, 1e-12);
  EXPECT_NEAR(acesFit(4.0), 40.28 / 41.38, 1e-12);
  EXPECT_EQ(acesFit(100.0), 1.0);  // 25103 / 24359.14 > 1: clamped
  EXPECT_EQ(acesFit(-1.0), 0.0);
  // sRGB: the linear toe, the knee where both pieces meet (0.04045), and 1.055 * 0.5^(1/2.4) - 0.055.
  EXPECT_NEAR(srgbCurve(0.001), 0.01292, 1e-12);
  EXPECT_NEAR(srgbCurve(0.0031308), 0.04044994, 1e-8);
  EXPECT_NEAR(1.055 * std::pow(0.0031308, 1.0 / 2.4) - 0.055, 0.04044994, 1e-6);  // continuous at the knee
  EXPECT_NEAR(srgbCurve(0.5), 0.7353570, 1e-7);
  EXPECT_NEAR(srgbCurve(1.0), 1.0, 1e-12);
  // The composition at mid grey and at 1.
  EXPECT_NEAR(srgbCurve(acesFit(0.18)), 0.5534576, 1e-7);
  EXPECT_NEAR(srgbCurve(acesFit(1.0)), 0.9082305, 1e-7);
}

class GpuBehaviour : public GpuTest {
 protected:
  engine::GpuFrameResult runGpu(const cpu::Frame& f, const cpu::Settings& s, OutputForm form = OutputForm::Layers,
                                OutputEncoding enc = OutputEncoding::Linear, float exposure = 1.0f) {
    engine::GpuFrameResult out;
    std::string error;
    EXPECT_EQ(runner().run(f, s, form, enc, exposure, true, out, error), Result::Success) << error;
    return out;
  }
  static const float* plane(const engine::GpuFrameResult& r, uint32_t p, size_t n) {
    return r.debug.data() + size_t(p) * n;
  }
};

constexpr uint32_t kW = 3, kWbarL = 4, kWbarR = 5, kSourceL = 8, kSourceR = 9;  // debug planes

cpu::Settings settingsFor(uint32_t W, uint32_t H, float proj[16]) {
  projection(0.9f, float(W) / float(H), proj);
  cpu::Settings s = defaultSettings(proj);
  s.stereo.interaxial = 0.3f;
  return s;
}

TEST_F(GpuBehaviour, PlanarInputIsShiftedByExactlyWb) {
  for (uint32_t ss : {1u, 2u}) {
    const uint32_t W = 64 * ss, H = 48 * ss;
    float proj[16];
    cpu::Settings s = settingsFor(W, H, proj);
    s.supersample = ss;
    s.stereo.microdisparity.wb = 1.5f;
    s.stereo.interaxial = 0.0f;
    cpu::Frame f = planarFrame(W, H, 3.0f);
    for (uint32_t y = 0; y < H; ++y) {
      for (uint32_t x = 0; x < W; ++x) {
        const float v = 0.01f * float(x) + 0.001f * float(y);
        f.specular[size_t(y) * W + x] = {v, 2.0f * v, 0.5f, 1.0f};
      }
    }
    const engine::GpuFrameResult g = runGpu(f, s);
    const size_t n = size_t(W) * H;
    const float shift = 1.5f * float(ss);
    for (size_t i = 0; i < n; ++i) {
      ASSERT_NEAR(plane(g, kWbarL, n)[i], shift, 1e-6f) << "ss " << ss << " at " << i;
      ASSERT_NEAR(plane(g, kWbarR, n)[i], -shift, 1e-6f) << "ss " << ss << " at " << i;
    }
    if (ss != 1) continue;
    for (uint32_t y = 0; y < H; ++y) {
      for (uint32_t x = 0; x < W; ++x) {
        const size_t i = size_t(y) * W + x;
        if (float(x) + shift <= float(W - 1)) {
          // Linear filtering weights have 8 sub-texel bits on many GPUs (Vulkan requires >= 4):
          // 0.5 px of a 0.01/px ramp is reproduced within 0.01 / 16 when only 4 bits are used.
          EXPECT_NEAR(g.outputs[2][i][0], 0.01f * (float(x) + shift) + 0.001f * float(y), 0.01f / 16.0f) << x;
        }
        if (float(x) - shift >= 0.0f) {
          EXPECT_NEAR(g.outputs[3][i][0], 0.01f * (float(x) - shift) + 0.001f * float(y), 0.01f / 16.0f) << x;
        }
      }
    }
  }
}

TEST_F(GpuBehaviour, PlanarInputWithIntegerWbTranslatesTheSpecularExactly) {
  const uint32_t W = 64, H = 48;
  float proj[16];
  cpu::Settings s = settingsFor(W, H, proj);
  s.stereo.microdisparity.wb = 2.0f;
  const cpu::Frame f = planarFrame(W, H, s.stereo.zeroParallaxDistance);
  const engine::GpuFrameResult g = runGpu(f, s);
  for (uint32_t y = 0; y < H; ++y) {
    for (uint32_t x = 2; x + 2 < W; ++x) {
      const size_t i = size_t(y) * W + x;
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(g.outputs[2][i][size_t(c)], f.specular[i + 2][size_t(c)], 1e-6f) << x << "," << y;
        ASSERT_NEAR(g.outputs[3][i][size_t(c)], f.specular[i - 2][size_t(c)], 1e-6f) << x << "," << y;
        ASSERT_EQ(g.outputs[0][i][size_t(c)], f.diffuse[i][size_t(c)]) << "diffuse on the zero-parallax plane";
      }
    }
  }
}

TEST_F(GpuBehaviour, ZeroInteraxialOutputsTheCentreDiffuseExactly) {
  const uint32_t W = 96, H = 64;
  float proj[16];
  cpu::Settings s = settingsFor(W, H, proj);
  s.stereo.interaxial = 0.0f;
  const cpu::Frame f = render(defaultScene(), W, H, proj);
  for (DibrMode m : {DibrMode::Fast, DibrMode::Search, DibrMode::Exact, DibrMode::CopyFloor}) {
    s.mode = m;
    const engine::GpuFrameResult g = runGpu(f, s);
    for (size_t i = 0; i < f.diffuse.size(); ++i) {
      ASSERT_EQ(g.outputs[0][i], f.diffuse[i]) << "left, mode " << int(m) << " at " << i;
      ASSERT_EQ(g.outputs[1][i], f.diffuse[i]) << "right, mode " << int(m) << " at " << i;
    }
    // And with w_b = 0 as well, the specular is the centre's too.
    cpu::Settings s0 = s;
    s0.stereo.microdisparity.wb = 0.0f;
    const engine::GpuFrameResult g0 = runGpu(f, s0);
    for (size_t i = 0; i < f.specular.size(); ++i) {
      ASSERT_EQ(g0.outputs[2][i], f.specular[i]) << "left specular, mode " << int(m) << " at " << i;
      ASSERT_EQ(g0.outputs[3][i], f.specular[i]) << "right specular, mode " << int(m) << " at " << i;
    }
  }
}

TEST_F(GpuBehaviour, ShiftIsClampedAndWarpMapsAreFoldFree) {
  for (uint32_t ss : {1u, 2u}) {
    const uint32_t W = 96 * ss, H = 64 * ss;
    float proj[16];
    cpu::Settings s = settingsFor(W, H, proj);
    s.supersample = ss;
    s.stereo.microdisparity.wb = kMaxShiftPx;
    s.constraints = {{20.0f, 20.0f, 16.0f, 1e-4f}, {70.0f, 40.0f, -16.0f, 0.01f}, {50.0f, 10.0f, 3.0f, 0.02f}};
    const cpu::Frame f = render(defaultScene(), W, H, proj);
    const engine::GpuFrameResult g = runGpu(f, s);
    const size_t n = size_t(W) * H;
    const float limit = kMaxShiftPx * float(ss);
    float maxW = 0.0f;
    for (size_t i = 0; i < n; ++i) {
      maxW = std::max(maxW, plane(g, kW, n)[i]);
      ASSERT_LE(plane(g, kW, n)[i], limit);
      ASSERT_GE(plane(g, kW, n)[i], 0.0f);
      ASSERT_LE(std::fabs(plane(g, kWbarL, n)[i]), limit) << i;
      ASSERT_LE(std::fabs(plane(g, kWbarR, n)[i]), limit) << i;
    }
    EXPECT_EQ(maxW, limit) << "the clamp must be reached for this test to mean something";
    size_t folds = 0;
    for (uint32_t y = 0; y < H; ++y) {
      for (uint32_t x = 0; x + 1 < W; ++x) {
        const size_t i = size_t(y) * W + x;
        const double l0 = x + double(plane(g, kWbarL, n)[i]), l1 = x + 1.0 + double(plane(g, kWbarL, n)[i + 1]);
        const double r0 = x + double(plane(g, kWbarR, n)[i]), r1 = x + 1.0 + double(plane(g, kWbarR, n)[i + 1]);
        folds += (l1 < l0 - 1e-5 || r1 < r0 - 1e-5) ? 1 : 0;
      }
    }
    EXPECT_EQ(folds, 0u) << "ss " << ss;
    // Same maps as the reference.
    cpu::Maps maps;
    cpu::StereoResult ref;
    const char* why = nullptr;
    ASSERT_TRUE(cpu::run(f, s, maps, ref, &why)) << why;
    for (size_t i = 0; i < n; ++i) {
      ASSERT_NEAR(plane(g, kWbarL, n)[i], maps.wbarLeft[i], 1e-4f) << i;
      ASSERT_NEAR(plane(g, kWbarR, n)[i], maps.wbarRight[i], 1e-4f) << i;
    }
  }
}

TEST_F(GpuBehaviour, FrontoParallelPlaneShiftsByTheDocumentedDisparity) {
  const uint32_t W = 96, H = 16;
  float proj[16];
  cpu::Settings s = settingsFor(W, H, proj);
  for (float z : {1.5f, 7.0f}) {
    const cpu::Frame f = planarFrame(W, H, z);
    const engine::GpuFrameResult g = runGpu(f, s);
    const float d =
        float(double(proj[0]) * W / 2.0 * s.stereo.interaxial / 2.0 * (1.0 / z - 1.0 / s.stereo.zeroParallaxDistance));
    const size_t n = size_t(W) * H;
    for (uint32_t y = 0; y < H; ++y) {
      for (uint32_t x = 0; x < W; ++x) {
        const size_t i = size_t(y) * W + x;
        const float sl = float(x) - d, sr = float(x) + d;
        if (sl >= 0.0f && sl <= float(W - 1)) {
          ASSERT_NEAR(plane(g, kSourceL, n)[i], sl, 1e-3f) << z << " " << x;
        }
        if (sr >= 0.0f && sr <= float(W - 1)) {
          ASSERT_NEAR(plane(g, kSourceR, n)[i], sr, 1e-3f) << z << " " << x;
        }
      }
    }
  }
}

// ---- output forms ---------------------------------------------------------------------------------

class GpuOutputForms : public GpuBehaviour {
 protected:
  void SetUp() override {
    GpuBehaviour::SetUp();
    W = 96;
    H = 64;
    s = settingsFor(W, H, proj);
    s.constraints = {{30.0f, 20.0f, 1.0f, 0.01f}};
    frame = render(defaultScene(), W, H, proj);
    pair = runGpu(frame, s, OutputForm::StereoPair);
    const char* why = nullptr;
    ASSERT_TRUE(cpu::run(frame, s, maps, ref, &why)) << why;
    for (size_t i = 0; i < ref.diffuseLeft.size(); ++i) {
      refL.push_back(cpu::composite(ref.diffuseLeft[i], ref.specularLeft[i]));
      refR.push_back(cpu::composite(ref.diffuseRight[i], ref.specularRight[i]));
    }
  }
  static void expectNear(const cpu::Vec4& a, const cpu::Vec4& b, float tol, const std::string& what) {
    for (int c = 0; c < 4; ++c) ASSERT_NEAR(a[size_t(c)], b[size_t(c)], tol) << what << " channel " << c;
  }
  uint32_t W = 0, H = 0;
  float proj[16];
  cpu::Settings s;
  cpu::Frame frame;
  engine::GpuFrameResult pair;
  cpu::Maps maps;
  cpu::StereoResult ref;
  std::vector<cpu::Vec4> refL, refR;
};

TEST_F(GpuOutputForms, StereoPairMatchesReferenceComposite) {
  ASSERT_EQ(pair.outputs.size(), 2u);
  EXPECT_GE(psnrSrgb(pair.outputs[0], refL), 50.0);
  EXPECT_GE(psnrSrgb(pair.outputs[1], refR), 50.0);
  // And equals D + S of the Layers form.
  const engine::GpuFrameResult layers = runGpu(frame, s, OutputForm::Layers);
  for (size_t i = 0; i < refL.size(); ++i) {
    expectNear(pair.outputs[0][i], cpu::composite(layers.outputs[0][i], layers.outputs[2][i]), 1e-5f, "L");
    expectNear(pair.outputs[1][i], cpu::composite(layers.outputs[1][i], layers.outputs[3][i]), 1e-5f, "R");
  }
}

TEST_F(GpuOutputForms, SideBySideIsLeftThenRight) {
  const engine::GpuFrameResult g = runGpu(frame, s, OutputForm::SideBySide);
  ASSERT_EQ(g.outputs.size(), 1u);
  ASSERT_EQ(g.outputWidths[0], 2 * W);
  ASSERT_EQ(g.outputHeights[0], H);
  std::vector<cpu::Vec4> L, R;
  for (uint32_t y = 0; y < H; ++y) {
    for (uint32_t x = 0; x < W; ++x) {
      const size_t i = size_t(y) * W + x;
      L.push_back(g.outputs[0][size_t(y) * 2 * W + x]);
      R.push_back(g.outputs[0][size_t(y) * 2 * W + W + x]);
      expectNear(L.back(), pair.outputs[0][i], 1e-5f, "SBS left half");
      expectNear(R.back(), pair.outputs[1][i], 1e-5f, "SBS right half");
    }
  }
  EXPECT_GE(psnrSrgb(L, refL), 50.0);
  EXPECT_GE(psnrSrgb(R, refR), 50.0);
  EXPECT_LT(psnrSrgb(L, R), 45.0) << "the halves must differ (b = 0.3), or the test proves nothing";
}

TEST_F(GpuOutputForms, TopBottomIsLeftOverRight) {
  const engine::GpuFrameResult g = runGpu(frame, s, OutputForm::TopBottom);
  ASSERT_EQ(g.outputs.size(), 1u);
  ASSERT_EQ(g.outputWidths[0], W);
  ASSERT_EQ(g.outputHeights[0], 2 * H);
  const size_t n = size_t(W) * H;
  for (size_t i = 0; i < n; ++i) {
    expectNear(g.outputs[0][i], pair.outputs[0][i], 1e-5f, "top (left eye)");
    expectNear(g.outputs[0][n + i], pair.outputs[1][i], 1e-5f, "bottom (right eye)");
  }
}

TEST_F(GpuOutputForms, AnaglyphIsDuboisOfLeftAndRight) {
  const engine::GpuFrameResult g = runGpu(frame, s, OutputForm::Anaglyph);
  ASSERT_EQ(g.outputs.size(), 1u);
  std::vector<cpu::Vec4> expectRef;
  for (size_t i = 0; i < refL.size(); ++i) {
    const cpu::Vec4 &l = pair.outputs[0][i], &r = pair.outputs[1][i];
    const cpu::Vec3 a = cpu::anaglyphDubois({l[0], l[1], l[2]}, {r[0], r[1], r[2]});
    const cpu::Vec4 want{a[0], a[1], a[2], std::min(l[3], r[3])};
    // Relative 1e-5 of the largest term (inputs are HDR: specular peaks reach ~4).
    const float tol = 1e-5f * std::max(1.0f, std::max({l[0], l[1], l[2], r[0], r[1], r[2]}));
    expectNear(g.outputs[0][i], want, tol, "anaglyph at " + std::to_string(i));
    const cpu::Vec3 b = cpu::anaglyphDubois({refL[i][0], refL[i][1], refL[i][2]}, {refR[i][0], refR[i][1], refR[i][2]});
    expectRef.push_back({b[0], b[1], b[2], std::min(refL[i][3], refR[i][3])});
  }
  EXPECT_GE(psnrSrgb(g.outputs[0], expectRef), 50.0);
}

TEST_F(GpuOutputForms, TonemappedSrgbIsAcesThenSrgbCurveOfLinear) {
  for (float exposure : {1.0f, 0.25f}) {
    const engine::GpuFrameResult g = runGpu(frame, s, OutputForm::StereoPair, OutputEncoding::TonemappedSrgb, exposure);
    ASSERT_EQ(g.outputs.size(), 2u);
    for (int e = 0; e < 2; ++e) {
      ASSERT_EQ(g.outputs[size_t(e)].size(), pair.outputs[size_t(e)].size());
      for (size_t i = 0; i < g.outputs[size_t(e)].size(); ++i) {
        expectNear(g.outputs[size_t(e)][i], tonemappedSrgb(pair.outputs[size_t(e)][i], exposure), 1e-3f,
                   "sRGB eye " + std::to_string(e) + " at " + std::to_string(i));
      }
    }
  }
  // Side-by-side sRGB too (the encoding is applied per form).
  const engine::GpuFrameResult g = runGpu(frame, s, OutputForm::SideBySide, OutputEncoding::TonemappedSrgb, 1.0f);
  ASSERT_EQ(g.outputs.size(), 1u);
  for (uint32_t y = 0; y < H; ++y) {
    for (uint32_t x = 0; x < W; ++x) {
      expectNear(g.outputs[0][size_t(y) * 2 * W + x], tonemappedSrgb(pair.outputs[0][size_t(y) * W + x], 1.0f), 1e-3f,
                 "SBS sRGB left");
    }
  }
}

TEST_F(GpuOutputForms, TonemappedSrgbAnaglyphIsDuboisOfTonemappedEyes) {
  // Dubois mixes display-linear colours: expected = sRGB(Dubois(tonemap(L), tonemap(R))).
  // tonemap(x) is recovered from the independent tonemappedSrgb by the sRGB decode; 1e-3 as above.
  auto decode = [](float c) { return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f); };
  auto encode = [](float c) {
    c = std::min(std::max(c, 0.0f), 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
  };
  const engine::GpuFrameResult g = runGpu(frame, s, OutputForm::Anaglyph, OutputEncoding::TonemappedSrgb, 1.0f);
  for (size_t i = 0; i < refL.size(); ++i) {
    const cpu::Vec4 l = tonemappedSrgb(pair.outputs[0][i], 1.0f), r = tonemappedSrgb(pair.outputs[1][i], 1.0f);
    const cpu::Vec3 a =
        cpu::anaglyphDubois({decode(l[0]), decode(l[1]), decode(l[2])}, {decode(r[0]), decode(r[1]), decode(r[2])});
    expectNear(g.outputs[0][i], {encode(a[0]), encode(a[1]), encode(a[2]), std::min(l[3], r[3])}, 1e-3f,
               "sRGB anaglyph at " + std::to_string(i));
  }
}

}  // namespace
}  // namespace luster::test
