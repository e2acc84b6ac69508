// Test support: the largest difference between two float arrays, where it is and how many values
// differ by more than a tolerance (NaN counts as the worst difference).
#pragma once

#include <cstddef>
#include <vector>

namespace luster::test {

struct WorstDiff {
  float worst = 0.0f;  ///< max |a[i] - b[i]|; NaN when any difference is NaN
  size_t at = 0;       ///< the index of the worst difference
  size_t over = 0;     ///< how many |a[i] - b[i]| are not <= tolerance (NaN included)
};

WorstDiff worstAbsDiff(const float* a, const float* b, size_t n, float tolerance = 0.0f);
/// The same over two arrays; a size mismatch fails the current test and gives worst = +Inf.
WorstDiff worstAbsDiff(const std::vector<float>& a, const std::vector<float>& b, float tolerance = 0.0f);

}  // namespace luster::test
