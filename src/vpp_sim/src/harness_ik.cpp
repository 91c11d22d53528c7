#include "vpp_sim/harness_ik.h"

#include <Eigen/Dense>
#include <vector>

#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/mujoco_model.h"

namespace vpp_sim {

ArmVector harnessIk(const mjModel* m, const char* body, const Eigen::Isometry3d& target, ArmVector seed,
                    bool* converged) {
  DataPtr d = makeData(m);
  const int b = bodyId(m, body);
  int dof[7];
  for (int c = 0; c < 7; ++c) dof[c] = m->jnt_dofadr[jointId(m, armJointName(c))];
  std::vector<double> jacp(3 * m->nv), jacr(3 * m->nv);
  bool ok = false;
  for (int it = 0; it < 300 && !ok; ++it) {
    setArmPositions(m, d.get(), std::vector<double>(seed.begin(), seed.end()));
    mj_kinematics(m, d.get());
    mj_comPos(m, d.get());
    const Eigen::Isometry3d t = bodyPose(m, d.get(), b);
    Eigen::Matrix<double, 6, 1> err;
    err.head<3>() = target.translation() - t.translation();
    const Eigen::AngleAxisd aa(target.linear() * t.linear().transpose());
    err.tail<3>() = aa.angle() * aa.axis();
    if (err.norm() < 1e-9) {
      ok = true;
      break;
    }
    mj_jacBody(m, d.get(), jacp.data(), jacr.data(), b);
    Eigen::Matrix<double, 6, 7> j;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 7; ++c) {
        j(r, c) = jacp[r * m->nv + dof[c]];
        j(r + 3, c) = jacr[r * m->nv + dof[c]];
      }
    }
    const Eigen::Matrix<double, 7, 1> dq =
        j.transpose() *
        (j * j.transpose() + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity()).ldlt().solve(err);
    for (int c = 0; c < 7; ++c) seed[c] += dq[c];
  }
  if (converged) *converged = ok;
  return seed;
}

}  // namespace vpp_sim
