// Helpers shared by the simulator's tests: the project's scene and a small damped
// least-squares IK on MuJoCo's Jacobian (test setup only; the product's IK lives in
// vpp_motion).
#pragma once

#include <Eigen/Dense>

#include "vpp_sim/simulator.h"

namespace vpp_sim_test {

inline vpp_sim::SceneInputs projectScene() { return vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR); }

inline vpp_sim::SimulatorOptions projectOptions() {
  vpp_sim::SimulatorOptions o = vpp_sim::loadSimulatorOptions(VPP_CONFIG_DIR "/sim.yaml");
  o.gl_backend = vpp_sim::GlBackend::kOsmesa;
  return o;
}

// Joint positions putting body `tool` at `target` with its z axis straight down and
// its x axis along `x_axis`, starting from `seed`; uses a scratch mjData.
inline vpp_sim::ArmVector toolDownIk(const mjModel* m, const Eigen::Vector3d& target,
                                     const Eigen::Vector3d& x_axis, vpp_sim::ArmVector seed) {
  mjData* d = mj_makeData(m);
  const int tool = mj_name2id(m, mjOBJ_BODY, "tool");
  Eigen::Matrix3d want;
  want.col(0) = x_axis.normalized();
  want.col(2) = -Eigen::Vector3d::UnitZ();
  want.col(1) = want.col(2).cross(want.col(0));
  std::vector<double> jacp(3 * m->nv), jacr(3 * m->nv);
  for (int it = 0; it < 200; ++it) {
    vpp_sim::setArmPositions(m, d, std::vector<double>(seed.begin(), seed.end()));
    mj_kinematics(m, d);
    mj_comPos(m, d);
    const Eigen::Isometry3d t = vpp_sim::bodyPose(m, d, tool);
    Eigen::Matrix<double, 6, 1> err;
    err.head<3>() = target - t.translation();
    const Eigen::AngleAxisd aa(want * t.linear().transpose());
    err.tail<3>() = aa.angle() * aa.axis();
    if (err.norm() < 1e-10) break;
    mj_jacBody(m, d, jacp.data(), jacr.data(), tool);
    Eigen::Matrix<double, 6, 7> j;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 7; ++c) {
        const int dof = m->jnt_dofadr[vpp_sim::jointId(m, vpp_sim::armJointName(c))];
        j(r, c) = jacp[r * m->nv + dof];
        j(r + 3, c) = jacr[r * m->nv + dof];
      }
    }
    const Eigen::Matrix<double, 7, 1> dq =
        j.transpose() *
        (j * j.transpose() + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(err);
    for (int c = 0; c < 7; ++c) seed[c] += dq[c];
  }
  mj_deleteData(d);
  return seed;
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
