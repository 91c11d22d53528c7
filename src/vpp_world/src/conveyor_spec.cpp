#include "vpp_world/conveyor_spec.h"

#include "vpp_world/scene_spec.h"

namespace vpp_world {
namespace {

Primitive box(const std::string& name, const Eigen::Isometry3d& pose, const Eigen::Vector3d& size,
              const std::array<double, 4>& rgba) {
  Primitive p;
  p.name = name;
  p.type = Primitive::Type::kBox;
  p.pose = pose;
  p.box_size = size;
  p.rgba = rgba;
  return p;
}

}  // namespace

Eigen::Vector3d ConveyorSpec::surfacePoint(double s, double lateral, double height) const {
  return pose * Eigen::Vector3d(s - length / 2, lateral, height);
}

Eigen::Vector3d ConveyorSpec::trayCentre() const {
  Eigen::Vector3d c = surfacePoint(length + tray_size.x() / 2 - 0.02);
  c.z() = 0;
  return c;
}

std::vector<Primitive> ConveyorSpec::obstacles() const {
  std::vector<Primitive> out;
  const Eigen::Isometry3d along(pose.linear());  // the belt's axes at the world's origin
  const auto at = [&](const Eigen::Vector3d& p) {
    Eigen::Isometry3d t = along;
    t.translation() = p;
    return t;
  };
  out.push_back(
      box(kConveyorBelt, at(surfacePoint(length / 2, 0, -thickness / 2)), {length, width, thickness}, rgba));
  // A leg under each end, from the floor to the belt.
  const double bottom = pose.translation().z() - thickness;
  for (const double s : {0.06, length - 0.06}) {
    Eigen::Vector3d c = surfacePoint(s);
    c.z() = bottom / 2;
    out.push_back(box(std::string("conveyor_leg_") + (s < length / 2 ? "upstream" : "downstream"), at(c),
                      {0.06, width, bottom}, frame_rgba));
  }
  const Eigen::Vector3d tray = trayCentre();
  const Eigen::Vector3d inner = tray_size;
  const double w = tray_wall;
  out.push_back(box("conveyor_tray/bottom", at(tray + Eigen::Vector3d(0, 0, w / 2)),
                    {inner.x() + 2 * w, inner.y() + 2 * w, w}, frame_rgba));
  for (const int side : {-1, 1}) {
    const Eigen::Vector3d off_x = along.linear() * Eigen::Vector3d(side * (inner.x() + w) / 2, 0, 0);
    const Eigen::Vector3d off_y = along.linear() * Eigen::Vector3d(0, side * (inner.y() + w) / 2, 0);
    const Eigen::Vector3d up(0, 0, w + inner.z() / 2);
    out.push_back(box("conveyor_tray/wall_" + std::string(side < 0 ? "upstream" : "downstream"),
                      at(tray + off_x + up), {w, inner.y() + 2 * w, inner.z()}, frame_rgba));
    out.push_back(box("conveyor_tray/wall_" + std::string(side < 0 ? "right" : "left"), at(tray + off_y + up),
                      {inner.x(), w, inner.z()}, frame_rgba));
  }
  return out;
}

}  // namespace vpp_world
