// MuJoCo's own collision detection on the exact URDF primitives, as bench_plan's check of
// planned paths independent of the planner's capsule model: the robot (and a held cube)
// against the scene's fixtures and the floor, the fingers open. The table's cubes are not
// obstacles of the benchmark; cube 0 stands for the held one, parked out of reach when
// nothing is held.
#pragma once

#include <Eigen/Geometry>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "vpp_motion/kinematics.h"
#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/mujoco_model.h"

namespace vpp_eval {

class MujocoPathCheck {
 public:
  // `excluded`: link pairs the planner's model leaves out by design (CollisionModel::
  // excludedPairs); their URDF primitives may touch without the real links doing so.
  MujocoPathCheck(const std::string& urdf, const std::string& config,
                  const std::vector<std::pair<std::string, std::string>>& excluded);
  // Penetrating contacts at `q`; `held` puts cube 0 at that pose (the tool's), where its
  // contacts with the fingers are the grasp and not counted. VPP_BENCH_DEBUG=1 names them.
  int contacts(const vpp_motion::ArmVector& q, const Eigen::Isometry3d* held);

 private:
  vpp_sim::SceneInputs scene_;
  vpp_sim::ModelPtr m_;
  vpp_sim::DataPtr d_;
  std::vector<int> cube_geom_;  // 0 not a pool object, 1 another pool object, 2 the held cube
  std::set<std::pair<int, int>> excluded_;
};

}  // namespace vpp_eval
