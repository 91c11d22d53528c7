// Which of a face's four grasps to use, chosen for the place as much as for the pick: the
// cube looks the same under quarter turns about the grasped face's normal, but the wrist
// does not, and a grasp that leaves A7 near its limit at the place can break the straight
// put-down ("no IK within the limits at 95% of the line").
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "vpp_motion/collision_model.h"
#include "vpp_motion/kinematics.h"
#include "vpp_task/grasp.h"
#include "vpp_task/outcome.h"

namespace vpp_task {

// Where the task puts the object down: the tool over the target, and `above` higher.
struct PlaceGeometry {
  Eigen::Vector3d target = Eigen::Vector3d::Zero();  // the object's centre, world (m)
  double yaw = 0;                                    // of the grasped face's x axis (rad)
  double tool_offset = 0;  // m the tool stays back from the grasp pose (grasp depth + clearance)
  double above = 0.10;     // m: the straight put-down's length
};

// Joint configurations joined by a straight tool line that stays on one IK branch, as the
// motion node's Cartesian planner follows it from `from`.
struct LineConfigs {
  bool ok = false;
  vpp_motion::ArmVector from{}, to{};
  double limit_margin = 0;  // rad: the least distance of any joint to its limits on the line
};

// IK at `to_pose` (seeded from `seed`), then at `from_pose` from there, then the line
// between them in 1 cm steps each seeded from the last (no restarts, no jumps > 0.2 rad).
LineConfigs straightLineConfigs(const vpp_motion::Kinematics& tool, const Eigen::Isometry3d& from_pose,
                                const Eigen::Isometry3d& to_pose, const vpp_motion::ArmVector& seed);

// The arm backing off from `pose` (where it is at `at`) along the approach, 1 cm at a time
// and the rest to `distance`, each step's IK seeded from the last (one branch, no jumps > 0.2 rad):
// (distance back, joints) from (0, at), as far as that goes.
std::vector<std::pair<double, vpp_motion::ArmVector>> backingOff(const vpp_motion::Kinematics& tool,
                                                                 const Eigen::Isometry3d& pose,
                                                                 const vpp_motion::ArmVector& at,
                                                                 double distance);

struct GraspChoice {
  bool ok = false;                                          // some grasp reaches both the pick and the place
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();  // tool pose at the pick (world)
  LineConfigs place;                                        // the put-down with that grasp
  double pick_margin = 0;                                   // rad: least joint-limit distance at the pick
  double score = 0;        // pick and put-down margins, each capped at 0.3 rad, summed
  double transit_s = 0;    // jointTravelTime from the seed to the pick, to the pre-place, and back
  int blocked = 0;         // grasps reaching pick and place left out: too near a neighbour or fixture
  std::string blocked_by;  // the closest pair of the last one left out
  Blocker blocked_kind = Blocker::kNone;  // and what it was too near
  double tilt = 0;                        // rad: the approach tilted about the closing axis (tiltedGrasp)
  // The arm at the pick (the grasp backed off grasp_offset); other_branch: not on the IK
  // branch nearest the seed, whose approach a link of the arm would not keep clear of the
  // scene. The approach is clear on this one: the pre-grasp is reached on it.
  vpp_motion::ArmVector pick_q{};
  bool other_branch = false;
};

// Obstacles a grasp keeps `clearance` (m) from: the cubes beside the one picked and those
// put down, the fixtures near the pick, the whole scene. `to_pregrasp`: checked on the
// approach from FingerCheck's pre-grasp, not only on its last `approach`.
struct ObstacleSet {
  std::vector<vpp_motion::Solid> solids;
  std::vector<std::string> names;
  double clearance = 0.003;
  bool to_pregrasp = false;
  size_t neighbours = 0;  // the first this many solids are objects, the rest fixtures
};

// The fingers against what is near: `model` is the robot alone, each of `sets` in turn its
// request obstacles; a grasp whose configurations at the pick and on the straight approach
// `approach` above it (fingers at `pick_opening`), or at the place and on the put-down above
// it (at `place_opening`, the release's), come closer than a set's clearance to one of its
// obstacles is left out. The model's opening and request obstacles are changed.
struct FingerCheck {
  vpp_motion::CollisionModel* model = nullptr;
  std::vector<ObstacleSet> sets;
  double approach = 0.07;  // m
  double pregrasp = 0;     // m: the lowest pre-grasp above the pick
  // m: what the sets checked to the pre-grasp keep there at least: the planned move to it
  // ends there, and the motion node refuses a goal nearer than its margin to the scene.
  double pregrasp_clearance = 0;
  double pick_opening = 0.085, place_opening = 0.085;  // m, pad to pad
};

// A lower bound of a move's time (s): the slowest joint's, at its velocity limit and, when
// `acceleration` (rad/s^2) is given, starting and ending at rest (a trapezoid, or a
// triangle for a short move).
double jointTravelTime(const vpp_motion::Kinematics& kin, const vpp_motion::ArmVector& from,
                       const vpp_motion::ArmVector& to, double acceleration = 0);

// A grasp this far (rad) from every joint limit at the pick and along the put-down is
// clear of them: a pose seen a little off, or a servo ending a little aside, still reaches.
constexpr double kClearOfLimits = 0.2;

// Of the grasps of `face` (a face frame in world, seed convention, with the object's
// extents) closing across its narrower side (four on a cube's face, two on a box's; `wide`:
// across its wider one), each with its put-down on the IK branch nearest `seed` and on the
// one nearest its pick, the quickest of those whose pick (the tool `grasp_offset` back from
// the grasp pose) and put-down are clear of the joint limits (kClearOfLimits): transit is
// jointTravelTime at `acceleration` from `seed` to the pick, from there to the pre-place,
// and from the place back to `seed`; among transits within 0.1 s of each other, the wrist
// turning least from `preferred_x` at the pick. When none is clear of the limits, the one
// farthest from them (margins at pick and put-down, each capped at 0.3 rad, summed), then
// the quickest. `seed` seeds every IK (q_ob, say). Each of `tilts` (rad, tiltedGrasp) in
// turn gives the grasps, until one of them will do: from straight above, the arm reaching a
// cube far out on the floor beside a fixture may meet the fixture, and tilted it may not.
GraspChoice chooseGrasp(const vpp_motion::Kinematics& tool, const ObjectFace& face, double grasp_offset,
                        const PlaceGeometry& place, const Eigen::Vector3d& preferred_x,
                        const vpp_motion::ArmVector& seed, const FingerCheck& fingers = {}, bool wide = false,
                        double acceleration = 0, const std::vector<double>& tilts = {0.0});

// The least distance of any joint of `q` to its limits (rad).
double jointLimitMargin(const vpp_motion::Kinematics& kin, const vpp_motion::ArmVector& q);

}  // namespace vpp_task
