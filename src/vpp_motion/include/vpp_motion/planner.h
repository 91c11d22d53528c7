// Joint-space and pose planning with OMPL over the collision model: a planner chosen by
// name, shortcutting and B-spline smoothing, and the reasons a request fails as codes.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "vpp_motion/baseline_prm.h"
#include "vpp_motion/collision_model.h"
#include "vpp_motion/planner_names.h"

namespace vpp_motion {

// The values of the error codes in vpp_msgs' planning services.
enum class MotionError {
  kOk = 0,
  kInvalidRequest = -1,    // NaN, wrong sizes, outside the joint limits, unknown planner
  kStartInCollision = -2,  // the start is closer than margin / 2 to something
  kGoalInCollision = -3,   // every goal configuration is
  kUnreachable = -4,       // no IK solution for the pose
  kNoPath = -5,            // the planner found nothing in its time
  kCartesianBroken = -6,   // a straight-line move hit an obstacle, a limit or a jump
};
const char* motionErrorName(MotionError e);

struct PlanOptions {
  std::string planner = "rrtconnect";
  double timeout_s = 1.0;  // first solution (or budget of an optimising planner)
  double margin = 0.02;    // clearance of every state (m); motions keep margin / 2
  bool smooth = true;      // shortcut + B-spline
  // The straight joint-space line when it is free, without the planner (benchmarks of the
  // planners turn it off).
  bool direct_first = true;
};

struct PlanOutcome {
  MotionError code = MotionError::kOk;
  std::string message;
  std::vector<ArmVector> raw, path;  // the planner's path; smoothed (or = raw)
  double plan_s = 0, smooth_s = 0;
  ArmVector goal{};
};

class MotionPlanner {
 public:
  // `baseline_prm` configures the seed replica (its roadmap is built on first use).
  MotionPlanner(const Kinematics& kin, CollisionModel& model, const BaselinePrmParams& baseline_prm,
                unsigned rng_seed = 1);

  PlanOutcome planToJoints(const ArmVector& start, const ArmVector& goal, const PlanOptions& options);
  // Goal configurations from IK (nearest to the start first), planned to in turn.
  PlanOutcome planToPose(const ArmVector& start, const Eigen::Isometry3d& tool_goal,
                         const PlanOptions& options);

  // A smoothed copy of `path` (valid for the margin).
  std::vector<ArmVector> smooth(const std::vector<ArmVector>& path, double margin);

  // For benchmarks: the OMPL set-up with this margin, and a planner by name.
  ompl::geometric::SimpleSetupPtr simpleSetup(double margin);
  ompl::base::PlannerPtr makePlanner(const std::string& name);
  const BaselineRoadmap& seedRoadmap();

  const Kinematics& kinematics() const { return kin_; }
  CollisionModel& collisionModel() { return model_; }
  std::mt19937& rng() { return rng_; }

 private:
  const Kinematics& kin_;
  CollisionModel& model_;
  BaselinePrmParams seed_params_;
  std::shared_ptr<BaselinePrmPlanner> baseline_planner_;
  ompl::geometric::SimpleSetupPtr setup_;
  std::shared_ptr<double> margin_;  // read by the validity checkers
  std::mt19937 rng_;
};

// OMPL state <-> ArmVector.
ArmVector toArm(const ompl::base::State* s);
void fromArm(const ArmVector& q, ompl::base::State* s);
std::vector<ArmVector> toPath(const ompl::geometric::PathGeometric& path);

}  // namespace vpp_motion
