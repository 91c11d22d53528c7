#include "vpp_world/camera_mount.h"

#include <urdf_parser/urdf_parser.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <sstream>

#include "vpp_world/config_error.h"
#include "vpp_world/robot_limits.h"
#include "vpp_world/yaml_reader.h"

namespace vpp_world {
namespace {

Eigen::Isometry3d fromUrdf(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return t;
}

urdf::ModelInterfaceSharedPtr parse(const std::string& urdf) {
  auto m = isUrdfText(urdf) ? urdf::parseURDF(urdf) : urdf::parseURDFFile(urdf);
  if (!m) throw ConfigError(urdfName(urdf) + ": cannot parse the URDF");
  return m;
}

// URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d rpyOf(const Eigen::Matrix3d& r) {
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof(b), "%.9g", std::abs(v) < 1e-15 ? 0.0 : v);
  return b;
}

}  // namespace

CameraMount loadCameraMount(const std::string& yaml_path) {
  const YamlReader y(yaml_path);
  CameraMount m;
  m.hand = y.text("hand");
  if (y.text("frame") != kOpticalFrame) y.fail("frame", std::string("must be ") + kOpticalFrame);
  const auto t = y.fixed<3>("translation");
  const auto q = y.fixed<4>("rotation_xyzw");
  const Eigen::Quaterniond quat(q[3], q[0], q[1], q[2]);
  if (std::abs(quat.norm() - 1) > 1e-3) y.fail("rotation_xyzw", "must be a unit quaternion");
  m.hand_T_optical.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  m.hand_T_optical.linear() = quat.normalized().toRotationMatrix();
  if (m.hand_T_optical.translation().norm() > 0.5)
    y.fail("translation", "puts the camera over 0.5 m from the hand");
  if (y.has("poses")) m.poses = y.integer("poses", 0, 10000);
  if (y.has("residual_mm")) m.residual_mm = y.number("residual_mm");
  if (y.has("residual_deg")) m.residual_deg = y.number("residual_deg");
  if (y.has("stamp")) m.stamp = y.text("stamp");
  return m;
}

void writeCameraMount(const std::string& yaml_path, const CameraMount& m) {
  std::ofstream out(yaml_path);
  if (!out) throw ConfigError(yaml_path + ": cannot write");
  const Eigen::Quaterniond q(m.hand_T_optical.linear());
  const Eigen::Vector3d t = m.hand_T_optical.translation();
  out << "# The wrist camera's mount from an eye-in-hand calibration (make handeye): the optical\n"
      << "# frame (REP-103: z forward, x right, y down) in the hand link. Launch with\n"
      << "# camera_mount:=<this file> to use it in place of the URDF's nominal mount.\n"
      << "hand: " << m.hand << "\nframe: " << kOpticalFrame << "\n"
      << "translation: [" << num(t.x()) << ", " << num(t.y()) << ", " << num(t.z()) << "]   # m\n"
      << "rotation_xyzw: [" << num(q.x()) << ", " << num(q.y()) << ", " << num(q.z()) << ", " << num(q.w())
      << "]\n"
      << "poses: " << m.poses << "\nresidual_mm: " << num(m.residual_mm)
      << "\nresidual_deg: " << num(m.residual_deg) << "\nstamp: \"" << m.stamp << "\"\n";
  if (!out) throw ConfigError(yaml_path + ": write failed");
}

CameraMount nominalCameraMount(const std::string& urdf) {
  const auto model = parse(urdf);
  const auto joint = model->getJoint(kCameraJoint);
  if (!joint) throw ConfigError(urdfName(urdf) + ": has no joint '" + std::string(kCameraJoint) + "'");
  CameraMount m;
  m.hand = joint->parent_link_name;
  // From the optical frame up to the hand, through fixed joints.
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  std::string link = kOpticalFrame;
  while (link != m.hand) {
    const auto l = model->getLink(link);
    if (!l || !l->parent_joint)
      throw ConfigError(urdfName(urdf) + ": " + kOpticalFrame + " does not hang from " + m.hand);
    t = fromUrdf(l->parent_joint->parent_to_joint_origin_transform) * t;
    link = l->parent_joint->parent_link_name;
  }
  m.hand_T_optical = t;
  return m;
}

std::string urdfWithCameraMount(const std::string& urdf_path, const std::string& mount_path) {
  std::ifstream in(urdf_path);
  if (!in) throw ConfigError(urdf_path + ": cannot read the URDF");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  if (mount_path.empty()) return xml;
  const CameraMount want = loadCameraMount(mount_path);
  const CameraMount nominal = nominalCameraMount(xml);
  if (nominal.hand != want.hand)
    throw ConfigError(mount_path + ": the mount is on '" + want.hand + "', the URDF's camera_joint on '" +
                      nominal.hand + "'");
  // camera_joint's origin J with J * (camera_link -> optical) = the file's mount.
  const auto model = parse(xml);
  const Eigen::Isometry3d joint = fromUrdf(model->getJoint(kCameraJoint)->parent_to_joint_origin_transform);
  const Eigen::Isometry3d below = joint.inverse() * nominal.hand_T_optical;
  const Eigen::Isometry3d j = want.hand_T_optical * below.inverse();
  const Eigen::Vector3d rpy = rpyOf(j.linear());
  const std::string origin = "<origin xyz=\"" + num(j.translation().x()) + " " + num(j.translation().y()) +
                             " " + num(j.translation().z()) + "\" rpy=\"" + num(rpy.x()) + " " +
                             num(rpy.y()) + " " + num(rpy.z()) + "\"/>";
  const std::regex joint_element("(<joint\\s+name=\"" + std::string(kCameraJoint) +
                                 "\"[^>]*>[\\s\\S]*?)<origin[^>]*/>");
  std::smatch m;
  if (!std::regex_search(xml, m, joint_element))
    throw ConfigError(urdf_path + ": camera_joint has no <origin .../> to replace");
  xml = m.prefix().str() + m[1].str() + origin + m.suffix().str();
  return xml;
}

}  // namespace vpp_world
