// The cell's workspace box (config/sim.yaml, `safety`): the simulator refuses commands
// that take the flange or the tool point out of it, and the planner keeps the whole robot
// inside it, so that a planned path is never refused for leaving it.
#pragma once

#include <Eigen/Core>
#include <string>

namespace vpp_world {

struct WorkspaceBox {
  Eigen::Vector3d min{-0.5, -1.0, 0.01};  // m, world
  Eigen::Vector3d max{1.1, 1.0, 1.5};
};

// `safety/workspace_min` and `safety/workspace_max` of a sim.yaml; throws ConfigError
// naming the key when missing or when min is not below max on every axis.
WorkspaceBox loadWorkspaceBox(const std::string& sim_yaml);

}  // namespace vpp_world
