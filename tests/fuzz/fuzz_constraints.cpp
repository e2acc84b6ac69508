// Fuzz target: the --constraints JSON file of luster-convert (luster::convert::loadConstraints)
// on bytes written to a file in a private temporary folder. Whatever it accepts must be within
// the library's own limits (count <= kMaxConstraints, finite positions, |h| <= 16, eps > 0), i.e.
// luster::validateDispatch would accept the constraints.
#include "fuzz_common.h"
#include "options.h"

#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = luster::fuzz::writeInput("constraints", "c.json", data, size);
  std::vector<luster::Constraint> out;
  std::string error;
  const bool ok = luster::convert::loadConstraints(path, out, error);
  luster::fuzz::countResult(ok, error);
  if (ok) {
    LUSTER_FUZZ_CHECK(out.size() <= luster::kMaxConstraints);
    for (const luster::Constraint& k : out) {
      LUSTER_FUZZ_CHECK(std::isfinite(k.x) && std::isfinite(k.y));
      LUSTER_FUZZ_CHECK(std::isfinite(k.strength) && std::fabs(k.strength) <= 16.0f);
      LUSTER_FUZZ_CHECK(std::isfinite(k.falloff) && k.falloff > 0.0f);
    }
  } else {
    LUSTER_FUZZ_CHECK(!error.empty());
  }
  return 0;
}
