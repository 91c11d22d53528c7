// The simulated cell, ROS-free: MuJoCo physics at a fixed step, the arm's joint
// controller (PD with gravity compensation, velocity feed-forward, effort limits), the
// gripper, cube spawning, reset, ground truth and the wrist camera.
//
// Time is counted in whole steps, so the same commands at the same step numbers after a
// reset give bit-identical states.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "vpp_sim/contact_monitor.h"
#include "vpp_sim/conveyor_drive.h"
#include "vpp_sim/gl_context.h"
#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/mujoco_model.h"
#include "vpp_sim/offscreen_renderer.h"
#include "vpp_sim/trajectory.h"
#include "vpp_world/camera_model.h"
#include "vpp_world/gripper_rating.h"

namespace vpp_sim {

struct TrajectoryStatus {
  enum class State { kNone, kActive, kSucceeded, kAborted, kPreempted };
  uint64_t id = 0;
  State state = State::kNone;
  TrajectoryError code = TrajectoryError::kOk;
  std::string message;
};

struct GripperStatus {
  double width = 0;         // m
  double speed = 0;         // m/s: the width's rate, negative while closing
  double target_width = 0;  // m
  double max_effort = 0;    // N
  double effort = 0;        // N
  bool moving = false;
  bool settled = false;  // fingers still, at the target or blocked
  bool holding = false;  // closing and blocked short of the target: an object is held
};

struct ArmState {
  ArmVector q{}, qd{}, effort{};
  ArmVector q_desired{}, qd_desired{};
};

// What the conveyor has done since the last reset (ground truth, for evaluation).
struct ConveyorCounts {
  int64_t fed = 0;           // objects the feeder dropped
  int64_t in_tray = 0;       // objects that fell off the downstream end into the tray (then parked)
  int64_t feed_skipped = 0;  // drops left out: no parked object of the kind drawn
  std::string last_in_tray;  // the body of the last one
};

struct CubePose {
  std::string name;
  Eigen::Vector3d position;
  Eigen::Quaterniond orientation;
};

class Simulator {
 public:
  // scene.sim holds the controller's and the safety limits' options.
  explicit Simulator(const SceneInputs& scene, GlBackend gl_backend = GlBackend::kAuto);
  ~Simulator();

  void step();
  int64_t steps() const { return steps_; }             // since construction, never rewound
  double time() const { return steps_ * timestep(); }  // s, monotonic
  double timestep() const { return model_->opt.timestep; }

  ArmState arm() const;
  GripperStatus gripper() const;
  const std::vector<vpp_world::JointLimit>& armLimits() const { return limits_; }
  double fingerPosition() const;  // one finger's joint value (m) = width / 2

  // Replaces any running trajectory (which ends kPreempted). A refused trajectory
  // leaves the arm as it was. With a `delay` (s, a scheduled start) the arm holds its
  // setpoint, at rest, until the trajectory starts; tolerances are checked from then.
  Verdict followTrajectory(const JointTrajectory& trajectory, const TrackingTolerances& tolerances,
                           double delay, uint64_t* id);
  // With the default tolerances (config/sim.yaml), starting now.
  Verdict followTrajectory(const JointTrajectory& trajectory, uint64_t* id);
  TrackingTolerances defaultTolerances() const;
  const TrajectoryStatus& trajectoryStatus() const { return status_; }
  // Times a velocity command was stopped at the workspace's walls, and why the last was.
  int64_t safetyStops() const { return safety_stops_; }
  const std::string& lastSafetyStop() const { return last_safety_stop_; }
  // The robot's contacts with the scene since construction (evaluation only).
  const SceneContactMonitor& sceneContacts() const { return *contacts_; }
  // Whether the flange and the tool point are inside the workspace box at `q`; if not,
  // `why` names the point and where it would be.
  bool insideWorkspace(const ArmVector& q, std::string* why = nullptr);
  void cancelTrajectory(const std::string& why);

  // Whether the arm follows a command (a trajectory, one waiting for its start included, or
  // velocity commands) rather than holding still.
  bool armCommanded() const { return mode_ != Mode::kHold; }

  // Joint velocity command (rad/s, arm order) for servoing; held for velocity_timeout.
  Verdict commandJointVelocities(const ArmVector& qd);

  // Opening (m, 0..stroke) and force limit (N, the 2F-85's rating, vpp_world/gripper_rating.h;
  // 0 = the configured default).
  Verdict commandGripper(double width, double max_effort);

  // Back to the initial state (arm, gripper, cubes); the clock keeps running.
  void reset();

  // Fault injection: the cube between the fingers (centre within one edge of the tool
  // point) slips out, moved one edge and 1 cm down along the world's z, at rest, from
  // where it falls. Refused when no cube is there.
  Verdict dropHeldCube();

  // Puts the arm at `q` at rest and holds it there, without moving through the space in
  // between: for benchmark and test harnesses that need a camera pose, never for the
  // product (which moves the arm through trajectories). Refuses positions beyond limits.
  Verdict teleportArm(const ArmVector& q);

  // Objects at given poses (world; a cube's centre, a part's own frame), the rest parked:
  // the last parts.size() of them are parts of those kinds (config/parts.yaml), the
  // `boxes` before those tagged boxes, the `tagged` before those tagged cubes
  // (SceneInputs::taggedObject), the others marked cubes.
  Verdict spawnCubes(const std::vector<CubePose>& poses, int tagged = 0, int boxes = 0,
                     const std::vector<std::string>& parts = {});
  // Moves a harness fixture (a mocap body of SceneInputs::extra_worldbody) to a world pose.
  Verdict placeFixture(const std::string& body, const Eigen::Isometry3d& world_T_body);
  // `count` random objects in a spawn region, drawn from `seed` (the cubes' draws do not
  // depend on `tagged`, `boxes` and `parts`, as spawnCubes's; a box rests on the drawn face at
  // its height, a part on a resting face drawn by kind, apart from the others by its reach).
  Verdict spawnRandomCubes(const std::string& region, int count, uint32_t seed, bool random_face,
                           double min_separation, std::vector<CubePose>* placed, int tagged = 0,
                           int boxes = 0, const std::vector<std::string>& parts = {});
  // Ground truth: the cubes in the scene (not parked). For evaluation and tests only.
  std::vector<CubePose> cubePoses() const;

  // The wrist camera: intrinsics from the compiled model, its REP-103 optical pose in the
  // world, and a rendered frame of the current state.
  vpp_world::PinholeIntrinsics wristIntrinsics() const;
  Eigen::Isometry3d wristCameraPose();
  void renderWrist(RgbImage* out, DepthImage* depth = nullptr);  // depth: registered, ideal
  std::string rendererName();

  // The conveyor (only when scene().scene.conveyor.enabled; else these do nothing): its
  // drive, started and stopped, and its set speed (m/s), the feeder on or off with its seed
  // and gap (m of travel between drops, uniform within +-jitter), and what it has done. A
  // reset stops the belt and clears the counts; the feeder keeps its setting.
  bool hasConveyor() const { return belt_qpos_ >= 0; }
  void runConveyor(bool on) { belt_.run(on); }
  void setConveyorSpeed(double speed) { belt_.setSpeed(speed); }
  const ConveyorDrive& conveyor() const { return belt_; }
  void setFeeder(bool on, uint32_t seed, double gap, double gap_jitter, int64_t max_drops = 0);
  bool feeding() const { return feeding_; }
  const ConveyorCounts& conveyorCounts() const { return conveyor_counts_; }

  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  const SceneInputs& scene() const { return scene_; }

 private:
  void setInitialState();
  void updateArmCommand();
  void updateVelocityCommand();
  ArmVector lookahead(const ArmVector& q) const;  // q on at the slewed velocity, 2 checks' steps
  void guardSetpoint();
  Verdict checkWorkspace(const ArmTrajectory& trajectory);
  void applyArmTorques();
  void updateGripper();
  void checkTrajectory();
  void finishTrajectory(TrajectoryStatus::State state, TrajectoryError code, const std::string& message);
  void holdHere();
  void setCubeActive(int i, bool active);
  void placeObject(int i, const Eigen::Vector3d& pos, const Eigen::Quaterniond& q);  // at rest
  void holdParkedCubes();
  void setGripperForceLimit(double newtons);
  void updatePositions();
  void initConveyor();
  void resetConveyor();
  void driveConveyor();  // before a step: the belt's surface, the feeder's drop
  void feed(const FeedDrop& drop);
  void collectTray();  // after a step

  ConveyorDrive belt_;
  ConveyorFeeder feeder_;
  bool feeding_ = false;
  uint32_t feed_seed_ = 1;
  int belt_qpos_ = -1, belt_dof_ = -1;
  ConveyorCounts conveyor_counts_;

  SceneInputs scene_;
  GlBackend gl_backend_;
  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<OffscreenRenderer> renderer_;
  std::vector<vpp_world::JointLimit> limits_;
  vpp_world::JointLimit finger_limit_;
  int arm_qpos_[vpp_world::kArmJoints], arm_dof_[vpp_world::kArmJoints], arm_actuator_[vpp_world::kArmJoints];
  int finger_qpos_, finger_dof_, mimic_qpos_, mimic_dof_, wrist_camera_;
  int gripper_actuator_[2];
  std::vector<int> cube_qpos_, cube_dof_, cube_body_;
  struct CubeGeom {
    int id, contype, conaffinity;
  };
  std::vector<std::vector<CubeGeom>> cube_geoms_;
  std::vector<bool> cube_active_;
  std::vector<int> pose_of_slot_;  // the last spawn's: which of its poses each slot holds (-1: parked)

  int64_t steps_ = 0;
  enum class Mode { kHold, kTrajectory, kVelocity } mode_ = Mode::kHold;
  ArmVector q_des_{}, qd_des_{};
  double slew_acceleration_ = 0;  // rad/s^2 of velocity mode: the safety limit, or a stop's
  ArmVector qdd_des_{};           // the trajectory's acceleration, fed forward through the mass matrix
  std::vector<mjtNum> ff_qdd_, ff_torque_;  // that feed-forward's buffers, nv long, kept between steps
  ArmTrajectory trajectory_;
  TrackingTolerances tolerances_;
  int64_t trajectory_start_ = 0;
  TrajectoryStatus status_;
  uint64_t next_trajectory_id_ = 1;
  ArmVector velocity_command_{};
  ArmVector velocity_slewed_{};       // the command after the acceleration limit
  int64_t next_workspace_check_ = 0;  // step of the next workspace check of velocity commands
  int64_t velocity_command_step_ = 0;
  DataPtr fk_data_;  // scratch state for the workspace check
  int flange_body_ = -1, tool_body_ = -1;
  int64_t safety_stops_ = 0;
  std::string last_safety_stop_;
  std::unique_ptr<SceneContactMonitor> contacts_;

  double gripper_target_ = 0, gripper_setpoint_ = 0, gripper_effort_ = 0;
  std::deque<double> recent_openings_;  // m: the fingers' over the last kStillTime
};

}  // namespace vpp_sim
