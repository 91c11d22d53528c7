#include "vpp_sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "vpp_world/config_error.h"
#include "vpp_world/gripper_rating.h"

namespace vpp_sim {
namespace {

constexpr int kN = vpp_world::kArmJoints;
constexpr double kMaxOpening = vpp_world::kGripperStroke;
constexpr double kMinEffort = vpp_world::kGripperMinForce, kMaxEffort = vpp_world::kGripperMaxForce;

constexpr double kStallMargin = 0.002;    // m short of the target that counts as holding
constexpr double kStillBand = 1e-4;       // m the opening may span over kStillTime and count as still
constexpr int kWorkspaceCheckSteps = 10;  // steps between workspace checks of velocity commands
constexpr double kStillTime = 0.03;       // s still before the fingers count as stopped

Verdict refuse(TrajectoryError code, const std::string& m) { return Verdict{code, m}; }

// Steps of openings the fingers' stillness is judged over: kStillTime and the one before it.
size_t stillWindow(double timestep) {
  return static_cast<size_t>(std::ceil(kStillTime / timestep - 1e-9)) + 1;
}

}  // namespace

Simulator::Simulator(const SceneInputs& scene, GlBackend gl_backend)
    : scene_(scene), gl_backend_(gl_backend) {
  model_ = loadModelFromXml(buildSceneMjcf(scene_));
  data_ = makeData(model_.get());
  const mjModel* m = model_.get();
  ff_qdd_.assign(m->nv, 0.0);
  ff_torque_.assign(m->nv, 0.0);
  limits_ = vpp_world::loadJointLimits(scene_.urdf_path, vpp_world::armJointNames());
  finger_limit_ = vpp_world::loadJointLimits(scene_.urdf_path, {kFingerJoint})[0];
  for (int i = 0; i < kN; ++i) {
    const int j = jointId(m, armJointName(i));
    arm_qpos_[i] = m->jnt_qposadr[j];
    arm_dof_[i] = m->jnt_dofadr[j];
    arm_actuator_[i] = mj_name2id(m, mjOBJ_ACTUATOR, (armJointName(i) + "_motor").c_str());
    if (arm_actuator_[i] < 0) throw std::runtime_error("the scene has no motor for " + armJointName(i));
    const double q0 = scene_.sim.controller.initial_arm[i];
    if (q0 < limits_[i].lower || q0 > limits_[i].upper) {
      throw vpp_world::ConfigError("controller.initial_arm: " + armJointName(i) + " is outside its limits");
    }
  }
  const int finger = jointId(m, kFingerJoint);
  finger_qpos_ = m->jnt_qposadr[finger];
  finger_dof_ = m->jnt_dofadr[finger];
  mimic_qpos_ = m->jnt_qposadr[jointId(m, kFingerMimicJoint)];
  for (int k = 0; k < 2; ++k) {
    const std::string name = std::string(k == 0 ? kFingerJoint : kFingerMimicJoint) + "_servo";
    gripper_actuator_[k] = mj_name2id(m, mjOBJ_ACTUATOR, name.c_str());
    if (gripper_actuator_[k] < 0) throw std::runtime_error("the scene has no " + name + " actuator");
  }
  mimic_dof_ = m->jnt_dofadr[jointId(m, kFingerMimicJoint)];
  wrist_camera_ = cameraId(m, kWristCamera);
  fk_data_ = makeData(m);
  flange_body_ = mj_name2id(m, mjOBJ_BODY, "iiwa_link_ee");
  tool_body_ = mj_name2id(m, mjOBJ_BODY, "tool");
  if (flange_body_ < 0 || tool_body_ < 0)
    throw std::runtime_error("the scene has no iiwa_link_ee or tool body");
  std::vector<int> cube_bodies;
  for (int i = 0; i < scene_.poolSize(); ++i) {
    const std::string name = scene_.bodyName(i);
    cube_qpos_.push_back(m->jnt_qposadr[jointId(m, name + "_joint")]);
    cube_dof_.push_back(m->jnt_dofadr[jointId(m, name + "_joint")]);
    // Every colliding geom of the object (a cube's box, corner spheres and edges; a part's
    // solids) with its contact bits.
    const int body = mj_name2id(m, mjOBJ_BODY, name.c_str());
    std::vector<CubeGeom> geoms;
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_bodyid[g] == body && (m->geom_contype[g] || m->geom_conaffinity[g]))
        geoms.push_back(CubeGeom{g, m->geom_contype[g], m->geom_conaffinity[g]});
    cube_geoms_.push_back(geoms);
    cube_bodies.push_back(body);
    cube_body_.push_back(body);
  }
  std::vector<int> fingers;
  for (const char* name : {"gripper_finger_left", "gripper_finger_right"}) {
    fingers.push_back(mj_name2id(m, mjOBJ_BODY, name));
    if (fingers.back() < 0) throw std::runtime_error(std::string("the scene has no ") + name + " body");
  }
  contacts_ = std::make_unique<SceneContactMonitor>(m, tool_body_, fingers, cube_bodies);
  initConveyor();
  setInitialState();
}

Simulator::~Simulator() = default;

void Simulator::setInitialState() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  mj_resetData(m, d);
  // The constraint solver's warm start survives mj_resetData in MuJoCo 2.2; clear it so
  // a reset state is bit-identical to a fresh one.
  mju_zero(d->qacc_warmstart, m->nv);
  for (int i = 0; i < kN; ++i) d->qpos[arm_qpos_[i]] = scene_.sim.controller.initial_arm[i];
  d->qpos[finger_qpos_] = d->qpos[mimic_qpos_] = scene_.sim.controller.initial_gripper_width / 2;
  cube_active_.assign(scene_.poolSize(), false);
  for (int i = 0; i < scene_.poolSize(); ++i) {
    const bool initial = i < static_cast<int>(scene_.scene.initial_cubes.size());
    const Eigen::Vector3d p = initial ? scene_.scene.initial_cubes[i].pos : scene_.scene.parkingPosition(i);
    const double yaw = initial ? scene_.scene.initial_cubes[i].yaw : 0.0;
    placeObject(i, p, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
    setCubeActive(i, initial);
  }
  q_des_ = scene_.sim.controller.initial_arm;
  qd_des_ = ArmVector{};
  velocity_slewed_ = ArmVector{};
  next_workspace_check_ = 0;
  mode_ = Mode::kHold;
  gripper_target_ = gripper_setpoint_ = scene_.sim.controller.initial_gripper_width;
  gripper_effort_ = scene_.sim.gripper_force;
  recent_openings_.clear();
  setGripperForceLimit(gripper_effort_);
  resetConveyor();
  mj_forward(m, d);
}

void Simulator::reset() {
  if (status_.state == TrajectoryStatus::State::kActive) {
    finishTrajectory(TrajectoryStatus::State::kPreempted, TrajectoryError::kPreempted,
                     "the simulator was reset");
  }
  setInitialState();
}

void Simulator::step() {
  const mjModel* m = model_.get();
  mjData* d = data_.get();
  driveConveyor();
  mj_step1(m, d);  // positions and velocities known, bias forces computed
  updateArmCommand();
  guardSetpoint();
  applyArmTorques();
  updateGripper();
  mj_step2(m, d);
  contacts_->update(m, d);
  holdParkedCubes();
  collectTray();
  ++steps_;
  if (mode_ == Mode::kTrajectory) checkTrajectory();
}

// Parked cubes take no part in the physics: they do not collide and are held at their
// parking spot (otherwise their contacts cost as much as the rest of the scene).
void Simulator::setCubeActive(int i, bool active) {
  cube_active_[i] = active;
  for (const CubeGeom& g : cube_geoms_[i]) {
    model_->geom_contype[g.id] = active ? g.contype : 0;
    model_->geom_conaffinity[g.id] = active ? g.conaffinity : 0;
  }
}

void Simulator::placeObject(int i, const Eigen::Vector3d& pos, const Eigen::Quaterniond& q) {
  double* qp = data_->qpos + cube_qpos_[i];
  qp[0] = pos.x(), qp[1] = pos.y(), qp[2] = pos.z();
  qp[3] = q.w(), qp[4] = q.x(), qp[5] = q.y(), qp[6] = q.z();
  for (int k = 0; k < 6; ++k) data_->qvel[cube_dof_[i] + k] = 0;
}

void Simulator::holdParkedCubes() {
  for (int i = 0; i < scene_.poolSize(); ++i) {
    if (cube_active_[i]) continue;
    const Eigen::Vector3d p = scene_.scene.parkingPosition(i);
    double* q = data_->qpos + cube_qpos_[i];
    q[0] = p.x();
    q[1] = p.y();
    q[2] = p.z();
    q[3] = 1;
    q[4] = q[5] = q[6] = 0;
    for (int k = 0; k < 6; ++k) data_->qvel[cube_dof_[i] + k] = 0;
  }
}

void Simulator::updateArmCommand() {
  qdd_des_ = ArmVector{};
  switch (mode_) {
    case Mode::kHold:
      qd_des_ = ArmVector{};
      break;
    case Mode::kTrajectory:
      if (steps_ < trajectory_start_) {
        qd_des_ = ArmVector{};  // a scheduled start: hold the setpoint until then
      } else {
        trajectory_.sample((steps_ - trajectory_start_) * timestep(), &q_des_, &qd_des_, &qdd_des_);
      }
      break;
    case Mode::kVelocity:
      updateVelocityCommand();
      break;
  }
}

// Servoing: the command slewed at max_acceleration (a stale one ramps down to rest, the
// watchdog), integrated into the position target, held at the joint limits and stopped
// at the workspace's walls.
void Simulator::updateVelocityCommand() {
  const bool stale = (steps_ - velocity_command_step_) * timestep() > scene_.sim.controller.velocity_timeout;
  const double dv = slew_acceleration_ * timestep();
  ArmVector q = q_des_;
  bool at_rest = true;
  for (int i = 0; i < kN; ++i) {
    const double wanted = stale ? 0.0 : velocity_command_[i];
    velocity_slewed_[i] += std::clamp(wanted - velocity_slewed_[i], -dv, dv);
    q[i] = q_des_[i] + velocity_slewed_[i] * timestep();
    if (q[i] < limits_[i].lower || q[i] > limits_[i].upper) {
      q[i] = std::clamp(q[i], limits_[i].lower, limits_[i].upper);
      velocity_slewed_[i] = 0;
    }
    at_rest = at_rest && velocity_slewed_[i] == 0;
  }
  // The box is checked every kWorkspaceCheckSteps steps where the setpoint will be twice
  // that many steps on at this speed (forward kinematics every step cost a quarter of one
  // while servoing): a stop comes a little early, never late.
  std::string why;
  if (!at_rest && steps_ >= next_workspace_check_ && !insideWorkspace(lookahead(q), &why)) {
    ++safety_stops_;
    last_safety_stop_ = "velocity command stopped: " + why;
    velocity_slewed_ = ArmVector{};
    qd_des_ = ArmVector{};
    mode_ = Mode::kHold;  // q_des_ stays where it was, inside
    return;
  }
  if (steps_ >= next_workspace_check_) next_workspace_check_ = steps_ + kWorkspaceCheckSteps;
  q_des_ = q;
  qd_des_ = velocity_slewed_;
  if (stale && at_rest) mode_ = Mode::kHold;
}

ArmVector Simulator::lookahead(const ArmVector& q) const {
  ArmVector ahead;
  for (int i = 0; i < kN; ++i)
    ahead[i] = std::clamp(q[i] + velocity_slewed_[i] * 2 * kWorkspaceCheckSteps * timestep(),
                          limits_[i].lower, limits_[i].upper);
  return ahead;
}

// The last check before the physics: whatever the mode, the setpoint is within the
// URDF's position and velocity limits (a spline may overshoot between its knots).
void Simulator::guardSetpoint() {
  for (int i = 0; i < kN; ++i) {
    if (q_des_[i] < limits_[i].lower || q_des_[i] > limits_[i].upper) {
      q_des_[i] = std::clamp(q_des_[i], limits_[i].lower, limits_[i].upper);
      qd_des_[i] = 0;
    }
    qd_des_[i] = std::clamp(qd_des_[i], -limits_[i].velocity, limits_[i].velocity);
  }
}

bool Simulator::insideWorkspace(const ArmVector& q, std::string* why) {
  const mjModel* m = model_.get();
  mjData* d = fk_data_.get();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = data_->qpos[i];
  for (int i = 0; i < kN; ++i) d->qpos[arm_qpos_[i]] = q[i];
  mj_kinematics(m, d);
  for (const int body : {flange_body_, tool_body_}) {
    const Eigen::Vector3d p(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
    if ((p.array() >= scene_.sim.safety.workspace_min.array()).all() &&
        (p.array() <= scene_.sim.safety.workspace_max.array()).all())
      continue;
    if (why) {
      char buf[200];
      std::snprintf(buf, sizeof(buf), "the %s would be at (%.3f, %.3f, %.3f) m, outside the workspace box",
                    body == tool_body_ ? "tool point" : "flange", p.x(), p.y(), p.z());
      *why = buf;
    }
    return false;
  }
  return true;
}

// Every 5 ms of the trajectory and its end.
Verdict Simulator::checkWorkspace(const ArmTrajectory& trajectory) {
  const double dt = 0.005;
  for (double t = 0;; t += dt) {
    const double ts = std::min(t, trajectory.duration());
    ArmVector q, qd;
    trajectory.sample(ts, &q, &qd);
    std::string why;
    if (!insideWorkspace(q, &why)) {
      char at[48];
      std::snprintf(at, sizeof(at), " at %.3f s", ts);
      return refuse(TrajectoryError::kLimitViolation, why + at);
    }
    if (ts >= trajectory.duration()) return Verdict{};
  }
}

void Simulator::applyArmTorques() {
  const mjData* d = data_.get();
  // The trajectory's acceleration through the arm's mass matrix (computed torque, as an
  // industrial controller's model-based feedforward): the PD gains only correct what the
  // model misses, and the arm keeps to its trajectory when it brakes.
  for (int i = 0; i < kN; ++i) ff_qdd_[arm_dof_[i]] = qdd_des_[i];
  mj_mulM(model_.get(), d, ff_torque_.data(), ff_qdd_.data());
  for (int i = 0; i < kN; ++i) {
    const double e = q_des_[i] - d->qpos[arm_qpos_[i]];
    const double ed = qd_des_[i] - d->qvel[arm_dof_[i]];
    // Gravity and Coriolis from the model (qfrc_bias), the joint's own damping fed forward.
    const double damping = model_->dof_damping[arm_dof_[i]] * qd_des_[i];
    const double tau = scene_.sim.arm_kp[i] * e + scene_.sim.arm_kv[i] * ed + d->qfrc_bias[arm_dof_[i]] +
                       damping + ff_torque_[arm_dof_[i]];
    data_->ctrl[arm_actuator_[i]] = std::clamp(tau, -limits_[i].effort, limits_[i].effort);
  }
}

void Simulator::updateGripper() {
  // The setpoint moves toward the target at the gripper's speed; the servo's force
  // saturates at the force limit once the fingers are blocked by an object.
  const double step = scene_.sim.controller.gripper_speed * timestep();
  // Opening starts from where the fingers are, as the 2F-85's does: a setpoint left inside
  // the object they closed on would first travel back out of it (0.4 s from a 50 mm cube).
  const double width = data_->qpos[finger_qpos_] + data_->qpos[mimic_qpos_];
  if (gripper_target_ > gripper_setpoint_ && gripper_setpoint_ < width) gripper_setpoint_ = width;
  const double delta = gripper_target_ - gripper_setpoint_;
  gripper_setpoint_ += std::clamp(delta, -step, step);
  for (int a : gripper_actuator_) data_->ctrl[a] = gripper_setpoint_ / 2;
  // Still is judged on the opening over the last kStillTime, not on its rate, as the 2F-85's
  // object detection does: fingers pressing on a part that chatters in them hold their gap
  // while their speed flickers.
  recent_openings_.push_back(width);
  while (recent_openings_.size() > stillWindow(timestep())) recent_openings_.pop_front();
}

void Simulator::checkTrajectory() {
  const mjData* d = data_.get();
  const double t = (steps_ - trajectory_start_) * timestep();
  if (t < 0) return;  // a scheduled start: not yet running
  const bool running = t < trajectory_.duration();
  const ArmVector& position_tolerance = running ? tolerances_.path_position : tolerances_.goal_position;
  const ArmVector& velocity_tolerance = running ? tolerances_.path_velocity : tolerances_.goal_velocity;
  // The first joint outside its tolerance, if any.
  std::string violation;
  for (int i = 0; i < kN && violation.empty(); ++i) {
    const double dq = std::abs(q_des_[i] - d->qpos[arm_qpos_[i]]);
    const double dv = std::abs((running ? qd_des_[i] : 0.0) - d->qvel[arm_dof_[i]]);
    char buf[160];
    if (dq > position_tolerance[i]) {
      std::snprintf(buf, sizeof buf, "%s position error %.4f rad exceeds %.4f", armJointName(i).c_str(), dq,
                    position_tolerance[i]);
      violation = buf;
    } else if (dv > velocity_tolerance[i]) {
      std::snprintf(buf, sizeof buf, "%s velocity error %.4f rad/s exceeds %.4f", armJointName(i).c_str(), dv,
                    velocity_tolerance[i]);
      violation = buf;
    }
  }
  if (running) {
    if (!violation.empty()) {
      holdHere();
      finishTrajectory(TrajectoryStatus::State::kAborted, TrajectoryError::kPathTolerance,
                       "path tolerance: " + violation);
    }
    return;
  }
  if (violation.empty()) {
    finishTrajectory(TrajectoryStatus::State::kSucceeded, TrajectoryError::kOk, "");
  } else if (t > trajectory_.duration() + tolerances_.goal_time) {
    finishTrajectory(TrajectoryStatus::State::kAborted, TrajectoryError::kGoalTolerance,
                     "goal tolerance: " + violation + " after the goal time");
  }
}

void Simulator::finishTrajectory(TrajectoryStatus::State state, TrajectoryError code,
                                 const std::string& message) {
  status_.state = state;
  status_.code = code;
  status_.message = message;
  if (mode_ == Mode::kTrajectory) {
    mode_ = Mode::kHold;
    qd_des_ = ArmVector{};
    if (state == TrajectoryStatus::State::kSucceeded) q_des_ = trajectory_.finalPositions();
  }
}

void Simulator::holdHere() {
  for (int i = 0; i < kN; ++i) q_des_[i] = data_->qpos[arm_qpos_[i]];
  qd_des_ = ArmVector{};
  mode_ = Mode::kHold;
}

// The setpoint brakes to rest from its velocity, each joint at stop_acceleration, and
// then holds (joint_trajectory_controller's stop trajectory): holding where the arm is
// would stop it beyond any acceleration limit.
void Simulator::cancelTrajectory(const std::string& why) {
  if (status_.state != TrajectoryStatus::State::kActive) return;
  const bool moving = mode_ == Mode::kTrajectory && steps_ >= trajectory_start_;
  const ArmVector qd = qd_des_;
  finishTrajectory(TrajectoryStatus::State::kPreempted, TrajectoryError::kPreempted, why);
  if (!moving) return;
  velocity_slewed_ = qd;
  slew_acceleration_ = scene_.sim.controller.stop_acceleration;
  velocity_command_ = ArmVector{};
  velocity_command_step_ = steps_;
  mode_ = Mode::kVelocity;
}

TrackingTolerances Simulator::defaultTolerances() const {
  return TrackingTolerances::uniform(scene_.sim.controller.path_tolerance,
                                     scene_.sim.controller.goal_tolerance, scene_.sim.controller.goal_time);
}

Verdict Simulator::followTrajectory(const JointTrajectory& trajectory, uint64_t* id) {
  return followTrajectory(trajectory, defaultTolerances(), 0.0, id);
}

Verdict Simulator::followTrajectory(const JointTrajectory& trajectory, const TrackingTolerances& tolerances,
                                    double delay, uint64_t* id) {
  if (!std::isfinite(delay) || delay < 0)
    return refuse(TrajectoryError::kInvalidGoal, "the start delay must be zero or positive");
  ArmTrajectory candidate;
  const ArmState now = arm();
  // A scheduled trajectory starts from the setpoint at rest: the arm holds there meanwhile.
  const ArmVector start_qd = delay > 0 ? ArmVector{} : qd_des_;
  const Verdict v =
      validateTrajectory(trajectory, limits_, now.q, q_des_, start_qd, scene_.sim.validation(), &candidate);
  if (!v.ok()) return v;
  const Verdict w = checkWorkspace(candidate);
  if (!w.ok()) return w;
  if (status_.state == TrajectoryStatus::State::kActive) {
    finishTrajectory(TrajectoryStatus::State::kPreempted, TrajectoryError::kPreempted,
                     "replaced by a new trajectory");
  }
  trajectory_ = candidate;
  tolerances_ = tolerances;
  if (delay > 0) qd_des_ = ArmVector{};
  trajectory_start_ = steps_ + static_cast<int64_t>(std::llround(delay / timestep()));
  mode_ = Mode::kTrajectory;
  status_ =
      TrajectoryStatus{next_trajectory_id_++, TrajectoryStatus::State::kActive, TrajectoryError::kOk, ""};
  if (id) *id = status_.id;
  return v;
}

Verdict Simulator::teleportArm(const ArmVector& q) {
  for (int i = 0; i < kN; ++i) {
    if (!std::isfinite(q[i]) || q[i] < limits_[i].lower || q[i] > limits_[i].upper) {
      return refuse(TrajectoryError::kLimitViolation, armJointName(i) + " is outside its limits");
    }
  }
  if (status_.state == TrajectoryStatus::State::kActive) {
    finishTrajectory(TrajectoryStatus::State::kPreempted, TrajectoryError::kPreempted,
                     "the arm was teleported");
  }
  for (int i = 0; i < kN; ++i) {
    data_->qpos[arm_qpos_[i]] = q[i];
    data_->qvel[arm_dof_[i]] = 0;
  }
  q_des_ = q;
  qd_des_ = ArmVector{};
  mode_ = Mode::kHold;
  mj_forward(model_.get(), data_.get());
  return Verdict{};
}

Verdict Simulator::commandJointVelocities(const ArmVector& qd) {
  for (int i = 0; i < kN; ++i) {
    if (!std::isfinite(qd[i]))
      return refuse(TrajectoryError::kInvalidGoal, "velocity command holds NaN or infinity");
    if (std::abs(qd[i]) > limits_[i].velocity) {
      return refuse(TrajectoryError::kLimitViolation, armJointName(i) + " velocity " + std::to_string(qd[i]) +
                                                          " exceeds " + std::to_string(limits_[i].velocity) +
                                                          " rad/s");
    }
  }
  if (status_.state == TrajectoryStatus::State::kActive) {
    finishTrajectory(TrajectoryStatus::State::kPreempted, TrajectoryError::kPreempted,
                     "replaced by a joint velocity command");
  }
  // Refused when it heads out of the box (where 50 ms of it would take the arm).
  ArmVector ahead = q_des_;
  for (int i = 0; i < kN; ++i)
    ahead[i] = std::clamp(q_des_[i] + 0.05 * qd[i], limits_[i].lower, limits_[i].upper);
  std::string why;
  if (!insideWorkspace(ahead, &why))
    return refuse(TrajectoryError::kLimitViolation, "velocity command: " + why);
  if (mode_ != Mode::kVelocity) {
    // Start integrating from where the arm is commanded to be now, from rest.
    mode_ = Mode::kVelocity;
    velocity_slewed_ = ArmVector{};
  }
  slew_acceleration_ = scene_.sim.safety.max_acceleration;
  velocity_command_ = qd;
  velocity_command_step_ = steps_;
  return Verdict{};
}

Verdict Simulator::commandGripper(double width, double max_effort) {
  if (!std::isfinite(width) || !std::isfinite(max_effort)) {
    return refuse(TrajectoryError::kInvalidGoal, "gripper command holds NaN or infinity");
  }
  if (width < 0 || width > kMaxOpening) {
    return refuse(TrajectoryError::kLimitViolation, "gripper opening " + std::to_string(width) +
                                                        " m is outside 0.." +
                                                        vpp_world::ratingText(kMaxOpening) + " m");
  }
  if (max_effort == 0) max_effort = scene_.sim.gripper_force;
  if (max_effort < kMinEffort || max_effort > kMaxEffort) {
    return refuse(TrajectoryError::kLimitViolation,
                  "gripper force " + std::to_string(max_effort) + " N is outside the 2F-85's " +
                      vpp_world::ratingText(kMinEffort) + ".." + vpp_world::ratingText(kMaxEffort) + " N");
  }
  gripper_target_ = width;
  gripper_effort_ = max_effort;
  setGripperForceLimit(max_effort);
  return Verdict{};
}

void Simulator::setGripperForceLimit(double newtons) {
  for (int a : gripper_actuator_) {
    model_->actuator_forcerange[2 * a] = -newtons;
    model_->actuator_forcerange[2 * a + 1] = newtons;
  }
}

ArmState Simulator::arm() const {
  ArmState s;
  for (int i = 0; i < kN; ++i) {
    s.q[i] = data_->qpos[arm_qpos_[i]];
    s.qd[i] = data_->qvel[arm_dof_[i]];
    s.effort[i] = data_->ctrl[arm_actuator_[i]];
  }
  s.q_desired = q_des_;
  s.qd_desired = qd_des_;
  return s;
}

double Simulator::fingerPosition() const { return data_->qpos[finger_qpos_]; }

GripperStatus Simulator::gripper() const {
  GripperStatus g;
  g.width = data_->qpos[finger_qpos_] + data_->qpos[mimic_qpos_];
  g.speed = data_->qvel[finger_dof_] + data_->qvel[mimic_dof_];
  g.target_width = gripper_target_;
  g.max_effort = gripper_effort_;
  g.effort = 0.5 * (std::abs(data_->actuator_force[gripper_actuator_[0]]) +
                    std::abs(data_->actuator_force[gripper_actuator_[1]]));
  // Like the 2F-85's object detection: the fingers stopped (30 ms still) short of where
  // they are driven while closing means something is between them.
  bool still = recent_openings_.size() >= stillWindow(timestep());
  if (still) {
    const auto [lo, hi] = std::minmax_element(recent_openings_.begin(), recent_openings_.end());
    still = *hi - *lo <= kStillBand;
  }
  g.moving = !still;
  const bool blocked =
      still && gripper_setpoint_ < g.width - kStallMargin && g.target_width < g.width - kStallMargin;
  g.holding = blocked;
  g.settled = still && (gripper_setpoint_ == gripper_target_ || blocked);
  return g;
}

void Simulator::updatePositions() {
  // After mj_step2 the derived positions describe the state before integration.
  mj_kinematics(model_.get(), data_.get());
  mj_camlight(model_.get(), data_.get());
}

vpp_world::PinholeIntrinsics Simulator::wristIntrinsics() const {
  return vpp_world::intrinsicsFromFovy(model_->cam_fovy[wrist_camera_], scene_.camera.width,
                                       scene_.camera.height);
}

Eigen::Isometry3d Simulator::wristCameraPose() {
  updatePositions();
  return cameraOpticalPose(model_.get(), data_.get(), wrist_camera_);
}

void Simulator::renderWrist(RgbImage* out, DepthImage* depth) {
  if (!renderer_) renderer_ = std::make_unique<OffscreenRenderer>(model_.get(), gl_backend_);
  updatePositions();
  renderer_->render(model_.get(), data_.get(), wrist_camera_, scene_.camera.width, scene_.camera.height, out,
                    depth);
}

std::string Simulator::rendererName() {
  if (!renderer_) renderer_ = std::make_unique<OffscreenRenderer>(model_.get(), gl_backend_);
  return renderer_->backend();
}

}  // namespace vpp_sim
