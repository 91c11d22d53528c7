// Checking motions without gaps: conservative advancement along straight joint-space
// segments. At a configuration where a pair of shapes is d apart, neither can travel
// further than its bound (sum_i r_i |dq_i| over the joints it follows) before d - required
// is used up, so the next check is placed exactly where the first pair could get there
// (CollisionModel::safeStep). An accepted segment keeps at least `required` clearance at
// EVERY configuration on it, not only at the checked ones.
#pragma once

#include <vector>

#include "vpp_motion/collision_model.h"

namespace vpp_motion {

struct SegmentCheck {
  bool free = false;
  int checks = 0;       // clearance evaluations
  double fraction = 0;  // how far along the segment the check got (1 when free)
};

SegmentCheck checkSegment(const CollisionModel& model, const ArmVector& a, const ArmVector& b,
                          double required);

// Every segment of a piecewise-linear path.
bool pathIsFree(const CollisionModel& model, const std::vector<ArmVector>& path, double required,
                int* checks = nullptr);

// Path lengths: total joint motion sum_k sum_i |dq_i| (the report's "total joint angle
// turned") and the sum over segments of the largest joint motion (L-infinity).
double pathJointMotion(const std::vector<ArmVector>& path);
double pathLinfLength(const std::vector<ArmVector>& path);

}  // namespace vpp_motion
