#include "vpp_sim/trajectory.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>

namespace vpp_sim {
namespace {

constexpr int kN = vpp_world::kArmJoints;
constexpr double kLimitSlack = 1e-9;

Verdict reject(TrajectoryError code, const std::string& message) { return Verdict{code, message}; }

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), f, a, b, c);
  return buf;
}

}  // namespace

int controlMsgsErrorCode(TrajectoryError e) {
  switch (e) {
    case TrajectoryError::kNonIncreasingTimes:
    case TrajectoryError::kLimitViolation:
    case TrajectoryError::kStartTooFar:
      return static_cast<int>(TrajectoryError::kInvalidGoal);
    case TrajectoryError::kPreempted:
      return static_cast<int>(TrajectoryError::kOk);
    default:
      return static_cast<int>(e);
  }
}

std::string finerReason(TrajectoryError e) {
  switch (e) {
    case TrajectoryError::kNonIncreasingTimes:
      return "times not increasing";
    case TrajectoryError::kLimitViolation:
      return "limit violation";
    case TrajectoryError::kStartTooFar:
      return "start too far";
    case TrajectoryError::kPreempted:
      return "preempted";
    default:
      return "";
  }
}

TrackingTolerances TrackingTolerances::uniform(double path_position, double goal_position, double goal_time) {
  TrackingTolerances t;
  const double unchecked = std::numeric_limits<double>::infinity();
  t.path_position.fill(path_position);
  t.path_velocity.fill(unchecked);
  t.goal_position.fill(goal_position);
  t.goal_velocity.fill(unchecked);
  t.goal_time = goal_time;
  return t;
}

namespace {

// Applies one list of JointTolerance over `position` and `velocity` (arm order).
Verdict applyTolerances(const std::vector<JointToleranceSpec>& specs, const char* which,
                        const std::vector<vpp_world::JointLimit>& limits, ArmVector* position,
                        ArmVector* velocity) {
  const double unchecked = std::numeric_limits<double>::infinity();
  std::vector<bool> seen(limits.size(), false);
  for (const JointToleranceSpec& s : specs) {
    size_t j = 0;
    while (j < limits.size() && limits[j].name != s.name) ++j;
    if (j == limits.size())
      return reject(TrajectoryError::kInvalidJoints,
                    std::string(which) + " for unknown joint '" + s.name + "'");
    if (seen[j])
      return reject(TrajectoryError::kInvalidJoints,
                    std::string(which) + " for joint '" + s.name + "' twice");
    seen[j] = true;
    if (!std::isfinite(s.position) || !std::isfinite(s.velocity) || !std::isfinite(s.acceleration))
      return reject(TrajectoryError::kInvalidGoal,
                    std::string(which) + " of '" + s.name + "' holds NaN or infinity");
    if (s.position != 0) (*position)[j] = s.position < 0 ? unchecked : s.position;
    if (s.velocity != 0) (*velocity)[j] = s.velocity < 0 ? unchecked : s.velocity;
  }
  return Verdict{};
}

}  // namespace

Verdict resolveTolerances(const std::vector<JointToleranceSpec>& path,
                          const std::vector<JointToleranceSpec>& goal, double goal_time,
                          const std::vector<vpp_world::JointLimit>& limits,
                          const TrackingTolerances& defaults, TrackingTolerances* out) {
  *out = defaults;
  if (!std::isfinite(goal_time) || goal_time < 0)
    return reject(TrajectoryError::kInvalidGoal,
                  fmt("goal_time_tolerance %.3f s must be zero or positive", goal_time));
  if (goal_time > 0) out->goal_time = goal_time;
  const Verdict p = applyTolerances(path, "path_tolerance", limits, &out->path_position, &out->path_velocity);
  if (!p.ok()) return p;
  return applyTolerances(goal, "goal_tolerance", limits, &out->goal_position, &out->goal_velocity);
}

Verdict scheduleTrajectory(double stamp, double now, JointTrajectory* trajectory, double* delay) {
  *delay = 0;
  if (!std::isfinite(stamp) || stamp <= 0) return Verdict{};
  if (stamp > now) {
    *delay = stamp - now;
    return Verdict{};
  }
  const double late = now - stamp;
  std::vector<TrajectoryPoint> ahead;
  for (TrajectoryPoint p : trajectory->points) {
    if (p.time_from_start <= late) continue;
    p.time_from_start -= late;
    ahead.push_back(std::move(p));
  }
  if (ahead.empty() && !trajectory->points.empty()) {
    return reject(TrajectoryError::kOldHeaderTimestamp,
                  fmt("the trajectory ended %.3f s ago (stamped %.3f s, received at %.3f s)",
                      late - trajectory->points.back().time_from_start, stamp, now));
  }
  trajectory->points = std::move(ahead);
  return Verdict{};
}

void ArmTrajectory::start(const ArmVector& q, const ArmVector& qd) {
  knots_.clear();
  knots_.push_back(Knot{0.0, q, qd});
  hermite_ = true;
}

void ArmTrajectory::addPoint(double t, const ArmVector& q, const ArmVector* qd) {
  if (!qd) hermite_ = false;
  knots_.push_back(Knot{t, q, qd ? *qd : ArmVector{}});
}

void ArmTrajectory::sample(double t, ArmVector* q, ArmVector* qd, ArmVector* qdd) const {
  if (qdd) *qdd = ArmVector{};
  if (t >= duration()) {
    *q = knots_.back().q;
    *qd = hermite_ ? knots_.back().qd : ArmVector{};
    return;
  }
  t = std::max(t, 0.0);
  size_t i = 1;
  while (knots_[i].t <= t) ++i;
  const Knot& a = knots_[i - 1];
  const Knot& b = knots_[i];
  const double h = b.t - a.t;
  const double s = (t - a.t) / h;
  for (int j = 0; j < kN; ++j) {
    if (!hermite_) {
      (*q)[j] = a.q[j] + s * (b.q[j] - a.q[j]);
      (*qd)[j] = (b.q[j] - a.q[j]) / h;
      continue;
    }
    const double s2 = s * s, s3 = s2 * s;
    const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
    (*q)[j] = h00 * a.q[j] + h10 * h * a.qd[j] + h01 * b.q[j] + h11 * h * b.qd[j];
    const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
    (*qd)[j] = (d00 * a.q[j] + d01 * b.q[j]) / h + d10 * a.qd[j] + d11 * b.qd[j];
    if (!qdd) continue;
    const double e00 = 12 * s - 6, e10 = 6 * s - 4, e01 = 6 - 12 * s, e11 = 6 * s - 2;
    (*qdd)[j] = ((e00 * a.q[j] + e01 * b.q[j]) / h + e10 * a.qd[j] + e11 * b.qd[j]) / h;
  }
}

ArmVector ArmTrajectory::peakAccelerations() const {
  ArmVector peak{};
  if (!hermite_) return peak;
  for (size_t i = 1; i < knots_.size(); ++i) {
    const Knot& a = knots_[i - 1];
    const Knot& b = knots_[i];
    const double h = b.t - a.t;
    for (int j = 0; j < kN; ++j) {
      // q'' at s = 0 and s = 1 of the cubic Hermite segment.
      const double dq = (b.q[j] - a.q[j]) / (h * h);
      const double at0 = 6 * dq - (4 * a.qd[j] + 2 * b.qd[j]) / h;
      const double at1 = -6 * dq + (2 * a.qd[j] + 4 * b.qd[j]) / h;
      peak[j] = std::max(peak[j], std::max(std::abs(at0), std::abs(at1)));
    }
  }
  return peak;
}

namespace {

// Column of each arm joint (arm order) in the trajectory: exactly the arm's joints, each
// once, in any order.
Verdict mapJointColumns(const JointTrajectory& in, const std::vector<vpp_world::JointLimit>& limits,
                        std::vector<int>* column_of) {
  std::map<std::string, int> index;
  for (int j = 0; j < kN; ++j) index[limits[j].name] = j;
  column_of->assign(kN, -1);
  for (size_t c = 0; c < in.joint_names.size(); ++c) {
    const auto it = index.find(in.joint_names[c]);
    if (it == index.end()) {
      return reject(TrajectoryError::kInvalidJoints, "unknown joint '" + in.joint_names[c] + "'");
    }
    if ((*column_of)[it->second] >= 0) {
      return reject(TrajectoryError::kInvalidJoints, "joint '" + in.joint_names[c] + "' appears twice");
    }
    (*column_of)[it->second] = static_cast<int>(c);
  }
  for (int j = 0; j < kN; ++j) {
    if ((*column_of)[j] < 0)
      return reject(TrajectoryError::kInvalidJoints, "joint '" + limits[j].name + "' is missing");
  }
  return Verdict{};
}

// Every point has one position (and none or one velocity) per joint, all finite.
Verdict checkShapes(const JointTrajectory& in) {
  const size_t n = in.joint_names.size();
  for (size_t p = 0; p < in.points.size(); ++p) {
    const TrajectoryPoint& pt = in.points[p];
    if (pt.positions.size() != n) {
      return reject(TrajectoryError::kInvalidGoal,
                    fmt("point %.0f has %.0f positions for %.0f joints", p, pt.positions.size(), n));
    }
    if (!pt.velocities.empty() && pt.velocities.size() != n) {
      return reject(TrajectoryError::kInvalidGoal,
                    fmt("point %.0f has %.0f velocities for %.0f joints", p, pt.velocities.size(), n));
    }
    if (!pt.velocities.empty() != !in.points[0].velocities.empty()) {
      return reject(TrajectoryError::kInvalidGoal, "either every point or none carries velocities");
    }
    bool finite = std::isfinite(pt.time_from_start);
    for (double v : pt.positions) finite = finite && std::isfinite(v);
    for (double v : pt.velocities) finite = finite && std::isfinite(v);
    if (!finite) return reject(TrajectoryError::kInvalidGoal, fmt("point %.0f holds NaN or infinity", p));
  }
  return Verdict{};
}

Verdict checkTimesIncrease(const JointTrajectory& in) {
  double previous = 0;
  for (size_t p = 0; p < in.points.size(); ++p) {
    const double t = in.points[p].time_from_start;
    if (t < 0 || (p > 0 && t <= previous)) {
      return reject(
          TrajectoryError::kNonIncreasingTimes,
          fmt("time_from_start must increase strictly: point %.0f at %.6f s after %.6f s", p, t, previous));
    }
    previous = t;
  }
  return Verdict{};
}

// Positions and velocities within the limits, and the speed each segment needs (from the
// current positions to the first point) within the velocity limits. The slack on speed is
// relative only: an absolute one would let a segment far shorter than a step move at any
// speed.
Verdict checkLimitsAndSpeeds(const JointTrajectory& in, const std::vector<vpp_world::JointLimit>& limits,
                             const std::vector<int>& column_of, const ArmVector& current_q,
                             double start_tolerance) {
  ArmVector last = current_q;
  double last_t = 0;
  for (size_t p = 0; p < in.points.size(); ++p) {
    const TrajectoryPoint& pt = in.points[p];
    for (int j = 0; j < kN; ++j) {
      const double q = pt.positions[column_of[j]];
      const auto& l = limits[j];
      if (q < l.lower - kLimitSlack || q > l.upper + kLimitSlack) {
        return reject(TrajectoryError::kLimitViolation,
                      l.name + fmt(" position %.6f at point %.0f is outside [%.6f, ", q, p, l.lower) +
                          fmt("%.6f]", l.upper));
      }
      if (!pt.velocities.empty() && std::abs(pt.velocities[column_of[j]]) > l.velocity + kLimitSlack) {
        return reject(TrajectoryError::kLimitViolation,
                      l.name + fmt(" velocity %.6f at point %.0f exceeds %.6f rad/s",
                                   pt.velocities[column_of[j]], p, l.velocity));
      }
      const double dt = pt.time_from_start - last_t;
      const double dq = std::abs(q - last[j]);
      if (p == 0 && dt <= 0) {
        if (dq > start_tolerance) {
          return reject(TrajectoryError::kStartTooFar,
                        l.name + fmt(" starts %.6f rad from its current position (tolerance %.6f) at time 0",
                                     dq, start_tolerance));
        }
      } else if (dq > l.velocity * dt * (1 + 1e-6)) {
        const TrajectoryError code =
            p == 0 ? TrajectoryError::kStartTooFar : TrajectoryError::kLimitViolation;
        return reject(code, l.name +
                                fmt(" must move %.6f rad in %.6f s, beyond %.6f rad/s", dq, dt, l.velocity) +
                                (p == 0 ? " from the current state" : fmt(" before point %.0f", p)));
      }
    }
    for (int j = 0; j < kN; ++j) last[j] = pt.positions[column_of[j]];
    last_t = pt.time_from_start;
  }
  return Verdict{};
}

// The spline leaves the arm's setpoint, not a point at time 0 (within start_tolerance of
// it): its first segment must be within the velocity limits from there too.
Verdict checkFirstSegmentFromSetpoint(const JointTrajectory& in,
                                      const std::vector<vpp_world::JointLimit>& limits,
                                      const std::vector<int>& column_of, const ArmVector& start_q) {
  if (in.points[0].time_from_start > 0 || in.points.size() < 2) return Verdict{};
  const TrajectoryPoint& pt = in.points[1];
  for (int j = 0; j < kN; ++j) {
    const double dq = std::abs(pt.positions[column_of[j]] - start_q[j]);
    if (dq > limits[j].velocity * pt.time_from_start * (1 + 1e-6)) {
      return reject(
          TrajectoryError::kStartTooFar,
          limits[j].name + fmt(" must move %.6f rad from the arm's setpoint in %.6f s, beyond %.6f rad/s", dq,
                               pt.time_from_start, limits[j].velocity));
    }
  }
  return Verdict{};
}

// The spline from (start_q, start_qd) through the points after time 0. A single point at
// time 0 (within start_tolerance) is gone to within the velocity limits, then held.
void buildSpline(const JointTrajectory& in, const std::vector<vpp_world::JointLimit>& limits,
                 const std::vector<int>& column_of, const ArmVector& start_q, const ArmVector& start_qd,
                 ArmTrajectory* out) {
  out->start(start_q, start_qd);
  for (const TrajectoryPoint& pt : in.points) {
    ArmVector q, qd;
    for (int j = 0; j < kN; ++j) {
      q[j] = pt.positions[column_of[j]];
      qd[j] = pt.velocities.empty() ? 0 : pt.velocities[column_of[j]];
    }
    if (pt.time_from_start <= 0) continue;  // a point at time 0 is the start itself
    out->addPoint(pt.time_from_start, q, pt.velocities.empty() ? nullptr : &qd);
  }
  if (out->duration() > 0) return;
  ArmVector q;
  double t = 1e-3;
  for (int j = 0; j < kN; ++j) {
    q[j] = in.points[0].positions[column_of[j]];
    t = std::max(t, std::abs(q[j] - start_q[j]) / limits[j].velocity);
  }
  out->addPoint(t, q, nullptr);
}

// The spline the client gave, within max_acceleration: from its point at time 0 when it
// has one (the joint between the arm's state and that point is within start_tolerance, and
// a planner's start is the measured state, a tracking error away from the setpoint), else
// from the arm's state, which its first segment then leaves.
Verdict checkAcceleration(const JointTrajectory& in, const std::vector<vpp_world::JointLimit>& limits,
                          const std::vector<int>& column_of, double max_acceleration,
                          const ArmTrajectory& built) {
  if (max_acceleration <= 0) return Verdict{};
  ArmTrajectory given = built;
  const TrajectoryPoint& first = in.points[0];
  if (first.time_from_start <= 0 && !first.velocities.empty() && in.points.size() > 1) {
    ArmVector q, qd;
    for (int j = 0; j < kN; ++j) {
      q[j] = first.positions[column_of[j]];
      qd[j] = first.velocities[column_of[j]];
    }
    given.start(q, qd);
    for (size_t p = 1; p < in.points.size(); ++p) {
      for (int j = 0; j < kN; ++j) {
        q[j] = in.points[p].positions[column_of[j]];
        qd[j] = in.points[p].velocities[column_of[j]];
      }
      given.addPoint(in.points[p].time_from_start, q, &qd);
    }
  }
  const ArmVector peak = given.peakAccelerations();
  for (int j = 0; j < kN; ++j) {
    if (peak[j] > max_acceleration * (1 + 1e-6)) {
      return reject(TrajectoryError::kLimitViolation,
                    limits[j].name + fmt(" would accelerate at %.3f rad/s^2, beyond the %.3f allowed",
                                         peak[j], max_acceleration));
    }
  }
  return Verdict{};
}

}  // namespace

Verdict validateTrajectory(const JointTrajectory& in, const std::vector<vpp_world::JointLimit>& limits,
                           const ArmVector& current_q, const ArmVector& start_q, const ArmVector& start_qd,
                           const ValidationOptions& options, ArmTrajectory* out) {
  if (limits.size() != static_cast<size_t>(kN))
    return reject(TrajectoryError::kInvalidGoal, "limits for 7 joints needed");
  if (in.points.empty()) return reject(TrajectoryError::kInvalidGoal, "the trajectory has no points");
  std::vector<int> column_of;
  for (const auto& check : std::initializer_list<std::function<Verdict()>>{
           [&] { return mapJointColumns(in, limits, &column_of); }, [&] { return checkShapes(in); },
           [&] { return checkTimesIncrease(in); },
           [&] { return checkLimitsAndSpeeds(in, limits, column_of, current_q, options.start_tolerance); },
           [&] { return checkFirstSegmentFromSetpoint(in, limits, column_of, start_q); }}) {
    const Verdict v = check();
    if (!v.ok()) return v;
  }
  buildSpline(in, limits, column_of, start_q, start_qd, out);
  return checkAcceleration(in, limits, column_of, options.max_acceleration, *out);
}

}  // namespace vpp_sim
