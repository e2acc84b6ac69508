// Fuzz target: luster-convert's --camera-json file (luster::convert::loadCameraJson) on bytes written
// to a file in a private temporary folder. Whatever it accepts must be 16 finite matrix entries and,
// when given, a horizontal field of view in (0, 180) degrees, as layers.h documents.
#include "fuzz_common.h"
#include "layers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = luster::fuzz::writeInput("camera_json", "camera.json", data, size);
  luster::convert::LayerCamera cam;
  std::string error;
  const bool ok = luster::convert::loadCameraJson(path, cam, error);
  luster::fuzz::countResult(ok, error);
  if (ok) {
    for (float m : cam.worldToView) LUSTER_FUZZ_CHECK(std::isfinite(m));
    if (cam.hfovDeg) LUSTER_FUZZ_CHECK(*cam.hfovDeg > 0.0f && *cam.hfovDeg < 180.0f);
  } else {
    LUSTER_FUZZ_CHECK(!error.empty());
  }
  return 0;
}
