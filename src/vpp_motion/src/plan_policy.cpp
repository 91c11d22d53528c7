#include "vpp_motion/plan_policy.h"

#include <algorithm>
#include <cmath>

#include "vpp_motion/planner_names.h"
#include "vpp_world/gripper_rating.h"

namespace vpp_motion {

bool resolveOptions(const RequestOptions& in, const PlanDefaults& defaults, ResolvedOptions* out,
                    std::string* why) {
  ResolvedOptions o;
  o.plan.planner = in.planner.empty() ? defaults.planner : in.planner;
  o.plan.timeout_s = in.timeout_s == 0 ? defaults.timeout_s : in.timeout_s;
  o.plan.margin = in.margin < 0 ? defaults.margin : in.margin;
  o.velocity_scale = in.velocity_scale == 0 ? 1.0 : in.velocity_scale;
  if (!isKnownPlanner(o.plan.planner)) {
    *why = "unknown planner '" + o.plan.planner + "'";
    return false;
  }
  if (!(o.plan.timeout_s > 0) || !std::isfinite(o.plan.timeout_s) || !std::isfinite(o.plan.margin) ||
      !(o.velocity_scale > 0 && o.velocity_scale <= 1) ||
      !(in.held_object_edge >= 0 && in.held_object_edge < 0.3) ||
      !(in.held_object_centre.allFinite() && in.held_object_centre.lpNorm<Eigen::Infinity>() <= 0.3)) {
    *why =
        "options out of range: timeout > 0, margin finite, velocity_scale in (0, 1], held_object_edge in [0, "
        "0.3), held_object_centre within 0.3 m of the tool frame";
    return false;
  }
  if (!(in.finger_opening >= 0 && in.finger_opening <= vpp_world::kGripperStroke)) {
    *why =
        "finger_opening must be in [0, " + std::to_string(vpp_world::kGripperStroke) + "] m (0: fully open)";
    return false;
  }
  if (!in.obstacles.empty() && o.plan.planner == "baseline_prm") {
    *why = "baseline_prm plans on its fixed roadmap: obstacles of a request need another planner";
    return false;
  }
  o.held_object_edge = in.held_object_edge;
  o.held_object_centre = in.held_object_centre;
  if (in.held_object_edge > 0) {
    o.held_shape = in.held_shape;
    o.held_part = in.held_part;
    o.held_part_pose = in.held_part_pose;
  }
  o.finger_opening = in.finger_opening > 0 ? in.finger_opening : vpp_world::kGripperStroke;
  o.obstacles = in.obstacles;
  o.names = in.names;
  *out = o;
  return true;
}

void applyOptions(const ResolvedOptions& o, CollisionModel* model) {
  model->setHeldCube(o.held_object_edge, o.held_object_centre);
  model->setHeldShape(o.held_shape);
  model->setFingerOpening(o.finger_opening);
  model->setRequestObstacles(o.obstacles, o.names);
}

TimedPath timeAndCheck(const std::vector<ArmVector>& path, const TimingLimits& limits, double margin,
                       const CollisionModel& model) {
  TimedPath out;
  out.trajectory = timeParameterize(path, limits);
  for (double t = 0; t <= out.trajectory.back().t; t += 0.005) {
    if (!model.isFree(sampleTrajectory(out.trajectory, t), kSplineMarginFraction * margin - 1e-9)) {
      out.code = MotionError::kNoPath;
      out.message = "the timed trajectory leaves the checked path by more than margin / 4";
      out.trajectory.clear();
      return out;
    }
  }
  return out;
}

RegionRequirement regionRequirement(int region, const std::vector<ResolvedOptions>& steps) {
  RegionRequirement r;
  const size_t k = static_cast<size_t>(region / 2);
  r.options_of = k;
  r.held_object_edge = steps[k].held_object_edge;
  r.held_object_centre = steps[k].held_object_centre;
  r.held_shape = steps[k].held_shape;
  r.clearance = kSplineMarginFraction * steps[k].plan.margin;
  if (region % 2 == 1 && k + 1 < steps.size()) {
    r.options_of = steps[k + 1].plan.margin > steps[k].plan.margin ? k + 1 : k;
    const ResolvedOptions &a = steps[k], &b = steps[k + 1];
    if (a.held_object_edge > 0 && b.held_object_edge > 0) {
      // The cube about the box that holds both cubes.
      const Eigen::Vector3d lo = (a.held_object_centre.array() - 0.5 * a.held_object_edge)
                                     .min(b.held_object_centre.array() - 0.5 * b.held_object_edge);
      const Eigen::Vector3d hi = (a.held_object_centre.array() + 0.5 * a.held_object_edge)
                                     .max(b.held_object_centre.array() + 0.5 * b.held_object_edge);
      r.held_object_edge = (hi - lo).maxCoeff();
      r.held_object_centre = 0.5 * (lo + hi);
      const bool same_part = !a.held_part.empty() && a.held_part == b.held_part &&
                             a.held_part_pose.isApprox(b.held_part_pose, 1e-9);
      r.held_shape = same_part ? a.held_shape : nullptr;
    } else if (b.held_object_edge > 0) {
      r.held_object_edge = b.held_object_edge;
      r.held_object_centre = b.held_object_centre;
      r.held_shape = b.held_shape;
    }
    r.clearance = steps[r.options_of].plan.margin;
  }
  return r;
}

}  // namespace vpp_motion
