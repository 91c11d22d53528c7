// handeye_node's private parameters, declared once (README table generated from here).
#pragma once

#include <vector>

#include "vpp_ros/param_spec.h"

namespace vpp_task {

inline std::vector<vpp_ros::ParamSpec> handeyeNodeParams() {
  using namespace vpp_ros::param;
  return join(
      {robotFiles("the hand's kinematics and the camera's believed mount", "task.yaml, tags.yaml"),
       {
           text("arm_action", "arm_controller/follow_joint_trajectory",
                "the arm's FollowJointTrajectory server (its client)"),
           integer("poses", 12, 3, 60, "", "views of the tag board, over a spherical cap above it"),
           required("out_file", "the calibration file written (camera_mount:= of the launch files)"),
           text("summary_file", "", "JSON of poses, residual_mm, residual_deg (empty: none)"),
           text("camera_mount", "", "a previous calibration to move by (empty: the URDF's nominal mount)"),
           number("settle", 0.5, 0, 5, "s", "wait at each view before the frame is taken (simulated time)"),
           integer("min_tags", 4, 1, 400, "", "board tags a view needs for its pose"),
           number("service_timeout", 30, 1, 600, "s", "longest planning call (wall time)"),
           number("arm_timeout", 120, 1, 3600, "s", "longest arm motion (wall time)"),
       }});
}

}  // namespace vpp_task
