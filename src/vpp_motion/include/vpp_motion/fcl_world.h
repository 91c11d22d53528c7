// The planner's world in FCL (libfcl 0.7, MoveIt's collision library), beside CollisionModel:
// the same robot shapes (boxes as boxes, capsules as capsules), pairs and obstacles, and
// besides them what the box-and-capsule model cannot hold: a part's convex solids
// (vpp_world::PartSolid: convex prisms and cylinders) lying in the scene or held in the tool.
// Signed distances from FCL's GJK and, for overlapping pairs, EPA (libccd).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vpp_motion/collision_model.h"
#include "vpp_world/part_model.h"

namespace vpp_motion {

// A part lying at `world_T_part` as the exact shape of the box that bounds it (Solid::exact):
// its convex solids measured by FCL, less `allowance` (m) for the error of the pose it was
// seen at, and never nearer than the box itself.
std::shared_ptr<const ExactShape> partShape(const vpp_world::PartSpec& part,
                                            const Eigen::Isometry3d& world_T_part, double allowance);

// A part held at `tool_T_part` in the tool frame as the held cube's own shape
// (CollisionModel::setHeldShape): its convex solids by FCL, less `allowance` (m), never nearer
// than the cube.
std::shared_ptr<const HeldShape> heldPartShape(const vpp_world::PartSpec& part,
                                               const Eigen::Isometry3d& tool_T_part, double allowance);

class FclWorld {
 public:
  // The model's robot shapes, pairs and obstacles (its scene's and its request's, as set
  // now), at its finger opening. `model` and `kinematics` must outlive this.
  FclWorld(const CollisionModel& model, const Kinematics& kinematics);
  ~FclWorld();
  FclWorld(const FclWorld&) = delete;
  FclWorld& operator=(const FclWorld&) = delete;

  // Leave out the model's request obstacles (the boxes it was given for what is seen), so
  // that parts added here stand for them instead.
  void dropRequestObstacles();
  // A part lying at `world_T_part`: each of its convex solids an obstacle named `name`/k.
  void addPart(const vpp_world::PartSpec& part, const Eigen::Isometry3d& world_T_part,
               const std::string& name);
  // The part held, at `tool_T_part` in the tool frame, in place of the model's held cube
  // (which must be set: its self pairs are the part's). nullptr: the model's held cube again.
  void setHeldPart(const vpp_world::PartSpec* part, const Eigen::Isometry3d& tool_T_part = {});

  // As CollisionModel::clearance: the smallest signed distance over the checked pairs, capped
  // at `cap`; `worst` names the closest pair. It moves the FCL objects to `q`: one FclWorld
  // answers one thread at a time.
  double clearance(const ArmVector& q, double cap = 0.5, ClosestPair* worst = nullptr) const;
  bool isFree(const ArmVector& q, double margin) const { return clearance(q, margin) >= margin; }
  size_t obstacleCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vpp_motion
