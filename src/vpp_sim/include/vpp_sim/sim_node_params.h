// sim_node's private parameters, declared once (README table generated from here).
#pragma once

#include <vector>

#include "vpp_ros/param_spec.h"
#include "vpp_world/checkerboard.h"

namespace vpp_sim {

inline std::vector<vpp_ros::ParamSpec> simNodeParams() {
  using namespace vpp_ros::param;
  return join(
      {robotFiles("the MJCF is built from it", "sim.yaml, scene.yaml, camera.yaml, cube.yaml"),
       actionNames("served here; a real driver's name to stand in for it"),
       {
           text(
               "camera_info_url", "",
               "calibration file (file:// or a path): its K, D, P are published and its plumb_bob distortion "
               "put into the frames (empty: the model's pinhole)"),
           choice("gl_backend", "auto", {"auto", "egl", "osmesa"},
                  "offscreen OpenGL (auto: EGL, else OSMesa)"),
           flag("checkerboard", false,
                "an 8 x 6 inner-corner board on the table, centred in the spawn region, visual only"),
           number("checkerboard_square", vpp_world::Checkerboard{}.square, 0.005, 0.05, "m",
                  "the board's square"),
           flag("tag_board", false,
                "config/tags.yaml's AprilTag board on the table, centred in the spawn region, visual only "
                "(the hand-eye calibration's target)"),
           flag("empty_table", false, "start with every cube parked (scene.yaml's initial cubes left out)"),
           flag("conveyor", false,
                "scene.yaml's conveyor in the cell (the table then starts empty): conveyor/joint_states, "
                "conveyor/run, ground_truth/conveyor"),
           number("conveyor_speed", -1, -1, 1, "m/s", "the belt's set speed (-1: scene.yaml's)"),
           flag("conveyor_running", true,
                "the belt runs from the start and after a reset (else: conveyor/run)"),
           flag("feeder", true, "the feeder drops objects on the running belt"),
           number("feed_gap", -1, -1, 5, "m", "belt travel between drops (-1: scene.yaml's)"),
           number("feed_gap_jitter", -1, -1, 5, "m", "each gap uniform within +- this (-1: scene.yaml's)"),
           integer("feed_seed", 1, 0, 1000000, "", "the feeder's kinds, places and yaws are drawn from it"),
           integer("feed_count", 0, 0, 1000000, "", "drops after each reset, at most (0: no limit)"),
           text("camera_mount_error", "",
                "'tx ty tz roll pitch yaw' (mm, deg): the simulated camera this far from the URDF's mount, "
                "in its optical frame, seen by no other node (empty: sim.yaml's camera_mount_error)"),
           number("realtime_factor", 0, 0, 100, "",
                  "0: as fast as possible while the robot moves (idle_realtime_factor while it holds); 1: "
                  "lockstep with wall time"),
           number("clock_rate", 1000, 1, 1000, "Hz", "/clock messages per simulated second"),
           number("joint_state_rate", 100, 1, 1000, "Hz", "joint_states per simulated second"),
           number("gripper_state_rate", 50, 1, 1000, "Hz", "gripper/state per simulated second"),
           number("ground_truth_rate", 30, 1, 1000, "Hz", "ground_truth/cubes per simulated second"),
           flag("camera_on_demand", true,
                "render a wrist frame only for someone: every due frame while a subscriber that sends no "
                "camera/frame_demand is connected, else the frames a demand asks for (false: every due "
                "frame while anyone subscribes)"),
           number("idle_realtime_factor", 1, 0, 100, "",
                  "with realtime_factor 0: the pace while the arm and the fingers hold still, so that "
                  "the nodes' thinking takes its real time (0: as fast as possible then too)"),
           number("camera_rate", 0, 0, 120, "Hz",
                  "wrist frames per simulated second (0: config/camera.yaml's rate)"),
           choice("depth_encoding", "16UC1", {"16UC1", "32FC1"},
                  "camera/depth/image_rect_raw's: mm with 0 for no reading, or m with NaN"),
           integer("depth_seed", 1, 0, 1000000, "",
                   "the depth sensor model's noise and holes are drawn from it"),
       }});
}

}  // namespace vpp_sim
