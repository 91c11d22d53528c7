// Distances between the primitives of the collision model: capsules (a segment swept by a
// ball; a sphere is a capsule of zero length), boxes, cylinders and the floor plane.
// Signed: negative when the shapes overlap (then |d| is a penetration estimate).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>

namespace vpp_motion {

class ExactShape;  // collision_model.h

struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();  // segment ends
  double radius = 0;
};

// A box (full extents `size`) or a z-aligned cylinder in its own frame `pose`.
struct Solid {
  enum class Type { kBox, kCylinder, kHalfSpaceBelowZ0 } type = Type::kBox;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d inverse = Eigen::Isometry3d::Identity();
  Eigen::Vector3d half = Eigen::Vector3d::Zero();  // box half extents; cylinder (r, r, half length)
  Eigen::Vector3d aabb_min = Eigen::Vector3d::Zero(), aabb_max = Eigen::Vector3d::Zero();
  // What the box stands for when that is not a box (a part lying in the scene): the box
  // encloses it, and a pair nearer the box than a query needs is measured against it.
  std::shared_ptr<const ExactShape> exact{};
};

Solid makeBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size);
Solid makeCylinder(const Eigen::Isometry3d& pose, double radius, double length);
Solid makeFloor();  // the half space z < 0

// Signed distance of a point to a solid (exact for boxes, cylinders and the floor).
double pointSolidDistance(const Eigen::Vector3d& p, const Solid& s);

// Signed distance between a capsule and a solid. The solid's signed distance is convex
// along the segment, so a golden-section search brackets its minimum to 1e-3 of the
// length; the result is a lower bound, at most 1e-3 of the segment's length below the truth.
double capsuleSolidDistance(const Capsule& c, const Solid& s);

// Distance between two segments' closest points (Ericson, Real-Time Collision Detection
// 5.1.9), minus both radii.
double capsuleCapsuleDistance(const Capsule& c1, const Capsule& c2);

// The eight corners of a box solid, in the world frame.
std::array<Eigen::Vector3d, 8> boxCorners(const Solid& box);

// Signed distance between a box solid and a box, cylinder or the floor: the smallest
// distance of each box's 12 edges to the other solid (a cylinder counts as its enclosing
// box). Disjoint convex polyhedra are closest at a point of an edge of one of them, so this
// is the distance, less at most the segment search's tolerance; overlapping ones give a
// value <= 0 (an edge of one of two overlapping polyhedra meets the other).
double boxSolidDistance(const Solid& box, const Solid& s);

// Lower bound of capsuleSolidDistance from axis-aligned boxes: cheap rejection.
double capsuleSolidAabbGap(const Capsule& c, const Solid& s);

// Distance between two axis-aligned boxes (0 when they overlap).
inline double aabbGap(const Eigen::Vector3d& min1, const Eigen::Vector3d& max1, const Eigen::Vector3d& min2,
                      const Eigen::Vector3d& max2) {
  return (min2 - max1).cwiseMax(min1 - max2).cwiseMax(0.0).norm();
}

}  // namespace vpp_motion
