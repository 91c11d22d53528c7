// Polygon and hull geometry for the part model (private to vpp_world).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <vector>

namespace vpp_world {
namespace part_geometry {

double signedArea(const std::vector<Eigen::Vector2d>& polygon);   // > 0: counter-clockwise
bool simplePolygon(const std::vector<Eigen::Vector2d>& polygon);  // no two edges cross
// Triangles of a simple counter-clockwise polygon, by corner index.
std::vector<std::array<int, 3>> earClip(const std::vector<Eigen::Vector2d>& polygon);
// Convex pieces (corner indices, counter-clockwise): ear clipping, then Hertel-Mehlhorn merging.
std::vector<std::vector<int>> convexPieceIndices(const std::vector<Eigen::Vector2d>& polygon);
std::vector<Eigen::Vector2d> convexHull2d(std::vector<Eigen::Vector2d> points);  // counter-clockwise

// A facet of a point set's convex hull: outward normal, offset (normal . x = offset on it)
// and the points on it.
struct HullFacet {
  Eigen::Vector3d normal;
  double offset;
  std::vector<int> on;
};
// Every facet, by brute force (parts have at most a few hundred hull points).
std::vector<HullFacet> hullFacets(const std::vector<Eigen::Vector3d>& points, double eps);
// How far `q` lies inside a convex counter-clockwise polygon (negative: outside).
double distanceInside(const std::vector<Eigen::Vector2d>& convex_ccw, const Eigen::Vector2d& q);

}  // namespace part_geometry
}  // namespace vpp_world
