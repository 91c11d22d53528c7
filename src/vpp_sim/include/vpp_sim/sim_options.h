// config/sim.yaml, all of it: the MuJoCo model's physics and actuators (its top-level keys),
// the joint controller (`controller`) and the safety limits (`safety`). Joint limits,
// efforts and geometry are not here: they come from the URDF.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "vpp_sim/trajectory.h"
#include "vpp_world/gripper_rating.h"

namespace vpp_sim {

// The simulated arm's and gripper's controller, between the commands and the physics.
struct ControllerOptions {
  ArmVector initial_arm{};                                   // rad
  double initial_gripper_width = vpp_world::kGripperStroke;  // m
  double velocity_timeout = 0.1;                             // s without a velocity command: hold
  double path_tolerance = 0.1;                               // rad of tracking error that aborts a trajectory
  double goal_tolerance = 0.002;                             // rad at the end of a trajectory
  double goal_time = 1.0;                                    // s after the last point to reach goal_tolerance
  double gripper_speed = 0.1;                                // m/s of opening change (2F-85: 0.02 to 0.15)
  double start_tolerance = 0.02;                             // rad: a first point at time 0 this close
  double stop_acceleration = 8.0;  // rad/s^2: a cancelled trajectory's setpoint brakes to rest at this
};

// Enforced before any arm command reaches the physics (with the URDF's position and velocity
// limits): trajectories accelerating faster or taking the flange or the tool point out of the
// box are refused; velocity commands are slewed at max_acceleration and stopped at the walls.
struct SafetyOptions {
  double max_acceleration = 10;                     // rad/s^2, every arm joint
  Eigen::Vector3d workspace_min{-0.5, -1.0, 0.01};  // m, world
  Eigen::Vector3d workspace_max{1.1, 1.0, 1.5};     // m, world
};

// How far the simulated camera sits from the URDF's nominal mount, in the nominal optical
// frame: the truth a hand-eye calibration must find. Only the renderer's camera moves; the
// URDF (and so perception, motion and task) keeps the nominal mount.
struct CameraMountError {
  Eigen::Vector3d translation_mm{0, 0, 0};
  Eigen::Vector3d rotation_deg{0, 0, 0};  // roll, pitch, yaw about the optical x, y, z
  bool zero() const { return translation_mm.isZero() && rotation_deg.isZero(); }
  // nominal optical frame -> true optical frame
  Eigen::Isometry3d transform() const;
};
// "tx ty tz roll pitch yaw" (mm, deg); throws std::invalid_argument otherwise.
CameraMountError parseCameraMountError(const std::string& six_numbers);

struct SimOptions {
  double timestep = 0.001;  // s
  std::string integrator = "euler";
  double impratio = 1;        // MuJoCo's frictional-to-normal impedance ratio
  int noslip_iterations = 0;  // MuJoCo's no-slip solver passes (holds grasps without creep)
  bool part_multiccd =
      true;  // multi-point convex collisions while parts are out (their meshes and cylinders)
  std::array<double, 7> arm_kp{};        // N m / rad
  std::array<double, 7> arm_kv{};        // N m s / rad
  std::array<double, 7> arm_armature{};  // kg m^2
  double gripper_kp = 10000;             // N / m
  double gripper_kv = 40;                // N s / m (explicit: keep kv * dt / finger mass below 1)
  double gripper_force = 100;            // N, grip force limit
  ControllerOptions controller;
  SafetyOptions safety;
  CameraMountError camera_mount_error;

  // The trajectory checks these options ask for.
  ValidationOptions validation() const {
    ValidationOptions v;
    v.start_tolerance = controller.start_tolerance;
    v.max_acceleration = safety.max_acceleration;
    return v;
  }
};

// Reads and validates config/sim.yaml; throws vpp_world::ConfigError naming the key at fault.
SimOptions loadSimOptions(const std::string& yaml_path);

}  // namespace vpp_sim
