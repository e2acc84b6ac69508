// The library's lifecycle as an engine relies on it: the version query, pipeline variants created
// up front (recordDispatch compiles nothing and refuses an undeclared variant), and statistics kept
// per frame slot so that two frames in flight do not overwrite each other's counters, and a
// context without statistics that says so.
#include "gpu_fixture.h"
#include "synthetic.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace luster::test {
namespace {

constexpr uint32_t kW = 32, kH = 16;

struct Messages {
  std::vector<std::string> all;
  static void callback(Result, const char* message, void* user) {
    static_cast<Messages*>(user)->all.push_back(message ? message : "");
  }
  std::string last() const { return all.empty() ? "" : all.back(); }
};

/// One uploaded input frame (R32 depth, RGBA32F normals and colours) and its two outputs.
struct Frame {
  engine::Image depth, normal, diffuse, specular, out[2];
};

class Lifecycle : public GpuTest {
 protected:
  ContextDesc contextDesc() {
    ContextDesc cd = engine::exactFloatContextDesc(*device_, kW, kH);
    cd.onMessage = &Messages::callback;
    cd.messageUser = &msgs_;
    return cd;
  }

  /// A plane at depth 0.5 whose first `nanPixels` depth values are NaN.
  Frame makeFrame(uint32_t nanPixels) {
    const VkImageUsageFlags in = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    Frame f;
    f.depth = engine::createImage(*device_, kW, kH, VK_FORMAT_R32_SFLOAT, in);
    f.normal = engine::createImage(*device_, kW, kH, VK_FORMAT_R32G32B32A32_SFLOAT, in);
    f.diffuse = engine::createImage(*device_, kW, kH, VK_FORMAT_R32G32B32A32_SFLOAT, in);
    f.specular = engine::createImage(*device_, kW, kH, VK_FORMAT_R32G32B32A32_SFLOAT, in);
    for (auto& o : f.out)
      o = engine::createImage(*device_, kW, kH, VK_FORMAT_R32G32B32A32_SFLOAT,
                              VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
    std::vector<float> depth(kW * kH, 0.5f);
    for (uint32_t i = 0; i < nanPixels; ++i) depth[i] = std::numeric_limits<float>::quiet_NaN();
    const std::vector<float> normal(kW * kH * 4, 0.0f), colour(kW * kH * 4, 0.25f);
    std::vector<float> n = normal;
    for (uint32_t i = 0; i < kW * kH; ++i) n[i * 4 + 2] = 1.0f;
    EXPECT_TRUE(engine::uploadImage(*device_, f.depth, depth.data(), depth.size() * 4));
    EXPECT_TRUE(engine::uploadImage(*device_, f.normal, n.data(), n.size() * 4));
    EXPECT_TRUE(engine::uploadImage(*device_, f.diffuse, colour.data(), colour.size() * 4));
    EXPECT_TRUE(engine::uploadImage(*device_, f.specular, colour.data(), colour.size() * 4));
    return f;
  }
  void destroy(Frame& f) {
    vkDeviceWaitIdle(device_->device());
    for (engine::Image* im : {&f.depth, &f.normal, &f.diffuse, &f.specular, &f.out[0], &f.out[1]}) {
      engine::destroyImage(*device_, *im);
    }
  }

  DispatchDesc desc(VkCommandBuffer cmd, const Frame& f) {
    DispatchDesc d;
    d.commandBuffer = cmd;
    d.depth = {f.depth.view, VK_FORMAT_R32_SFLOAT, kW, kH};
    d.normal = {f.normal.view, VK_FORMAT_R32G32B32A32_SFLOAT, kW, kH};
    d.diffuse = {f.diffuse.view, VK_FORMAT_R32G32B32A32_SFLOAT, kW, kH};
    d.specular = {f.specular.view, VK_FORMAT_R32G32B32A32_SFLOAT, kW, kH};
    for (int i = 0; i < 2; ++i) d.outputs[i] = {f.out[i].view, VK_FORMAT_R32G32B32A32_SFLOAT, kW, kH};
    projection(0.9f, float(kW) / float(kH), d.projection);
    d.form = OutputForm::StereoPair;
    return d;
  }

  static void prepareImages(VkCommandBuffer cmd, Frame& f) {
    for (engine::Image& o : f.out) {
      engine::imageBarrier(cmd, o, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE,
                           VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                           VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    }
  }

  Messages msgs_;
};

TEST_F(Lifecycle, VersionMatchesTheHeader) {
  EXPECT_EQ(version(), uint32_t(LUSTER_VERSION_MAJOR * 10000 + LUSTER_VERSION_MINOR * 100 + LUSTER_VERSION_PATCH));
}

TEST_F(Lifecycle, UndeclaredVariantIsRefusedUntilCreated) {
  ContextDesc cd = contextDesc();
  Context* ctx = nullptr;
  ASSERT_EQ(createContext(cd, &ctx), Result::Success) << msgs_.last();
  Frame f = makeFrame(0);
  // The default variant (DispatchDesc's defaults) was created by createContext; Fast was not.
  Result declared = Result::VulkanError, undeclared = Result::VulkanError, afterCreate = Result::VulkanError;
  device_->submitAndWait([&](VkCommandBuffer cmd) {
    prepareImages(cmd, f);
    declared = recordDispatch(ctx, desc(cmd, f));
    DispatchDesc fast = desc(cmd, f);
    fast.mode = DibrMode::Fast;
    undeclared = recordDispatch(ctx, fast);
  });
  EXPECT_EQ(declared, Result::Success) << msgs_.last();
  EXPECT_EQ(undeclared, Result::InvalidArgument);
  EXPECT_NE(msgs_.last().find("ContextDesc.variants"), std::string::npos) << msgs_.last();

  VariantDesc v;
  v.mode = DibrMode::Fast;
  ASSERT_EQ(createVariants(ctx, &v, 1), Result::Success) << msgs_.last();
  device_->submitAndWait([&](VkCommandBuffer cmd) {
    prepareImages(cmd, f);
    DispatchDesc fast = desc(cmd, f);
    fast.mode = DibrMode::Fast;
    afterCreate = recordDispatch(ctx, fast);
  });
  EXPECT_EQ(afterCreate, Result::Success) << msgs_.last();
  destroy(f);
  destroyContext(ctx);
}

TEST_F(Lifecycle, InvalidVariantDeclarationsAreRefusedByName) {
  ContextDesc cd = contextDesc();
  VariantDesc bad;
  bad.mode = DibrMode::Search;
  bad.searchSteps = 0;
  cd.variants = &bad;
  cd.variantCount = 1;
  Context* ctx = nullptr;
  EXPECT_EQ(createContext(cd, &ctx), Result::InvalidArgument);
  EXPECT_EQ(ctx, nullptr);
  EXPECT_NE(msgs_.last().find("ContextDesc.variants[0].searchSteps"), std::string::npos) << msgs_.last();
  cd = contextDesc();
  cd.maxFramesInFlight = 0;
  EXPECT_EQ(createContext(cd, &ctx), Result::InvalidArgument);
  EXPECT_NE(msgs_.last().find("maxFramesInFlight"), std::string::npos) << msgs_.last();
}

TEST_F(Lifecycle, StatisticsAreKeptPerFrameSlot) {
  // Two frames recorded back to back before anything is waited for, as an engine with two frames
  // in flight does: frame 0 has 7 non-finite depth values, frame 1 none. Each slot must hold its
  // own frame's counters (one shared counter buffer would report frame 1's zero for both).
  ContextDesc cd = contextDesc();
  cd.maxFramesInFlight = 2;
  Context* ctx = nullptr;
  ASSERT_EQ(createContext(cd, &ctx), Result::Success) << msgs_.last();
  Frame a = makeFrame(7), b = makeFrame(0);
  Result ra = Result::VulkanError, rb = Result::VulkanError, outOfRange = Result::Success;
  device_->submitAndWait([&](VkCommandBuffer cmd) {
    prepareImages(cmd, a);
    prepareImages(cmd, b);
    DispatchDesc da = desc(cmd, a);
    da.frameSlot = 0;
    ra = recordDispatch(ctx, da);
    DispatchDesc db = desc(cmd, b);
    db.frameSlot = 1;
    rb = recordDispatch(ctx, db);
    DispatchDesc bad = desc(cmd, b);
    bad.frameSlot = 2;
    outOfRange = recordDispatch(ctx, bad);
  });
  ASSERT_EQ(ra, Result::Success) << msgs_.last();
  ASSERT_EQ(rb, Result::Success) << msgs_.last();
  EXPECT_EQ(outOfRange, Result::InvalidArgument);
  Statistics s0, s1, ignored;
  ASSERT_EQ(readStatistics(ctx, 0u, &s0), Result::Success);
  ASSERT_EQ(readStatistics(ctx, 1u, &s1), Result::Success);
  EXPECT_EQ(s0.nonFinite, 7u);
  EXPECT_EQ(s1.nonFinite, 0u);
  EXPECT_EQ(readStatistics(ctx, 2u, &ignored), Result::InvalidArgument);
  destroy(a);
  destroy(b);
  destroyContext(ctx);
}

TEST_F(Lifecycle, StatisticsCanBeTurnedOff) {
  // ContextDesc::statistics = false compiles the counters out: the images must be those of a
  // context with statistics (bit for bit: the counters never feed the colour), and readStatistics
  // must say that nothing was counted instead of returning zeros that look like a clean frame.
  ContextDesc on = contextDesc(), off = contextDesc();
  off.statistics = false;
  Context* ctxOn = nullptr;
  Context* ctxOff = nullptr;
  ASSERT_EQ(createContext(on, &ctxOn), Result::Success) << msgs_.last();
  ASSERT_EQ(createContext(off, &ctxOff), Result::Success) << msgs_.last();
  Frame a = makeFrame(7), b = makeFrame(7);
  Result ra = Result::VulkanError, rb = Result::VulkanError;
  device_->submitAndWait([&](VkCommandBuffer cmd) {
    prepareImages(cmd, a);
    prepareImages(cmd, b);
    ra = recordDispatch(ctxOn, desc(cmd, a));
    rb = recordDispatch(ctxOff, desc(cmd, b));
  });
  ASSERT_EQ(ra, Result::Success) << msgs_.last();
  ASSERT_EQ(rb, Result::Success) << msgs_.last();
  for (int e = 0; e < 2; ++e) {
    std::vector<uint8_t> withStats, without;
    ASSERT_TRUE(engine::readbackImage(*device_, a.out[e], VK_IMAGE_LAYOUT_GENERAL, withStats));
    ASSERT_TRUE(engine::readbackImage(*device_, b.out[e], VK_IMAGE_LAYOUT_GENERAL, without));
    EXPECT_EQ(withStats, without) << "eye " << e;
  }
  Statistics counted, unavailable;
  unavailable.nonFinite = 99u;
  ASSERT_EQ(readStatistics(ctxOn, &counted), Result::Success);
  EXPECT_EQ(counted.nonFinite, 7u);
  EXPECT_EQ(readStatistics(ctxOff, &unavailable), Result::InvalidArgument);
  EXPECT_NE(msgs_.last().find("ContextDesc.statistics"), std::string::npos) << msgs_.last();
  EXPECT_EQ(unavailable.nonFinite, 0u);
  destroy(a);
  destroy(b);
  destroyContext(ctxOn);
  destroyContext(ctxOff);
}

}  // namespace
}  // namespace luster::test
