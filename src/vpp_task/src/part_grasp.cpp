#include "vpp_task/part_grasp.h"

#include <algorithm>
#include <cmath>

namespace vpp_task {

namespace {

constexpr double kAsHigh = 0.001;  // m: grasps this near in height are alike
constexpr double kAsWide = 0.001;  // m: and this near in width

// The box of `size` whose top face is centred at `top_centre`, x along `x` (level), z down.
ObjectFace levelBox(const Eigen::Vector3d& top_centre, const Eigen::Vector3d& x,
                    const Eigen::Vector3d& size) {
  ObjectFace f;
  f.size = size;
  const Eigen::Vector3d z(0, 0, -1), y = z.cross(x);
  f.pose.linear().col(0) = x;
  f.pose.linear().col(1) = y;
  f.pose.linear().col(2) = z;
  f.pose.translation() = top_centre - 0.5 * size.x() * x - 0.5 * size.y() * y;
  return f;
}

// The grasp of the part at `world_T_part` (`hull`: its hullPoints, sampled once for every pose tried).
PartGraspBox graspBoxAt(const vpp_world::PartSpec& part, const std::vector<Eigen::Vector3d>& hull,
                        const Eigen::Isometry3d& world_T_part, double surface_z, double yaw,
                        const PartGraspLimits& limits, double* grasp_height) {
  PartGraspBox out;
  double top = -1e9;
  for (const auto& p : hull) top = std::max(top, (world_T_part * p).z() - surface_z);
  const Eigen::Matrix3d r = world_T_part.linear();
  const Eigen::Vector3d part_axis = r.col(2);  // a cylinder's
  double best_height = -1e9, best_lever = 1e9;
  const Eigen::Vector3d com = world_T_part * part.com;
  std::string why = "no grasp of " + part.name + " in its definition";
  int stage = 0;  // how far the best refused grasp got: its reason is the one told
  const auto refuse = [&](int at, const std::string& reason) {
    if (at >= stage) stage = at, why = reason;
  };
  for (size_t i = 0; i < part.grasps.size(); ++i) {
    const vpp_world::PartGrasp& g = part.grasps[i];
    Eigen::Vector3d across = r * g.close_along;
    if (part.shape == "cylinder" && std::abs(part_axis.z()) < limits.max_axis_tilt) {
      across = part_axis.cross(Eigen::Vector3d::UnitZ()).normalized();  // lying: across its diameter
    } else if (part.shape == "cylinder" && std::abs(part_axis.z()) > 1 - 1e-3) {
      across.z() = 0;  // upright: any level axis is across it
      if (std::isfinite(yaw)) across = Eigen::Vector3d(std::sin(yaw), -std::cos(yaw), 0);  // x at yaw
      if (across.norm() < 1e-6) across = Eigen::Vector3d::UnitX();
      across.normalize();
    }
    if (std::abs(across.z()) > limits.max_axis_tilt) {
      refuse(1, "no grasp closes level as " + part.name + " lies");
      continue;
    }
    if (g.width > limits.max_width) {
      refuse(2, "every level grasp is wider than the fingers open");
      continue;
    }
    const Eigen::Vector3d centre = world_T_part * g.centre;
    const double height = centre.z() - surface_z;
    const double grip = std::max({height, limits.min_grip_height, top - limits.palm_clearance});
    if (grip - std::max(height, limits.min_grip_height) > limits.max_raise + 1e-9) {
      refuse(3, "every level grasp is too low for the palm to clear the part's top");
      continue;
    }
    across.z() = 0;
    across.normalize();
    const Eigen::Vector3d x = across.cross(Eigen::Vector3d(0, 0, -1));
    // The highest; of those as high, the widest (a thin leg leaves the fingers little to close
    // on); of those as wide, the one nearest over the centre of mass, which the part would
    // otherwise swing about between the pads.
    const double lever = std::abs(x.dot(com - centre));
    if (out.ok && height < best_height + kAsHigh) {
      if (height < best_height - kAsHigh || g.width < out.face.size.y() - kAsWide) continue;
      if (g.width < out.face.size.y() + kAsWide && lever >= best_lever - 1e-4) continue;
    }
    double reach = 0, radius = 0;
    for (const auto& p : hull) {
      const Eigen::Vector3d d = world_T_part * p - centre;
      reach = std::max(reach, std::abs(x.dot(d)));
      radius = std::max(radius, d.head<2>().norm());
    }
    const Eigen::Vector3d size(std::max(2 * reach, g.width + 0.001), g.width, top);
    best_height = height;
    best_lever = lever;
    out.ok = true;
    out.grasp = static_cast<int>(i);
    out.face = levelBox(Eigen::Vector3d(centre.x(), centre.y(), surface_z + top), x, size);
    out.face.grip_height = grip;
    out.face.grasp_height = height;
    out.face.part = part.name;
    out.face.part_pose = world_T_part;
    out.face.reach = radius;
  }
  if (!out.ok) out.why = why;
  *grasp_height = best_height;
  return out;
}

}  // namespace

PartGraspBox partGraspBox(const vpp_world::PartSpec& part, const Eigen::Isometry3d& world_T_part,
                          double surface_z, double yaw, const PartGraspLimits& limits) {
  const std::vector<Eigen::Vector3d> hull = part.hullPoints();
  double height = 0;
  PartGraspBox best = graspBoxAt(part, hull, world_T_part, surface_z, yaw, limits, &height);
  if (!std::isfinite(yaw)) return best;
  // A pose seen is known up to the part's symmetries: of the grasps as high, the one whose box
  // is turned nearest `yaw`.
  const auto turn = [&](const PartGraspBox& g) {
    return std::abs(std::remainder(faceYaw(g.face.pose) - yaw, 2 * M_PI));
  };
  for (size_t k = 1; k < part.symmetries.size(); ++k) {
    Eigen::Isometry3d pose = world_T_part;
    pose.linear() = world_T_part.linear() * part.symmetries[k];
    double h = 0;
    const PartGraspBox g = graspBoxAt(part, hull, pose, surface_z, yaw, limits, &h);
    if (!g.ok) continue;
    if (!best.ok || h > height + kAsHigh || (h > height - kAsHigh && turn(g) < turn(best)))
      best = g, height = h;
  }
  return best;
}

ObjectFace partBounds(const vpp_world::PartSpec& part, const Eigen::Isometry3d& world_T_part,
                      double surface_z) {
  const Eigen::Matrix3d r = world_T_part.linear();
  int level = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(r.col(k).z()) < std::abs(r.col(level).z())) level = k;
  Eigen::Vector3d x = r.col(level);
  x.z() = 0;
  x.normalize();
  const Eigen::Vector3d y = Eigen::Vector3d::UnitZ().cross(x);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const auto& p : part.hullPoints()) {
    const Eigen::Vector3d w = world_T_part * p;
    const Eigen::Vector3d local(x.dot(w), y.dot(w), w.z());
    lo = lo.cwiseMin(local), hi = hi.cwiseMax(local);
  }
  lo.z() = std::min(lo.z(), surface_z);  // a pose seen a little low still lies inside
  const Eigen::Vector3d mid = 0.5 * (lo + hi);
  ObjectFace box = levelBox(mid.x() * x + mid.y() * y + Eigen::Vector3d(0, 0, hi.z()), x, hi - lo);
  box.part = part.name;
  box.part_pose = world_T_part;
  return box;
}

Eigen::Isometry3d levelCentreFrame(const ObjectFace& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  Eigen::Vector3d x = f.pose.linear().col(0);
  x.z() = 0;
  x.normalize();
  t.linear().col(0) = x;
  t.linear().col(1) = Eigen::Vector3d::UnitZ().cross(x);
  t.linear().col(2) = Eigen::Vector3d::UnitZ();
  t.translation() = f.centre();
  return t;
}

ObjectFace footprintBox(const Eigen::Vector3d& centre, double yaw, double length, double width,
                        double height) {
  return levelBox(centre + Eigen::Vector3d(0, 0, height), Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0),
                  Eigen::Vector3d(length, width, height));
}

}  // namespace vpp_task
