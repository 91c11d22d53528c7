#include "vpp_motion/collision_model.h"

#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "vpp_world/config_error.h"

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

// The capsule enclosing a cylinder, box or sphere given in its link's frame.
bool encloseGeometry(const urdf::Collision& col, Eigen::Vector3d* a, Eigen::Vector3d* b, double* radius) {
  const Eigen::Isometry3d origin = toEigen(col.origin);
  Eigen::Vector3d half_axis = Eigen::Vector3d::Zero();
  if (col.geometry->type == urdf::Geometry::CYLINDER) {
    const auto& c = static_cast<const urdf::Cylinder&>(*col.geometry);
    half_axis = Eigen::Vector3d(0, 0, 0.5 * c.length);
    *radius = c.radius;
  } else if (col.geometry->type == urdf::Geometry::SPHERE) {
    *radius = static_cast<const urdf::Sphere&>(*col.geometry).radius;
  } else if (col.geometry->type == urdf::Geometry::BOX) {
    // Along the longest side, the radius reaching the corners of the cross-section.
    const auto& d = static_cast<const urdf::Box&>(*col.geometry).dim;
    const Eigen::Vector3d size(d.x, d.y, d.z);
    int axis = 0;
    size.maxCoeff(&axis);
    half_axis[axis] = 0.5 * size[axis];
    Eigen::Vector3d cross = 0.5 * size;
    cross[axis] = 0;
    *radius = cross.norm();
  } else {
    return false;
  }
  *a = origin * (-half_axis);
  *b = origin * half_axis;
  return true;
}

}  // namespace

int CollisionModel::bodyOf(int link) const {
  while (link >= 0 && kin_.armJointOfLink(link) < 0 && kin_.parentLink(link) >= 0)
    link = kin_.parentLink(link);
  return link;
}

CollisionModel::CollisionModel(const Kinematics& kinematics, const std::string& urdf_path,
                               const vpp_world::SceneSpec& scene, const vpp_world::WorkspaceBox* workspace)
    : kin_(kinematics) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) throw vpp_world::ConfigError(urdf_path + ": cannot parse the URDF");
  const auto& names = kin_.linkNames();
  for (size_t l = 0; l < names.size(); ++l) {
    const auto link = model->getLink(names[l]);
    if (!link) continue;
    int n = 0;
    for (const auto& col : link->collision_array) {
      LinkCapsule c;
      if (!col || !col->geometry || !encloseGeometry(*col, &c.a, &c.b, &c.radius)) {
        throw vpp_world::ConfigError(urdf_path + ": link '" + names[l] +
                                     "' has a collision geometry that is not a box, cylinder or sphere");
      }
      c.link = static_cast<int>(l);
      c.body = bodyOf(c.link);
      c.name = names[l] + "/" + std::to_string(n++);
      capsules_.push_back(c);
    }
  }
  robot_capsules_ = capsules_.size();
  tool_link_ = kin_.linkIndex("tool");
  held_body_ = bodyOf(tool_link_);
  for (const auto& c : capsules_) {
    // Fixed to the world: the base link never moves, so it is only a self-collision target.
    static_capsule_.push_back(kin_.armJointOfLink(c.body) < 0);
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
  std::vector<Capsule> world;
  computeWorld(ArmVector{}, &world);
  auto adjacent = [&](int b1, int b2) {
    return bodyOf(std::max(kin_.parentLink(b1), 0)) == b2 || bodyOf(std::max(kin_.parentLink(b2), 0)) == b1;
  };
  for (size_t i = 0; i < robot_capsules_; ++i) {
    for (size_t j = i + 1; j < robot_capsules_; ++j) {
      const int bi = capsules_[i].body, bj = capsules_[j].body;
      if (bi == bj || adjacent(bi, bj)) continue;
      if (capsuleCapsuleDistance(world[i], world[j]) < kDefaultContactGap) {
        excluded_names_.emplace_back(capsules_[i].name, capsules_[j].name);
        continue;
      }
      self_pairs_.emplace_back(static_cast<int>(i), static_cast<int>(j));
    }
  }
  updateReach();
}

void CollisionModel::setHeldCube(double edge) {
  capsules_.resize(robot_capsules_);
  static_capsule_.resize(robot_capsules_);
  self_pairs_.erase(std::remove_if(self_pairs_.begin(), self_pairs_.end(),
                                   [&](const std::pair<int, int>& p) {
                                     return p.second >= static_cast<int>(robot_capsules_);
                                   }),
                    self_pairs_.end());
  held_cube_edge_ = edge > 0 ? edge : 0;
  if (held_cube_edge_ > 0) {
    LinkCapsule c;
    c.link = tool_link_;
    c.body = held_body_;
    c.a = c.b = Eigen::Vector3d::Zero();
    c.radius = 0.5 * std::sqrt(3.0) * held_cube_edge_;
    c.name = "held_cube";
    capsules_.push_back(c);
    static_capsule_.push_back(false);
    // Against every link except those of the holding body and the one before it.
    const int idx = static_cast<int>(capsules_.size()) - 1;
    const int holder_parent = bodyOf(kin_.parentLink(held_body_));
    for (size_t i = 0; i < robot_capsules_; ++i) {
      const int b = capsules_[i].body;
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
  // r_i: joint spacing from joint i outwards plus the farthest point of any capsule
  // beyond the last joint it follows, measured from that joint's origin.
  const auto& spacing = kin_.jointSpacing();
  std::vector<Eigen::Isometry3d> poses;
  kin_.linkPoses(ArmVector{}, finger_opening_, &poses);
  std::vector<Capsule> world;
  computeWorld(ArmVector{}, &world);
  reach_.assign(vpp_world::kArmJoints, 0.0);
  capsule_reach_.assign(capsules_.size(), ArmVector{});
  capsule_joint_.assign(capsules_.size(), -1);
  for (size_t c = 0; c < capsules_.size(); ++c) {
    const int body = capsules_[c].body;
    const int k = kin_.armJointOfLink(body);  // the last arm joint before the capsule
    capsule_joint_[c] = k;
    if (k < 0) continue;
    // The body's frame origin lies on joint k's axis.
    const Eigen::Vector3d origin = poses[body].translation();
    const double extent =
        std::max((world[c].a - origin).norm(), (world[c].b - origin).norm()) + world[c].radius;
    double along = 0;
    for (int i = k; i >= 0; --i) {
      reach_[i] = std::max(reach_[i], along + extent);
      capsule_reach_[c][i] = along + extent;
      if (i > 0) along += spacing[i - 1];
    }
  }
}

void CollisionModel::computeWorld(const ArmVector& q, std::vector<Capsule>* out) const {
  thread_local std::vector<Eigen::Isometry3d> poses;
  kin_.linkPoses(q, finger_opening_, &poses);
  out->resize(capsules_.size());
  for (size_t i = 0; i < capsules_.size(); ++i) {
    const Eigen::Isometry3d& t = poses[capsules_[i].link];
    (*out)[i].a = t * capsules_[i].a;
    (*out)[i].b = t * capsules_[i].b;
    (*out)[i].radius = capsules_[i].radius;
  }
}

std::vector<Capsule> CollisionModel::worldCapsules(const ArmVector& q) const {
  std::vector<Capsule> out;
  computeWorld(q, &out);
  return out;
}

double CollisionModel::evaluate(const ArmVector& q, double cap, double stop_below, ClosestPair* worst) const {
  thread_local std::vector<Capsule> world;
  computeWorld(q, &world);
  double best = cap;
  int bi = -1, bj = -1;
  bool self = false;
  thread_local std::vector<Eigen::Vector3d> lo, hi;
  lo.resize(world.size());
  hi.resize(world.size());
  for (size_t i = 0; i < world.size(); ++i) {
    lo[i] = world[i].a.cwiseMin(world[i].b).array() - world[i].radius;
    hi[i] = world[i].a.cwiseMax(world[i].b).array() + world[i].radius;
  }
  // A pair whose boxes are `gap` apart cannot beat `best` (boxes that touch always might:
  // best may be negative).
  auto prune = [&](double gap) { return gap >= std::max(best, 1e-12); };
  for (size_t i = 0; i < world.size(); ++i) {
    if (static_capsule_[i]) continue;
    for (const auto& g : groups_) {
      if (prune(aabbGap(lo[i], hi[i], g.min, g.max))) continue;
      for (int o : g.members) {
        if (prune(aabbGap(lo[i], hi[i], obstacles_[o].aabb_min, obstacles_[o].aabb_max))) continue;
        const double d = capsuleSolidDistance(world[i], obstacles_[o]);
        if (d < best) {
          best = d, bi = static_cast<int>(i), bj = o, self = false;
          if (best < stop_below) goto done;
        }
      }
    }
  }
  for (const auto& [i, j] : self_pairs_) {
    if (prune(aabbGap(lo[i], hi[i], lo[j], hi[j]))) continue;
    const double d = capsuleCapsuleDistance(world[i], world[j]);
    if (d < best) {
      best = d, bi = i, bj = j, self = true;
      if (best < stop_below) goto done;
    }
  }
done:
  if (worst) {
    worst->distance = best;
    worst->first = bi >= 0 ? capsules_[bi].name : "";
    worst->second = bj < 0 ? "" : (self ? capsules_[bj].name : obstacle_names_[bj]);
  }
  return best;
}

double CollisionModel::clearance(const ArmVector& q, double cap, ClosestPair* worst) const {
  return evaluate(q, cap, -std::numeric_limits<double>::infinity(), worst);
}

bool CollisionModel::isFree(const ArmVector& q, double margin) const {
  return evaluate(q, margin + 1e-9, margin, nullptr) >= margin;
}

double CollisionModel::safeStep(const ArmVector& q, const ArmVector& dq, double required, double min_progress,
                                double enough) const {
  thread_local std::vector<Capsule> world;
  thread_local std::vector<double> travel;
  thread_local std::vector<Eigen::Vector3d> lo, hi;
  computeWorld(q, &world);
  travel.resize(world.size());
  lo.resize(world.size());
  hi.resize(world.size());
  for (size_t i = 0; i < world.size(); ++i) {
    double t = 0;
    for (int j = 0; j < vpp_world::kArmJoints; ++j) t += capsule_reach_[i][j] * std::abs(dq[j]);
    travel[i] = t;
    lo[i] = world[i].a.cwiseMin(world[i].b).array() - world[i].radius;
    hi[i] = world[i].a.cwiseMax(world[i].b).array() + world[i].radius;
  }
  double step = enough;
  // A pair at distance d whose ends travel (Ta + Tb) per unit t allows t = (d - required) / (Ta + Tb).
  auto consider = [&](double d, double t) {
    if (d - required < min_progress) return false;
    if (t > 0) step = std::min(step, (d - required) / t);
    return true;
  };
  for (size_t i = 0; i < world.size(); ++i) {
    if (static_capsule_[i]) continue;
    for (const auto& g : groups_) {
      if (aabbGap(lo[i], hi[i], g.min, g.max) >= required + step * travel[i] + min_progress) continue;
      for (int o : g.members) {
        if (aabbGap(lo[i], hi[i], obstacles_[o].aabb_min, obstacles_[o].aabb_max) >=
            required + step * travel[i] + min_progress)
          continue;
        if (!consider(capsuleSolidDistance(world[i], obstacles_[o]), travel[i])) return -1;
      }
    }
  }
  for (const auto& [i, j] : self_pairs_) {
    // Relative to the proximal capsule only the joints between the two move the other.
    const bool i_distal = capsule_joint_[i] > capsule_joint_[j];
    const int near = i_distal ? j : i, far = i_distal ? i : j;
    double t = 0;
    for (int m = capsule_joint_[near] + 1; m <= capsule_joint_[far]; ++m)
      t += capsule_reach_[far][m] * std::abs(dq[m]);
    if (aabbGap(lo[i], hi[i], lo[j], hi[j]) >= required + step * t + min_progress) continue;
    if (!consider(capsuleCapsuleDistance(world[i], world[j]), t)) return -1;
  }
  return step;
}

double CollisionModel::displacementBound(const ArmVector& dq) const {
  double s = 0;
  for (int i = 0; i < vpp_world::kArmJoints; ++i) s += reach_[i] * std::abs(dq[i]);
  return s;
}

}  // namespace vpp_motion
