// Ordering a face's corners M1..M4 from its red dot (report 2.2, object frame of report 1.2).
//
// M1 is the corner nearest the dot p_f; M3 the corner opposite it, on the same diagonal as
// the dot; M2 and M4 follow M1 clockwise as seen from outside the face, which is
// clockwise on the screen: with v pointing down, (M2 - M1) x (M4 - M1) > 0.
#pragma once

#include "vpp_perception/types.h"

namespace vpp_perception {

struct OrderingOptions {
  // The nearest corner must be this much nearer the dot than the next one (ratio).
  double min_distance_ratio = 1.5;
  // The dot must lie within this fraction of the diagonal's length from the M1-M3 line.
  double max_off_diagonal = 0.12;
};

// `corners` in outline order (either direction); false (and `why`) if the dot does not
// identify one corner or the quad is not convex.
bool orderCorners(const Quad& corners, const Point2& dot, const OrderingOptions& o, Quad* ordered,
                  FaceStatus* why);

}  // namespace vpp_perception
