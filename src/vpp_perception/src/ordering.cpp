#include "vpp_perception/ordering.h"

#include <algorithm>
#include <cmath>

namespace vpp_perception {
namespace {

double cross(const Point2& a, const Point2& b) { return a.x() * b.y() - a.y() * b.x(); }

}  // namespace

bool orderCorners(const Quad& corners, const Point2& dot, const OrderingOptions& o, Quad* ordered,
                  FaceStatus* why) {
  // Convex, in outline order: all turns the same way.
  double sign = 0;
  for (int i = 0; i < 4; ++i) {
    const double c = cross(corners[(i + 1) % 4] - corners[i], corners[(i + 2) % 4] - corners[(i + 1) % 4]);
    if (c == 0 || (sign != 0 && (c > 0) != (sign > 0))) {
      *why = FaceStatus::kNotQuad;
      return false;
    }
    sign = c;
  }
  int m1 = 0;
  double d[4];
  for (int i = 0; i < 4; ++i) {
    d[i] = (corners[i] - dot).norm();
    if (d[i] < d[m1]) m1 = i;
  }
  double second = 1e18;
  for (int i = 0; i < 4; ++i) {
    if (i != m1) second = std::min(second, d[i]);
  }
  const Point2 diag = corners[(m1 + 2) % 4] - corners[m1];
  const double off = std::abs(cross(diag.normalized(), dot - corners[m1])) / diag.norm();
  if (second < o.min_distance_ratio * d[m1] || off > o.max_off_diagonal) {
    *why = FaceStatus::kAmbiguousDot;
    return false;
  }
  // Clockwise on screen (v down) means positive turns in (u, v); reverse if needed.
  const int step = sign > 0 ? 1 : 3;
  for (int k = 0; k < 4; ++k) (*ordered)[k] = corners[(m1 + k * step) % 4];
  return true;
}

}  // namespace vpp_perception
