#include "vpp_motion/time_parameterization.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

namespace vpp_motion {

namespace {

constexpr int kJoints = vpp_world::kArmJoints;
constexpr double kHoldDuration = 0.05;             // s: the trajectory of a path that does not move
const double kCorner = std::cos(45 * M_PI / 180);  // a sharper turn at a knot is a corner

// Peak |v| / vmax and |a| / amax of one Hermite segment, all joints.
void segmentRatios(const TimedPoint& p0, const TimedPoint& p1, const TimingLimits& lim, double* vr,
                   double* ar) {
  const double T = p1.t - p0.t;
  *vr = *ar = 0;
  for (int i = 0; i < kJoints; ++i) {
    const double dq = p1.q[i] - p0.q[i], v0 = p0.qd[i], v1 = p1.qd[i];
    // Acceleration is linear in t: its extremes are at the ends.
    const double a0 = (6 * dq - 4 * v0 * T - 2 * v1 * T) / (T * T);
    const double a1 = (-6 * dq + 2 * v0 * T + 4 * v1 * T) / (T * T);
    double vmax = std::max(std::abs(v0), std::abs(v1));
    const double jerk = (a1 - a0) / T;
    if (std::abs(jerk) > 1e-12) {
      const double ts = -a0 / jerk;
      if (ts > 0 && ts < T) vmax = std::max(vmax, std::abs(v0 + a0 * ts + 0.5 * jerk * ts * ts));
    }
    *vr = std::max(*vr, vmax / lim.velocity[i]);
    *ar = std::max(*ar, std::max(std::abs(a0), std::abs(a1)) / lim.acceleration[i]);
  }
}

// A first timing from a path-speed profile: the path parameter s (joint-space arc length)
// accelerates and brakes as fast as the tightest joint allows, limited at each knot by the
// joint velocities and by the turn of the path there; forward and backward passes. A joint's
// acceleration is q' s'' + q'' s'^2: where the path turns, its share q'' s'^2 is taken from
// what the joint has for s''. The spline turns over the segments beside the knot, with twice
// the turn over the shorter one at their ends.
std::vector<double> pathSpeedDurations(std::vector<TimedPoint>* pts_io, const TimingLimits& lim) {
  std::vector<TimedPoint>& pts = *pts_io;
  const size_t n = pts.size();
  using Joints = Eigen::Matrix<double, kJoints, 1>;
  std::vector<Joints> dir(n - 1);
  std::vector<double> ds(n - 1);
  for (size_t k = 0; k + 1 < n; ++k) {
    for (int i = 0; i < kJoints; ++i) dir[k][i] = pts[k + 1].q[i] - pts[k].q[i];
    ds[k] = dir[k].norm();
    dir[k] /= ds[k];
  }
  // A corner (where two motions meet) is passed at rest: a spline through it at any speed
  // swings wide of the path. Elsewhere |q''| at each knot (rad / rad^2).
  std::vector<bool> corner(n, false);
  std::vector<Joints> curve(n, Joints::Zero());
  for (size_t k = 1; k + 1 < n; ++k) {
    corner[k] = dir[k - 1].dot(dir[k]) < kCorner;
    if (!corner[k]) curve[k] = 2 * (dir[k] - dir[k - 1]).cwiseAbs() / std::min(ds[k - 1], ds[k]);
  }
  // The path acceleration segment k allows at path speed `speed`: what each joint has left
  // after the turns at its two knots.
  auto segmentAccel = [&](size_t k, double speed) {
    double a = 1e9;
    for (int i = 0; i < kJoints; ++i) {
      const double turn = std::max(curve[k][i], curve[k + 1][i]) * speed * speed;
      a = std::min(a, std::max(lim.acceleration[i] - turn, 0.0) / std::max(std::abs(dir[k][i]), 1e-9));
    }
    return a;
  };
  std::vector<double> vmax(n, 0.0);
  for (size_t k = 1; k + 1 < n; ++k) {
    double v = 1e9;
    for (int i = 0; i < kJoints; ++i) {
      const double d = std::max(std::abs(dir[k - 1][i]), std::abs(dir[k][i]));
      v = std::min(v, lim.velocity[i] / std::max(d, 1e-9));
      // Turning at the knot takes the joint's whole acceleration at this speed.
      if (curve[k][i] > 1e-12) v = std::min(v, std::sqrt(lim.acceleration[i] / curve[k][i]));
    }
    vmax[k] = corner[k] ? 0.0 : v;
  }
  // One step of a pass over segment k from speed s0: the acceleration allowed at the faster
  // end it reaches, found by one refinement (the turn's share grows with the speed).
  auto reach = [&](size_t k, double s0) {
    const double first = std::sqrt(s0 * s0 + 2 * segmentAccel(k, s0) * ds[k]);
    return std::sqrt(s0 * s0 + 2 * segmentAccel(k, first) * ds[k]);
  };
  std::vector<double> sdot = vmax;
  for (size_t k = 0; k + 1 < n; ++k) sdot[k + 1] = std::min(sdot[k + 1], reach(k, sdot[k]));
  for (size_t k = n - 1; k > 0; --k) sdot[k - 1] = std::min(sdot[k - 1], reach(k - 1, sdot[k]));
  std::vector<double> dur(n - 1);
  for (size_t k = 0; k + 1 < n; ++k) {
    const double v = sdot[k] + sdot[k + 1];
    // From rest to rest within one segment (no knot between): accelerate, then brake.
    dur[k] = v > 1e-9 ? 2 * ds[k] / v : 2 * std::sqrt(ds[k] / segmentAccel(k, 0));
    dur[k] = std::max(dur[k], 1e-4);
  }
  // Knot velocities along the mean of the neighbouring directions (exact on straight
  // stretches, where the Hermite segments then accelerate uniformly as planned).
  pts.front().t = 0;
  for (size_t k = 0; k < n; ++k) {
    if (k > 0) pts[k].t = pts[k - 1].t + dur[k - 1];
    const bool end = k == 0 || k + 1 == n;
    for (int i = 0; i < kJoints; ++i) pts[k].qd[i] = end ? 0.0 : 0.5 * sdot[k] * (dir[k - 1][i] + dir[k][i]);
  }
  return dur;
}

}  // namespace

TimingLimits timingLimits(const Kinematics& kin, double acceleration, double velocity_scale) {
  TimingLimits l;
  for (int i = 0; i < kJoints; ++i) {
    l.velocity[i] = kin.limits()[i].velocity * velocity_scale;
    l.acceleration[i] = acceleration;
  }
  return l;
}

namespace {

// The path resampled so no joint moves more than `max_step` between points, at least two
// pieces per segment (so every segment has a knot to pass at speed), repeats dropped.
std::vector<TimedPoint> densify(const std::vector<ArmVector>& path, double max_step) {
  std::vector<TimedPoint> pts;
  if (path.empty()) return pts;
  pts.push_back({path.front(), {}, 0});
  for (size_t k = 0; k + 1 < path.size(); ++k) {
    const int pieces =
        std::max(2, static_cast<int>(std::ceil(linfDistance(path[k], path[k + 1]) / max_step)));
    for (int s = 1; s <= pieces; ++s) {
      TimedPoint p;
      for (int i = 0; i < kJoints; ++i) p.q[i] = path[k][i] + (path[k + 1][i] - path[k][i]) * s / pieces;
      if (linfDistance(p.q, pts.back().q) > 1e-9) pts.push_back(p);
    }
  }
  return pts;
}

}  // namespace

double timeOptimalDuration(const std::vector<ArmVector>& path, const TimingLimits& lim, double max_step) {
  std::vector<TimedPoint> pts = densify(path, max_step);
  if (pts.size() < 2) return 0;
  double t = 0;
  for (double d : pathSpeedDurations(&pts, lim)) t += d;
  return t;
}

std::vector<TimedPoint> timeParameterize(const std::vector<ArmVector>& path, const TimingLimits& lim,
                                         double max_step) {
  std::vector<TimedPoint> pts = densify(path, max_step);
  if (pts.empty()) return pts;
  if (pts.size() == 1) {
    // Already there: a trajectory still needs an end, so it holds the start for a moment.
    TimedPoint hold = pts.front();
    hold.t = kHoldDuration;
    pts.push_back(hold);
    return pts;
  }
  pathSpeedDurations(&pts, lim);
  // What the profile could not foresee (turns inside the Hermite segments) is absorbed by
  // a uniform slow-down: scaling time by r divides velocities by r, accelerations by r^2.
  const TimingCheck c = checkTiming(pts, lim);
  const double r = std::max(c.velocity_ratio, std::sqrt(c.acceleration_ratio));
  if (r > 1) {
    for (auto& p : pts) {
      p.t *= r * (1 + 1e-9);
      for (double& v : p.qd) v /= r * (1 + 1e-9);
    }
  }
  return pts;
}

TimingCheck checkTiming(const std::vector<TimedPoint>& traj, const TimingLimits& lim) {
  TimingCheck c;
  for (size_t k = 0; k + 1 < traj.size(); ++k) {
    double vr, ar;
    segmentRatios(traj[k], traj[k + 1], lim, &vr, &ar);
    c.velocity_ratio = std::max(c.velocity_ratio, vr);
    c.acceleration_ratio = std::max(c.acceleration_ratio, ar);
  }
  return c;
}

ArmVector sampleTrajectory(const std::vector<TimedPoint>& traj, double t) {
  if (traj.empty()) return {};
  ArmVector q, qd;
  evaluateTrajectory(traj, t, &q, &qd);
  return q;
}

void evaluateTrajectory(const std::vector<TimedPoint>& traj, double t, ArmVector* q, ArmVector* qd) {
  qd->fill(0);
  if (t <= traj.front().t) {
    *q = traj.front().q;
    return;
  }
  if (t >= traj.back().t) {
    *q = traj.back().q;
    return;
  }
  const auto it =
      std::upper_bound(traj.begin(), traj.end(), t, [](double v, const TimedPoint& p) { return v < p.t; });
  const TimedPoint& p1 = *it;
  const TimedPoint& p0 = *(it - 1);
  const double T = p1.t - p0.t, s = (t - p0.t) / T;
  const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
  const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
  const double d00 = (6 * s * s - 6 * s) / T, d10 = 3 * s * s - 4 * s + 1;
  const double d01 = (-6 * s * s + 6 * s) / T, d11 = 3 * s * s - 2 * s;
  for (int i = 0; i < kJoints; ++i) {
    (*q)[i] = h00 * p0.q[i] + h10 * T * p0.qd[i] + h01 * p1.q[i] + h11 * T * p1.qd[i];
    (*qd)[i] = d00 * p0.q[i] + d10 * p0.qd[i] + d01 * p1.q[i] + d11 * p1.qd[i];
  }
}

}  // namespace vpp_motion
