// Straight-line moves of the tool (approach and retreat along a face normal): the line
// and a slerp of the orientation cut into small steps, IK at each from the previous
// solution, refused on a joint jump, a limit, a deviation from the line or a collision.
#pragma once

#include <vector>

#include "vpp_motion/collision_model.h"
#include "vpp_motion/planner.h"

namespace vpp_motion {

struct CartesianOptions {
  double step = 0.005;           // m between waypoints (and 0.02 rad of rotation)
  double max_joint_step = 0.1;   // rad: a larger jump between waypoints breaks the move
  double max_deviation = 0.002;  // m: the tool may leave the line by this much between waypoints
  double margin = 0.02;          // clearance of the waypoints; motions keep margin / 2
};

struct CartesianOutcome {
  MotionError code = MotionError::kOk;
  std::string message;
  std::vector<ArmVector> path;  // the start and every waypoint reached
  double fraction = 0;          // of the line achieved
};

CartesianOutcome planCartesian(const Kinematics& kin, const CollisionModel& model, const ArmVector& start,
                               const Eigen::Isometry3d& tool_goal, const CartesianOptions& options);

}  // namespace vpp_motion
