#include "vpp_motion/geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vpp_motion {

namespace {

void setAabb(Solid* s, const Eigen::Vector3d& local_half) {
  // The world AABB of an oriented box with these half extents.
  const Eigen::Matrix3d abs_r = s->pose.linear().cwiseAbs();
  const Eigen::Vector3d ext = abs_r * local_half;
  s->aabb_min = s->pose.translation() - ext;
  s->aabb_max = s->pose.translation() + ext;
}

}  // namespace

Solid makeBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& size) {
  Solid s;
  s.type = Solid::Type::kBox;
  s.pose = pose;
  s.inverse = pose.inverse();
  s.half = 0.5 * size;
  setAabb(&s, s.half);
  return s;
}

Solid makeCylinder(const Eigen::Isometry3d& pose, double radius, double length) {
  Solid s;
  s.type = Solid::Type::kCylinder;
  s.pose = pose;
  s.inverse = pose.inverse();
  s.half = Eigen::Vector3d(radius, radius, 0.5 * length);
  setAabb(&s, s.half);
  return s;
}

Solid makeFloor() {
  Solid s;
  s.type = Solid::Type::kHalfSpaceBelowZ0;
  const double big = 1e9;
  s.aabb_min = Eigen::Vector3d(-big, -big, -big);
  s.aabb_max = Eigen::Vector3d(big, big, 0.0);
  return s;
}

namespace {

// Signed distance of a point given in the solid's own frame (box or cylinder).
double localDistance(const Eigen::Vector3d& p, const Solid& s) {
  if (s.type == Solid::Type::kBox) {
    const Eigen::Vector3d q = p.cwiseAbs() - s.half;
    const double outside = q.cwiseMax(0.0).norm();
    const double inside = std::min(q.maxCoeff(), 0.0);
    return outside + inside;
  }
  // Cylinder about z: a 2-D box in (radial distance, |z|).
  const double dr = std::hypot(p.x(), p.y()) - s.half.x();
  const double dz = std::abs(p.z()) - s.half.z();
  const double outside = std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
  const double inside = std::min(std::max(dr, dz), 0.0);
  return outside + inside;
}

}  // namespace

double pointSolidDistance(const Eigen::Vector3d& p_world, const Solid& s) {
  if (s.type == Solid::Type::kHalfSpaceBelowZ0) return p_world.z();
  return localDistance(s.inverse * p_world, s);
}

double capsuleSolidDistance(const Capsule& c, const Solid& s) {
  if (s.type == Solid::Type::kHalfSpaceBelowZ0) return std::min(c.a.z(), c.b.z()) - c.radius;
  // In the solid's frame once, not at every step of the search.
  const Eigen::Vector3d a = s.inverse * c.a, d = s.inverse.linear() * (c.b - c.a);
  auto f = [&](double t) { return localDistance(a + t * d, s); };
  if (d.squaredNorm() < 1e-18) return f(0.0) - c.radius;
  // Golden-section search of the convex f on [0, 1].
  constexpr double kInvPhi = 0.6180339887498949;
  double lo = 0, hi = 1;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  while (hi - lo > 1e-3) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = f(x2);
    }
  }
  // The minimum lies in [lo, hi] and f changes by at most |d| per unit of t there, so
  // subtracting (hi - lo) |d| keeps the answer a lower bound (conservative).
  const double best = std::min({f1, f2, f(0.0), f(1.0)});
  return best - c.radius - (hi - lo) * std::sqrt(d.squaredNorm());
}

std::array<Eigen::Vector3d, 8> boxCorners(const Solid& box) {
  std::array<Eigen::Vector3d, 8> out;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d sign(k & 1 ? 1 : -1, k & 2 ? 1 : -1, k & 4 ? 1 : -1);
    out[k] = box.pose * box.half.cwiseProduct(sign);
  }
  return out;
}

namespace {

// The smallest distance of the box's edges (corners k and k | bit, for the corners k
// without that bit) to the solid.
double edgesToSolid(const std::array<Eigen::Vector3d, 8>& corners, const Solid& s, double best) {
  for (int k = 0; k < 8; ++k) {
    for (int bit = 1; bit < 8; bit <<= 1) {
      if (k & bit) continue;
      const Eigen::Vector3d &a = corners[k], &b = corners[k | bit];
      // An edge whose box is farther from the solid's than the best so far cannot beat it.
      if (aabbGap(a.cwiseMin(b), a.cwiseMax(b), s.aabb_min, s.aabb_max) >= std::max(best, 1e-12)) continue;
      best = std::min(best, capsuleSolidDistance(Capsule{a, b, 0.0}, s));
    }
  }
  return best;
}

}  // namespace

double boxSolidDistance(const Solid& box, const Solid& s) {
  const auto corners = boxCorners(box);
  if (s.type == Solid::Type::kHalfSpaceBelowZ0) {
    double z = corners[0].z();
    for (const auto& c : corners) z = std::min(z, c.z());
    return z;
  }
  Solid other = s;
  other.type = Solid::Type::kBox;  // a cylinder's half extents are its enclosing box's
  const double d = edgesToSolid(corners, other, std::numeric_limits<double>::infinity());
  return edgesToSolid(boxCorners(other), box, d);
}

double capsuleCapsuleDistance(const Capsule& c1, const Capsule& c2) {
  const Eigen::Vector3d d1 = c1.b - c1.a, d2 = c2.b - c2.a, r = c1.a - c2.a;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  constexpr double kEps = 1e-12;
  double s = 0, t = 0;
  if (a <= kEps && e <= kEps) {
    s = t = 0;
  } else if (a <= kEps) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kEps) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > kEps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  const Eigen::Vector3d p1 = c1.a + s * d1, p2 = c2.a + t * d2;
  return (p1 - p2).norm() - c1.radius - c2.radius;
}

double capsuleSolidAabbGap(const Capsule& c, const Solid& s) {
  const Eigen::Vector3d cmin = c.a.cwiseMin(c.b).array() - c.radius;
  const Eigen::Vector3d cmax = c.a.cwiseMax(c.b).array() + c.radius;
  const Eigen::Vector3d gap = (s.aabb_min - cmax).cwiseMax(cmin - s.aabb_max).cwiseMax(0.0);
  return gap.norm();
}

}  // namespace vpp_motion
