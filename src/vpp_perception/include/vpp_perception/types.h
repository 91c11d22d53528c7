// Plain types of the perception core: image points, intrinsics, poses, statuses.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

#include "vpp_world/camera_model.h"

namespace vpp_perception {

using Point2 = Eigen::Vector2d;      // pixel (u right, v down), centres at integers
using Quad = std::array<Point2, 4>;  // four corners

// The pinhole of vpp_world plus the lens distortion a calibration measures.
struct Intrinsics : vpp_world::PinholeIntrinsics {
  // plumb_bob (k1, k2, p1, p2, k3) as in CameraInfo.D; all zero: an ideal camera.
  std::array<double, 5> distortion{};
  bool distorted() const {
    for (double d : distortion) {
      if (d != 0) return true;
    }
    return false;
  }
  // Normalised image coordinates of a pixel, and back.
  Eigen::Vector2d normalise(const Point2& p) const { return {(p.x() - cx) / fx, (p.y() - cy) / fy}; }
  Point2 project(const Eigen::Vector3d& c) const {
    return {fx * c.x() / c.z() + cx, fy * c.y() / c.z() + cy};
  }
};

// The ideal camera of a vpp_world model (no distortion).
inline Intrinsics fromPinhole(const vpp_world::PinholeIntrinsics& p) {
  Intrinsics k;
  static_cast<vpp_world::PinholeIntrinsics&>(k) = p;
  return k;
}

// Why a face candidate did or did not give a pose.
enum class FaceStatus {
  kOk = 0,
  kCutByBorder,   // the face touches the image border
  kNoDot,         // no red dot (hole) inside the face: corners cannot be ordered
  kAmbiguousDot,  // the dot is not clearly nearest one corner, or off the diagonal
  kNotQuad,       // the outline is not a quadrilateral
  kEdgeOn,        // seen nearly edge-on: too thin to trust
  kPoseFailed,    // the pose method gave no valid pose (behind the camera, no convergence)
};
const char* statusName(FaceStatus s);

}  // namespace vpp_perception
