// Hard inputs: degenerate normals, depth and colour (the fixture, its tolerances and their reasons:
// hard_cases_fixture.h).
#include "hard_cases_fixture.h"

#include <cmath>

namespace luster::test {
namespace {

using namespace hard_cases;

TEST_F(HardCases, ZeroNzSilhouettesGetNoMicrodisparityButLevelSurfacesDo) {
  // Contract (passes.h, "Normals"): the slope n_x / n_z, in the frame of the pixel's view ray
  // x/-z = u, is taken with |n_z| >= 1e-4 |n|. With every normal perpendicular to its own pixel's
  // ray (n_z = u n_x), every pixel whose normal has n_x != 0 (or whose neighbours' do) is seen
  // edge-on: w_c = 0. A surface seen level (n_x = n_z = 0, like a floor from a level camera) keeps
  // slope 0 and therefore w_c = 1 where its neighbours are level too. Zero normals (the back wall's
  // (0,0,1) becomes (0,0,0)) are invalid: w_c = 0.
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(96, 64, f, s);
  for (size_t i = 0; i < f.normal.size(); ++i) {
    cpu::Vec3& n = f.normal[i];
    const cpu::Vec3 e = edgeOnNormal(s, f.width, uint32_t(i % f.width));  // e_z / e_x = u
    n = {n[0], n[1], n[0] * e[2] / e[0]};
  }
  const uint32_t W = f.width;
  auto level = [&](size_t i) { return f.normal[i][0] == 0.0f && f.normal[i][1] != 0.0f; };
  size_t levelCount = 0;
  for (DibrMode m : kModes) {
    s.mode = m;
    const Both b = runBoth(f, s);
    for (size_t i = 0; i < b.maps.w.size(); ++i) {
      const size_t x = i % W;
      const size_t l = x == 0 ? i : i - 1, r = x == W - 1 ? i : i + 1;
      const float expected = level(l) && level(i) && level(r) ? 1.0f : 0.0f;
      levelCount += expected > 0.0f ? 1 : 0;
      ASSERT_EQ(b.maps.wc[i], expected) << i;
      ASSERT_EQ(b.plane(kWc)[i], expected) << i;
    }
  }
  EXPECT_GT(levelCount, 0u) << "the floor should provide level pixels";
}

TEST_F(HardCases, FlippedNormalsGiveTheSameWeights) {
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(96, 64, f, s);
  const Both base = runBoth(f, s);
  // The whole normal negated: the same surface line, the same slope. (Flipping n_z alone is a
  // different surface off the view axis, mirrored about the image plane: w_c measures the slope
  // in the frame of each pixel's view ray, where that mirror changes it; on the axis it did not.)
  cpu::Frame all = f;
  for (auto& n : all.normal) n = {-n[0], -n[1], -n[2]};
  const Both b = runBoth(all, s);
  for (uint32_t p = 0; p < 6; ++p) {
    for (size_t i = 0; i < b.maps.w.size(); ++i) {
      ASSERT_EQ(cpuPlane(b.maps, p)[i], cpuPlane(base.maps, p)[i]) << kPlaneNames[p] << " cpu at " << i;
      ASSERT_EQ(b.plane(p)[i], base.plane(p)[i]) << kPlaneNames[p] << " gpu at " << i;
    }
  }
}

TEST_F(HardCases, ZeroNormalsGetNoMicrodisparity) {
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(96, 64, f, s);
  for (auto& n : f.normal) n = {0.0f, 0.0f, 0.0f};
  const Both b = runBoth(f, s);
  cpu::Settings onSurface = s;
  onSurface.specular = SpecularMode::OnSurface;
  engine::GpuFrameResult flat;
  std::string error;
  ASSERT_EQ(runner().run(f, onSurface, OutputForm::Layers, OutputEncoding::Linear, 1.0f, false, flat, error),
            Result::Success);
  for (size_t i = 0; i < b.maps.w.size(); ++i) {
    ASSERT_EQ(b.maps.w[i], 0.0f);
    ASSERT_EQ(b.plane(kW)[i], 0.0f);
    ASSERT_EQ(b.plane(kWbarL)[i], 0.0f);
    ASSERT_EQ(b.plane(kWbarR)[i], 0.0f);
  }
  for (size_t i = 0; i < flat.outputs[2].size(); ++i) {
    ASSERT_EQ(b.gpu.outputs[2][i], flat.outputs[2][i]) << "w = 0: microdisparity == on-surface at " << i;
    ASSERT_EQ(b.gpu.outputs[3][i], flat.outputs[3][i]) << i;
  }
}

TEST_F(HardCases, UnnormalisedNormalsGiveTheSameWeights) {
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(96, 64, f, s);
  const Both base = runBoth(f, s);
  for (float k : {4.0f, 0.0625f, 0.37f, 5.3f}) {
    cpu::Frame g = f;
    for (auto& n : g.normal) n = {n[0] * k, n[1] * k, n[2] * k};
    const Both b = runBoth(g, s);
    // Powers of two scale exactly; others round n_x and n_z independently (1 ulp each), which
    // |h| / c_max amplifies to ~1e-4 at slopes ~10 (and w_c clamps to 0 beyond): 1e-3 px on w.
    const bool exact = k == 4.0f || k == 0.0625f;
    for (size_t i = 0; i < b.maps.w.size(); ++i) {
      if (exact) {
        ASSERT_EQ(b.maps.w[i], base.maps.w[i]) << "k " << k << " at " << i;
        ASSERT_EQ(b.plane(kW)[i], base.plane(kW)[i]) << "k " << k << " at " << i;
      } else {
        ASSERT_NEAR(b.maps.w[i], base.maps.w[i], 1e-3f) << "k " << k << " at " << i;
        ASSERT_NEAR(b.plane(kW)[i], base.plane(kW)[i], 1e-3f) << "k " << k << " at " << i;
      }
    }
  }
}

TEST_F(HardCases, NonFiniteDepthIsCountedAndTreatedAsFarPlane) {
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(96, 64, f, s);
  std::vector<size_t> bad;
  for (size_t i = 7; i < f.depth.size(); i += 97) bad.push_back(i);
  for (size_t k = 0; k < bad.size(); ++k) f.depth[bad[k]] = k % 3 == 0 ? kNaN : k % 3 == 1 ? kInf : -kInf;
  for (DibrMode m : kModes) {
    s.mode = m;
    const Both b = runBoth(f, s);
    EXPECT_EQ(b.maps.nonFinite, bad.size());
    EXPECT_EQ(b.gpu.statistics.nonFinite, bad.size());
    cpu::FrameConstants k;
    const char* why = nullptr;
    ASSERT_TRUE(cpu::deriveConstants(s, f.width, k, &why));
    const float farD = k.dispScale * (k.qFar - k.qZeroParallax);
    for (size_t i : bad) EXPECT_FLOAT_EQ(b.maps.disparity[i], farD) << "non-finite depth at " << i << " is far";
  }
}

TEST_F(HardCases, AZeroInteraxialFrameCountsAndMapsLikeTheCpu) {
  // b = 0 frames run prepare without the tile-bounds reduction (LUSTER_SPEC_TILE_BOUNDS 0: they run no
  // tile pass); its weights, debug maps and statistics must still be the CPU reference's, with and
  // without debug maps (without them, the frame luster-passes-bench times as exact-microdisparity-b0).
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(96, 64, f, s);
  s.stereo.interaxial = 0.0f;
  std::vector<size_t> bad;
  for (size_t i = 5; i < f.depth.size(); i += 89) bad.push_back(i);
  for (size_t i : bad) f.depth[i] = kNaN;
  for (DibrMode m : kModes) {
    s.mode = m;
    const Both b = runBoth(f, s);  // debug maps: the weight planes and the statistics GPU = CPU
    EXPECT_EQ(b.gpu.statistics.nonFinite, bad.size());
    engine::GpuFrameResult g;
    std::string error;
    ASSERT_EQ(runner().run(f, s, OutputForm::Layers, OutputEncoding::Linear, 1.0f, false, g, error), Result::Success)
        << error;
    EXPECT_EQ(g.statistics.nonFinite, b.maps.nonFinite);
    EXPECT_EQ(g.statistics.clampedDisparity, b.maps.clamped);
    const std::vector<cpu::Vec4>* ref[4] = {&b.ref.diffuseLeft, &b.ref.diffuseRight, &b.ref.specularLeft,
                                            &b.ref.specularRight};
    for (size_t i = 0; i < 4; ++i) EXPECT_GE(psnrSrgb(g.outputs[i], *ref[i]), 50.0) << "output " << i;  // as runBoth
  }
}

TEST_F(HardCases, DepthOutsideUnitRangeIsClamped) {
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(96, 64, f, s);
  cpu::Frame g = f;
  for (size_t i = 0; i < g.depth.size(); i += 5) g.depth[i] = g.depth[i] == 0.0f ? -0.5f : g.depth[i];
  for (size_t i = 0; i < 96; ++i) f.depth[i] = 1.0f, g.depth[i] = 1.5f;  // top row at the near plane
  const Both a = runBoth(f, s), b = runBoth(g, s);
  for (size_t i = 0; i < a.maps.w.size(); ++i) {
    ASSERT_EQ(a.maps.disparity[i], b.maps.disparity[i]) << i;
    ASSERT_EQ(a.plane(kW)[i], b.plane(kW)[i]) << i;
  }
  EXPECT_EQ(b.maps.nonFinite, 0u);
}

TEST_F(HardCases, NonFiniteNormalsZeroTheCurvatureWeightAround) {
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(96, 64, f, s);
  const uint32_t W = f.width;
  std::vector<size_t> bad;
  for (size_t i = 3 * W + 5; i < f.normal.size(); i += 101) bad.push_back(i);
  for (size_t k = 0; k < bad.size(); ++k) {
    f.normal[bad[k]] = k % 2 ? cpu::Vec3{kNaN, 0.0f, 1.0f} : cpu::Vec3{0.0f, kInf, 1.0f};
  }
  const Both b = runBoth(f, s);
  EXPECT_EQ(b.maps.nonFinite, 0u) << "non-finite normals are not counted (only depth is)";
  for (size_t i : bad) {
    if (i % W == 0 || i % W == W - 1) continue;  // keep both neighbours on the same row
    // h at x-1 and x+1 uses this pixel's slope: infinite curvature there.
    for (size_t j : {i - 1, i + 1}) {
      EXPECT_EQ(b.maps.wc[j], 0.0f) << j;
      EXPECT_EQ(b.plane(kWc)[j], 0.0f) << j;
    }
  }
}

TEST_F(HardCases, InvalidNormalPixelItselfGetsNoMicrodisparity) {
  // Contract (passes.h, "Normals"): a zero or non-finite normal means infinite curvature, for the
  // pixel itself as well as for its neighbours, and a pixel seen edge-on (its normal perpendicular
  // to its view ray) gets w_c = 0 too. The central difference h(x) = (g(x+1) - g(x-1)) / 2 never reads g(x), so the
  // pixel's own normal must be checked separately (this test found that it was not).
  const uint32_t W = 64, H = 16;
  float proj[16];
  cpu::Settings s = settingsFor(W, H, proj);
  cpu::Frame f = planarFrame(W, H, 3.0f);
  const size_t bad[3] = {size_t(5) * W + 20, size_t(8) * W + 30, size_t(11) * W + 40};
  f.normal[bad[0]] = {kNaN, kNaN, kNaN};
  f.normal[bad[1]] = {0.0f, 0.0f, 0.0f};
  f.normal[bad[2]] = edgeOnNormal(s, W, 40);  // perpendicular to its view ray: grazing
  const Both b = runBoth(f, s);
  for (size_t i : bad) {
    EXPECT_EQ(b.maps.w[i], 0.0f) << "CPU reference: pixel " << i << " with an invalid normal has w_c " << b.maps.wc[i];
    EXPECT_EQ(b.plane(kW)[i], 0.0f) << "GPU: pixel " << i << " with an invalid normal has w_c " << b.plane(kWc)[i];
  }
}

TEST_F(HardCases, NonFiniteColourGivesZeroNeverNaN) {
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(96, 64, f, s);
  std::vector<size_t> bad;
  for (size_t i = 11; i < f.diffuse.size(); i += 89) bad.push_back(i);
  for (size_t k = 0; k < bad.size(); ++k) {
    const float v = k % 2 ? kNaN : kInf;
    f.diffuse[bad[k]][k % 3] = v;
    f.specular[bad[(k + 7) % bad.size()]][(k + 1) % 3] = -v;
  }
  for (DibrMode m : kModes) {
    s.mode = m;
    runBoth(f, s, nullptr, /*compareImages=*/false);  // finite and bounded (agreement: next test)
  }
  // With the identity rig (b = 0, w_b = 0) the sample sits exactly on the bad texel: output 0.
  s.stereo.interaxial = 0.0f;
  s.stereo.microdisparity.wb = 0.0f;
  s.mode = DibrMode::Exact;
  const Both b = runBoth(f, s, nullptr, false);
  for (size_t i : bad) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(b.ref.diffuseLeft[i][size_t(c)], 0.0f) << i;
      EXPECT_EQ(b.gpu.outputs[0][i][size_t(c)], 0.0f) << i;
      EXPECT_EQ(b.gpu.outputs[1][i][size_t(c)], 0.0f) << i;
    }
  }
}

TEST_F(HardCases, NonFiniteColourAffectsOnlyItsOwnFootprint) {
  // A non-finite colour texel is read as 0 before the two texels of a row are blended, so it may
  // change only the eye samples whose footprint (texels floor(sigma) and floor(sigma) + 1 of the
  // same row) contains it: never another row (a hardware linear sample at a texel-centre v still
  // reads the next row with weight 0, and 0 * NaN = NaN). Checked on a real rig, where sources are
  // fractional, against the same frame without the bad texels.
  cpu::Frame clean;
  cpu::Settings s;
  sceneFrame(96, 64, clean, s);
  s.specular = SpecularMode::OnSurface;  // the diffuse and specular footprints coincide
  cpu::Frame dirty = clean;
  std::vector<bool> bad(clean.diffuse.size(), false);
  for (size_t i = 11; i < dirty.diffuse.size(); i += 89) {
    dirty.diffuse[i][0] = kNaN;
    dirty.diffuse[i][1] = kInf;
    bad[i] = true;
  }
  const Both d = runBoth(dirty, s);  // GPU = CPU on the dirty frame (images >= 50 dB)
  const Both c = runBoth(clean, s);
  const uint32_t W = clean.width;
  size_t changed = 0, outsideFootprint = 0;
  for (size_t i = 0; i < clean.diffuse.size(); ++i) {
    for (int e = 0; e < 2; ++e) {
      const cpu::Vec4& a = d.gpu.outputs[size_t(e)][i];
      const cpu::Vec4& b = c.gpu.outputs[size_t(e)][i];
      if (a == b) continue;
      ++changed;
      const float sigma = (e == 0 ? d.ref.sourceLeft : d.ref.sourceRight)[i];
      const size_t row = i / W * W;
      const size_t i0 = row + size_t(std::floor(sigma)), i1 = std::min(i0 + 1, row + W - 1);
      if (!bad[i0] && !bad[i1]) ++outsideFootprint;
    }
  }
  EXPECT_GT(changed, 0u) << "the bad texels must change some samples, or this test checks nothing";
  EXPECT_EQ(outsideFootprint, 0u) << "samples changed whose own footprint holds no bad texel";
  for (const auto& img : d.gpu.outputs) {
    for (const cpu::Vec4& v : img) {
      for (float x : v) ASSERT_TRUE(std::isfinite(x));
    }
  }
}

TEST_F(HardCases, CopyFloorSanitisesNonFiniteInputsToo) {
  // CopyFloor "reads the same inputs, writes the same outputs"; the contract's "non-finite colour
  // values are replaced by 0 in the output" and "NaN/Inf depth ... treated as the far plane" hold
  // for every mode. The CPU reference's CopyFloor sanitises; the shader must as well.
  cpu::Frame f;
  cpu::Settings s;
  sceneFrame(64, 48, f, s);
  f.diffuse[100][0] = kNaN;
  f.specular[200][1] = kInf;
  f.depth[300] = kNaN;
  f.depth[400] = kInf;
  f.normal[500] = {kNaN, 0.0f, 1.0f};
  s.mode = DibrMode::CopyFloor;
  const Both b = runBoth(f, s);
  for (size_t i : {size_t(100), size_t(200), size_t(300), size_t(400), size_t(500)}) {
    for (int o = 0; o < 4; ++o) {
      EXPECT_TRUE(std::isfinite(b.gpu.outputs[size_t(o)][i][0]) && std::isfinite(b.gpu.outputs[size_t(o)][i][1]))
          << "GPU CopyFloor output " << o << " at " << i << " is not finite";
    }
  }
}

}  // namespace
}  // namespace luster::test
