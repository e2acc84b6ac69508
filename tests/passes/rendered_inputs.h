// The fixture of the GPU-against-CPU tests on rendered inputs (test_rendered_inputs.cpp): the
// scenes, the G-buffer pass, one dispatch on the rendered G-buffer and the CPU side's inputs.
//
// How the CPU reference gets the same inputs. The G-buffer targets are read back and decoded
// to exactly what the sampler returns:
//   * D32_SFLOAT: the float as stored.
//   * B10G11R11_UFLOAT: engine::unpackB10G11R11, exact (every 10/11-bit float is a float).
//   * R16G16_SNORM: e = max(c / 32767, -1) (the Vulkan SNORM rule), then the SAME octahedral decode
//     with the library's luster_decode_octahedral (luster/octahedral.h), which does NOT normalise.
//     engine::decodeToRgba uses the engine's luster_eng_oct_decode, which normalises. The slope
//     n_x / n_z and the test |n_z| >= 1e-4 |n| are scale-invariant, so normalising changes the
//     slope only by rounding (a few ulp); the test RawAndNormalisedDecodeAgree measures this on the
//     rendered normals, and the main test uses the raw decode so that both sides run the same
//     float operations.
// The library writes its layers to R32G32B32A32_SFLOAT outputs of this test (the StereoRenderer
// layers are RGBA16F, whose quantisation alone would cost ~ 60-70 dB and hide 1e-4 map errors
// behind no image error), and its debug maps to a host-visible buffer.
#pragma once

#include "gpu_fixture.h"

#include "gbuffer/gbuffer.h"

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace luster::test::rendered {

constexpr uint32_t kW = 192, kH = 108;  // output size; ss = 2 renders 384 x 216
constexpr float kZNear = 0.05f;         // as StereoRenderer
constexpr VkFormat kOut = VK_FORMAT_R32G32B32A32_SFLOAT;

enum class SceneId { Default, Garage };

struct Case {
  SceneId scene;
  float t;  // walkthrough time
  DibrMode mode;
  uint32_t steps;
  SpecularMode specular;
  uint32_t supersample;
};

/// The test's name suffix of a case, e.g. default_t50_exact_micro_ss2.
std::string caseName(const Case& c);

/// Vulkan SNORM to float: max(c / (2^15 - 1), -1).
float snorm16(int16_t c);
/// The library's decode (luster/octahedral.h): sign(0) = +1, not normalised.
cpu::Vec3 decodeOctahedralRaw(float ex, float ey);

/// What the CPU side needs of one rendered G-buffer.
struct Rendered {
  cpu::Frame frame;                          // raw octahedral decode (what the shader computes)
  std::vector<cpu::Vec3> normalsNormalised;  // engine::decodeToRgba (normalised) for comparison
  float projection[16] = {};
  uint32_t sky = 0;  // pixels with depth 0
};

/// The scenes, loaded once per process (CPU data only).
struct LoadedScene {
  bool ok = false;
  bool missingAssets = false;  ///< the only reason a test may skip (a failed load is a failure)
  std::string why;
  engine::Scene scene;
  engine::CameraPath walk;
};

/// The scene of `id`, loaded once per process.
const LoadedScene& loadScene(SceneId id);

class RenderedInputs : public GpuTest {
 protected:
  /// One pass context per suite for the G-buffer's own formats, float outputs.
  static void SetUpTestSuite();
  static void TearDownTestSuite();

  /// The G-buffer pass of a scene (created once per suite), nullptr when the scene is missing.
  static engine::GBufferPass* pass(SceneId id);

  /// Renders the G-buffer at (W_in, H_in) for walkthrough time t, dispatches the library on it in
  /// the same command buffer and reads back both the G-buffer and the library's outputs.
  void renderAndDispatch(const Case& c, const cpu::Settings& s, const LoadedScene& scene, engine::GBufferPass& gp,
                         Rendered& in, engine::GpuFrameResult& gpu);

  /// The settings of a case: larger interaxial and c_max than the paper's, and two constraints (why: in the .cpp).
  static cpu::Settings settingsFor(const Case& c, const float proj[16]);

  static Context* context_;
  static std::string contextError_, passError_, message_;
  static std::map<SceneId, std::unique_ptr<engine::GBufferPass>> passes_;
};

}  // namespace luster::test::rendered
