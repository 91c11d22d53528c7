#include "vpp_task/grasp.h"

#include <cmath>

#include "vpp_world/gripper_rating.h"

namespace vpp_task {

Eigen::Vector3d cubeCentre(const Eigen::Isometry3d& face, double edge) {
  return face * Eigen::Vector3d(0.5 * edge, 0.5 * edge, 0.5 * edge);
}

ObjectFace objectAt(const Eigen::Isometry3d& centre, const Eigen::Vector3d& size) {
  return ObjectFace{centre * Eigen::Translation3d(-0.5 * size), size};
}

double closingWidth(const ObjectFace& face, int quarter_turns) {
  // Turned by an even number of quarters the fingers close along the face's y, else its x.
  return (quarter_turns % 2 == 0) ? face.size.y() : face.size.x();
}

bool closesAcross(const ObjectFace& face, int quarter_turns, bool wide) {
  const double across = closingWidth(face, quarter_turns);
  return wide ? across >= face.size.head<2>().maxCoeff() - 1e-6 : across <= face.graspWidth() + 1e-6;
}

Eigen::Isometry3d graspToolPose(const ObjectFace& face, const Eigen::Vector3d& preferred_x, bool wide) {
  Eigen::Isometry3d best = Eigen::Isometry3d::Identity();
  double best_dot = -2;
  for (int k = 0; k < 4; ++k) {
    if (!closesAcross(face, k, wide)) continue;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() =
        face.pose.linear() * Eigen::AngleAxisd(k * M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    t.translation() = face.centre();
    const double d = t.linear().col(0).dot(preferred_x.normalized());
    if (d > best_dot) best_dot = d, best = t;
  }
  return best;
}

HeldCube heldCube(const ObjectFace& in_tool) {
  HeldCube c;
  c.centre = in_tool.centre();
  if (in_tool.reach <= 0) {
    c.edge = in_tool.size.maxCoeff();
    return c;
  }
  // The face box, its x and y widened about its centre to +-reach (face frame: [0, size]).
  const Eigen::Vector3d half(in_tool.reach, in_tool.reach, 0.5 * in_tool.size.z());
  const Eigen::Vector3d mid = 0.5 * in_tool.size;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner(k & 1 ? half.x() : -half.x(), k & 2 ? half.y() : -half.y(),
                                 k & 4 ? half.z() : -half.z());
    const Eigen::Vector3d p = in_tool.pose * (mid + corner);
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  c.edge = (hi - lo).maxCoeff();
  c.centre = 0.5 * (lo + hi);
  return c;
}

Eigen::Isometry3d backOff(const Eigen::Isometry3d& tool, double distance) {
  Eigen::Isometry3d t = tool;
  t.translation() -= distance * tool.linear().col(2);
  return t;
}

Eigen::Isometry3d tiltedGrasp(const Eigen::Isometry3d& grasp, double tilt, const ObjectFace& face) {
  // The object's side along the tool's x (the way it tilts), and its height.
  const double along = (face.pose.linear().transpose() * grasp.linear().col(0)).cwiseAbs().dot(face.size);
  const double height = face.size.z();
  const Eigen::Isometry3d tilted = grasp * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY());
  return backOff(tilted, 0.5 * (along * std::abs(std::sin(tilt)) + height * std::cos(tilt) - height));
}

bool tiltedGraspHolds(const ObjectFace& face, const Eigen::Isometry3d& tilted_pick) {
  constexpr double kPadHold = 0.005;  // m inside the pads' edges
  if (face.grasp_height < 0) return true;
  const Eigen::Vector3d centre = face.pose * Eigen::Vector3d(0.5 * face.size.x(), 0.5 * face.size.y(),
                                                             face.size.z() - face.grasp_height);
  const Eigen::Vector3d in_tool = tilted_pick.inverse() * centre;
  return std::abs(in_tool.z()) <= 0.5 * vpp_world::kPadHeight - kPadHold &&
         std::abs(in_tool.x()) <= 0.5 * vpp_world::kPadWidth - kPadHold;
}

Eigen::Isometry3d placeToolPose(const Eigen::Isometry3d& tool_to_face, const Eigen::Vector3d& size,
                                const Eigen::Vector3d& centre, double yaw) {
  // The face at the target: z (into the object) pointing down, x at `yaw`.
  Eigen::Isometry3d face = Eigen::Isometry3d::Identity();
  face.linear() =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  face.translation() = centre - face.linear() * (0.5 * size);
  return face * tool_to_face.inverse();
}

ObjectFace topFace(const ObjectFace& any_face) {
  const Eigen::Matrix3d axes = any_face.pose.linear();
  int up = 0;
  double best = -2;
  Eigen::Vector3d n_up = Eigen::Vector3d::UnitZ();
  for (int k = 0; k < 3; ++k) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d a = sign * axes.col(k);
      if (a.z() > best) best = a.z(), up = k, n_up = a;
    }
  }
  const int along_x = (up + 1) % 3, along_y = (up + 2) % 3;
  ObjectFace f;
  if (up == 2 && any_face.pose.linear().col(2).z() < 0)  // the same top
    f.grip_height = any_face.grip_height, f.grasp_height = any_face.grasp_height;
  f.reach = any_face.reach;  // the object's, whichever face is up
  f.part = any_face.part, f.part_pose = any_face.part_pose, f.exact = any_face.exact;
  f.height_cell = any_face.height_cell, f.height_cells_x = any_face.height_cells_x,
  f.heights = any_face.heights;
  f.size = Eigen::Vector3d(any_face.size[along_x], any_face.size[along_y], any_face.size[up]);
  f.pose.linear().col(0) = axes.col(along_x);
  f.pose.linear().col(2) = -n_up;
  f.pose.linear().col(1) = f.pose.linear().col(2).cross(axes.col(along_x));
  const Eigen::Vector3d c = any_face.centre();
  f.pose.translation() = c -
                         0.5 * (f.size.x() * f.pose.linear().col(0) + f.size.y() * f.pose.linear().col(1)) +
                         0.5 * f.size.z() * n_up;
  return f;
}

namespace {
struct Footprint {
  Eigen::Vector2d centre, axis[2];
  double half[2];
};
Footprint footprintOf(const ObjectFace& any_face) {
  const ObjectFace top = topFace(any_face);
  Footprint f;
  f.centre = top.centre().head<2>();
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector2d a = top.pose.linear().col(k).head<2>();
    f.axis[k] = a.norm() > 1e-9 ? a.normalized() : Eigen::Vector2d::Unit(k);
    f.half[k] = 0.5 * top.size[k];
  }
  return f;
}
double extentAlong(const Footprint& f, const Eigen::Vector2d& u) {
  return f.half[0] * std::abs(f.axis[0].dot(u)) + f.half[1] * std::abs(f.axis[1].dot(u));
}
}  // namespace

bool footprintsCloserThan(const ObjectFace& a, const ObjectFace& b, double margin) {
  // Separating axes: the rectangles are apart when on one of their four edge directions
  // their projections are.
  const Footprint fa = footprintOf(a), fb = footprintOf(b);
  const Eigen::Vector2d d = fb.centre - fa.centre;
  for (const Eigen::Vector2d& u : {fa.axis[0], fa.axis[1], fb.axis[0], fb.axis[1]})
    if (std::abs(d.dot(u)) > extentAlong(fa, u) + extentAlong(fb, u) + margin) return false;
  return true;
}

bool discCloserThan(const Eigen::Vector2d& centre, double radius, const ObjectFace& b, double margin) {
  const Footprint f = footprintOf(b);
  const Eigen::Vector2d d = centre - f.centre;
  Eigen::Vector2d outside;  // of the rectangle, along its axes
  for (int k = 0; k < 2; ++k) outside[k] = std::max(0.0, std::abs(d.dot(f.axis[k])) - f.half[k]);
  return outside.norm() <= radius + margin;
}

double faceYaw(const Eigen::Isometry3d& face) {
  const Eigen::Vector3d x = face.linear().col(0);
  return std::atan2(x.y(), x.x());
}

}  // namespace vpp_task
