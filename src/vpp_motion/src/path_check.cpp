#include "vpp_motion/path_check.h"

#include <algorithm>
#include <cmath>

namespace vpp_motion {

namespace {
// Closer than this above `required`, the step would be too small to make progress: the
// segment is refused (conservatively) rather than crawled along.
constexpr double kMinProgress = 1e-4;  // m
}  // namespace

SegmentCheck checkSegment(const CollisionModel& model, const ArmVector& a, const ArmVector& b,
                          double required) {
  SegmentCheck out;
  ArmVector d;
  for (size_t i = 0; i < a.size(); ++i) d[i] = b[i] - a[i];
  double t = 0;
  while (true) {
    ArmVector q;
    for (size_t i = 0; i < a.size(); ++i) q[i] = a[i] + t * d[i];
    const double step = model.safeStep(q, d, required, kMinProgress, 1 - t);
    ++out.checks;
    out.fraction = t;
    if (step < 0) return out;
    if (step >= 1 - t) break;
    t += step;
  }
  out.free = true;
  out.fraction = 1;
  return out;
}

bool pathIsFree(const CollisionModel& model, const std::vector<ArmVector>& path, double required,
                int* checks) {
  int n = 0;
  bool ok = true;
  for (size_t k = 0; k + 1 < path.size() && ok; ++k) {
    const SegmentCheck c = checkSegment(model, path[k], path[k + 1], required);
    n += c.checks;
    ok = c.free;
  }
  if (path.size() == 1) {
    ok = model.clearance(path[0], required + kMinProgress) >= required;
    ++n;
  }
  if (checks) *checks = n;
  return ok && !path.empty();
}

double pathJointMotion(const std::vector<ArmVector>& path) {
  double s = 0;
  for (size_t k = 0; k + 1 < path.size(); ++k)
    for (size_t i = 0; i < path[k].size(); ++i) s += std::abs(path[k + 1][i] - path[k][i]);
  return s;
}

double pathLinfLength(const std::vector<ArmVector>& path) {
  double s = 0;
  for (size_t k = 0; k + 1 < path.size(); ++k) s += linfDistance(path[k], path[k + 1]);
  return s;
}

}  // namespace vpp_motion
