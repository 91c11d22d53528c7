// The pick-and-place sequence of report 2.5 with an IBVS second look, as a ROS-free state
// machine over `TaskPorts`: what it drives (motion, gripper, perception, the servo loop)
// and whom it tells. task_node implements the ports over ROS; test_sequence over a
// kinematic world. Steps and their failures: vpp_task/README.md.
#pragma once

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vpp_motion/collision_model.h"
#include "vpp_motion/kinematics.h"
#include "vpp_task/grasp_choice.h"
#include "vpp_task/moving_grasp.h"
#include "vpp_task/outcome.h"
#include "vpp_world/gripper_rating.h"
#include "vpp_world/scene_spec.h"

namespace vpp_task {

// Why a step failed: `outcome` says what happened (the goal's error_code), the message
// names the step and its cause for people.
struct TaskFailure : std::runtime_error {
  TaskFailure(Outcome outcome, const std::string& what) : std::runtime_error(what), outcome(outcome) {}
  Outcome outcome;
};

// A failure worth another grasp attempt from above the cube (a missed grasp, the cube
// lost from view while servoing, a face from the pre-grasp that is not the top one).
struct RetryableFailure : TaskFailure {
  explicit RetryableFailure(const std::string& what, Outcome outcome = Outcome::kGraspFailed)
      : TaskFailure(outcome, what) {}
};

// Perception answered and saw no cube (none not yet placed).
struct NoObjectSeen : TaskFailure {
  explicit NoObjectSeen(const std::string& what) : TaskFailure(Outcome::kNoObjectSeen, what) {}
};

// The cube slipped out of the fingers after the grasp (the arm stopped where it noticed):
// it is looked for again from q_ob, once.
struct ObjectDropped : TaskFailure {
  explicit ObjectDropped(const std::string& what) : TaskFailure(Outcome::kObjectDropped, what) {}
};

// The arm's controller failed a trajectory; code as vpp_msgs/FollowJointTrajectory's.
struct ArmFailure : TaskFailure {
  static constexpr int kGoalToleranceViolated = -5;
  ArmFailure(const std::string& what, int code) : TaskFailure(Outcome::kArmFailed, what), code(code) {}
  int code;
};

// A planned move the motion node refused or failed; `code` is vpp_msgs/MotionPlan's error_code.
struct PlanFailure : TaskFailure {
  PlanFailure(const std::string& what, int code) : TaskFailure(Outcome::kPlanningFailed, what), code(code) {}
  int code;
};

// What the fingers close on, as the sequence knows it: the ports keep it where it outlives
// the task's process (task_node: the parameter server), so a restarted task can put the
// object down rather than open the fingers wherever the arm stands.
struct HeldObject {
  ObjectFace in_tool;      // the grasped face in the tool frame, with the object's extents
  ObjectFace picked;       // its top face where it was picked (world): where it came from
  double grasp_width = 0;  // m, the span the fingers close on
  double gap = -1;         // m, where they stopped on it; -1 while they close
  // As 26 numbers (each face: x y z qx qy qz qw, size, grip_height, reach; then grasp_width, gap)
  // and back; fromNumbers is false on any other
  // count or a non-finite number.
  std::vector<double> toNumbers() const;
  static bool fromNumbers(const std::vector<double>& v, HeldObject* out);
  // SequenceGoal's target (a cube's centre) that puts the object back where it was picked.
  Eigen::Vector3d pickedTarget(double edge) const;
};

struct ServoOutcome {
  double final_rms_px = 0;
  int iterations = 0;
  bool moved = true;  // false: the look before it was already within the goal, the arm stayed
};

// What the sequence drives. Every call blocks until done and throws a TaskFailure (with
// the step `what` in its message) when it cannot be.
class TaskPorts {
 public:
  virtual ~TaskPorts() = default;
  virtual vpp_motion::ArmVector joints() = 0;
  // Planned moves (collision-free at the planner's margin), holding an object inside a cube
  // of `held_edge` (0: none); holding one, a move stops and throws ObjectDropped when the
  // fingers lose it.
  virtual void moveJoints(const vpp_motion::ArmVector& goal, double held_edge, const std::string& what) = 0;
  virtual void moveTool(const Eigen::Isometry3d& tool_pose, double held_edge, const std::string& what) = 0;
  // A straight tool line near surfaces (margin 0, planned without a held cube).
  virtual void moveLine(const Eigen::Isometry3d& tool_pose, const std::string& what) = 0;
  // Moves played as one motion, each next one starting while the one before still brakes
  // where that stays clear (vpp_motion's plan_sequence); here, one after another.
  struct Move {
    bool line = false;  // moveLine to `pose`, else moveJoints to `goal` holding `held_edge`
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    vpp_motion::ArmVector goal{};
    double held_edge = 0;
    std::string what;
    Eigen::Vector3d held_centre = Eigen::Vector3d::Zero();  // the held cube's centre, tool frame
    // The part held in that cube (config/parts.yaml; empty: the cube is the object) and its pose
    // in the tool frame: the planner checks its solids where the cube is near something.
    std::string held_part{};
    Eigen::Isometry3d held_part_pose = Eigen::Isometry3d::Identity();
  };
  virtual void moveBlended(const std::vector<Move>& moves, const std::string& what) {
    (void)what;
    for (const Move& m : moves) m.line ? moveLine(m.pose, m.what) : moveJoints(m.goal, m.held_edge, m.what);
  }
  // Fingers to `opening` (m); whether they hold something after (they stopped on it short
  // of `opening`: later, holding() while they stay within a slip of that gap).
  virtual bool grip(double opening, const std::string& what) = 0;
  // Fingers to `opening` while the arm goes on (only where their motion can touch nothing):
  // returns at once; a failure shows at the next grip.
  virtual void startGrip(double opening, const std::string& what) = 0;
  // Fingers to `opening`, letting go of what they hold: returns once they are measured
  // `clear_by` (m) wider than where they stopped on it, while they go on opening; a failure
  // to get there throws, one after that shows at the next grip.
  virtual void release(double opening, double clear_by, const std::string& what) {
    (void)clear_by;
    grip(opening, what);
  }
  virtual bool holding() = 0;
  // A face of an object (a cube, or a tagged box) in world from a fresh frame: the largest
  // not within 3 cm of `placed`, or with `near` the one nearest that point. Throws
  // NoObjectSeen when there is none.
  virtual ObjectFace detect(const std::string& what, const std::vector<Eigen::Vector3d>& placed,
                            const Eigen::Vector3d* near) = 0;
  // Every object of the last detect's frame, one face each (world), the largest first.
  virtual std::vector<ObjectFace> facesSeen() = 0;
  // Objects every later planned motion keeps clear of, until replaced.
  virtual void setObstacles(const std::vector<ObjectFace>& objects) = 0;
  // IBVS on `face` (world) until the camera sees it as from the tool at `pregrasp`.
  virtual ServoOutcome servo(const ObjectFace& face, const Eigen::Isometry3d& pregrasp) = 0;
  virtual void stop() = 0;  // the arm still, now
  virtual void feedback(const std::string& state, const std::string& message) = 0;
  // Called just before the fingers close on `object`; the ports forget it when a grip
  // leaves nothing held (an opening, a close on nothing) or holding() finds it gone.
  virtual void closingOn(const HeldObject& /*object*/) {}
  // The conveyor. Grasps the object whose top face is `face` (world, as the look at `seen_at`
  // saw it, moving at `velocity`) on the move (runMovingGrasp), the tool closing at
  // `tool_in_face` (in the face's frame).
  virtual MovingGraspResult graspMoving(const ObjectFace& /*face*/, double /*seen_at*/,
                                        const Eigen::Vector3d& /*velocity*/,
                                        const Eigen::Isometry3d& /*tool_in_face*/,
                                        const MovingGraspConfig& /*config*/) {
    throw TaskFailure(Outcome::kInvalidGoal, "this task has no conveyor");
  }
  virtual std::optional<BeltReading> belt() { return std::nullopt; }  // the encoder's latest
  virtual double now() { return 0; }                                  // s, the clock of the stamps
  virtual double lastLookStamp() { return now(); }  // when the last detect's frame was taken
};

// A moving object the task did not take: let go before or during its grasp, with why.
struct LetGo : TaskFailure {
  LetGo(const std::string& what, Outcome outcome = Outcome::kLetGo) : TaskFailure(outcome, what) {}
};

// Where the arm watches the belt (scene.conveyor), the window it takes objects in, and how
// it meets one (belt coordinates: m from the belt's upstream end along its travel).
struct ConveyorConfig {
  // m: the tool above this point of the belt's centre line looks down on it from watch_height
  // above the belt (higher or farther out, the iiwa 14 does not reach it pointing down).
  double watch_at = 0.50, watch_height = 0.25;
  double window_end = 1.05;  // m: an object the fingers have not closed on by then is let go
  // s from a look to the arm above the object (the planning and the move: the first meet's; each
  // next one takes the mean of this and the last measured), and m it arrives ahead
  // (downstream) of it.
  double meet_lead = 1.6, meet_ahead = 0.03;
  double wait = 20;         // s: the longest wait for an object to come into view
  int max_misses = 5;       // objects let go in a row before the goal gives up (kLetGo)
  bool use_encoder = true;  // the motion from the belt's encoder (else from the frames alone)
  MovingGraspConfig grasp;
};

struct SequenceConfig {
  vpp_motion::ArmVector q_observe{};
  double edge = 0.05;               // m, the cube's
  double pregrasp_distance = 0.20;  // m above the face
  // m: where the arm does not reach pregrasp_distance above the face (on the shelf's top
  // board, 0.7 m out), the pre-grasp comes lower, to this at the lowest: from 14 cm the
  // camera, 65 mm off the tool's axis, still has a face turned 45 deg whole in view.
  double lowest_pregrasp = 0.14;
  double grasp_offset = 0.01;              // m the tool stops above a cube's centre (graspOffset)
  double put_down_clearance = 0.002;       // m above the surface the put-down ends
  double lift = 0.10, above_place = 0.10;  // m
  // m: the final look's tool height above the place (at least the pre-place's). From 15 cm the
  // whole top face is in view at every place; lower, the camera's offset from the tool cuts it.
  double final_look_height = 0.15;
  int max_pick_attempts = 3;
  // The face seen from the pre-grasp is the one approached when their normals are within
  // ~25 deg (task.yaml's top_face_min_cos): a side face is 90 deg off.
  double top_face_min_cos = 0.9;
  double verify_tolerance = 0.01;                // m: the final look's distance of the cube from its target
  double verify_yaw_tolerance = 5 * M_PI / 180;  // rad: and its top face's turn from the yaw asked
  int max_cubes = 10;                            // with all_cubes
  double open = vpp_world::kGripperStroke;       // m, the fingers open
  // The fingers open only `narrow_open` beyond the object for a pick (5 mm a side: the
  // poses are within 1 mm, a 5 deg turn adds 4 mm across); a grasp whose open
  // fingers come closer than `finger_clearance` to a neighbour (or a fixture) on the way down is not
  // chosen; the final look checks the cubes put down within `crowded` of the target.
  double crowded = 0.12, narrow_open = 0.01, finger_clearance = 0.003;  // m
  // m: and nothing of the robot nearer than this to a fixture near the pick (the gripper's
  // body passes 2 to 3 mm over the bowl's wall from a cube in the bowl off its centre).
  double fixture_clearance = 0.001;
  // m: nothing seen may stand nearer than this to the footprint of the object put down at
  // the target (a goal whose place is not clear is refused before the pick).
  double place_clearance = 0.005;
  // rad: the grasps' tilts about the closing axis (tiltedGrasp), tried in turn until one
  // will do. Reaching from straight above for a cube on the floor in front of the shelf, the
  // forearm meets the shelf's top board; tilted 17 or 34 deg, it may pass beside it.
  std::vector<double> grasp_tilts = {0.0, 0.3, -0.3, 0.6, -0.6};
  // The release opens the fingers this far beyond the edge only: a row's neighbour 7 cm
  // away is 20 mm from the cube's face.
  double release_open = 0.01;  // m
  // The retreat starts once the fingers are this much wider than where they stopped on the
  // object (1 mm a side: free of it), before they end their stroke, which overlaps the retreat.
  double release_clear = 0.002;  // m
  // rad/s^2: the motion node's joint acceleration, with which grasps are ranked by their
  // moves' times (0: by the velocity limits alone).
  double move_acceleration = 0;
  // m: the motion node's margin, which the planned moves keep from the scene (and so the
  // pre-grasp a grasp is chosen for).
  double planned_margin = 0;
  // The camera's optical frame in the tool frame (its axis along the tool's z): looks for a
  // cube that slipped out put the camera, not the tool, over the point looked at.
  Eigen::Isometry3d camera_in_tool = Eigen::Isometry3d::Identity();
  // The scene's obstacles: a cube that slipped out and is not seen from above is looked for
  // from the side, aimed at the floor and the surfaces below where it slipped out.
  vpp_world::SceneSpec scene;
  double side_look_distance = 0.5;  // m from the camera to the point a side look aims at
  ConveyorConfig conveyor;          // with scene.conveyor.enabled
};

struct SequenceGoal {
  // The cube's centre, world (m). An object of another height is put down with its bottom
  // where the cube's would be: its centre (height - edge) / 2 higher.
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  double yaw = 0;          // of its top face's x axis (rad)
  bool all_cubes = false;  // cube k to target + k * row_step until none is seen
  Eigen::Vector3d row_step = Eigen::Vector3d::Zero();
  // Every cube seen, one on another: the first at the target, each next on the one below
  // where the final look saw that one.
  bool stack = false;
  // On the cube seen from q_ob nearest the target (within kOntoCubeRadius of it in x and
  // y; the target's z is not used), where that look sees it.
  bool onto_cube = false;
  static constexpr double kOntoCubeRadius = 0.05;  // m
  // The goal names its cube (a tag id: the ports' detect sees no other): that cube or a
  // failure, never another one in its place when its neighbours block every grasp.
  bool named_cube = false;
  // m above the place its pre-place and the put-down's start are (0: SequenceConfig's).
  double above_place = 0;
  // The next `count` objects from the moving belt, object k to target + k * row_step.
  bool from_conveyor = false;
  int count = 1;
};

struct SequenceResult {
  bool success = false;
  Outcome outcome = Outcome::kInternal;  // kSucceeded with success
  std::string message;
  int cubes_placed = 0;
  std::vector<std::string> cube_messages;  // a line per cube tried
  std::vector<Outcome> cube_outcomes;      // per cube tried from the belt
  int pick_attempts = 0, ibvs_iterations = 0;
  int drops = 0;  // cubes that slipped out in transit and were looked for again
  double ibvs_final_rms_px = 0;
  double verified_err = -1;  // m, the last final look's; -1 if none
  // World, the centre of the object handled as its last look saw it (after a failure: where
  // the task says it is); empty when none was seen.
  std::optional<Eigen::Vector3d> last_seen;
};

class PickPlaceSequence {
 public:
  // `tool` is the kinematics of the URDF's `tool` frame (grasp choice, pre-place IK).
  // `fingers`, when given, is a collision model of the robot alone (no scene) on which the
  // grasps are checked against the cubes seen beside the picked one.
  PickPlaceSequence(const vpp_motion::Kinematics& tool, const SequenceConfig& config, TaskPorts& ports,
                    vpp_motion::CollisionModel* fingers = nullptr);
  // Runs a goal to its end; never throws. On failure the arm is stopped.
  SequenceResult run(const SequenceGoal& goal);
  // Puts down `held`, which the fingers hold (a restarted task's), at `target` turned to
  // `yaw` (SequenceGoal's meanings), looks at it and goes to q_ob: first straight up by
  // the lift where the arm can, then as a goal's place. Never throws.
  SequenceResult putDown(const HeldObject& held, const Eigen::Vector3d& target, double yaw);

 private:
  void toObserve();
  // from_conveyor (sequence_conveyor.cpp): objects taken off the belt until goal.count are placed.
  void conveyorObjects(const SequenceGoal& goal, SequenceResult* r);
  // The next object coming along the belt that can still be met before `window_end` (world,
  // along the travel), its velocity and when it was seen; false when none came in time.
  bool nextOnBelt(double window_end, ObjectFace* face, Eigen::Vector3d* velocity, double* seen_at,
                  SequenceResult* r);
  // The object lies on the belt (its centre over it, its bottom on it, within 1 cm).
  bool onBelt(const ObjectFace& face) const;
  void takeFromBelt(ObjectFace face, const Eigen::Vector3d& velocity, double seen_at,
                    const Eigen::Vector3d& target, double yaw, double window_end, SequenceResult* r);
  void placeOne(int k, Eigen::Vector3d target, double yaw, std::vector<Eigen::Vector3d>* placed,
                SequenceResult* r, bool* none_left);
  // A target standing on an object seen in the first look (its bottom on that object's top):
  // that object is never the one picked. Another seen becomes `chosen`, `target` its place on
  // top (as onto_cube's) and the object below joins `placed`; with no other in view, the goal
  // is refused (kInvalidGoal) before anything moves.
  void onSupport(Eigen::Vector3d* target, std::vector<Eigen::Vector3d>* placed, ObjectFace* chosen);
  void pickAndPlace(ObjectFace face, const Eigen::Vector3d& target, double yaw, SequenceResult* r);
  // ports_.detect of the object handled, keeping where it was seen.
  ObjectFace look(const std::string& what, const std::vector<Eigen::Vector3d>& placed,
                  const Eigen::Vector3d* near);
  ObjectFace lookWhereDropped(const std::string& dropped, const std::vector<Eigen::Vector3d>& placed);
  // look(), refusing a face that puts the cube below the floor (NoObjectSeen).
  ObjectFace lookForDropped(const std::string& what, const std::vector<Eigen::Vector3d>& placed,
                            const Eigen::Vector3d* near);
  // From the side, aimed at the surfaces below where it slipped out; throws NoObjectSeen with
  // the looks taken appended to `why` when none sees it.
  ObjectFace lookFromTheSide(const std::vector<Eigen::Vector3d>& points,
                             const std::vector<Eigen::Vector3d>& placed, std::string* why);
  // A look again at `seen` from closer (the first view within reach); `seen` itself when
  // that view does not show it.
  ObjectFace lookCloser(const ObjectFace& seen, const std::vector<Eigen::Vector3d>& placed);
  // A view: the camera's place and direction, as tool poses turned about it (tried in turn).
  struct LookView {
    double down;  // deg below the horizontal
    std::vector<Eigen::Isometry3d> tools;
  };
  std::vector<LookView> viewsOf(const Eigen::Vector3d& aim, double distance, bool from_above) const;
  // The camera at `camera` looking along `view` (unit).
  LookView viewFrom(const Eigen::Vector3d& camera, const Eigen::Vector3d& view, double down) const;
  // Moves to the first of the view's tool poses within reach: "" then, else why the first was not.
  std::string moveToView(const LookView& view, const std::string& what);
  // From the lift's end: the pre-place, the put-down, the release, the final look and home.
  // From a lift to `lift` (none: from where the arm is) to the place, and the release.
  void placeHeld(const ObjectFace& held, const PlaceGeometry& place_geometry, double yaw, SequenceResult* r,
                 const Eigen::Isometry3d* lift = nullptr);
  // Returns the grasped face in the tool frame (its pose) with its extents.
  ObjectFace pickOnce(ObjectFace face, const PlaceGeometry& place, SequenceResult* r);
  // `last_centre`: where the cube was seen last (world); the look afterwards is of the cube
  // nearest it.
  ObjectFace recover(const std::string& why, int attempt, const Eigen::Vector3d& last_centre);
  Eigen::Isometry3d chooseGrasp(const ObjectFace& top, const PlaceGeometry& place);
  // Of the cubes seen in the first look (`chosen` is perception's choice), the first in
  // perception's order that some grasp reaches without its fingers touching a neighbour;
  // the others not put down become the obstacles of its pick.
  ObjectFace chooseCube(const ObjectFace& chosen, const std::vector<Eigen::Vector3d>& placed,
                        const Eigen::Vector3d& target, double yaw, bool named_cube);
  // Where an object no grasp takes to its target is put down to be grasped anew: of a grid
  // over the table's spawn region (in view from q_ob, reached from above), the spot nearest
  // `from` at least kStagingClearance in x and y from every point of `taken`.
  std::optional<Eigen::Vector3d> stagingSpot(const std::vector<Eigen::Vector3d>& taken,
                                             const Eigen::Vector3d& from) const;
  static constexpr double kStagingClearance = 0.09;  // m: a cube's diagonal and 2 cm
  // Some grasp of the object whose top face is `top`, lying at `spot` turned `lying_yaw`,
  // reaches `target` (the arm alone: neighbours and fixtures not checked).
  bool reachesFrom(const ObjectFace& top, const Eigen::Vector3d& spot, double lying_yaw,
                   const Eigen::Vector3d& target, double yaw) const;
  // The place for the object whose top face is `top`: `target` raised for its height.
  PlaceGeometry placeGeometry(const Eigen::Vector3d& target, double yaw, const ObjectFace& top) const;
  // Throws kPlaceOccupied when an object seen (not `chosen`, not one put down, nothing lower
  // than the put-down's bottom: a support) stands within place_clearance of where `chosen`
  // would be put down at `target`, turned to `yaw` (a part: anywhere within its reach).
  void checkPlaceClear(const ObjectFace& chosen, const std::vector<Eigen::Vector3d>& placed,
                       const Eigen::Vector3d& target, double yaw) const;
  // How far above the object's centre the tool stops: as high over its bottom as over a
  // cube's, so the palm clears cube-high neighbours as beside a cube, and at least as far
  // below its top as on a cube, so the palm clears the object itself.
  // A part's grasp closes at its own height (ObjectFace::grip_height).
  double graspOffset(const ObjectFace& top) const {
    if (top.grip_height >= 0) return top.grip_height - 0.5 * top.size.z();
    const double h = top.size.z(), e = config_.edge, o = config_.grasp_offset;
    return std::max(e / 2 + o - h / 2, h / 2 - (e / 2 - o));
  }
  double releaseOpening(double width) const { return std::min(config_.open, width + config_.release_open); }
  void verify(const Eigen::Isometry3d& place, const Eigen::Vector3d& target, double yaw, SequenceResult* r);
  // Tries `move(h)` at h = `highest`, then 2 cm lower each time its plan is refused (said as
  // `state`), while h > `above`: the first h that moved, or NaN when none did. An
  // ArmFailure (the arm stopped, not a plan refused) is thrown unless `arm_failure_lowers`.
  double firstHeightReached(double highest, double above, const std::string& state,
                            const std::function<void(double)>& move, bool arm_failure_lowers = false);
  // The centre of the cube seen from q_ob nearest `point` in x and y, for onto_cube.
  Eigen::Vector3d cubeSeenNear(const Eigen::Vector3d& point);

  const vpp_motion::Kinematics& tool_;
  SequenceConfig config_;
  TaskPorts& ports_;
  vpp_motion::CollisionModel* fingers_;
  std::vector<ObstacleSet> finger_sets_;                  // the grasps' finger checks: chooseCube's
  const std::vector<Eigen::Vector3d>* placed_ = nullptr;  // this goal's targets put down before
  double opening_ = 0;                                    // the fingers' opening for the next approach
  bool wide_grasp_ = false;  // the grasp chosen closes across the face's wider side
  double grasp_tilt_ = 0;    // rad, its tilt (tiltedGrasp)
  // The arm at its pick, when the pre-grasp is reached as joints on that branch (a tilted
  // grasp, or one whose approach keeps the arm clear of the scene on another branch only).
  std::optional<vpp_motion::ArmVector> approach_branch_;
  double grasp_width_ = 0;  // m, the span it closes on
  // Seeds the put-down's IK: the branch the chosen grasp was timed on (q_ob when none is).
  std::optional<vpp_motion::ArmVector> put_down_seed_;
  ObjectFace picked_;  // the top face of the object being picked, where it was seen first
  Eigen::Vector3d dropped_at_ = Eigen::Vector3d::Zero();    // the tool where a cube slipped out
  Eigen::Vector3d cube_target_ = Eigen::Vector3d::Zero();   // where the cube in hand goes
  std::optional<Eigen::Vector3d> last_seen_;                // SequenceResult::last_seen
  Eigen::Vector3d transit_from_ = Eigen::Vector3d::Zero();  // and where its transit began
  Eigen::Vector3d seen_placed_ = Eigen::Vector3d::Zero();   // the last final look's cube centre
  bool named_cube_ = false;                                 // the goal's SequenceGoal::named_cube
  double above_place_ = 0;                                  // m: this goal's pre-place height
  size_t found_below_ = 0;      // leading entries of *placed_ not put down by this goal (onto_cube's)
  bool support_check_ = false;  // the goal's one target may stand on an object (onSupport)
  std::optional<Eigen::Isometry3d> home_tool_;  // where a place ends instead of q_ob (the belt's watch)
  double meet_lead_ = 0;  // s: from a look to the arm above the object, as the last meets took
  std::vector<std::pair<double, Eigen::Vector3d>> too_late_;  // objects let go unmet: when, where seen
};

}  // namespace vpp_task
