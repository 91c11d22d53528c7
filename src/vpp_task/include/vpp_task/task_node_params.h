// task_node's private parameters, declared once (README table generated from here).
#pragma once

#include <vector>

#include "vpp_ros/param_spec.h"
#include "vpp_world/gripper_rating.h"

namespace vpp_task {

inline std::vector<vpp_ros::ParamSpec> taskNodeParams() {
  using namespace vpp_ros::param;
  return join(
      {robotFiles("kinematics of the tool and the camera", "task.yaml, cube.yaml, scene.yaml, tags.yaml"),
       actionNames("its client: the task sends its goals there"),
       {
           text("camera_mount", "",
                "hand-eye calibration file (make handeye) whose camera mount replaces the URDF's (empty: the "
                "URDF's nominal mount)"),
           text("finger_joint", "gripper_finger_left_joint",
                "joint_states name of the finger (half the gap, m)"),
           number("pregrasp_distance", 0.20, 0.05, 0.5, "m",
                  "height of the pre-grasp pose above the face (lower, 2 cm at a time to 0.14 m, where the "
                  "arm does not reach it)"),
           number("grasp_height_offset", 0.01, -0.02, 0.02, "m", "grasp point above the cube's centre"),
           number("servo_rms_px", 0.5, 0.05, 20, "px", "RMS corner error at which the second look ends"),
           number("servo_timeout", 15, 0.5, 300, "s", "longest second look (simulated time)"),
           number("servo_horizon", 0.1, 0.02, 1.0, "s",
                  "each servo step moves this long, then comes to rest"),
           number("servo_acceleration", 4.0, 0.1, 20, "rad/s^2", "joint acceleration of the servo steps"),
           number("grip_force", 100, vpp_world::kGripperMinForce, vpp_world::kGripperMaxForce, "N",
                  "GripperCommand max_effort of a close"),
           number("lift", 0.10, 0.02, 0.3, "m", "straight lift after the grasp"),
           number("final_look_height", 0.15, 0.05, 0.5, "m",
                  "the final look's tool height above the place (2 cm lower each time the arm cannot reach "
                  "it, down to the pre-place)"),
           number("above_place", 0.10, 0.02, 0.3, "m",
                  "height of the pre-place pose above the place (a place's `approach` in scene.yaml "
                  "overrides it)"),
           number("dependency_timeout", 60, 0.1, 3600, "s",
                  "how long a goal waits for the services and actions to come up"),
           number("service_timeout", 20, 0.5, 600, "s",
                  "longest planning or detection call (wall time; a look at parts takes seconds on a loaded "
                  "machine)"),
           number("dark_frame_wait", 10, 0, 600, "s",
                  "how long (wall time) a look waits for light while perception calls the frames dark (a "
                  "covered lens) before the goal fails"),
           integer("max_pick_attempts", 3, 1, 10, "", "grasps tried per cube"),
           number("line_speed_scale", 1.0, 0.05, 1, "",
                  "of the URDF velocity limits, for the straight-line moves"),
           number("verify_tolerance", 0.01, 0.001, 0.1, "m",
                  "final look: the cube's distance from the target it accepts"),
           number("verify_yaw_tolerance", 5, 0.1, 180, "deg",
                  "final look: the cube's turn from the yaw asked it accepts"),
           integer("max_cubes", 10, 1, 100, "", "the most cubes one all_cubes goal places"),
           integer("max_waiting_goals", 8, 1, 1000, "",
                   "goals taken to wait, in arrival order, while one runs (more are refused); at least 1, "
                   "the place every goal passes through"),
           flag("conveyor", false,
                "scene.yaml's conveyor is in the cell: its belt is an obstacle, and from_conveyor goals take "
                "cubes off it"),
           text("belt_encoder", "conveyor/joint_states",
                "sensor_msgs/JointState of the belt's encoder (empty: no encoder, the motion from the frames "
                "alone)"),
           text("belt_joint", "conveyor_belt_joint",
                "the belt's joint on belt_encoder (position m, velocity m/s)"),
           number("conveyor_meet_lead", 1.6, 0.2, 10, "s",
                  "from the look at a cube on the belt to the arm above it (the planning and the move)"),
           number(
               "conveyor_window_end", 1.05, 0.1, 5, "m",
               "along the belt from its upstream end: a cube the fingers have not closed on by then is let "
               "go"),
           number("conveyor_descent_speed", 0.25, 0.02, 1, "m/s", "the descent onto a cube on the move"),
           number("conveyor_wait", 20, 0.5, 3600, "s",
                  "a from_conveyor goal ends (NO_OBJECT_SEEN) when no cube it can meet comes into view this "
                  "long"),
           text("put_down", "origin",
                "where an object still in the fingers after a failed goal or a restart goes: origin "
                "(back where it was picked) or a scene.yaml place"),
       }});
}

}  // namespace vpp_task
