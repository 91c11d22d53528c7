// A part without markers as the sequence picks it: of its grasps (config/parts.yaml), the one
// that suits the way it lies, as a box (ObjectFace) whose top face the tool comes down on and
// whose narrower side the fingers close across, centred where the grasp is; and any object
// seen in depth as the box the planner and the finger checks keep clear of. ROS-free.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <string>

#include "vpp_task/grasp.h"
#include "vpp_world/part_model.h"

namespace vpp_task {

struct PartGraspLimits {
  double max_width = 0.075;        // m: the stroke less the fingers' 5 mm a side (narrow_open)
  double min_grip_height = 0.024;  // m: the pads' centre above the surface (their 40 mm, 4 mm clear of it)
  // m: the part's top at most this above the pads' centre: the palm is 20 mm above it (the URDF's
  // gripper_base), 5 mm kept, as the sequence's rule for a box (graspOffset) keeps on a cube.
  double palm_clearance = 0.015;
  double max_raise = 0.02;  // m: the pads' centre at most this above the grasp's (their 40 mm still reach it)
  double max_axis_tilt = 0.17;  // the closing axis' z component at most (about 10 deg from level)
};

struct PartGraspBox {
  bool ok = false;
  std::string why;  // when not ok: why no grasp suits
  int grasp = -1;   // into the part's grasps
  ObjectFace face;  // the grasp as a box: top face down on it, fingers across its y
};

// The grasp whose centre is highest above the surface (at `surface_z`, world; of those within
// 1 mm of it, the widest) among those
// closing level, no wider than the stroke allows and low enough for the palm to clear the part's
// top (the pads' centre raised above the grasp's by up to `max_raise` for that). A cylinder closes across its
// diameter along whichever level axis is square to its own; standing, it has every yaw: its box's x is at
// `yaw` (rad) when that is given. With `yaw`, the pose is taken up to the part's symmetries: of the grasps as
// high, the one turned nearest it (a symmetric part's yaw is known only up to them). The box: x = y x z, y
// the closing axis (level), z down; size: along x the part's reach from the grasp (twice, and wider than y),
// the grasp's width, the part's top above the surface; its centre over the grasp's, its grip height where the
// pads close.
PartGraspBox partGraspBox(const vpp_world::PartSpec& part, const Eigen::Isometry3d& world_T_part,
                          double surface_z, double yaw = std::nan(""), const PartGraspLimits& limits = {});

// The box bounding the part in world, level, axes along its footprint's (the part frame's axis
// nearest level), bottom on the surface: what neighbours keep clear of. It names the part and
// its pose (ObjectFace::part, part_pose); its exact shape is the caller's to add.
ObjectFace partBounds(const vpp_world::PartSpec& part, const Eigen::Isometry3d& world_T_part,
                      double surface_z);

// The centre of `f`'s box, in the frame of its face's x (level), y to the left of it, z up: the
// frame an object's height map is given in (ObjectFace::heights).
Eigen::Isometry3d levelCentreFrame(const ObjectFace& f);

// A footprint rectangle (centre on the surface, yaw of its `length` side, its `width`) standing
// `height` high, as a box: an unknown object's.
ObjectFace footprintBox(const Eigen::Vector3d& centre, double yaw, double length, double width,
                        double height);

}  // namespace vpp_task
