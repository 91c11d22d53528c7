// Evaluation only: the p-quantile (0..1) of a sample, the element at rank p (n - 1) rounded
// (the C++ benchmarks' one definition; 0 for an empty sample).
#pragma once

#include <algorithm>
#include <vector>

namespace vpp_eval {

inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5))];
}

}  // namespace vpp_eval
