#include "vpp_world/workspace_box.h"

#include "vpp_world/yaml_reader.h"

namespace vpp_world {

WorkspaceBox loadWorkspaceBox(const std::string& sim_yaml) {
  const YamlReader safety = YamlReader(sim_yaml).child("safety");
  const auto lo = safety.fixed<3>("workspace_min"), hi = safety.fixed<3>("workspace_max");
  WorkspaceBox box;
  box.min = Eigen::Vector3d(lo[0], lo[1], lo[2]);
  box.max = Eigen::Vector3d(hi[0], hi[1], hi[2]);
  if (!(box.min.array() < box.max.array()).all())
    safety.fail("workspace_min", "must be below workspace_max on every axis");
  return box;
}

}  // namespace vpp_world
