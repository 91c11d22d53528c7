// MuJoCo-specific options of the simulated robot (config/sim.yaml). Joint limits,
// efforts and geometry are not here: they come from the URDF.
#pragma once

#include <array>
#include <string>

namespace vpp_sim {

struct SimOptions {
  double timestep = 0.001;  // s
  std::string integrator = "euler";
  double impratio = 1;                   // MuJoCo's frictional-to-normal impedance ratio
  int noslip_iterations = 0;             // MuJoCo's no-slip solver passes (holds grasps without creep)
  std::array<double, 7> arm_kp{};        // N m / rad
  std::array<double, 7> arm_kv{};        // N m s / rad
  std::array<double, 7> arm_armature{};  // kg m^2
  double gripper_kp = 10000;             // N / m
  double gripper_kv = 40;                // N s / m (explicit: keep kv * dt / finger mass below 1)
  double gripper_force = 100;            // N, grip force limit
};

// Reads and validates config/sim.yaml; throws vpp_world::ConfigError.
SimOptions loadSimOptions(const std::string& yaml_path);

}  // namespace vpp_sim
