#include "vpp_sim/sim_options.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "vpp_world/gripper_rating.h"
#include "vpp_world/workspace_box.h"
#include "vpp_world/yaml_reader.h"

namespace vpp_sim {
namespace {

ControllerOptions loadController(const vpp_world::YamlReader& y) {
  ControllerOptions o;
  o.initial_arm = y.fixed<vpp_world::kArmJoints>("initial_arm");
  o.initial_gripper_width = y.number("initial_gripper_width");
  if (o.initial_gripper_width < 0 || o.initial_gripper_width > vpp_world::kGripperStroke) {
    y.fail("initial_gripper_width",
           "must be within 0.." + vpp_world::ratingText(vpp_world::kGripperStroke) + " m");
  }
  o.velocity_timeout = y.positive("velocity_timeout");
  o.path_tolerance = y.positive("path_tolerance");
  o.goal_tolerance = y.positive("goal_tolerance");
  o.goal_time = y.positive("goal_time");
  o.gripper_speed = y.positive("gripper_speed");
  if (o.gripper_speed < vpp_world::kGripperMinSpeed || o.gripper_speed > vpp_world::kGripperMaxSpeed)
    y.fail("gripper_speed", "must be within the 2F-85's " +
                                vpp_world::ratingText(vpp_world::kGripperMinSpeed) + ".." +
                                vpp_world::ratingText(vpp_world::kGripperMaxSpeed) + " m/s");
  o.start_tolerance = y.positive("start_tolerance");
  o.stop_acceleration = y.positive("stop_acceleration");
  return o;
}

}  // namespace

SimOptions loadSimOptions(const std::string& yaml_path) {
  const vpp_world::YamlReader y(yaml_path);
  SimOptions o;
  o.timestep = y.positive("timestep");
  if (o.timestep > 0.01) y.fail("timestep", "must be at most 0.01 s for stable contacts");
  o.integrator = y.text("integrator");
  if (o.integrator != "euler" && o.integrator != "rk4" && o.integrator != "implicit") {
    y.fail("integrator", "must be euler, rk4 or implicit (got '" + o.integrator + "')");
  }
  o.impratio = y.positive("impratio");
  o.noslip_iterations = y.integer("noslip_iterations", 0, 100);
  const std::string multiccd = y.text("part_multiccd");
  if (multiccd != "enable" && multiccd != "disable")
    y.fail("part_multiccd", "must be enable or disable (got '" + multiccd + "')");
  o.part_multiccd = multiccd == "enable";
  o.arm_kp = y.fixed<7>("arm_kp");
  o.arm_kv = y.fixed<7>("arm_kv");
  o.arm_armature = y.fixed<7>("arm_armature");
  for (int i = 0; i < 7; ++i) {
    if (o.arm_kp[i] <= 0) y.fail("arm_kp", "must be positive");
    if (o.arm_kv[i] < 0) y.fail("arm_kv", "must not be negative");
    if (o.arm_armature[i] < 0) y.fail("arm_armature", "must not be negative");
  }
  o.gripper_kp = y.positive("gripper_kp");
  o.gripper_kv = y.positive("gripper_kv");
  o.gripper_force = y.positive("gripper_force");
  if (o.gripper_force < vpp_world::kGripperMinForce || o.gripper_force > vpp_world::kGripperMaxForce) {
    y.fail("gripper_force", "must be within the 2F-85's " + std::to_string(int(vpp_world::kGripperMinForce)) +
                                " to " + std::to_string(int(vpp_world::kGripperMaxForce)) + " N");
  }
  o.controller = loadController(y.child("controller"));
  o.safety.max_acceleration = y.child("safety").positive("max_acceleration");
  if (o.controller.stop_acceleration > o.safety.max_acceleration)
    y.child("controller").fail("stop_acceleration", "must not exceed safety.max_acceleration");
  const vpp_world::WorkspaceBox box = vpp_world::loadWorkspaceBox(yaml_path);
  o.safety.workspace_min = box.min;
  o.safety.workspace_max = box.max;
  if (y.has("camera_mount_error")) {
    const vpp_world::YamlReader e = y.child("camera_mount_error");
    const auto t = e.fixed<3>("translation_mm"), r = e.fixed<3>("rotation_deg");
    o.camera_mount_error.translation_mm = Eigen::Vector3d(t[0], t[1], t[2]);
    o.camera_mount_error.rotation_deg = Eigen::Vector3d(r[0], r[1], r[2]);
  }
  return o;
}

Eigen::Isometry3d CameraMountError::transform() const {
  const Eigen::Vector3d r = rotation_deg * M_PI / 180;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = translation_mm / 1000;
  t.linear() = (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

CameraMountError parseCameraMountError(const std::string& six_numbers) {
  std::istringstream in(six_numbers);
  double v[6];
  for (double& x : v) {
    if (!(in >> x) || !std::isfinite(x))
      throw std::invalid_argument(
          "camera_mount_error: want 6 numbers 'tx ty tz roll pitch yaw' (mm, deg), got '" + six_numbers +
          "'");
  }
  std::string rest;
  if (in >> rest)
    throw std::invalid_argument("camera_mount_error: more than 6 numbers in '" + six_numbers + "'");
  CameraMountError e;
  e.translation_mm = Eigen::Vector3d(v[0], v[1], v[2]);
  e.rotation_deg = Eigen::Vector3d(v[3], v[4], v[5]);
  if (e.translation_mm.norm() > 50 || e.rotation_deg.cwiseAbs().maxCoeff() > 20)
    throw std::invalid_argument("camera_mount_error: beyond 50 mm or 20 deg, not a mounting error");
  return e;
}

}  // namespace vpp_sim
