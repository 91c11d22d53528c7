// The simulator as sim_node's parameters describe it: the scene from ~urdf and
// ~config_dir, a calibration board or a tag board on the table, the camera off its mount,
// the renderer's GL backend, an empty table.
#pragma once

#include <memory>

#include "vpp_ros/param_reader.h"
#include "vpp_sim/simulator.h"

namespace vpp_sim {

std::unique_ptr<Simulator> makeSimulator(vpp_ros::ParamReader& params);

}  // namespace vpp_sim
