#include "vpp_perception/depth_objects.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <opencv2/imgproc.hpp>
#include <random>

namespace vpp_perception {

namespace {

constexpr double kInlier = 0.003;   // m: a point this near the surface fits it
constexpr int kRefinePoints = 600;  // points a hypothesis is refined and scored on
constexpr int kRefineIterations = 10;
constexpr int kManyFacesOfAKind = 4;
constexpr double kHigherPlaneGap = 0.02;  // m
constexpr double kHigherPlaneShare = 0.4;
constexpr double kSeeThroughMinCos =
    0.4;  // cos 66 deg  // more faces of one kind: a solid of revolution's facets, one tried

// The plane through three points, normal upward; false when degenerate or too tilted.
bool planeOf(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double min_cos,
             SupportPlane* p) {
  Eigen::Vector3d n = (b - a).cross(c - a);
  if (n.norm() < 1e-9) return false;
  n.normalize();
  if (n.z() < 0) n = -n;
  if (n.z() < min_cos) return false;
  p->normal = n;
  p->offset = n.dot(a);
  return true;
}

// Least squares plane through points (their centroid and least-variance direction).
void refinePlane(const std::vector<Eigen::Vector3d>& pts, SupportPlane* p) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& q : pts) c += q;
  c /= pts.size();
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& q : pts) cov += (q - c) * (q - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> e(cov);
  Eigen::Vector3d n = e.eigenvectors().col(0);
  if (n.z() < 0) n = -n;
  p->normal = n;
  p->offset = n.dot(c);
}

cv::RotatedRect footprintRect(const std::vector<Eigen::Vector2d>& xy) {
  std::vector<cv::Point2f> pts;
  pts.reserve(xy.size());
  for (const auto& q : xy) pts.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
  return cv::minAreaRect(pts);
}

// Sides (length >= width) and the yaw of the length side of a rectangle.
void sides(const cv::RotatedRect& r, double* length, double* width, double* yaw) {
  double a = r.angle * M_PI / 180;
  double l = r.size.width, w = r.size.height;
  if (w > l) std::swap(l, w), a += M_PI / 2;
  *length = l, *width = w, *yaw = a;
}

struct SurfaceSample {
  Eigen::Vector3d point, normal;
};

struct FaceFootprint {
  double length, width, height, yaw;
  Eigen::Vector2d centre;  // of the rectangle, in the resting part's x, y (origin over 0, 0)
  // m: how much shorter each side may read because only steep surfaces cover that much of it
  // (seen from aside, a surface tilted toward grazing reads no depth).
  double hideable_length = 0, hideable_width = 0;
};

constexpr double kReadableCos = 0.7071;  // surfaces tilted up to 45 deg read from any view of them

// The part resting on `f`; with `samples`, the sides its steep surfaces alone cover.
FaceFootprint faceFootprint(const vpp_world::PartSpec& p, const vpp_world::RestingFace& f,
                            const std::vector<SurfaceSample>* samples = nullptr) {
  const Eigen::Quaterniond q = f.orientation();
  std::vector<Eigen::Vector2d> xy;
  double top = -1e9, bottom = 1e9;
  for (const auto& h : p.hullPoints()) {
    const Eigen::Vector3d r = q * h;
    xy.emplace_back(r.x(), r.y());
    top = std::max(top, r.z()), bottom = std::min(bottom, r.z());
  }
  const cv::RotatedRect rect = footprintRect(xy);
  FaceFootprint out;
  sides(rect, &out.length, &out.width, &out.yaw);
  out.height = top - bottom;
  out.centre = Eigen::Vector2d(rect.center.x, rect.center.y);
  if (!samples) return out;
  const Eigen::Vector2d l(std::cos(out.yaw), std::sin(out.yaw)), w(-l.y(), l.x());
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (const auto& s : *samples) {
    if ((q * s.normal).z() < kReadableCos) continue;
    const Eigen::Vector3d r = q * s.point;
    const double a[2] = {l.dot(r.head<2>()), w.dot(r.head<2>())};
    for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], a[k]), hi[k] = std::max(hi[k], a[k]);
  }
  if (hi[0] < lo[0]) return out;
  out.hideable_length = std::max(0.0, out.length - (hi[0] - lo[0]));
  out.hideable_width = std::max(0.0, out.width - (hi[1] - lo[1]));
  return out;
}

double huber(double d) {
  const double a = std::abs(d), k = 0.002;
  return a <= k ? 0.5 * d * d : k * (a - 0.5 * k);
}

double cost(const vpp_world::PartSpec& p, const Eigen::Isometry3d& world_T_part,
            const std::vector<Eigen::Vector3d>& pts) {
  const Eigen::Isometry3d part_T_world = world_T_part.inverse();
  double c = 0;
  for (const auto& q : pts) c += huber(p.distance(part_T_world * q));
  return c;
}

PartHypothesis refine(const vpp_world::PartCatalogue& parts, int part, int face, const SupportPlane& plane,
                      double x, double y, double yaw, const std::vector<Eigen::Vector3d>& pts) {
  const vpp_world::PartSpec& p = parts.parts[part];
  const vpp_world::RestingFace& f = p.resting_faces[face];
  Eigen::Vector3d s(x, y, yaw);
  auto at = [&](const Eigen::Vector3d& v) { return cost(p, restingPose(f, plane, v[0], v[1], v[2]), pts); };
  double current = at(s);
  const Eigen::Vector3d step(2e-4, 2e-4, 2e-3);
  for (int it = 0; it < kRefineIterations; ++it) {
    // Newton on the cost with central differences (3 parameters), then a step back if worse.
    Eigen::Vector3d g;
    Eigen::Matrix3d h;
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d a = s, b = s;
      a[i] += step[i], b[i] -= step[i];
      const double ca = at(a), cb = at(b);
      g[i] = (ca - cb) / (2 * step[i]);
      h(i, i) = (ca - 2 * current + cb) / (step[i] * step[i]);
      for (int j = 0; j < i; ++j) {
        Eigen::Vector3d pp = s, pm = s, mp = s, mm = s;
        pp[i] += step[i], pp[j] += step[j];
        pm[i] += step[i], pm[j] -= step[j];
        mp[i] -= step[i], mp[j] += step[j];
        mm[i] -= step[i], mm[j] -= step[j];
        h(i, j) = h(j, i) = (at(pp) - at(pm) - at(mp) + at(mm)) / (4 * step[i] * step[j]);
      }
    }
    Eigen::Vector3d delta = -(h + 1e-9 * Eigen::Matrix3d::Identity()).ldlt().solve(g);
    if (!delta.allFinite() || (h.diagonal().array() <= 0).any())
      delta = -g.cwiseProduct(step.cwiseProduct(step)) * 1e3;
    delta[0] = std::clamp(delta[0], -0.005, 0.005);
    delta[1] = std::clamp(delta[1], -0.005, 0.005);
    delta[2] = std::clamp(delta[2], -0.1, 0.1);
    bool improved = false;
    for (int half = 0; half < 5 && !improved; ++half, delta /= 2) {
      const double c = at(s + delta);
      if (c < current) s += delta, current = c, improved = true;
    }
    if (!improved || delta.head<2>().norm() < 1e-6) break;
  }
  PartHypothesis out;
  out.part = part, out.face = face;
  out.world_T_part = restingPose(f, plane, s[0], s[1], s[2]);
  const Eigen::Isometry3d part_T_world = out.world_T_part.inverse();
  double sum = 0;
  int in = 0;
  for (const auto& q : pts) {
    const double d = std::abs(p.distance(part_T_world * q));
    sum += d;
    in += d <= kInlier;
  }
  out.mean_distance = sum / pts.size();
  out.inlier_fraction = static_cast<double>(in) / pts.size();
  return out;
}

// A cluster's footprint rectangle on the plane and the height of its top.
void measure(DepthCluster* c, const SupportPlane& plane) {
  std::vector<Eigen::Vector2d> xy;
  std::vector<double> heights;
  for (const auto& q : c->points) {
    const Eigen::Vector3d on_plane = q - plane.height(q) * plane.normal;
    xy.emplace_back(on_plane.x(), on_plane.y());
    heights.push_back(plane.height(q));
  }
  const cv::RotatedRect rect = footprintRect(xy);
  sides(rect, &c->length, &c->width, &c->yaw);
  c->centre = Eigen::Vector2d(rect.center.x, rect.center.y);
  std::nth_element(heights.begin(), heights.begin() + heights.size() * 98 / 100, heights.end());
  c->height = heights[heights.size() * 98 / 100];
}

// Clusters of one object split where the camera cannot see between them (an L's upright
// leg hides part of its lying one) or a face read no depth: two clusters are one object when
// one comes within `distance` of the other's footprint or of the plane it hides from the
// camera (each point's shadow along its ray down to the plane).
void mergeNearClusters(std::vector<DepthObject>* objects, const SupportPlane& plane,
                       const Eigen::Vector3d& camera, double distance) {
  const double cell = distance / 2;
  std::map<std::pair<long, long>, int> owner;
  std::vector<int> parent(objects->size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
  std::function<int(int)> root = [&](int i) { return parent[i] == i ? i : parent[i] = root(parent[i]); };
  auto mark = [&](int i, const Eigen::Vector3d& on_plane) {
    const long cu = std::lround(on_plane.x() / cell), cv = std::lround(on_plane.y() / cell);
    for (long du = -1; du <= 1; ++du)
      for (long dv = -1; dv <= 1; ++dv) {
        const auto it = owner.find({cu + du, cv + dv});
        if (it != owner.end() && root(it->second) != root(i)) parent[root(it->second)] = root(i);
      }
    owner[{cu, cv}] = i;
  };
  for (size_t i = 0; i < objects->size(); ++i) {
    const auto& pts = (*objects)[i].cluster.points;
    for (size_t k = 0; k < pts.size(); k += 2) {
      const Eigen::Vector3d& q = pts[k];
      const double h = plane.height(q);
      const Eigen::Vector3d foot = q - h * plane.normal;
      mark(static_cast<int>(i), foot);
      const double toward = plane.normal.dot(camera - q);
      if (toward <= 0) continue;
      const Eigen::Vector3d hit = q + (h / toward) * (q - camera);
      const int steps = static_cast<int>((hit - foot).norm() / cell);
      for (int s = 1; s <= steps; ++s)
        mark(static_cast<int>(i), foot + (hit - foot) * (static_cast<double>(s) / steps));
    }
  }
  std::vector<DepthObject> merged;
  std::map<int, size_t> index;
  for (size_t i = 0; i < objects->size(); ++i) {
    const int r = root(static_cast<int>(i));
    if (!index.count(r)) {
      index[r] = merged.size();
      merged.push_back(DepthObject{});
    }
    DepthCluster& into = merged[index[r]].cluster;
    const DepthCluster& from = (*objects)[i].cluster;
    into.points.insert(into.points.end(), from.points.begin(), from.points.end());
    into.pixels.insert(into.pixels.end(), from.pixels.begin(), from.pixels.end());
    into.touches_border |= from.touches_border;
  }
  *objects = merged;
}

// Points on a part's surface (part frame) with their outward normals, about 2 mm apart: each
// solid's faces, without what lies inside another solid (an L's inner joint, a tee's branch in
// its pipe).
std::vector<SurfaceSample> surfaceSamples(const vpp_world::PartSpec& p) {
  constexpr double kStep = 0.002;
  std::vector<SurfaceSample> raw;
  auto quad = [&](const Eigen::Vector3d& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                  const Eigen::Vector3d& n) {  // the parallelogram o + s a + t b
    const int na = std::max(1, static_cast<int>(a.norm() / kStep)),
              nb = std::max(1, static_cast<int>(b.norm() / kStep));
    for (int i = 0; i < na; ++i)
      for (int j = 0; j < nb; ++j) raw.push_back({o + (i + 0.5) / na * a + (j + 0.5) / nb * b, n});
  };
  for (const auto& s : p.solids) {
    if (s.kind == vpp_world::PartSolid::Kind::kConvexPrism) {
      const size_t n = s.vertices.size() / 2;
      const double z0 = s.vertices[0].z(), z1 = s.vertices[n].z();
      for (size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d e = s.vertices[(i + 1) % n] - s.vertices[i];
        quad(s.vertices[i], e, Eigen::Vector3d(0, 0, z1 - z0),
             Eigen::Vector3d(e.y(), -e.x(), 0).normalized());
      }
      // The caps: a fan of triangles from the first corner, sampled as their bounding grid.
      double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
      for (size_t i = 0; i < n; ++i)
        for (int a = 0; a < 2; ++a)
          lo[a] = std::min(lo[a], s.vertices[i][a]), hi[a] = std::max(hi[a], s.vertices[i][a]);
      for (double x = lo[0] + kStep / 2; x < hi[0]; x += kStep)
        for (double y = lo[1] + kStep / 2; y < hi[1]; y += kStep) {
          bool inside = true;
          for (size_t i = 0; i < n && inside; ++i) {
            const Eigen::Vector3d e = s.vertices[(i + 1) % n] - s.vertices[i];
            inside = e.x() * (y - s.vertices[i].y()) - e.y() * (x - s.vertices[i].x()) >= 0;
          }
          if (!inside) continue;
          raw.push_back({Eigen::Vector3d(x, y, z1), Eigen::Vector3d::UnitZ()});
          raw.push_back({Eigen::Vector3d(x, y, z0), -Eigen::Vector3d::UnitZ()});
        }
      continue;
    }
    const double length = (s.to - s.from).norm();
    const Eigen::Vector3d u = (s.to - s.from) / length;
    const Eigen::Vector3d a =
        (std::abs(u.z()) < 0.9 ? u.cross(Eigen::Vector3d::UnitZ()) : u.cross(Eigen::Vector3d::UnitX()))
            .normalized();
    const Eigen::Vector3d b = u.cross(a);
    const int around = static_cast<int>(2 * M_PI * s.radius / kStep),
              along = std::max(1, static_cast<int>(length / kStep));
    for (int i = 0; i < around; ++i) {
      const double t = 2 * M_PI * (i + 0.5) / around;
      const Eigen::Vector3d r = std::cos(t) * a + std::sin(t) * b;
      for (int j = 0; j < along; ++j)
        raw.push_back({s.from + (j + 0.5) / along * length * u + s.radius * r, r});
    }
    for (double x = -s.radius; x <= s.radius; x += kStep)
      for (double y = -s.radius; y <= s.radius; y += kStep) {
        if (x * x + y * y > s.radius * s.radius) continue;
        raw.push_back({s.from + x * a + y * b, -u});
        raw.push_back({s.to + x * a + y * b, u});
      }
  }
  std::vector<SurfaceSample> out;
  for (const auto& r : raw)
    if (!p.contains(r.point + 0.0005 * r.normal)) out.push_back(r);
  return out;
}

// The fraction of the part's camera-facing surface, at `world_T_part`, where the depth reads
// `margin` or more beyond it.
double seeThrough(const std::vector<SurfaceSample>& samples, const Eigen::Isometry3d& world_T_part,
                  const DepthView& view, double margin) {
  const Eigen::Isometry3d camera_T_part = view.world_T_camera.inverse() * world_T_part;
  int facing = 0, through = 0;
  for (const auto& s : samples) {
    const Eigen::Vector3d c = camera_T_part * s.point, n = camera_T_part.linear() * s.normal;
    // Behind the camera, facing away, or seen within 24 deg of edge-on (there a fraction of a
    // millimetre of pose error moves the surface centimetres along the ray).
    if (c.z() <= 0 || -n.dot(c) < kSeeThroughMinCos * c.norm()) continue;
    const int u = static_cast<int>(std::lround(view.k.fx * c.x() / c.z() + view.k.cx));
    const int v = static_cast<int>(std::lround(view.k.fy * c.y() / c.z() + view.k.cy));
    if (u < 0 || v < 0 || u >= view.width || v >= view.height) continue;
    const float z = view.at(u, v);
    if (!(z > 0)) continue;
    ++facing;
    through += z > c.z() + margin;
  }
  return facing ? static_cast<double>(through) / facing : 0;
}

}  // namespace

HeightMap clusterHeights(const DepthCluster& cluster, const SupportPlane& plane, double cell) {
  HeightMap m;
  if (!(cell > 0)) return m;
  m.cell = cell;
  m.cells_x = std::max(1, static_cast<int>(std::ceil(cluster.length / cell - 1e-9)));
  m.cells_y = std::max(1, static_cast<int>(std::ceil(cluster.width / cell - 1e-9)));
  std::vector<float> seen(static_cast<size_t>(m.cells_x) * m.cells_y, -1.0f);
  const Eigen::Vector2d x(std::cos(cluster.yaw), std::sin(cluster.yaw)), y(-x.y(), x.x());
  for (const auto& p : cluster.points) {
    const double h = plane.height(p);
    const Eigen::Vector3d on_plane = p - h * plane.normal;
    const Eigen::Vector2d d = on_plane.head<2>() - cluster.centre;
    const int i =
        std::clamp(static_cast<int>(std::floor((x.dot(d) + 0.5 * cluster.length) / cell)), 0, m.cells_x - 1);
    const int j =
        std::clamp(static_cast<int>(std::floor((y.dot(d) + 0.5 * cluster.width) / cell)), 0, m.cells_y - 1);
    float& c = seen[static_cast<size_t>(j) * m.cells_x + i];
    c = std::max(c, static_cast<float>(h));
  }
  m.heights.assign(seen.size(), 0.0f);
  for (int j = 0; j < m.cells_y; ++j)
    for (int i = 0; i < m.cells_x; ++i) {
      float h = seen[static_cast<size_t>(j) * m.cells_x + i];
      if (h < 0)
        for (int dj = -1; dj <= 1; ++dj)
          for (int di = -1; di <= 1; ++di) {
            const int a = i + di, b = j + dj;
            if (a >= 0 && b >= 0 && a < m.cells_x && b < m.cells_y)
              h = std::max(h, seen[static_cast<size_t>(b) * m.cells_x + a]);
          }
      m.heights[static_cast<size_t>(j) * m.cells_x + i] = std::max(h, 0.0f);
    }
  return m;
}

Eigen::Isometry3d restingPose(const vpp_world::RestingFace& f, const SupportPlane& plane, double x, double y,
                              double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  const Eigen::Quaterniond tilt = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), plane.normal);
  t.linear() = (tilt * Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * f.orientation()).toRotationMatrix();
  // On the plane under (x, y): its height there, plus the face's origin height along the normal.
  const double z = (plane.offset - plane.normal.x() * x - plane.normal.y() * y) / plane.normal.z();
  t.translation() = Eigen::Vector3d(x, y, z) + f.origin_height * plane.normal;
  return t;
}

bool restOnPlane(const vpp_world::RestingFace& f, const SupportPlane& plane,
                 const Eigen::Isometry3d& world_T_part, double max_tilt, Eigen::Isometry3d* rested) {
  if (!world_T_part.matrix().allFinite()) return false;
  const Eigen::Quaterniond tilt = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), plane.normal);
  // About the plane's normal, this is a turn about z alone when the part rests on `f`.
  const Eigen::Matrix3d turn = tilt.inverse() * world_T_part.linear() * f.orientation().inverse();
  if (std::acos(std::clamp(turn(2, 2), -1.0, 1.0)) > max_tilt) return false;
  const Eigen::Vector3d origin = world_T_part.translation() - f.origin_height * plane.normal;
  const Eigen::Quaterniond q(turn);  // its twist about z: the yaw, whatever the lean's axis
  *rested = restingPose(f, plane, origin.x(), origin.y(), 2 * std::atan2(q.z(), q.w()));
  return true;
}

double seeThroughFraction(const vpp_world::PartSpec& p, const Eigen::Isometry3d& world_T_part,
                          const DepthView& view, double margin) {
  return seeThrough(surfaceSamples(p), world_T_part, view, margin);
}

void restingFootprint(const vpp_world::PartSpec& p, const vpp_world::RestingFace& f, double* length,
                      double* width, double* height) {
  const FaceFootprint fp = faceFootprint(p, f);
  *length = fp.length, *width = fp.width, *height = fp.height;
}

DepthScene findDepthObjects(const DepthView& view, const vpp_world::PartCatalogue& parts,
                            const DepthObjectOptions& o, uint32_t seed) {
  DepthScene scene;
  const int gw = (view.width + o.stride - 1) / o.stride, gh = (view.height + o.stride - 1) / o.stride;
  std::vector<Eigen::Vector3d> grid(static_cast<size_t>(gw) * gh);
  std::vector<char> valid(grid.size(), 0);
  std::vector<float> depth(grid.size(), 0);
  std::vector<Eigen::Vector3d> all;
  for (int gv = 0; gv < gh; ++gv)
    for (int gu = 0; gu < gw; ++gu) {
      const int u = gu * o.stride, v = gv * o.stride;
      const float z = view.at(u, v);
      if (!(z > 0)) continue;
      const Eigen::Vector3d c(z * (u - view.k.cx) / view.k.fx, z * (v - view.k.cy) / view.k.fy, z);
      const size_t i = static_cast<size_t>(gv) * gw + gu;
      grid[i] = view.world_T_camera * c;
      valid[i] = 1;
      depth[i] = z;
      all.push_back(grid[i]);
    }
  if (all.size() < 3) return scene;
  // RANSAC on a subsample, then least squares on the inliers of all points.
  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, all.size() - 1);
  std::vector<Eigen::Vector3d> sample;
  for (int k = 0; k < 3000; ++k) sample.push_back(all[pick(rng)]);
  const double min_cos = std::cos(o.max_tilt_deg * M_PI / 180);
  auto bestPlane = [&](const std::vector<Eigen::Vector3d>& points) {
    SupportPlane best;
    if (points.size() < 3) return best;
    std::uniform_int_distribution<size_t> any(0, points.size() - 1);
    for (int it = 0; it < o.ransac_iterations; ++it) {
      SupportPlane p;
      if (!planeOf(points[any(rng)], points[any(rng)], points[any(rng)], min_cos, &p)) continue;
      for (const auto& q : points) p.inliers += std::abs(p.height(q)) <= o.plane_tolerance;
      if (p.inliers > best.inliers) best = p;
    }
    return best;
  };
  SupportPlane best = bestPlane(sample);
  if (best.inliers < 100) return scene;
  // Near the table's edge the floor beyond it may hold more of the view than the table: a plane
  // above the best, holding at least kHigherPlaneShare of its support, is the one objects stand
  // on (a part's top face holds a few percent of a view).
  for (;;) {
    std::vector<Eigen::Vector3d> higher;
    for (const auto& q : sample)
      if (best.height(q) > kHigherPlaneGap) higher.push_back(q);
    const SupportPlane up = bestPlane(higher);
    if (up.inliers < 100 || up.inliers < kHigherPlaneShare * best.inliers) break;
    best = up;
  }
  std::vector<Eigen::Vector3d> on;
  for (const auto& q : all)
    if (std::abs(best.height(q)) <= o.plane_tolerance) on.push_back(q);
  refinePlane(on, &best);
  best.inliers = static_cast<int>(on.size());
  scene.plane = best;
  scene.plane_found = true;

  // Clusters: 4-connected sampled points above the plane, their depths no more than `jump` apart.
  std::vector<int> label(grid.size(), -1);
  auto above = [&](size_t i) { return valid[i] && best.height(grid[i]) > o.min_height; };
  int next = 0;
  std::vector<size_t> stack;
  for (size_t start = 0; start < grid.size(); ++start) {
    if (label[start] >= 0 || !above(start)) continue;
    DepthCluster c;
    stack = {start};
    label[start] = next;
    while (!stack.empty()) {
      const size_t i = stack.back();
      stack.pop_back();
      const int gu = static_cast<int>(i % gw), gv = static_cast<int>(i / gw);
      c.points.push_back(grid[i]);
      c.pixels.emplace_back(gu * o.stride, gv * o.stride);
      if (gu == 0 || gv == 0 || gu == gw - 1 || gv == gh - 1) c.touches_border = true;
      const int nu[4] = {gu - 1, gu + 1, gu, gu}, nv[4] = {gv, gv, gv - 1, gv + 1};
      for (int k = 0; k < 4; ++k) {
        if (nu[k] < 0 || nv[k] < 0 || nu[k] >= gw || nv[k] >= gh) continue;
        const size_t j = static_cast<size_t>(nv[k]) * gw + nu[k];
        if (label[j] >= 0 || !above(j) || std::abs(depth[j] - depth[i]) > o.jump) continue;
        label[j] = next;
        stack.push_back(j);
      }
    }
    ++next;
    if (static_cast<int>(c.points.size()) < o.min_points) continue;
    DepthObject object;
    object.cluster = c;
    scene.objects.push_back(object);
  }
  mergeNearClusters(&scene.objects, best, view.world_T_camera.translation(), o.merge_distance);
  for (DepthObject& object : scene.objects) measure(&object.cluster, best);

  std::vector<std::vector<SurfaceSample>> samples;
  std::vector<std::vector<FaceFootprint>> footprints(parts.parts.size());
  for (size_t pi = 0; pi < parts.parts.size(); ++pi) {
    samples.push_back(surfaceSamples(parts.parts[pi]));
    for (const auto& f : parts.parts[pi].resting_faces)
      footprints[pi].push_back(faceFootprint(parts.parts[pi], f, &samples[pi]));
  }

  // Hypotheses: every resting face whose footprint and height fit, at each turn of the
  // footprint rectangle onto the cluster's, refined and kept when its points fit.
  for (DepthObject& object : scene.objects) {
    const DepthCluster& c = object.cluster;
    std::vector<Eigen::Vector3d> pts;
    const size_t every = std::max<size_t>(1, c.points.size() / kRefinePoints);
    for (size_t i = 0; i < c.points.size(); i += every) pts.push_back(c.points[i]);
    for (size_t pi = 0; pi < parts.parts.size(); ++pi) {
      const vpp_world::PartSpec& p = parts.parts[pi];
      for (size_t fi = 0; fi < p.resting_faces.size(); ++fi) {
        const vpp_world::RestingFace& f = p.resting_faces[fi];
        int of_kind = 0, before = 0;
        for (size_t k = 0; k < p.resting_faces.size(); ++k) {
          of_kind += p.resting_faces[k].kind == f.kind;
          before += k < fi && p.resting_faces[k].kind == f.kind;
        }
        if (of_kind > kManyFacesOfAKind && before > 0) continue;
        const FaceFootprint& fp = footprints[pi][fi];
        auto fits = [&](double want, double seen, double hideable) {
          return seen <= want + o.size_tolerance &&
                 seen >= want - o.size_tolerance - std::max(o.hidden_allowance, hideable);
        };
        if (!fits(fp.length, c.length, fp.hideable_length) || !fits(fp.width, c.width, fp.hideable_width) ||
            std::abs(fp.height - c.height) > o.size_tolerance)
          continue;
        std::vector<double> turns = {0, M_PI};
        if (fp.length - fp.width < 2 * o.size_tolerance + o.hidden_allowance)
          turns = {0, M_PI / 2, M_PI, -M_PI / 2};
        // Where a side reads short, the hidden part may be at either end: start from both.
        auto shifts = [&](double want, double seen) {
          const double gap = std::max(0.0, want - seen) / 2;
          return gap > o.size_tolerance / 2 ? std::vector<double>{-gap, 0, gap} : std::vector<double>{0};
        };
        for (const double turn : turns) {
          const double yaw = c.yaw - fp.yaw + turn;
          const bool across = std::abs(std::sin(turn)) > 0.5;  // the part's length along the cluster's width
          const auto along_shifts = shifts(across ? fp.width : fp.length, c.length);
          const auto side_shifts = shifts(across ? fp.length : fp.width, c.width);
          const Eigen::Vector2d l_dir(std::cos(c.yaw), std::sin(c.yaw)), w_dir(-l_dir.y(), l_dir.x());
          for (const double sl : along_shifts)
            for (const double sw : side_shifts) {
              const Eigen::Vector2d centre = c.centre + sl * l_dir + sw * w_dir;
              const Eigen::Vector2d offset = Eigen::Rotation2Dd(yaw) * fp.centre;
              const PartHypothesis h = refine(parts, static_cast<int>(pi), static_cast<int>(fi), best,
                                              centre.x() - offset.x(), centre.y() - offset.y(), yaw, pts);
              if (h.mean_distance > o.max_mean_distance) continue;
              PartHypothesis kept = h;
              kept.see_through = seeThrough(samples[pi], h.world_T_part, view, o.see_through_margin);
              if (kept.see_through <= o.max_see_through) object.hypotheses.push_back(kept);
            }
        }
      }
    }
    std::sort(
        object.hypotheses.begin(), object.hypotheses.end(),
        [](const PartHypothesis& a, const PartHypothesis& b) { return a.mean_distance < b.mean_distance; });
  }
  return scene;
}

}  // namespace vpp_perception
