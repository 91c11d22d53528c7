#include "vpp_world/part_model.h"

#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "part_geometry.h"
#include "vpp_world/config_error.h"
#include "vpp_world/yaml_reader.h"

namespace vpp_world {

namespace pg = part_geometry;

namespace {

constexpr double kHullEps = 1e-7;   // m: points this near a facet's plane are on it
constexpr double kOverLine = 5e-4;  // m: a centre of mass this near a cylinder's contact line is over it

// Volume, first and second moments (integrals of 1, x and x x^T over a solid).
struct Moments {
  double volume = 0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  void add(const Moments& m) { volume += m.volume, first += m.first, second += m.second; }
};

Moments prismMoments(const std::vector<Eigen::Vector2d>& p, double h) {
  double a = 0, sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d& u = p[i];
    const Eigen::Vector2d& v = p[(i + 1) % p.size()];
    const double c = u.x() * v.y() - v.x() * u.y();
    a += c / 2;
    sx += (u.x() + v.x()) * c / 6;
    sy += (u.y() + v.y()) * c / 6;
    sxx += (u.x() * u.x() + u.x() * v.x() + v.x() * v.x()) * c / 12;
    syy += (u.y() * u.y() + u.y() * v.y() + v.y() * v.y()) * c / 12;
    sxy += (u.x() * v.y() + 2 * u.x() * u.y() + 2 * v.x() * v.y() + v.x() * u.y()) * c / 24;
  }
  Moments m;
  m.volume = a * h;
  m.first = Eigen::Vector3d(sx * h, sy * h, 0);
  m.second << sxx * h, sxy * h, 0, sxy * h, syy * h, 0, 0, 0, a * h * h * h / 12;
  return m;
}

Moments cylinderMoments(const Eigen::Vector3d& from, const Eigen::Vector3d& to, double r) {
  const double length = (to - from).norm();
  const Eigen::Vector3d u = (to - from) / length, c = (from + to) / 2;
  Moments m;
  m.volume = M_PI * r * r * length;
  m.first = m.volume * c;
  const Eigen::Matrix3d uu = u * u.transpose();
  m.second = m.volume * (r * r / 4 * (Eigen::Matrix3d::Identity() - uu) + length * length / 12 * uu) +
             m.volume * c * c.transpose();
  return m;
}

// The interval of t for which centre + t axis is inside the solid (empty: lo > hi).
std::pair<double, double> chord(const PartSolid& s, const Eigen::Vector3d& centre,
                                const Eigen::Vector3d& axis) {
  double lo = -1e9, hi = 1e9;
  auto clip = [&](const Eigen::Vector3d& n, double d) {  // keep n . x <= d
    const double a = n.dot(axis), b = d - n.dot(centre);
    if (std::abs(a) < 1e-12) {
      if (b < 0) lo = 1, hi = 0;
    } else if (a > 0) {
      hi = std::min(hi, b / a);
    } else {
      lo = std::max(lo, b / a);
    }
  };
  if (s.kind == PartSolid::Kind::kConvexPrism) {
    const size_t n = s.vertices.size() / 2;
    const double z0 = s.vertices[0].z(), z1 = s.vertices[n].z();
    clip(Eigen::Vector3d::UnitZ(), z1);
    clip(-Eigen::Vector3d::UnitZ(), -z0);
    for (size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d e = s.vertices[(i + 1) % n] - s.vertices[i];
      const Eigen::Vector3d out = Eigen::Vector3d(e.y(), -e.x(), 0).normalized();
      clip(out, out.dot(s.vertices[i]));
    }
    return {lo, hi};
  }
  const double length = (s.to - s.from).norm();
  const Eigen::Vector3d u = (s.to - s.from) / length;
  clip(u, u.dot(s.to));
  clip(-u, -u.dot(s.from));
  // |(centre + t axis - from) x u|^2 <= r^2
  const Eigen::Vector3d p = (centre - s.from).cross(u), q = axis.cross(u);
  const double a = q.squaredNorm(), b = 2 * p.dot(q), c = p.squaredNorm() - s.radius * s.radius;
  if (a < 1e-12) {
    if (c > 0) lo = 1, hi = 0;
    return {lo, hi};
  }
  const double disc = b * b - 4 * a * c;
  if (disc < 0) return {1, 0};
  lo = std::max(lo, (-b - std::sqrt(disc)) / (2 * a));
  hi = std::min(hi, (-b + std::sqrt(disc)) / (2 * a));
  return {lo, hi};
}

std::vector<Eigen::Vector3d> ring(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double r) {
  const Eigen::Vector3d u = axis.normalized();
  const Eigen::Vector3d a =
      (std::abs(u.z()) < 0.9 ? u.cross(Eigen::Vector3d::UnitZ()) : u.cross(Eigen::Vector3d::UnitX()))
          .normalized();
  const Eigen::Vector3d b = u.cross(a);
  std::vector<Eigen::Vector3d> out;
  for (int k = 0; k < kRingSegments; ++k) {
    const double t = 2 * M_PI * k / kRingSegments;
    out.push_back(centre + r * (std::cos(t) * a + std::sin(t) * b));
  }
  return out;
}

void addCylinderSurface(PartSurface* s, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double r,
                        bool circle_from, bool circle_to) {
  // Its facets (counter-clockwise seen from outside), for the dense depth only.
  const auto a = ring(from, to - from, r), b = ring(to, to - from, r);
  const int base = static_cast<int>(s->points.size());
  s->points.insert(s->points.end(), a.begin(), a.end());
  s->points.insert(s->points.end(), b.begin(), b.end());
  const int n = kRingSegments;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    s->polygons.push_back({base + i, base + j, base + n + j, base + n + i});
    s->polygon_names.push_back(kDepthOnly);
  }
  std::vector<int> top, bottom;
  for (int i = 0; i < n; ++i) top.push_back(base + n + i), bottom.push_back(base + n - 1 - i);
  if (circle_to) s->polygons.push_back(top), s->polygon_names.push_back(kDepthOnly);
  if (circle_from) s->polygons.push_back(bottom), s->polygon_names.push_back(kDepthOnly);
  const int f = static_cast<int>(s->points.size());
  s->points.push_back(from);
  s->points.push_back(to);
  s->cylinders.push_back({f, f + 1, r});
  for (const int end : {0, 1}) {
    if (!(end == 0 ? circle_from : circle_to)) continue;
    const Eigen::Vector3d c = end == 0 ? from : to;
    const std::vector<Eigen::Vector3d> rim = ring(c, to - from, r);
    const int k = static_cast<int>(s->points.size());
    s->points.push_back(rim[0]);
    s->points.push_back(rim[kRingSegments / 4]);
    s->circles.push_back({f + end, k, k + 1, r});
  }
}

void buildPrism(PartSpec* part, const std::vector<Eigen::Vector2d>& profile, double h) {
  const int n = static_cast<int>(profile.size());
  for (const auto& piece : pg::convexPieceIndices(profile)) {
    PartSolid s;
    for (const double z : {-h / 2, h / 2})
      for (const int i : piece) s.vertices.emplace_back(profile[i].x(), profile[i].y(), z);
    part->solids.push_back(s);
  }
  PartSurface& surf = part->surface;
  for (const double z : {-h / 2, h / 2})
    for (const auto& c : profile) surf.points.emplace_back(c.x(), c.y(), z);
  std::vector<int> top, bottom;
  for (int i = 0; i < n; ++i) top.push_back(n + i), bottom.push_back(n - 1 - i);
  surf.polygons = {top, bottom};
  for (int i = 0; i < n; ++i) surf.polygons.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
  surf.polygon_names.assign(surf.polygons.size(), "");
}

void addCylinderSolid(PartSpec* part, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double r) {
  PartSolid s;
  s.kind = PartSolid::Kind::kCylinder;
  s.from = from, s.to = to, s.radius = r;
  part->solids.push_back(s);
}

void massProperties(PartSpec* part, const std::vector<Eigen::Vector2d>& profile, double height) {
  Moments m;
  if (part->shape == "prism") {
    m = prismMoments(profile, height);
  } else {
    for (const auto& s : part->solids) m.add(cylinderMoments(s.from, s.to, s.radius));
  }
  part->volume = m.volume;
  part->com = m.first / m.volume;
  const double density = part->mass / m.volume;
  const Eigen::Matrix3d second = m.second - m.volume * part->com * part->com.transpose();
  part->inertia = density * (second.trace() * Eigen::Matrix3d::Identity() - second);
}

// On a cylinder's side: every point of the facet on a ring of a cylinder whose axis lies in it.
bool cylinderSide(const pg::HullFacet& f, const std::vector<Eigen::Vector3d>& axes, Eigen::Vector3d* axis) {
  for (const int i : f.on) {
    if (axes[i].isZero() || std::abs(axes[i].dot(f.normal)) > 1e-9) return false;
    *axis = axes[i];
  }
  return true;
}

// A point on the axis of the cylinder whose side the facet lies on (the one nearest the facet).
Eigen::Vector3d axisPoint(const PartSpec& part, const Eigen::Vector3d& axis, const pg::HullFacet& f) {
  Eigen::Vector3d best = Eigen::Vector3d::Zero();
  double nearest = 1e9;
  for (const auto& s : part.solids)
    if (s.kind == PartSolid::Kind::kCylinder && std::abs((s.to - s.from).normalized().dot(axis)) > 1 - 1e-9) {
      const double gap = f.offset - f.normal.dot(s.from) - s.radius;
      if (std::abs(gap) < nearest) nearest = std::abs(gap), best = s.from;
    }
  return best;
}

void restingFaces(PartSpec* part) {
  std::vector<Eigen::Vector3d> axes;
  const std::vector<Eigen::Vector3d> hull = part->hullPoints(&axes);
  for (const auto& f : pg::hullFacets(hull, kHullEps)) {
    const Eigen::Vector3d a = (std::abs(f.normal.z()) < 0.9 ? f.normal.cross(Eigen::Vector3d::UnitZ())
                                                            : f.normal.cross(Eigen::Vector3d::UnitX()))
                                  .normalized();
    const Eigen::Vector3d b = f.normal.cross(a);
    std::vector<Eigen::Vector2d> flat;
    for (const int i : f.on) flat.emplace_back(a.dot(hull[i]), b.dot(hull[i]));
    const std::vector<Eigen::Vector2d> support = pg::convexHull2d(flat);
    if (support.size() < 3) continue;
    const Eigen::Vector2d com(a.dot(part->com), b.dot(part->com));
    double inside = pg::distanceInside(support, com);
    Eigen::Vector3d axis = Eigen::Vector3d::Zero();
    if (cylinderSide(f, axes, &axis)) {
      // The true contact is the line along the axis under the facet's middle: over it, the
      // part tips only over its ends.
      const Eigen::Vector2d along = Eigen::Vector2d(a.dot(axis), b.dot(axis)).normalized();
      const Eigen::Vector2d across(-along.y(), along.x());
      double lo = 1e9, hi = -1e9, mid = 0;
      for (const auto& q : support) {
        lo = std::min(lo, along.dot(q)), hi = std::max(hi, along.dot(q));
        mid += across.dot(q) / support.size();
      }
      const double off_line = std::abs(across.dot(com) - mid);
      // Over the line, it stays only with its centre of mass no higher than the axis (a weight
      // above a rolling cylinder's axis rolls it over).
      const double axis_height = f.offset - f.normal.dot(axisPoint(*part, axis, f));
      const bool rolls = f.offset - f.normal.dot(part->com) > axis_height + 1e-6;
      inside = off_line > kOverLine || rolls ? -1 : std::min(along.dot(com) - lo, hi - along.dot(com));
    }
    RestingFace r;
    r.normal = f.normal;
    r.com_height = f.offset - f.normal.dot(part->com);
    r.tip_angle = std::atan2(inside, r.com_height);
    r.area = pg::signedArea(support);
    r.origin_height = f.offset;
    if (r.tip_angle < kMinTipAngle) continue;
    r.kind = -1;
    for (const auto& o : part->resting_faces)
      if (std::abs(o.area - r.area) < 1e-7 && std::abs(o.com_height - r.com_height) < 1e-5 &&
          std::abs(o.tip_angle - r.tip_angle) < 1e-3)
        r.kind = o.kind;
    if (r.kind < 0) {
      int kinds = 0;
      for (const auto& o : part->resting_faces) kinds = std::max(kinds, o.kind + 1);
      r.kind = kinds;
    }
    part->resting_faces.push_back(r);
  }
}

}  // namespace

Eigen::Quaterniond RestingFace::orientation() const {
  return Eigen::Quaterniond::FromTwoVectors(normal, -Eigen::Vector3d::UnitZ());
}

std::vector<Eigen::Vector3d> PartSpec::hullPoints(std::vector<Eigen::Vector3d>* axes) const {
  std::vector<Eigen::Vector3d> out;
  for (const auto& s : solids) {
    if (s.kind == PartSolid::Kind::kConvexPrism) {
      out.insert(out.end(), s.vertices.begin(), s.vertices.end());
      if (axes) axes->resize(out.size(), Eigen::Vector3d::Zero());
      continue;
    }
    for (const Eigen::Vector3d& c : {s.from, s.to}) {
      const auto r = ring(c, s.to - s.from, s.radius);
      out.insert(out.end(), r.begin(), r.end());
      if (axes) axes->resize(out.size(), (s.to - s.from).normalized());
    }
  }
  return out;
}

bool PartSpec::contains(const Eigen::Vector3d& p) const {
  for (const auto& s : solids) {
    const auto ch = chord(s, p, Eigen::Vector3d::UnitX());
    if (ch.first <= 0 && ch.second >= 0) return true;
  }
  return false;
}

double PartSpec::distance(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : solids) {
    double d;
    if (s.kind == PartSolid::Kind::kConvexPrism) {
      const size_t n = s.vertices.size() / 2;
      d = std::max(p.z() - s.vertices[n].z(), s.vertices[0].z() - p.z());
      for (size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d e = s.vertices[(i + 1) % n] - s.vertices[i];
        const Eigen::Vector3d out = Eigen::Vector3d(e.y(), -e.x(), 0).normalized();
        d = std::max(d, out.dot(p - s.vertices[i]));
      }
    } else {
      const double length = (s.to - s.from).norm();
      const Eigen::Vector3d u = (s.to - s.from) / length, c = (s.from + s.to) / 2;
      const double along = std::abs(u.dot(p - c)) - length / 2;
      const double radial = ((p - c) - u.dot(p - c) * u).norm() - s.radius;
      d = along > 0 && radial > 0 ? std::hypot(along, radial) : std::max(along, radial);
    }
    best = std::min(best, d);
  }
  return best;
}

const PartSpec* PartCatalogue::find(const std::string& name) const {
  for (const auto& p : parts)
    if (p.name == name) return &p;
  return nullptr;
}

const PartSpec* PartCatalogue::findPooled(const std::string& name) const {
  for (const auto& p : unknown_objects)
    if (p.name == name) return &p;
  return find(name);
}

std::vector<std::vector<Eigen::Vector2d>> convexPieces(const std::vector<Eigen::Vector2d>& polygon) {
  std::vector<std::vector<Eigen::Vector2d>> out;
  for (const auto& piece : pg::convexPieceIndices(polygon)) {
    out.emplace_back();
    for (const int i : piece) out.back().push_back(polygon[i]);
  }
  return out;
}

namespace {

std::vector<Eigen::Matrix3d> symmetriesOf(const PartSpec& part) {
  const std::vector<Eigen::Vector3d> pts = part.hullPoints();
  auto maps = [&](const Eigen::Matrix3d& r) {
    for (const auto& p : pts) {
      const Eigen::Vector3d q = r * p;
      bool found = false;
      for (const auto& o : pts) found |= (o - q).norm() < 1e-6;
      if (!found) return false;
    }
    return true;
  };
  std::vector<Eigen::Matrix3d> out;
  const Eigen::Matrix3d flips[3] = {Eigen::Matrix3d::Identity(),
                                    Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                                    Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix()};
  for (const auto& flip : flips)
    for (int n = 1; n <= 12; ++n)
      for (int k = 0; k < n; ++k) {
        const Eigen::Matrix3d r =
            Eigen::AngleAxisd(2 * M_PI * k / n, Eigen::Vector3d::UnitZ()).toRotationMatrix() * flip;
        bool known = false;
        for (const auto& o : out) known |= (o - r).norm() < 1e-9;
        if (!known && maps(r)) out.push_back(r);
      }
  return out;
}

}  // namespace

namespace {

PartSpec readPart(const YamlReader& p, bool needs_grasps) {
  PartSpec part;
  part.name = p.text("name");
  part.shape = p.text("shape");
  part.mass = p.positive("mass");
  part.rgba = p.rgba("rgba");
  std::vector<Eigen::Vector2d> profile;
  double height = 0;
  if (part.shape == "prism") {
    for (const auto& xy : p.lists("profile", 2)) profile.emplace_back(xy[0], xy[1]);
    if (profile.size() < 3) p.fail("profile", "needs 3 or more [x, y] corners");
    if (pg::signedArea(profile) <= 0) p.fail("profile", "must run counter-clockwise seen from +z");
    if (!pg::simplePolygon(profile)) p.fail("profile", "crosses itself");
    height = p.positive("height");
    buildPrism(&part, profile, height);
  } else if (part.shape == "cylinder") {
    const double r = p.positive("radius"), l = p.positive("length");
    addCylinderSolid(&part, Eigen::Vector3d(0, 0, -l / 2), Eigen::Vector3d(0, 0, l / 2), r);
    addCylinderSurface(&part.surface, Eigen::Vector3d(0, 0, -l / 2), Eigen::Vector3d(0, 0, l / 2), r, true,
                       true);
  } else if (part.shape == "tee") {
    const double r = p.positive("radius"), l = p.positive("length"), rb = p.positive("branch_radius"),
                 top = p.positive("branch_top");
    if (rb >= r) p.fail("branch_radius", "must be below radius");
    if (top <= r) p.fail("branch_top", "must stand above the pipe (beyond radius)");
    // The branch starts where its side meets the pipe's: the two overlap by under 1 % of the volume.
    const double bottom = std::sqrt(r * r - rb * rb);
    addCylinderSolid(&part, Eigen::Vector3d(-l / 2, 0, 0), Eigen::Vector3d(l / 2, 0, 0), r);
    addCylinderSolid(&part, Eigen::Vector3d(0, 0, bottom), Eigen::Vector3d(0, 0, top), rb);
    addCylinderSurface(&part.surface, Eigen::Vector3d(-l / 2, 0, 0), Eigen::Vector3d(l / 2, 0, 0), r, true,
                       true);
    addCylinderSurface(&part.surface, Eigen::Vector3d(0, 0, bottom), Eigen::Vector3d(0, 0, top), rb, false,
                       true);
  } else {
    p.fail("shape", "'" + part.shape + "' is none of prism, cylinder, tee");
  }
  massProperties(&part, profile, height);
  for (const YamlReader& g :
       p.has("grasps") || needs_grasps ? p.sequence("grasps") : std::vector<YamlReader>{}) {
    PartGrasp grasp;
    const auto c = g.fixed<3>("centre"), a = g.fixed<3>("close_along");
    grasp.centre = Eigen::Vector3d(c[0], c[1], c[2]);
    grasp.close_along = Eigen::Vector3d(a[0], a[1], a[2]);
    if (grasp.close_along.norm() < 1e-9) g.fail("close_along", "must not be zero");
    grasp.close_along.normalize();
    // The union of the solids' chords through the centre, grown from the one holding it.
    std::vector<std::pair<double, double>> chords;
    for (const auto& s : part.solids) {
      const auto ch = chord(s, grasp.centre, grasp.close_along);
      if (ch.first <= ch.second) chords.push_back(ch);
    }
    double lo = 0, hi = 0;
    bool inside = false;
    for (const auto& ch : chords) inside |= ch.first <= 0 && ch.second >= 0;
    if (!inside) g.fail("centre", "is not inside " + part.name);
    for (bool grew = true; grew;) {
      grew = false;
      for (const auto& ch : chords)
        if (ch.first <= hi + 1e-12 && ch.second >= lo - 1e-12 && (ch.first < lo || ch.second > hi)) {
          lo = std::min(lo, ch.first), hi = std::max(hi, ch.second);
          grew = true;
        }
    }
    grasp.width = hi - lo;
    part.grasps.push_back(grasp);
  }
  if (needs_grasps && part.grasps.empty()) p.fail("grasps", "needs at least one grasp");
  for (const auto& q : part.hullPoints()) part.half_extents = part.half_extents.cwiseMax(q.cwiseAbs());
  restingFaces(&part);
  part.symmetries = symmetriesOf(part);
  if (part.resting_faces.empty()) p.fail("shape", "gives " + part.name + " no stable resting face");
  return part;
}

}  // namespace

PartCatalogue loadPartCatalogue(const std::string& yaml_path) {
  const YamlReader y(yaml_path);
  PartCatalogue cat;
  cat.pool_copies = y.integer("pool_copies", 0, 20);
  cat.rolling_friction = y.number("rolling_friction");
  if (!(cat.rolling_friction >= 0 && cat.rolling_friction <= 0.01))
    y.fail("rolling_friction", "must be within 0 to 0.01 m");
  if (y.has("pose_allowance")) cat.pose_allowance = y.number("pose_allowance");
  if (!(cat.pose_allowance >= 0 && cat.pose_allowance <= 0.02))
    y.fail("pose_allowance", "must be within 0 to 0.02 m");
  const auto named = [&cat](const std::string& name) { return cat.findPooled(name) != nullptr; };
  for (const YamlReader& p : y.sequence("parts")) {
    if (named(p.text("name"))) p.fail("name", "'" + p.text("name") + "' is named twice");
    cat.parts.push_back(readPart(p, true));
  }
  if (y.has("unknown_objects"))
    for (const YamlReader& p : y.sequence("unknown_objects")) {
      if (named(p.text("name"))) p.fail("name", "'" + p.text("name") + "' is named twice");
      cat.unknown_objects.push_back(readPart(p, false));
    }
  return cat;
}

std::string caoModel(const PartSpec& part) {
  const PartSurface& s = part.surface;
  std::ostringstream o;
  o << std::setprecision(9);
  o << "V1\n# " << part.name
    << ": written by `make part-models` from config/parts.yaml (m, the part's frame)\n";
  o << "# 3D Points\n" << s.points.size() << "\n";
  for (const auto& p : s.points) o << p.x() << " " << p.y() << " " << p.z() << "\n";
  o << "# 3D Lines\n0\n# Faces from 3D lines\n0\n# Faces from 3D points\n" << s.polygons.size() << "\n";
  for (size_t k = 0; k < s.polygons.size(); ++k) {
    o << s.polygons[k].size();
    for (const int i : s.polygons[k]) o << " " << i;
    if (!s.polygon_names[k].empty()) o << " name=" << s.polygon_names[k];
    o << "\n";
  }
  o << "# 3D cylinders\n" << s.cylinders.size() << "\n";
  for (const auto& c : s.cylinders) o << c.from << " " << c.to << " " << c.radius << "\n";
  o << "# 3D circles\n" << s.circles.size() << "\n";
  for (const auto& c : s.circles)
    o << c.radius << " " << c.centre << " " << c.first << " " << c.second << "\n";
  return o.str();
}

std::string objMesh(const PartSpec& part) {
  std::ostringstream o;
  o << std::setprecision(9);
  o << "# " << part.name << ": written by `make part-models` from config/parts.yaml (m, the part's frame)\n";
  int base = 1;  // .obj counts from 1
  auto face = [&](std::initializer_list<int> f) {
    o << "f";
    for (const int i : f) o << " " << base + i;
    o << "\n";
  };
  if (part.shape == "prism") {
    const auto& pts = part.surface.points;
    for (const auto& p : pts) o << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    const int n = static_cast<int>(pts.size() / 2);
    std::vector<Eigen::Vector2d> profile;
    for (int i = 0; i < n; ++i) profile.emplace_back(pts[i].x(), pts[i].y());
    for (const auto& t : pg::earClip(profile)) {
      face({n + t[0], n + t[1], n + t[2]});
      face({t[2], t[1], t[0]});
    }
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      face({i, j, n + j});
      face({i, n + j, n + i});
    }
    return o.str();
  }
  for (const auto& s : part.solids) {  // each cylinder closed, as rings
    const auto a = ring(s.from, s.to - s.from, s.radius), b = ring(s.to, s.to - s.from, s.radius);
    for (const auto& p : a) o << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    for (const auto& p : b) o << "v " << p.x() << " " << p.y() << " " << p.z() << "\n";
    o << "v " << s.from.x() << " " << s.from.y() << " " << s.from.z() << "\n";
    o << "v " << s.to.x() << " " << s.to.y() << " " << s.to.z() << "\n";
    const int n = kRingSegments;
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      face({i, j, n + j});
      face({i, n + j, n + i});
      face({2 * n, j, i});
      face({2 * n + 1, n + i, n + j});
    }
    base += 2 * n + 2;
  }
  return o.str();
}

}  // namespace vpp_world
