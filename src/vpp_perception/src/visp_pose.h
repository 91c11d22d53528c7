// Eigen poses to and from ViSP's homogeneous matrices (private to vpp_perception's core).
#pragma once

#include <visp3/core/vpHomogeneousMatrix.h>

#include <Eigen/Geometry>

namespace vpp_perception {

inline vpHomogeneousMatrix toVisp(const Eigen::Isometry3d& t) {
  vpHomogeneousMatrix m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m[r][c] = t.linear()(r, c);
    m[r][3] = t.translation()[r];
  }
  return m;
}

inline Eigen::Isometry3d fromVisp(const vpHomogeneousMatrix& m) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = m[r][c];
    t.translation()[r] = m[r][3];
  }
  return t;
}

}  // namespace vpp_perception
