// Joint trajectories for the arm: validation against the URDF's limits, tolerances and
// scheduled starts with joint_trajectory_controller's semantics, and sampling in time.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "vpp_world/robot_limits.h"

namespace vpp_sim {

using ArmVector = std::array<double, vpp_world::kArmJoints>;

// Why a command was refused or a trajectory ended. The first six are
// control_msgs/FollowJointTrajectoryResult's codes; the rest are finer reasons, reported
// on the action as INVALID_GOAL (see controlMsgsErrorCode) with the reason in the text.
enum class TrajectoryError {
  kOk = 0,
  kInvalidGoal = -1,
  kInvalidJoints = -2,
  kOldHeaderTimestamp = -3,
  kPathTolerance = -4,
  kGoalTolerance = -5,
  kNonIncreasingTimes = -10,
  kLimitViolation = -11,
  kStartTooFar = -12,
  kPreempted = -13,
};

struct Verdict {
  TrajectoryError code = TrajectoryError::kOk;
  std::string message;
  bool ok() const { return code == TrajectoryError::kOk; }
};

// The error code a control_msgs client sees: kNonIncreasingTimes, kLimitViolation and
// kStartTooFar are INVALID_GOAL; kPreempted is SUCCESSFUL (the goal's state, canceled,
// says what happened, as in joint_trajectory_controller).
int controlMsgsErrorCode(TrajectoryError e);
// A short name of the finer reason ("limit violation", ...), empty for the standard codes.
std::string finerReason(TrajectoryError e);

struct TrajectoryPoint {
  std::vector<double> positions;
  std::vector<double> velocities;  // empty, or one per joint
  double time_from_start = 0;      // s
};

// As received: joints in any order.
struct JointTrajectory {
  std::vector<std::string> joint_names;
  std::vector<TrajectoryPoint> points;
};

// Limits of the tracking error, per arm joint (arm order); +infinity: unchecked.
struct TrackingTolerances {
  ArmVector path_position{}, path_velocity{};  // rad, rad/s while the trajectory runs
  ArmVector goal_position{}, goal_velocity{};  // rad, rad/s at its end
  double goal_time = 0;                        // s after the last point to meet the goal's
  // The same tolerance for every joint (+infinity for a velocity means unchecked).
  static TrackingTolerances uniform(double path_position, double goal_position, double goal_time);
};

// One joint's tolerance as control_msgs/JointTolerance gives it: 0 keeps the default,
// a negative value turns the check off. Accelerations are not checked.
struct JointToleranceSpec {
  std::string name;
  double position = 0, velocity = 0, acceleration = 0;
};

// A goal's tolerances over `defaults`: goal_time 0 keeps the default. Unknown or repeated
// joint names -> kInvalidJoints; NaN or a negative goal_time -> kInvalidGoal.
Verdict resolveTolerances(const std::vector<JointToleranceSpec>& path,
                          const std::vector<JointToleranceSpec>& goal, double goal_time,
                          const std::vector<vpp_world::JointLimit>& limits,
                          const TrackingTolerances& defaults, TrackingTolerances* out);

// A trajectory stamped `stamp` (s; 0: start on receipt) received at `now`, as
// joint_trajectory_controller takes it: a start in the future waits (`delay` > 0); points
// already past are dropped and the rest timed from now. Nothing left in the future ->
// kOldHeaderTimestamp.
Verdict scheduleTrajectory(double stamp, double now, JointTrajectory* trajectory, double* delay);

struct ValidationOptions {
  // A first point at time 0 must be this close to the current positions (rad).
  double start_tolerance = 0.02;
  // rad/s^2, every joint: a trajectory with velocities whose spline accelerates faster
  // anywhere is refused (0: unchecked); the spline is the client's, from its point at
  // time 0 when it has one (the step from the arm's setpoint to that point is within
  // start_tolerance and not checked). Position-only trajectories are linear, with
  // velocity steps at their knots, and are checked for velocity only.
  double max_acceleration = 0;
};

// A validated trajectory in arm joint order, times from its start. Between points it is
// a cubic Hermite spline when the points carry velocities, linear otherwise; the first
// segment starts from the state given to start().
class ArmTrajectory {
 public:
  void start(const ArmVector& q, const ArmVector& qd);
  void addPoint(double t, const ArmVector& q, const ArmVector* qd);
  double duration() const { return knots_.empty() ? 0 : knots_.back().t; }
  // Position and velocity at t, and (when asked) the acceleration: zero past the end and on
  // a linear trajectory.
  void sample(double t, ArmVector* q, ArmVector* qd, ArmVector* qdd = nullptr) const;
  const ArmVector& finalPositions() const { return knots_.back().q; }
  bool hermite() const { return hermite_; }
  // The largest |acceleration| of each joint over the whole spline (a cubic's is linear
  // in time, so the largest is at a segment's end); zeros for a linear trajectory.
  ArmVector peakAccelerations() const;

 private:
  struct Knot {
    double t;
    ArmVector q, qd;
  };
  std::vector<Knot> knots_;
  bool hermite_ = true;
};

// Checks `in` against the limits (arm order) and the current positions; on success
// fills `out` starting from (start_q, start_qd). The first failing rule decides the
// code: malformed (sizes, NaN, no points) -> kInvalidGoal; unknown, missing or repeated
// joints -> kInvalidJoints; times not strictly increasing -> kNonIncreasingTimes;
// positions or velocities beyond the limits -> kLimitViolation; a first point that
// cannot be reached from the current positions within the velocity limits (or at
// time 0 further than start_tolerance) -> kStartTooFar; a spline accelerating beyond
// max_acceleration -> kLimitViolation.
Verdict validateTrajectory(const JointTrajectory& in, const std::vector<vpp_world::JointLimit>& limits,
                           const ArmVector& current_q, const ArmVector& start_q, const ArmVector& start_qd,
                           const ValidationOptions& options, ArmTrajectory* out);

}  // namespace vpp_sim
