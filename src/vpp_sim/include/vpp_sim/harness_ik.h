// A small damped least-squares IK on MuJoCo's Jacobian, for test and benchmark harnesses
// that need the arm somewhere (a pre-grasp, a tilted camera). The product's IK, with
// joint limits, restarts and collision checks, is vpp_motion's.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include "vpp_sim/trajectory.h"

namespace vpp_sim {

// Joint positions putting body `body` at pose `target` (world), from `seed`; `converged`
// tells whether the pose was reached within 1e-9 (position m + orientation rad).
ArmVector harnessIk(const mjModel* m, const char* body, const Eigen::Isometry3d& target, ArmVector seed,
                    bool* converged = nullptr);

}  // namespace vpp_sim
