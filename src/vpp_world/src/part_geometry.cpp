// Polygon, hull and chord geometry behind vpp_world's part model.
#include "part_geometry.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace vpp_world {
namespace part_geometry {

namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

bool convexPolygon(const std::vector<Eigen::Vector2d>& p) {
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i)
    if (cross2(p[(i + 1) % n] - p[i], p[(i + 2) % n] - p[(i + 1) % n]) < -1e-12) return false;
  return true;
}

bool insideTriangle(const Eigen::Vector2d& q, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                    const Eigen::Vector2d& c) {
  return cross2(b - a, q - a) > 1e-12 && cross2(c - b, q - b) > 1e-12 && cross2(a - c, q - c) > 1e-12;
}

}  // namespace

double signedArea(const std::vector<Eigen::Vector2d>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) a += cross2(p[i], p[(i + 1) % p.size()]);
  return a / 2;
}

bool simplePolygon(const std::vector<Eigen::Vector2d>& p) {
  const size_t n = p.size();
  auto crosses = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                    const Eigen::Vector2d& d) {
    const double d1 = cross2(b - a, c - a), d2 = cross2(b - a, d - a), d3 = cross2(d - c, a - c),
                 d4 = cross2(d - c, b - c);
    return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
  };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours
      if (crosses(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return false;
    }
  return true;
}

std::vector<std::array<int, 3>> earClip(const std::vector<Eigen::Vector2d>& p) {
  std::vector<int> left(p.size());
  for (size_t i = 0; i < p.size(); ++i) left[i] = static_cast<int>(i);
  std::vector<std::array<int, 3>> triangles;
  while (left.size() > 3) {
    bool clipped = false;
    for (size_t k = 0; k < left.size() && !clipped; ++k) {
      const int a = left[(k + left.size() - 1) % left.size()], b = left[k], c = left[(k + 1) % left.size()];
      if (cross2(p[b] - p[a], p[c] - p[b]) <= 1e-12) continue;  // reflex or flat
      bool empty = true;
      for (const int q : left)
        if (q != a && q != b && q != c && insideTriangle(p[q], p[a], p[b], p[c])) empty = false;
      if (!empty) continue;
      triangles.push_back({a, b, c});
      left.erase(left.begin() + static_cast<long>(k));
      clipped = true;
    }
    if (!clipped) throw std::invalid_argument("earClip: the polygon is not simple and counter-clockwise");
  }
  triangles.push_back({left[0], left[1], left[2]});
  return triangles;
}

std::vector<std::vector<int>> convexPieceIndices(const std::vector<Eigen::Vector2d>& p) {
  std::vector<std::vector<int>> pieces;
  for (const auto& t : earClip(p)) pieces.push_back({t[0], t[1], t[2]});
  auto points = [&](const std::vector<int>& piece) {
    std::vector<Eigen::Vector2d> out;
    for (const int i : piece) out.push_back(p[i]);
    return out;
  };
  for (bool merged = true; merged;) {
    merged = false;
    for (size_t a = 0; a < pieces.size() && !merged; ++a)
      for (size_t b = a + 1; b < pieces.size() && !merged; ++b) {
        const auto& A = pieces[a];
        const auto& B = pieces[b];
        for (size_t i = 0; i < A.size() && !merged; ++i) {
          const int u = A[i], v = A[(i + 1) % A.size()];
          const auto at = std::find(B.begin(), B.end(), v);
          if (at == B.end() || B[(at - B.begin() + 1) % B.size()] != u) continue;
          // A from v round to u, then B from u round to v, each shared corner once.
          std::vector<int> joined;
          for (size_t k = 0; k < A.size(); ++k) joined.push_back(A[(i + 1 + k) % A.size()]);
          const size_t bu = (at - B.begin() + 1) % B.size();
          for (size_t k = 1; k + 1 < B.size(); ++k) joined.push_back(B[(bu + k) % B.size()]);
          if (!convexPolygon(points(joined))) continue;
          pieces[a] = joined;
          pieces.erase(pieces.begin() + static_cast<long>(b));
          merged = true;
        }
      }
  }
  return pieces;
}

std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 1] - h[k - 2], p[i] - h[k - 2]) <= 1e-15) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(h[k - 1] - h[k - 2], p[i - 1] - h[k - 2]) <= 1e-15) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

std::vector<HullFacet> hullFacets(const std::vector<Eigen::Vector3d>& p, double eps) {
  std::vector<HullFacet> facets;
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      for (size_t k = j + 1; k < n; ++k) {
        Eigen::Vector3d normal = (p[j] - p[i]).cross(p[k] - p[i]);
        if (normal.norm() < 1e-9) continue;
        normal.normalize();
        double d = normal.dot(p[i]);
        bool above = false, below = false;
        for (const auto& q : p) {
          const double s = normal.dot(q) - d;
          above |= s > eps;
          below |= s < -eps;
          if (above && below) break;
        }
        if (above && below) continue;
        if (above) normal = -normal, d = -d;
        bool known = false;
        for (const auto& f : facets) known |= f.normal.dot(normal) > 1 - 1e-9 && std::abs(f.offset - d) < eps;
        if (known) continue;
        HullFacet f{normal, d, {}};
        for (size_t q = 0; q < n; ++q)
          if (std::abs(normal.dot(p[q]) - d) <= eps) f.on.push_back(static_cast<int>(q));
        facets.push_back(f);
      }
  return facets;
}

double distanceInside(const std::vector<Eigen::Vector2d>& convex_ccw, const Eigen::Vector2d& q) {
  double least = std::numeric_limits<double>::infinity();
  const size_t n = convex_ccw.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = convex_ccw[(i + 1) % n] - convex_ccw[i];
    least = std::min(least, cross2(e, q - convex_ccw[i]) / e.norm());
  }
  return least;
}

}  // namespace part_geometry
}  // namespace vpp_world
