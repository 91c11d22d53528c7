// Helpers shared by the simulator's tests: the project's scene and a small damped
// least-squares IK on MuJoCo's Jacobian (test setup only; the product's IK lives in
// vpp_motion).
#pragma once

#include <Eigen/Dense>

#include "vpp_sim/harness_ik.h"
#include "vpp_sim/simulator.h"

namespace vpp_sim_test {

inline vpp_sim::SceneInputs projectScene() { return vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR); }

// The tests render through OSMesa (no EGL device on a CI machine).
constexpr vpp_sim::GlBackend kTestGl = vpp_sim::GlBackend::kOsmesa;

// Joint positions putting body `tool` at `target` with its z axis straight down and
// its x axis along `x_axis`, starting from `seed`.
inline vpp_sim::ArmVector toolDownIk(const mjModel* m, const Eigen::Vector3d& target,
                                     const Eigen::Vector3d& x_axis, vpp_sim::ArmVector seed) {
  Eigen::Isometry3d want = Eigen::Isometry3d::Identity();
  want.linear().col(0) = x_axis.normalized();
  want.linear().col(2) = -Eigen::Vector3d::UnitZ();
  want.linear().col(1) = want.linear().col(2).cross(want.linear().col(0));
  want.translation() = target;
  return vpp_sim::harnessIk(m, "tool", want, seed);
}

// A trajectory to `q` over `seconds`, one point, no velocities.
inline vpp_sim::JointTrajectory moveTo(const vpp_sim::ArmVector& q, double seconds) {
  vpp_sim::JointTrajectory t;
  t.joint_names = vpp_world::armJointNames();
  t.points.push_back(vpp_sim::TrajectoryPoint{std::vector<double>(q.begin(), q.end()), {}, seconds});
  return t;
}

// Steps until the current trajectory ends (or `max_seconds`), returns its state.
inline vpp_sim::TrajectoryStatus::State runTrajectory(vpp_sim::Simulator* sim, double max_seconds) {
  const int64_t end = sim->steps() + static_cast<int64_t>(max_seconds / sim->timestep());
  while (sim->steps() < end && sim->trajectoryStatus().state == vpp_sim::TrajectoryStatus::State::kActive) {
    sim->step();
  }
  return sim->trajectoryStatus().state;
}

inline void runFor(vpp_sim::Simulator* sim, double seconds) {
  const int64_t n = static_cast<int64_t>(std::llround(seconds / sim->timestep()));
  for (int64_t i = 0; i < n; ++i) sim->step();
}

}  // namespace vpp_sim_test
