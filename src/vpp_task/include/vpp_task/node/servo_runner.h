// The second look: IBVS (vpp_task::runServoLoop) on the face the last look chose, over
// perception's detections (a tagged object's: perception/tags) and the arm's action, each
// step reported on vpp_task/servo_status. Subscribed to the detections only while
// servoing: a simulated camera renders frames only for someone who needs them
// (vpp_msgs/FrameDemand).
#pragma once

#include <ros/ros.h>

#include "vpp_motion/kinematics.h"
#include "vpp_task/grasp.h"
#include "vpp_task/moving_grasp.h"
#include "vpp_task/node/arm_client.h"
#include "vpp_task/node/belt_monitor.h"
#include "vpp_task/node/gripper_client.h"
#include "vpp_task/node/perception_client.h"
#include "vpp_task/node/phases.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/tag_model.h"

namespace vpp_task_node {

struct ServoRunnerConfig {
  double rms_goal_px = 0.5;  // converged below this
  double timeout_s = 15;  // longest servo (simulated time; also ended by this much wall time without a frame)
  int max_lost_frames = 10;
};

struct ServoRun {
  double final_rms_px = 1e9;  // 1e9 when no step was made
  double first_rms_px = -1;
  int iterations = 0;
  bool moved = false;
};

class ServoRunner {
 public:
  ServoRunner(ros::NodeHandle& nh, const ServoRunnerConfig& config, const vpp_motion::Kinematics& camera_kin,
              const vpp_motion::Kinematics& tool_kin, const Eigen::Isometry3d& tool_to_camera,
              const vpp_world::CubeSpec& cube, const vpp_world::TagSpec& tags, PerceptionClient& perception,
              JointMonitor& joints, ArmClient& arm, PhaseTimes& phases);
  // IBVS until the camera sees `face_world` as from the tool at `pregrasp`: on the tag's
  // corners when the last look's face was a tagged object's, else on the blue face's.
  ServoRun run(const vpp_task::ObjectFace& face_world, const Eigen::Isometry3d& pregrasp);
  double rmsGoal() const { return config_.rms_goal_px; }
  // A marked cube's grasp on the move (vpp_task::runMovingGrasp), reported on
  // vpp_task/moving_grasp.
  vpp_task::MovingGraspResult runMoving(const vpp_task::ObjectFace& face_world, double seen_at,
                                        const Eigen::Vector3d& velocity,
                                        const Eigen::Isometry3d& tool_in_face,
                                        const vpp_task::MovingGraspConfig& config, GripperClient& gripper,
                                        BeltMonitor& belt);

 private:
  ros::NodeHandle nh_;
  const ServoRunnerConfig config_;
  const vpp_motion::Kinematics& camera_kin_;
  const vpp_motion::Kinematics& tool_kin_;
  const Eigen::Isometry3d tool_to_camera_;
  const vpp_world::CubeSpec& cube_;
  const vpp_world::TagSpec& tags_;
  PerceptionClient& perception_;
  JointMonitor& joints_;
  ArmClient& arm_;
  PhaseTimes& phases_;
  ros::Publisher status_pub_, moving_pub_;
};

}  // namespace vpp_task_node
