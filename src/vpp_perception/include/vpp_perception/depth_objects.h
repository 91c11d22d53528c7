// Objects from a registered depth image, ROS-free: the support plane (RANSAC), what stands
// above it (clusters of pixels, split where the depth jumps), each cluster's footprint and
// height, and its match against the known parts (config/parts.yaml) as pose hypotheses, one per
// resting face and footprint turn that fits, each refined on the plane (x, y, yaw) to the
// cluster's points and scored by their distance to the part's surface; a hypothesis the camera
// sees through (the depth reads beyond its surface over a tenth of what faces the camera) is
// dropped. A cluster that fits no part is an unknown object.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <vector>

#include "vpp_world/camera_model.h"
#include "vpp_world/part_model.h"

namespace vpp_perception {

// One depth frame: metres along the optical axis (0 or NaN: no reading), rows from the top,
// the camera's intrinsics and its pose in the world at the frame's stamp.
struct DepthView {
  int width = 0, height = 0;
  const float* metres = nullptr;
  vpp_world::PinholeIntrinsics k;
  Eigen::Isometry3d world_T_camera = Eigen::Isometry3d::Identity();
  float at(int u, int v) const { return metres[static_cast<size_t>(v) * width + u]; }
};

struct SupportPlane {
  Eigen::Vector3d normal{0, 0, 1};  // world, upward
  double offset = 0;                // normal . x = offset on it
  int inliers = 0;
  double height(const Eigen::Vector3d& world) const { return normal.dot(world) - offset; }
};

struct DepthObjectOptions {
  int stride = 2;                  // px: every stride-th pixel of each stride-th row is used
  double min_height = 0.004;       // m above the plane: an object's point
  double plane_tolerance = 0.003;  // m: a RANSAC inlier
  int ransac_iterations = 200;
  double max_tilt_deg = 10;           // the plane's normal at most this far from world z
  double jump = 0.008;                // m: neighbours farther apart in depth are not one object
  int min_points = 60;                // sampled points: fewer is noise
  double size_tolerance = 0.006;      // m: footprint sides and height against a part's
  double hidden_allowance = 0.012;    // m: a footprint side may be this much shorter (a face seen too
                                      // obliquely reads no depth)
  double merge_distance = 0.004;      // m: clusters whose footprints come this near are one object
  double max_mean_distance = 0.0025;  // m: a hypothesis's points' mean distance to the surface, at most
  double max_see_through = 0.1;       // a hypothesis's see-through fraction, at most
  double see_through_margin = 0.005;  // m: depth read this far beyond its surface sees through it
  double height_cell = 0.01;          // m: the cells of an unknown object's height map (clusterHeights)
};

struct DepthCluster {
  std::vector<Eigen::Vector3d> points;  // world
  std::vector<Eigen::Vector2i> pixels;  // where they were sampled
  Eigen::Vector2d centre{0, 0};         // m: the footprint rectangle's centre (world x, y)
  double length = 0, width = 0;         // m: its sides, length >= width
  double yaw = 0;                       // rad: of its length side about world z
  double height = 0;                    // m: the top's above the plane (98th percentile)
  bool touches_border = false;          // reaches the image's edge: maybe cut
};

struct PartHypothesis {
  int part = -1;  // into the catalogue
  int face = -1;  // into its resting_faces
  Eigen::Isometry3d world_T_part = Eigen::Isometry3d::Identity();
  double mean_distance = 0;    // m: of the cluster's points to its surface
  double inlier_fraction = 0;  // of the points within 3 mm of it
  // Of its surface facing the camera, the fraction where the depth reads beyond it (the camera
  // sees through where it would be: a box hypothesis over an L's notch).
  double see_through = 0;
};

struct DepthObject {
  DepthCluster cluster;
  std::vector<PartHypothesis> hypotheses;  // best first (least mean distance)
  bool known() const { return !hypotheses.empty(); }
};

struct DepthScene {
  SupportPlane plane;
  std::vector<DepthObject> objects;
  bool plane_found = false;
};

// A cluster's heights above the plane on a grid of `cell` (m) squares over its footprint
// rectangle, from the corner at -length/2, -width/2 in its frame (x along the length side),
// row-major, x fastest: each cell the highest point in it; a cell with none the highest of its
// eight neighbours (a hole in the depth, or the outline's edge), else 0 (air).
struct HeightMap {
  double cell = 0;
  int cells_x = 0, cells_y = 0;
  std::vector<float> heights;  // m
};
HeightMap clusterHeights(const DepthCluster& cluster, const SupportPlane& plane, double cell);

// The plane, the clusters above it and their hypotheses; `seed` draws RANSAC's samples.
DepthScene findDepthObjects(const DepthView& view, const vpp_world::PartCatalogue& parts,
                            const DepthObjectOptions& options, uint32_t seed = 1);

// The fraction of part `p`'s surface facing the camera, at `world_T_part`, where `view` reads
// `margin` or more beyond it (seen within 24 deg of edge-on: not counted).
double seeThroughFraction(const vpp_world::PartSpec& p, const Eigen::Isometry3d& world_T_part,
                          const DepthView& view, double margin);

// Part resting on face `f` on `plane`, its origin over world (x, y), turned `yaw` about the
// plane's normal from the face's own orientation.
Eigen::Isometry3d restingPose(const vpp_world::RestingFace& f, const SupportPlane& plane, double x, double y,
                              double yaw);

// The pose resting on face `f` on `plane` nearest `world_T_part`: its origin's x, y and its yaw
// kept, its tilt off the face and its height dropped. False when it leans more than `max_tilt`
// (rad) off the face or is not finite.
bool restOnPlane(const vpp_world::RestingFace& f, const SupportPlane& plane,
                 const Eigen::Isometry3d& world_T_part, double max_tilt, Eigen::Isometry3d* rested);

// The footprint (rectangle sides, length >= width) and top height of part `p` resting on face `f`.
void restingFootprint(const vpp_world::PartSpec& p, const vpp_world::RestingFace& f, double* length,
                      double* width, double* height);

}  // namespace vpp_perception
