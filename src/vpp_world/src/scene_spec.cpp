#include "vpp_world/scene_spec.h"

#include <algorithm>
#include <cmath>

#include "vpp_world/yaml_reader.h"

namespace vpp_world {
namespace {

Eigen::Vector3d vec3(const YamlReader& y, const std::string& key) {
  const std::vector<double> v = y.numbers(key, 3);
  return {v[0], v[1], v[2]};
}

Eigen::Isometry3d poseOf(const YamlReader& y) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = vec3(y, "pos");
  if (y.has("rpy")) {
    const Eigen::Vector3d rpy = vec3(y, "rpy");
    t.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                  Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  }
  return t;
}

// A bowl: a cylinder bottom `wall` thick and a ring of `segments` boxes, all resting on
// the bowl's pose (its bottom centre). The boxes overlap a little so the ring is closed.
void expandBowl(const YamlReader& y, const std::string& name, const Eigen::Isometry3d& base,
                const std::array<double, 4>& rgba, std::vector<Primitive>* out) {
  const double r = y.positive("radius");
  const double h = y.positive("height");
  const double wall = y.positive("wall");
  const int n = y.integer("segments", 6, 64);
  if (wall >= h) y.fail("wall", "must be thinner than the bowl is high");
  Primitive bottom;
  bottom.name = name + "/bottom";
  bottom.type = Primitive::Type::kCylinder;
  bottom.radius = r + wall;
  bottom.length = wall;
  bottom.pose = base * Eigen::Translation3d(0, 0, wall / 2);
  bottom.rgba = rgba;
  out->push_back(bottom);
  const double mid = r + wall / 2;
  const double chord = 2 * (r + wall) * std::tan(M_PI / n);
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    Primitive seg;
    seg.name = name + "/wall_" + std::to_string(i);
    seg.type = Primitive::Type::kBox;
    seg.box_size = Eigen::Vector3d(wall, chord, h - wall);
    seg.pose = base * Eigen::Translation3d(mid * std::cos(a), mid * std::sin(a), wall + (h - wall) / 2) *
               Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ());
    seg.rgba = rgba;
    out->push_back(seg);
  }
}

bool contains(const Primitive& p, const Eigen::Vector3d& point) {
  const Eigen::Vector3d in = p.pose.inverse() * point;
  if (p.type == Primitive::Type::kBox) return (in.array().abs() <= p.box_size.array() / 2).all();
  return in.head<2>().norm() <= p.radius && std::abs(in.z()) <= p.length / 2;
}

ConveyorSpec readConveyor(const YamlReader& y) {
  ConveyorSpec c;
  c.pose =
      Eigen::Translation3d(vec3(y, "pos")) * Eigen::AngleAxisd(y.number("yaw"), Eigen::Vector3d::UnitZ());
  c.length = y.positive("length");
  c.width = y.positive("width");
  c.thickness = y.positive("thickness");
  c.speed = y.number("speed");
  if (!(c.speed >= 0 && c.speed <= 1)) y.fail("speed", "must be within 0..1 m/s");
  c.acceleration = y.positive("acceleration");
  c.ripple = y.number("ripple");
  if (!(c.ripple >= 0 && c.ripple < 0.5)) y.fail("ripple", "must be within 0..0.5 of the speed");
  c.ripple_period = y.positive("ripple_period");
  c.encoder_rate = y.positive("encoder_rate");
  const YamlReader f = y.child("feeder");
  c.feed_at = f.positive("at");
  c.gap = f.positive("gap");
  c.gap_jitter = f.number("gap_jitter");
  if (!(c.gap_jitter >= 0 && c.gap_jitter < c.gap)) f.fail("gap_jitter", "must be within 0..gap");
  c.lateral_jitter = f.number("lateral_jitter");
  if (!(c.lateral_jitter >= 0 && c.lateral_jitter < c.width / 2))
    f.fail("lateral_jitter", "must be within 0..width/2");
  c.drop_height = f.number("drop_height");
  if (!(c.drop_height >= 0 && c.drop_height < 0.2)) f.fail("drop_height", "must be within 0..0.2 m");
  const YamlReader w = f.child("weights");
  c.marked_weight = w.number("marked");
  c.tagged_weight = w.number("tagged");
  c.box_weight = w.number("boxes");
  if (!(c.marked_weight >= 0 && c.tagged_weight >= 0 && c.box_weight >= 0) ||
      c.marked_weight + c.tagged_weight + c.box_weight <= 0)
    f.fail("weights", "must be at least 0, and not all 0");
  if (c.feed_at >= c.length) f.fail("at", "must be on the belt");
  c.cube_pool = y.integer("cube_pool", 1, 64);
  const YamlReader t = y.child("tray");
  c.tray_size = vec3(t, "size");
  if ((c.tray_size.array() <= 0).any()) t.fail("size", "must be positive in x, y and z");
  c.tray_wall = t.positive("wall");
  c.rgba = y.rgba("rgba");
  c.frame_rgba = y.rgba("frame_rgba");
  return c;
}

}  // namespace

std::vector<double> SceneSpec::restHeightsUnder(const Eigen::Vector2d& xy, double edge) const {
  std::vector<double> z = {edge / 2};
  for (const Primitive& p : obstacles) {
    const bool box = p.type == Primitive::Type::kBox;
    const double across = box ? p.box_size.head<2>().minCoeff() : 2 * p.radius;
    const double top = p.pose.translation().z() + (box ? p.box_size.z() : p.length) / 2;
    const Eigen::Vector3d on(xy.x(), xy.y(), top - 1e-4), above(xy.x(), xy.y(), top + 1e-3);
    if (across < edge || !contains(p, on)) continue;
    // A top another obstacle stands on (the table's base under its top) is no surface.
    bool covered = false;
    for (const Primitive& q : obstacles) covered = covered || (&q != &p && contains(q, above));
    if (!covered) z.push_back(top + edge / 2);
  }
  std::sort(z.begin(), z.end());
  std::vector<double> merged;
  for (double h : z)
    if (merged.empty() || h - merged.back() > 0.01) merged.push_back(h);
  return merged;
}

std::string SceneSpec::hiding(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const {
  constexpr double kStep = 0.002;  // m
  // A line with no finite length hides what it ends at (and its sample count is undefined).
  if (!from.allFinite() || !to.allFinite()) return "a line that is not finite";
  const int n = std::max(1, static_cast<int>(std::ceil((to - from).norm() / kStep)));
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector3d point = from + (to - from) * (static_cast<double>(i) / n);
    for (const Primitive& p : obstacles)
      if (contains(p, point)) return p.name;
  }
  return "";
}

std::optional<Eigen::Vector2d> SceneSpec::nearestOpenFloor(const Eigen::Vector2d& xy, double edge,
                                                           double reach) const {
  // Open: no obstacle reaching higher than the cube over its centre or its circumscribed
  // circle (obstacles upright: their footprints are their sections at their centre's height).
  const auto open = [&](const Eigen::Vector2d& c) {
    for (int k = 0; k <= 8; ++k) {
      const double a = k * M_PI / 4;
      const Eigen::Vector2d e =
          c + (k < 8 ? edge / std::sqrt(2.0) : 0.0) * Eigen::Vector2d(std::cos(a), std::sin(a));
      for (const Primitive& p : obstacles) {
        const double half = (p.type == Primitive::Type::kBox ? p.box_size.z() : p.length) / 2;
        const Eigen::Vector3d level(e.x(), e.y(), p.pose.translation().z());
        if (p.pose.translation().z() + half > edge && contains(p, level)) return false;
      }
    }
    return true;
  };
  if (open(xy)) return xy;
  for (double d = 0.01; d <= reach + 1e-9; d += 0.01)
    for (int k = 0; k < 16; ++k) {
      const double a = k * M_PI / 8;
      const Eigen::Vector2d c = xy + d * Eigen::Vector2d(std::cos(a), std::sin(a));
      if (open(c)) return c;
    }
  return std::nullopt;
}

SceneSpec loadSceneSpec(const std::string& yaml_path, bool with_conveyor) {
  const YamlReader y(yaml_path);
  SceneSpec s;
  for (const YamlReader& o : y.sequence("obstacles")) {
    const std::string name = o.text("name");
    const std::string type = o.text("type");
    const Eigen::Isometry3d pose = poseOf(o);
    const std::array<double, 4> rgba = o.rgba("rgba");
    if (type == "bowl") {
      expandBowl(o, name, pose, rgba, &s.obstacles);
      continue;
    }
    Primitive p;
    p.name = name;
    p.pose = pose;
    p.rgba = rgba;
    if (type == "box") {
      p.type = Primitive::Type::kBox;
      p.box_size = vec3(o, "size");
      if ((p.box_size.array() <= 0).any()) o.fail("size", "must be positive in x, y and z");
    } else if (type == "cylinder") {
      p.type = Primitive::Type::kCylinder;
      p.radius = o.positive("radius");
      p.length = o.positive("length");
    } else {
      o.fail("type", "must be box, cylinder or bowl (got '" + type + "')");
    }
    s.obstacles.push_back(p);
  }

  const YamlReader places = y.child("places");
  for (const std::string& name : places.keys()) {
    const YamlReader place = places.child(name);
    s.places[name] = vec3(place, "pos");
    if (place.has("approach")) s.place_approach[name] = place.positive("approach");
  }

  const YamlReader regions = y.child("spawn_regions");
  for (const std::string& name : regions.keys()) {
    const YamlReader r = regions.child(name);
    const std::vector<double> x = r.numbers("x", 2);
    const std::vector<double> yy = r.numbers("y", 2);
    if (!(x[0] < x[1])) r.fail("x", "must be [min, max] with min < max");
    if (!(yy[0] < yy[1])) r.fail("y", "must be [min, max] with min < max");
    s.spawn_regions[name] = SpawnRegion{x[0], x[1], yy[0], yy[1], r.number("z")};
  }

  const YamlReader cubes = y.child("cubes");
  s.cube_pool = cubes.integer("pool", 1, 64);
  s.parking_origin = vec3(cubes, "parking_origin");
  s.parking_step = vec3(cubes, "parking_step");
  for (const YamlReader& c : cubes.sequence("initial")) {
    s.initial_cubes.push_back(CubePlacement{vec3(c, "pos"), c.number("yaw")});
  }
  if (static_cast<int>(s.initial_cubes.size()) > s.cube_pool) {
    cubes.fail("initial", "holds more cubes than the pool");
  }

  const YamlReader cam = y.child("overview_camera");
  s.overview.pos = vec3(cam, "pos");
  s.overview.lookat = vec3(cam, "lookat");
  s.overview.fovy_deg = cam.positive("fovy_deg");
  s.overview.width = cam.integer("width", 16, 4096);
  s.overview.height = cam.integer("height", 16, 4096);
  if ((s.overview.pos - s.overview.lookat).norm() < 1e-6) cam.fail("lookat", "must differ from pos");

  s.floor_rgba = y.rgba("floor_rgba");
  s.conveyor = readConveyor(y.child("conveyor"));
  if (with_conveyor) {
    s.conveyor.enabled = true;
    for (const Primitive& p : s.conveyor.obstacles()) s.obstacles.push_back(p);
    s.cube_pool = s.conveyor.cube_pool;
    s.initial_cubes.clear();
  }
  return s;
}

}  // namespace vpp_world
