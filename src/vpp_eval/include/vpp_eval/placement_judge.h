// Evaluation only (make demo, make bench-task, rostests): where a cube ended up relative
// to a place target, from the simulator's ground truth. The task never uses this.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <functional>
#include <vector>

#include "vpp_world/cube_model.h"
#include "vpp_world/tag_model.h"

namespace vpp_eval {

struct Placement {
  int cube = -1;         // index of the cube nearest the target, -1 if none
  double err_m = -1;     // its centre's distance from the target
  double yaw_err = -1;   // rad, |yaw of its top face's x axis - asked yaw|, wrapped to [0, pi]
  bool upright = false;  // a face within 10 deg of straight up (the cube rests flat)
  int top_face = -1;     // vpp_world::CubeFace now on top
};

// The yaw of the face now on top: the grasped one, since the gripper comes from above.
// `face_frame`: a face's frame in the cube's body frame (z into the cube, x the axis the
// goal's yaw turns): a marked cube's vpp_world::faceFrame, a tagged cube's tag frame.
inline Placement judgePlacement(const std::vector<Eigen::Isometry3d>& cubes,
                                const std::function<Eigen::Isometry3d(vpp_world::CubeFace)>& face_frame,
                                const Eigen::Vector3d& target, double yaw) {
  Placement p;
  for (size_t i = 0; i < cubes.size(); ++i) {
    const double e = (cubes[i].translation() - target).norm();
    if (p.cube >= 0 && e >= p.err_m) continue;
    p.cube = static_cast<int>(i);
    p.err_m = e;
    double best_up = -2;
    for (int f = 0; f < vpp_world::kNumFaces; ++f) {
      const Eigen::Isometry3d face = cubes[i] * face_frame(static_cast<vpp_world::CubeFace>(f));
      const double up = -face.linear().col(2).z();  // face frames' z points into the cube
      if (up <= best_up) continue;
      best_up = up;
      p.top_face = f;
      const Eigen::Vector3d x = face.linear().col(0);
      p.yaw_err = std::abs(std::remainder(std::atan2(x.y(), x.x()) - yaw, 2 * M_PI));
    }
    p.upright = best_up > std::cos(10 * M_PI / 180);
  }
  return p;
}

// Marked cubes (their faces' report 1.2 frames).
inline Placement judgePlacement(const std::vector<Eigen::Isometry3d>& cubes, const vpp_world::CubeSpec& spec,
                                const Eigen::Vector3d& target, double yaw) {
  return judgePlacement(
      cubes, [&spec](vpp_world::CubeFace f) { return vpp_world::faceFrame(spec, f); }, target, yaw);
}

// Tagged objects (all of them tagged object `object`, a cube or a box): a face's x is its
// tag's (M1 to M2), what a goal's yaw turns for them. `cube_target` is where a cube's
// centre would be; a box's bottom goes where the cube's would: its target is raised by half
// its height (along its axis now nearest up) less the cube's edge.
inline Placement judgeTaggedPlacement(const std::vector<Eigen::Isometry3d>& objects,
                                      const vpp_world::TagSpec& tags, const Eigen::Vector3d& cube_target,
                                      double yaw, int object = 0) {
  const Eigen::Vector3d size = tags.objectSize(object);
  const auto frame = [&](vpp_world::CubeFace f) { return vpp_world::objectTagFrame(size, f); };
  Placement best;
  for (size_t i = 0; i < objects.size(); ++i) {
    const Eigen::Vector3d up = objects[i].linear().transpose() * Eigen::Vector3d::UnitZ();
    Eigen::Index axis = 0;
    up.cwiseAbs().maxCoeff(&axis);
    const Eigen::Vector3d target = cube_target + Eigen::Vector3d(0, 0, 0.5 * (size[axis] - tags.cube_edge));
    Placement p = judgePlacement({objects[i]}, frame, target, yaw);
    if (best.cube >= 0 && p.err_m >= best.err_m) continue;
    p.cube = static_cast<int>(i);
    best = p;
  }
  return best;
}

// The one verdict the demo, the benchmark and the tests give a placement: the cube rests
// flat, its centre within 1 cm of the target and its top face within 5 deg of the asked yaw.
constexpr double kPlacedWithinM = 0.01;
constexpr double kPlacedYawWithinRad = 5 * M_PI / 180;
inline bool placed(const Placement& p) {
  return p.cube >= 0 && p.upright && p.err_m < kPlacedWithinM && p.yaw_err < kPlacedYawWithinRad;
}

}  // namespace vpp_eval
