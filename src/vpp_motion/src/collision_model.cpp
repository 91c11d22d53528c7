#include "vpp_motion/collision_model.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "vpp_world/config_error.h"
#include "vpp_world/robot_limits.h"

namespace vpp_motion {

namespace {

// Self pairs closer than this at q = 0 are left out, as an SRDF's "default" collisions
// are: e.g. the sphere at joint 6 and the gripper stay 16 mm apart at every q.
constexpr double kDefaultContactGap = 0.03;

Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  return t;
}

// The capsule enclosing a box (in the link's frame): a sphere for a near-cube, else along
// the longest side with the radius reaching the corners of the cross-section.
void encloseBox(LinkShape* shape) {
  const Eigen::Vector3d& size = shape->box_size;
  Eigen::Vector3d half_axis = Eigen::Vector3d::Zero();
  int axis = 0;
  if (size.maxCoeff() < 1.5 * size.minCoeff()) {
    shape->radius = 0.5 * size.norm();
  } else {
    size.maxCoeff(&axis);
    half_axis[axis] = 0.5 * size[axis];
    Eigen::Vector3d cross = 0.5 * size;
    cross[axis] = 0;
    shape->radius = cross.norm();
  }
  shape->a = shape->box_origin * (-half_axis);
  shape->b = shape->box_origin * half_axis;
}

// A link's shape from a URDF collision element: a box as it is (with the capsule enclosing
// it, a cheap lower bound), a cylinder or sphere as the capsule enclosing it.
bool shapeOf(const urdf::Collision& col, LinkShape* shape) {
  const Eigen::Isometry3d origin = toEigen(col.origin);
  if (col.geometry->type == urdf::Geometry::BOX) {
    const auto& d = static_cast<const urdf::Box&>(*col.geometry).dim;
    shape->is_box = true;
    shape->box_origin = origin;
    shape->box_size = Eigen::Vector3d(d.x, d.y, d.z);
    encloseBox(shape);
    return true;
  }
  Eigen::Vector3d half_axis = Eigen::Vector3d::Zero();
  if (col.geometry->type == urdf::Geometry::CYLINDER) {
    const auto& c = static_cast<const urdf::Cylinder&>(*col.geometry);
    half_axis = Eigen::Vector3d(0, 0, 0.5 * c.length);
    shape->radius = c.radius;
  } else if (col.geometry->type == urdf::Geometry::SPHERE) {
    shape->radius = static_cast<const urdf::Sphere&>(*col.geometry).radius;
  } else {
    return false;
  }
  shape->a = origin * (-half_axis);
  shape->b = origin * half_axis;
  return true;
}

// The distance of a shape to a solid, exact for a capsule. For a box, the distance of its
// enclosing capsule when that is at least `enough` already (a lower bound; the pair cannot
// matter), else the box's own (24 segment searches instead of one).
double shapeSolidDistance(const WorldShape& w, const Solid& s, double enough) {
  const double bound = capsuleSolidDistance(w.capsule, s);
  if (!w.is_box || bound >= enough) return bound;
  return boxSolidDistance(w.box, s);
}

double shapeShapeDistance(const WorldShape& w1, const WorldShape& w2, double enough) {
  const double bound = capsuleCapsuleDistance(w1.capsule, w2.capsule);
  if ((!w1.is_box && !w2.is_box) || bound >= enough) return bound;
  if (w1.is_box && w2.is_box) return boxSolidDistance(w1.box, w2.box);
  return w1.is_box ? capsuleSolidDistance(w2.capsule, w1.box) : capsuleSolidDistance(w1.capsule, w2.box);
}

class ColumnsShape : public ExactShape {
 public:
  ColumnsShape(std::vector<Solid> columns, double allowance)
      : columns_(std::move(columns)), allowance_(allowance) {}
  double distance(const WorldShape& shape, double box_distance) const override {
    double best = std::numeric_limits<double>::infinity();
    for (const Solid& c : columns_) {
      if (aabbGap(shape.aabb_min, shape.aabb_max, c.aabb_min, c.aabb_max) >= best) continue;
      best = std::min(best, shapeSolidDistance(shape, c, best));
    }
    return std::max(box_distance, best - allowance_);
  }

 private:
  std::vector<Solid> columns_;
  double allowance_;
};

// The farthest any point of the shape is from p.
double farthestFrom(const WorldShape& w, const Eigen::Vector3d& p) {
  if (!w.is_box) return std::max((w.capsule.a - p).norm(), (w.capsule.b - p).norm()) + w.capsule.radius;
  double d = 0;
  for (const auto& c : boxCorners(w.box)) d = std::max(d, (c - p).norm());
  return d;
}

}  // namespace

int CollisionModel::bodyOf(int link) const {
  while (link >= 0 && kin_.armJointOfLink(link) < 0 && kin_.parentLink(link) >= 0)
    link = kin_.parentLink(link);
  return link;
}

CollisionModel::CollisionModel(const Kinematics& kinematics, const std::string& urdf,
                               const vpp_world::SceneSpec& scene, const vpp_world::WorkspaceBox* workspace)
    : kin_(kinematics) {
  const std::string urdf_path = vpp_world::urdfName(urdf);
  const urdf::ModelInterfaceSharedPtr model =
      vpp_world::isUrdfText(urdf) ? urdf::parseURDF(urdf) : urdf::parseURDFFile(urdf);
  if (!model) throw vpp_world::ConfigError(urdf_path + ": cannot parse the URDF");
  const auto& names = kin_.linkNames();
  for (size_t l = 0; l < names.size(); ++l) {
    const auto link = model->getLink(names[l]);
    if (!link) continue;
    int n = 0;
    for (const auto& col : link->collision_array) {
      LinkShape c;
      if (!col || !col->geometry || !shapeOf(*col, &c)) {
        throw vpp_world::ConfigError(urdf_path + ": link '" + names[l] +
                                     "' has a collision geometry that is not a box, cylinder or sphere");
      }
      c.link = static_cast<int>(l);
      c.body = bodyOf(c.link);
      c.name = names[l] + "/" + std::to_string(n++);
      shapes_.push_back(c);
    }
  }
  robot_shapes_ = shapes_.size();
  tool_link_ = kin_.linkIndex("tool");
  held_body_ = bodyOf(tool_link_);
  for (const auto& c : shapes_) {
    // Fixed to the world: the base link never moves, so it is only a self-collision target.
    static_shape_.push_back(kin_.armJointOfLink(c.body) < 0);
  }
  // Obstacles: the scene's primitives and the floor.
  for (const auto& p : scene.obstacles) {
    obstacles_.push_back(p.type == vpp_world::Primitive::Type::kBox
                             ? makeBox(p.pose, p.box_size)
                             : makeCylinder(p.pose, p.radius, p.length));
    obstacle_names_.push_back(p.name);
  }
  obstacles_.push_back(makeFloor());
  obstacle_names_.push_back("floor");
  if (workspace) {
    // Slabs 1 m thick outside each face, 10 m wide; the floor stands for the bottom.
    const Eigen::Vector3d lo = workspace->min, hi = workspace->max, centre = 0.5 * (lo + hi);
    const char* names[] = {"x_min", "x_max", "y_min", "y_max", "z_max"};
    for (int k = 0; k < 5; ++k) {
      const int axis = k / 2;
      Eigen::Vector3d size = Eigen::Vector3d::Constant(10.0), at = centre;
      size[axis] = 1.0;
      at[axis] = k % 2 == 0 && k < 4 ? lo[axis] - 0.5 : hi[axis] + 0.5;
      obstacles_.push_back(makeBox(Eigen::Isometry3d(Eigen::Translation3d(at)), size));
      obstacle_names_.push_back(std::string("workspace/") + names[k]);
    }
  }
  for (size_t o = 0; o < obstacles_.size(); ++o) {
    const std::string group = obstacle_names_[o].substr(0, obstacle_names_[o].find('/'));
    const bool same = o > 0 && group == obstacle_names_[o - 1].substr(0, obstacle_names_[o - 1].find('/'));
    if (!same) groups_.push_back({obstacles_[o].aabb_min, obstacles_[o].aabb_max, {}});
    groups_.back().min = groups_.back().min.cwiseMin(obstacles_[o].aabb_min);
    groups_.back().max = groups_.back().max.cwiseMax(obstacles_[o].aabb_max);
    groups_.back().members.push_back(static_cast<int>(o));
  }
  scene_obstacles_ = obstacles_.size();
  scene_groups_ = groups_.size();
  // Self pairs: different bodies, not parent and child, not touching at q = 0.
  std::vector<WorldShape> world;
  computeWorld(ArmVector{}, &world);
  auto adjacent = [&](int b1, int b2) {
    return bodyOf(std::max(kin_.parentLink(b1), 0)) == b2 || bodyOf(std::max(kin_.parentLink(b2), 0)) == b1;
  };
  for (size_t i = 0; i < robot_shapes_; ++i) {
    for (size_t j = i + 1; j < robot_shapes_; ++j) {
      const int bi = shapes_[i].body, bj = shapes_[j].body;
      if (bi == bj || adjacent(bi, bj)) continue;
      if (shapeShapeDistance(world[i], world[j], kDefaultContactGap) < kDefaultContactGap) {
        excluded_names_.emplace_back(shapes_[i].name, shapes_[j].name);
        continue;
      }
      self_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }
  updateReach();
}

void CollisionModel::setHeldCube(double edge, const Eigen::Vector3d& centre) {
  shapes_.resize(robot_shapes_);
  static_shape_.resize(robot_shapes_);
  self_pairs_.erase(std::remove_if(self_pairs_.begin(), self_pairs_.end(),
                                   [&](const std::pair<int, int>& p) {
                                     return p.second >= static_cast<int>(robot_shapes_);
                                   }),
                    self_pairs_.end());
  held_object_edge_ = edge > 0 ? edge : 0;
  held_object_centre_ = held_object_edge_ > 0 ? centre : Eigen::Vector3d::Zero();
  held_index_ = -1;
  if (held_object_edge_ > 0) {
    LinkShape c;
    c.link = tool_link_;
    c.body = held_body_;
    c.is_box = true;
    c.box_size = Eigen::Vector3d::Constant(held_object_edge_ + 2 * kHeldCubeSlack);
    c.box_origin = Eigen::Translation3d(held_object_centre_) * Eigen::Isometry3d::Identity();
    encloseBox(&c);
    c.name = "held_cube";
    shapes_.push_back(c);
    static_shape_.push_back(false);
    // Against every link except those of the holding body and the one before it.
    const int idx = static_cast<int>(shapes_.size()) - 1;
    held_index_ = idx;
    const int holder_parent = bodyOf(kin_.parentLink(held_body_));
    for (size_t i = 0; i < robot_shapes_; ++i) {
      const int b = shapes_[i].body;
      if (b != held_body_ && b != holder_parent) self_pairs_.emplace_back(static_cast<int>(i), idx);
    }
  }
  updateReach();
}

void CollisionModel::setFingerOpening(double opening) {
  if (opening == finger_opening_) return;
  finger_opening_ = opening;
  updateReach();
}

void CollisionModel::setRequestObstacles(const std::vector<Solid>& solids,
                                         const std::vector<std::string>& names) {
  obstacles_.resize(scene_obstacles_);
  obstacle_names_.resize(scene_obstacles_);
  groups_.resize(scene_groups_);
  for (size_t k = 0; k < solids.size(); ++k) {
    groups_.push_back({solids[k].aabb_min, solids[k].aabb_max, {static_cast<int>(obstacles_.size())}});
    obstacles_.push_back(solids[k]);
    obstacle_names_.push_back(k < names.size() ? names[k] : "request/" + std::to_string(k));
  }
}

void CollisionModel::updateReach() {
  // r_i: joint spacing from joint i outwards plus the farthest point of any shape
  // beyond the last joint it follows, measured from that joint's origin.
  const auto& spacing = kin_.jointSpacing();
  std::vector<Eigen::Isometry3d> poses;
  kin_.linkPoses(ArmVector{}, finger_opening_, &poses);
  std::vector<WorldShape> world;
  computeWorld(ArmVector{}, &world);
  reach_.assign(vpp_world::kArmJoints, 0.0);
  shape_reach_.assign(shapes_.size(), ArmVector{});
  shape_joint_.assign(shapes_.size(), -1);
  for (size_t c = 0; c < shapes_.size(); ++c) {
    const int body = shapes_[c].body;
    const int k = kin_.armJointOfLink(body);  // the last arm joint before the shape
    shape_joint_[c] = k;
    if (k < 0) continue;
    // The body's frame origin lies on joint k's axis.
    const double extent = farthestFrom(world[c], poses[body].translation());
    double along = 0;
    for (int i = k; i >= 0; --i) {
      reach_[i] = std::max(reach_[i], along + extent);
      shape_reach_[c][i] = along + extent;
      if (i > 0) along += spacing[i - 1];
    }
  }
}

void CollisionModel::computeWorld(const ArmVector& q, std::vector<WorldShape>* out) const {
  thread_local std::vector<Eigen::Isometry3d> poses;
  kin_.linkPoses(q, finger_opening_, &poses);
  out->resize(shapes_.size());
  for (size_t i = 0; i < shapes_.size(); ++i) {
    const LinkShape& s = shapes_[i];
    const Eigen::Isometry3d& t = poses[s.link];
    WorldShape& w = (*out)[i];
    w.is_box = s.is_box;
    w.capsule = Capsule{t * s.a, t * s.b, s.radius};
    if (s.is_box) {
      w.box = makeBox(t * s.box_origin, s.box_size);
      w.aabb_min = w.box.aabb_min;
      w.aabb_max = w.box.aabb_max;
    } else {
      w.aabb_min = w.capsule.a.cwiseMin(w.capsule.b).array() - s.radius;
      w.aabb_max = w.capsule.a.cwiseMax(w.capsule.b).array() + s.radius;
    }
  }
}

std::vector<WorldShape> CollisionModel::worldShapes(const ArmVector& q) const {
  std::vector<WorldShape> out;
  computeWorld(q, &out);
  return out;
}

double CollisionModel::evaluate(const ArmVector& q, double cap, double stop_below, ClosestPair* worst) const {
  thread_local std::vector<WorldShape> world;
  computeWorld(q, &world);
  double best = cap;
  int bi = -1, bj = -1;
  bool self = false;
  // A pair whose boxes are `gap` apart cannot beat `best` (boxes that touch always might:
  // best may be negative).
  auto prune = [&](double gap) { return gap >= std::max(best, 1e-12); };
  for (size_t i = 0; i < world.size(); ++i) {
    if (static_shape_[i]) continue;
    const Eigen::Vector3d &lo = world[i].aabb_min, &hi = world[i].aabb_max;
    for (const auto& g : groups_) {
      if (prune(aabbGap(lo, hi, g.min, g.max))) continue;
      for (int o : g.members) {
        if (prune(aabbGap(lo, hi, obstacles_[o].aabb_min, obstacles_[o].aabb_max))) continue;
        const double d = obstacleDistance(world, static_cast<int>(i), o, best);
        if (d < best) {
          best = d, bi = static_cast<int>(i), bj = o, self = false;
          if (best < stop_below) goto done;
        }
      }
    }
  }
  for (const auto& [i, j] : self_pairs_) {
    if (prune(aabbGap(world[i].aabb_min, world[i].aabb_max, world[j].aabb_min, world[j].aabb_max))) continue;
    const double d = selfDistance(world, i, j, best);
    if (d < best) {
      best = d, bi = i, bj = j, self = true;
      if (best < stop_below) goto done;
    }
  }
done:
  if (worst) {
    worst->distance = best;
    worst->first = bi >= 0 ? shapes_[bi].name : "";
    worst->second = bj < 0 ? "" : (self ? shapes_[bj].name : obstacle_names_[bj]);
    worst->request_obstacle =
        !self && bj >= static_cast<int>(scene_obstacles_) ? bj - static_cast<int>(scene_obstacles_) : -1;
  }
  return best;
}

std::shared_ptr<const ExactShape> columnsShape(const Solid& box, double cell, int cells_x, int cells_y,
                                               const std::vector<float>& heights, double allowance) {
  const Eigen::Vector3d size = 2 * box.half;
  if (box.type != Solid::Type::kBox || !(cell > 0) || cells_x < 1 || cells_y < 1 ||
      heights.size() != static_cast<size_t>(cells_x) * cells_y || (cells_x - 1) * cell > size.x() + 1e-9 ||
      (cells_y - 1) * cell > size.y() + 1e-9)
    return nullptr;
  std::vector<Solid> columns;
  for (int j = 0; j < cells_y; ++j)
    for (int i = 0; i < cells_x; ++i) {
      const double h = heights[static_cast<size_t>(j) * cells_x + i];
      if (!std::isfinite(h)) return nullptr;
      const double top = std::min(h, size.z());
      const double x0 = i * cell, y0 = j * cell;
      const double x1 = std::min(x0 + cell, size.x()), y1 = std::min(y0 + cell, size.y());
      if (top <= 0 || x1 <= x0 || y1 <= y0) continue;
      const Eigen::Vector3d centre(0.5 * (x0 + x1), 0.5 * (y0 + y1), 0.5 * top);
      columns.push_back(makeBox(box.pose * Eigen::Translation3d(centre - box.half), {x1 - x0, y1 - y0, top}));
    }
  return std::make_shared<ColumnsShape>(std::move(columns), allowance);
}

double CollisionModel::obstacleDistance(const std::vector<WorldShape>& world, int shape, int obstacle,
                                        double enough) const {
  const Solid& s = obstacles_[obstacle];
  const WorldShape& w = world[shape];
  const double d = shapeSolidDistance(w, s, enough);
  if (d >= enough) return d;
  if (isHeldShape(shape))  // the held object against the obstacle's box
    return held_shape_->distance(w.box.pose * Eigen::Translation3d(-held_object_centre_), s, d);
  return s.exact ? s.exact->distance(w, d) : d;
}

double CollisionModel::selfDistance(const std::vector<WorldShape>& world, int i, int j, double enough) const {
  const double d = shapeShapeDistance(world[i], world[j], enough);
  if (d >= enough || !(isHeldShape(i) || isHeldShape(j))) return d;
  const int held = isHeldShape(i) ? i : j, other = held == i ? j : i;
  return held_shape_->distance(world[held].box.pose * Eigen::Translation3d(-held_object_centre_),
                               world[other], d);
}

double CollisionModel::clearance(const ArmVector& q, double cap, ClosestPair* worst) const {
  return evaluate(q, cap, -std::numeric_limits<double>::infinity(), worst);
}

bool CollisionModel::isFree(const ArmVector& q, double margin) const {
  return evaluate(q, margin + 1e-9, margin, nullptr) >= margin;
}

double CollisionModel::safeStep(const ArmVector& q, const ArmVector& dq, double required, double min_progress,
                                double enough) const {
  thread_local std::vector<WorldShape> world;
  thread_local std::vector<double> travel;
  computeWorld(q, &world);
  travel.resize(world.size());
  for (size_t i = 0; i < world.size(); ++i) {
    double t = 0;
    for (int j = 0; j < vpp_world::kArmJoints; ++j) t += shape_reach_[i][j] * std::abs(dq[j]);
    travel[i] = t;
  }
  double step = enough;
  // A pair at distance d whose ends travel (Ta + Tb) per unit t allows t = (d - required) / (Ta + Tb).
  auto consider = [&](double d, double t) {
    if (d - required < min_progress) return false;
    if (t > 0) step = std::min(step, (d - required) / t);
    return true;
  };
  for (size_t i = 0; i < world.size(); ++i) {
    if (static_shape_[i]) continue;
    const Eigen::Vector3d &lo = world[i].aabb_min, &hi = world[i].aabb_max;
    for (const auto& g : groups_) {
      if (aabbGap(lo, hi, g.min, g.max) >= required + step * travel[i] + min_progress) continue;
      for (int o : g.members) {
        if (aabbGap(lo, hi, obstacles_[o].aabb_min, obstacles_[o].aabb_max) >=
            required + step * travel[i] + min_progress)
          continue;
        const double enough = required + step * travel[i] + min_progress;
        if (!consider(obstacleDistance(world, static_cast<int>(i), o, enough), travel[i])) return -1;
      }
    }
  }
  for (const auto& [i, j] : self_pairs_) {
    // Relative to the proximal capsule only the joints between the two move the other.
    const bool i_distal = shape_joint_[i] > shape_joint_[j];
    const int near = i_distal ? j : i, far = i_distal ? i : j;
    double t = 0;
    for (int m = shape_joint_[near] + 1; m <= shape_joint_[far]; ++m)
      t += shape_reach_[far][m] * std::abs(dq[m]);
    if (aabbGap(world[i].aabb_min, world[i].aabb_max, world[j].aabb_min, world[j].aabb_max) >=
        required + step * t + min_progress)
      continue;
    if (!consider(selfDistance(world, i, j, required + step * t + min_progress), t)) return -1;
  }
  return step;
}

double CollisionModel::displacementBound(const ArmVector& dq) const {
  double s = 0;
  for (int i = 0; i < vpp_world::kArmJoints; ++i) s += reach_[i] * std::abs(dq[i]);
  return s;
}

}  // namespace vpp_motion
