#include "seed_dh.h"

#include <cmath>

namespace vpp_test {
namespace {

Eigen::Isometry3d dh(double a, double alpha, double d, double theta) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.rotate(Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()));
  t.translate(Eigen::Vector3d(a, 0, d));
  t.rotate(Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()));
  return t;
}

}  // namespace

std::array<DhRow, 7> correctedSeedDhTable() {
  const double p = M_PI / 2;
  return {{{0, p, 0.36, M_PI},
           {0, -p, 0, 0},
           {0, -p, 0.42, 0},
           {0, p, 0, 0},
           {0, p, 0.40, 0},
           {0, -p, 0, 0},
           {0, 0, 0.126, M_PI}}};
}

Eigen::Isometry3d dhFlange(const std::array<DhRow, 7>& table, const std::array<double, 7>& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i)
    t = t * dh(table[i].a, table[i].alpha, table[i].d, q[i] + table[i].theta_offset);
  return t;
}

Eigen::Isometry3d seedDhAsPrintedFlange(const std::array<double, 7>& q) {
  const double p = M_PI / 2;
  return dh(0, 0, 0.1575, 0) * dh(0, -p, 0.2025, q[0] + M_PI) * dh(0, -p, 0, q[1] - M_PI) *
         dh(0, p, 0.42, q[2]) * dh(0, p, 0, q[3] - M_PI) * dh(0, -p, 0.40, q[4]) * dh(0, p, 0, q[5] + M_PI) *
         dh(0, 0, 0.126, q[6]);
}

}  // namespace vpp_test
