#include "vpp_motion/cartesian.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "vpp_motion/path_check.h"

namespace vpp_motion {

CartesianOutcome planCartesian(const Kinematics& kin, const CollisionModel& model, const ArmVector& start,
                               const Eigen::Isometry3d& goal, const CartesianOptions& o) {
  CartesianOutcome r;
  auto fail = [&](MotionError code, const std::string& msg) {
    r.code = code;
    r.message = msg;
    return r;
  };
  if (!goal.matrix().allFinite() || !(o.step > 0) || !(o.max_joint_step > 0) || !(o.margin >= 0))
    return fail(MotionError::kInvalidRequest, "NaN goal, or step / max_joint_step not > 0, or margin < 0");
  if (!kin.withinLimits(start, 1e-6))
    return fail(MotionError::kInvalidRequest, "start outside the joint limits");
  const ArmVector q0 = kin.clampToLimits(start);
  if (!model.isFree(q0, 0.5 * o.margin))
    return fail(MotionError::kStartInCollision, "the start is closer than margin / 2 to an obstacle");
  const Eigen::Isometry3d from = kin.tipPose(q0);
  const Eigen::Quaterniond r0(from.linear()), r1(goal.linear());
  const double length = (goal.translation() - from.translation()).norm();
  const double angle = r0.angularDistance(r1);
  const int n = std::max(1, static_cast<int>(std::ceil(std::max(length / o.step, angle / 0.02))));
  auto poseAt = [&](double s) {
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = from.translation() + s * (goal.translation() - from.translation());
    t.linear() = r0.slerp(s, r1).toRotationMatrix();
    return t;
  };
  IkOptions ik;
  ik.max_attempts = 1;  // from the previous waypoint only: a restart could jump branches
  ik.null_space_gain = 0;
  std::mt19937 unused(0);
  r.path.push_back(q0);
  for (int k = 1; k <= n; ++k) {
    const double s = static_cast<double>(k) / n;
    const IkResult sol = kin.solveIk(poseAt(s), r.path.back(), ik, &unused);
    const std::string where = " at " + std::to_string(static_cast<int>(100 * s)) + "% of the line";
    if (!sol.ok) return fail(MotionError::kCartesianBroken, "no IK within the limits" + where);
    if (linfDistance(sol.q, r.path.back()) > o.max_joint_step)
      return fail(MotionError::kCartesianBroken, "joint jump" + where);
    // Between waypoints the joints move linearly; the tool must stay near the line.
    ArmVector mid;
    for (size_t i = 0; i < mid.size(); ++i) mid[i] = 0.5 * (sol.q[i] + r.path.back()[i]);
    if ((kin.tipPose(mid).translation() - poseAt(s - 0.5 / n).translation()).norm() > o.max_deviation)
      return fail(MotionError::kCartesianBroken, "the tool leaves the line" + where);
    if (!model.isFree(sol.q, o.margin) || !checkSegment(model, r.path.back(), sol.q, 0.5 * o.margin).free) {
      ClosestPair worst;
      model.clearance(sol.q, 0.5, &worst);
      return fail(MotionError::kCartesianBroken,
                  "collision" + where + " (" + worst.first + " vs " + worst.second + ")");
    }
    r.path.push_back(sol.q);
    r.fraction = s;
  }
  return r;
}

}  // namespace vpp_motion
