// The report's Denavit-Hartenberg model of the iiwa (report 2.1.1, Table 1), as corrected to
// match the real robot's joint frames (see test/README.md). Test-only reference model.
#pragma once

#include <Eigen/Geometry>
#include <array>

namespace vpp_test {

// Standard DH, T = Rot_z(theta) Trans_z(d) Trans_x(a) Rot_x(alpha).
struct DhRow {
  double a, alpha, d, theta_offset;
};

// The corrected table (lengths from ../shared/FACTS.md: L1 + L2 = 0.36, L4 = 0.42,
// L6 = 0.40, L8 = 0.126).
std::array<DhRow, 7> correctedSeedDhTable();

// The table exactly as printed in the seed (8 rows, the first one fixed).
Eigen::Isometry3d seedDhAsPrintedFlange(const std::array<double, 7>& q);

// Flange pose in the base frame from a 7-row table.
Eigen::Isometry3d dhFlange(const std::array<DhRow, 7>& table, const std::array<double, 7>& q);

}  // namespace vpp_test
