// What a planning request means, as the motion node serves it, without ROS: a request's
// options with the node's defaults filled in (or why they are refused), the collision model
// set for them, a path timed at the limits and held to a quarter of its margin between the
// knots, and what each region of a blended sequence must keep.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vpp_motion/collision_model.h"
#include "vpp_motion/planner.h"
#include "vpp_motion/time_parameterization.h"

namespace vpp_motion {

// A request's options as sent: 0 or empty (or a negative margin) asks for the default.
struct RequestOptions {
  std::string planner;
  double timeout_s = 0;
  double margin = -1;           // m
  double velocity_scale = 0;    // of the node's velocity limits, (0, 1]
  double held_object_edge = 0;  // m: the held object's enclosing cube; 0 none
  Eigen::Vector3d held_object_centre = Eigen::Vector3d::Zero();  // m: that cube's centre, tool frame
  double finger_opening = 0;                                     // m, pad to pad; 0 fully open
  std::vector<Solid> obstacles;
  std::vector<std::string> names;
  // The held object's own shape in its cube, and the part it is and its pose in the tool frame.
  std::shared_ptr<const HeldShape> held_shape;
  std::string held_part;
  Eigen::Isometry3d held_part_pose = Eigen::Isometry3d::Identity();
};

struct PlanDefaults {
  std::string planner = "rrtconnect";
  double timeout_s = 1.0;
  double margin = 0.02;
};

// A request resolved: every option a value.
struct ResolvedOptions {
  PlanOptions plan;
  double velocity_scale = 1;
  double held_object_edge = 0;
  Eigen::Vector3d held_object_centre = Eigen::Vector3d::Zero();
  double finger_opening = 0;  // m, never 0: the stroke when fully open
  std::vector<Solid> obstacles;
  std::vector<std::string> names;
  std::shared_ptr<const HeldShape> held_shape;  // none while no cube is held
  std::string held_part;
  Eigen::Isometry3d held_part_pose = Eigen::Isometry3d::Identity();
};

// False, saying why, for an unknown planner, a timeout not > 0, a margin not finite, a
// velocity scale outside (0, 1], a held cube outside [0, 0.3) m or centred farther than
// 0.3 m from the tool frame (or not finite), a finger opening outside
// [0, stroke], or obstacles with baseline_prm (it plans on its fixed roadmap).
bool resolveOptions(const RequestOptions& in, const PlanDefaults& defaults, ResolvedOptions* out,
                    std::string* why);

// The model as the request's plans and checks see it: the held cube, the fingers' opening,
// the request's obstacles.
void applyOptions(const ResolvedOptions& o, CollisionModel* model);

// The clearance a timed trajectory keeps between its knots, against its path's margin: the
// spline bends a little off the checked path.
constexpr double kSplineMarginFraction = 0.25;

struct TimedPath {
  MotionError code = MotionError::kOk;
  std::string message;
  std::vector<TimedPoint> trajectory;
};

// `path` timed at `limits`, sampled every 5 ms against the model (as applyOptions set it):
// kNoPath when a sample is nearer than kSplineMarginFraction of `margin` to something.
TimedPath timeAndCheck(const std::vector<ArmVector>& path, const TimingLimits& limits, double margin,
                       const CollisionModel& model);

// What region `region` of a blended chain of steps (even: step region/2 alone; odd: the
// overlap of steps region/2 and region/2 + 1) keeps: a step alone a quarter of its margin, as
// its own service checks its spline; an overlap the larger margin of its two steps, with that
// step's options, holding the cube that holds both their held cubes, and the held object's shape
// only when both hold the same part at the same pose (else the cube is the object).
struct RegionRequirement {
  size_t options_of = 0;  // the step whose options (obstacles, fingers) apply
  double held_object_edge = 0;
  Eigen::Vector3d held_object_centre = Eigen::Vector3d::Zero();
  std::shared_ptr<const HeldShape> held_shape;
  double clearance = 0;  // m
};
RegionRequirement regionRequirement(int region, const std::vector<ResolvedOptions>& steps);

}  // namespace vpp_motion
