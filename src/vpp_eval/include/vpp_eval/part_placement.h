// Evaluation only (make bench-task PARTS=..., rostests): where a part without markers ended
// up against its goal, from the simulator's ground truth. A part's goal puts its grasp (the box
// the task picks it by, vpp_task::partGraspBox) over the target, bottom on the surface, the box's
// x at the goal's yaw (up to the part's symmetries), resting on the face it was picked from.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

#include "vpp_eval/placement_judge.h"
#include "vpp_task/part_grasp.h"
#include "vpp_world/part_model.h"

namespace vpp_eval {

// `spawned`, `now`: the part's poses before and after (world); `cube_target`: the goal's target
// (a cube's centre, the cube of `edge`); Placement's upright: on a face of the kind it rested on
// before (a cylinder's side facets are one kind: it may roll), within 10 deg; top_face: the index
// of the face it rested on before.
inline Placement judgePartPlacement(const vpp_world::PartSpec& part, const Eigen::Isometry3d& spawned,
                                    const Eigen::Isometry3d& now, const Eigen::Vector3d& cube_target,
                                    double yaw, double edge) {
  Placement p;
  double down = 2;
  for (size_t f = 0; f < part.resting_faces.size(); ++f) {
    const double z = (spawned.linear() * part.resting_faces[f].normal).z();
    if (z < down) down = z, p.top_face = static_cast<int>(f);
  }
  if (p.top_face < 0) return p;
  for (const auto& f : part.resting_faces)
    if (f.kind == part.resting_faces[p.top_face].kind)
      p.upright = p.upright || (now.linear() * f.normal).z() < -std::cos(10 * M_PI / 180);
  const double surface = cube_target.z() - 0.5 * edge;
  const vpp_task::PartGraspBox g = vpp_task::partGraspBox(part, now, surface, yaw);
  if (!g.ok) return p;
  p.cube = 0;
  const Eigen::Vector3d expected(cube_target.x(), cube_target.y(), surface + 0.5 * g.face.size.z());
  p.err_m = (g.face.centre() - expected).norm();
  p.yaw_err = std::abs(std::remainder(vpp_task::faceYaw(g.face.pose) - yaw, 2 * M_PI));
  return p;
}

}  // namespace vpp_eval
