#include "worst_diff.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace luster::test {

WorstDiff worstAbsDiff(const float* a, const float* b, size_t n, float tolerance) {
  WorstDiff r;
  for (size_t i = 0; i < n; ++i) {
    const float d = std::fabs(a[i] - b[i]);
    r.over += d <= tolerance ? 0 : 1;
    if (!(d <= r.worst) && !std::isnan(r.worst)) {  // the first NaN sticks
      r.worst = d;
      r.at = i;
    }
  }
  return r;
}

WorstDiff worstAbsDiff(const std::vector<float>& a, const std::vector<float>& b, float tolerance) {
  if (a.size() != b.size()) {
    ADD_FAILURE() << "compared arrays differ in size: " << a.size() << " and " << b.size();
    WorstDiff r;
    r.worst = std::numeric_limits<float>::infinity();
    r.over = std::max(a.size(), b.size());
    return r;
  }
  return worstAbsDiff(a.data(), b.data(), a.size(), tolerance);
}

}  // namespace luster::test
