// The camera-calibration checkerboard: one definition for the board the simulator shows
// and the one calibration looks for.
#pragma once

namespace vpp_world {

struct Checkerboard {
  int inner_cols = 8;    // inner corners along the board's x
  int inner_rows = 6;    // and y
  double square = 0.02;  // m
};

}  // namespace vpp_world
