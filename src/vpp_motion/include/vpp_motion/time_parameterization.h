// Timing a joint-space path within velocity and acceleration limits. The path is
// resampled densely, then each segment gets a duration and each waypoint a velocity such
// that the cubic Hermite spline through them (what the simulator's trajectory follower
// plays) respects both limits everywhere; durations only grow from the velocity-limited
// minimum, so the result is close to time-optimal along the dense path.
#pragma once

#include <vector>

#include "vpp_motion/kinematics.h"

namespace vpp_motion {

struct TimingLimits {
  ArmVector velocity{};      // rad/s (the URDF's)
  ArmVector acceleration{};  // rad/s^2 (a parameter: the URDF has none)
};

TimingLimits timingLimits(const Kinematics& kin, double acceleration, double velocity_scale = 1.0);

struct TimedPoint {
  ArmVector q{}, qd{};
  double t = 0;  // s from the start
};

// Starts and ends at rest. `max_step`: largest joint motion (rad) between samples. A path
// that does not move gives two points 0.05 s apart, so the trajectory still has an end.
std::vector<TimedPoint> timeParameterize(const std::vector<ArmVector>& path, const TimingLimits& limits,
                                         double max_step = 0.05);

// The time-optimal rest-to-rest traversal of the path (s) under the limits: the path-speed
// profile timeParameterize starts from (forward and backward passes at each joint's
// acceleration limit, capped at each knot by the joint velocities and the path's turn)
// before the Hermite spline's slow-down. The bound a trajectory along this path can reach.
double timeOptimalDuration(const std::vector<ArmVector>& path, const TimingLimits& limits,
                           double max_step = 0.05);

// The largest |velocity| / limit and |acceleration| / limit over the Hermite spline.
struct TimingCheck {
  double velocity_ratio = 0, acceleration_ratio = 0;
};
TimingCheck checkTiming(const std::vector<TimedPoint>& traj, const TimingLimits& limits);

// Position on the spline at time t (clamped to the ends).
ArmVector sampleTrajectory(const std::vector<TimedPoint>& traj, double t);
// Position and velocity on the spline at time t (at rest beyond its ends).
void evaluateTrajectory(const std::vector<TimedPoint>& traj, double t, ArmVector* q, ArmVector* qd);

}  // namespace vpp_motion
