#include "vpp_motion/fcl_world.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <limits>
#include <mutex>
#include <stdexcept>

namespace vpp_motion {

namespace {

using Object = fcl::CollisionObjectd;
using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

// z of the frame along `axis` (unit), origin at `centre`.
Eigen::Isometry3d frameAlong(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
  t.translation() = centre;
  return t;
}

// A convex prism's polytope: its corners (bottom ring, then top), each face's corners
// counter-clockwise seen from outside (FCL's Convex requires it).
Geometry convexPrism(const std::vector<Eigen::Vector3d>& corners) {
  const int n = static_cast<int>(corners.size()) / 2;
  auto vertices = std::make_shared<std::vector<Eigen::Vector3d>>(corners);
  Eigen::Vector3d inside = Eigen::Vector3d::Zero();
  for (const auto& c : corners) inside += c / corners.size();
  auto faces = std::make_shared<std::vector<int>>();
  const auto addFace = [&](std::vector<int> f) {
    const Eigen::Vector3d normal = (corners[f[1]] - corners[f[0]]).cross(corners[f[2]] - corners[f[1]]);
    if (normal.dot(corners[f[0]] - inside) < 0) std::reverse(f.begin(), f.end());
    faces->push_back(static_cast<int>(f.size()));
    faces->insert(faces->end(), f.begin(), f.end());
  };
  std::vector<int> bottom, top;
  for (int i = 0; i < n; ++i) bottom.push_back(i), top.push_back(n + i);
  addFace(bottom);
  addFace(top);
  for (int i = 0; i < n; ++i) addFace({i, (i + 1) % n, n + (i + 1) % n, n + i});
  return std::make_shared<fcl::Convexd>(vertices, n + 2, faces);
}

// A part's solids: the geometry of each and its pose in the part's frame.
void partSolids(const vpp_world::PartSpec& part, std::vector<Geometry>* geometry,
                std::vector<Eigen::Isometry3d>* in_part) {
  for (const vpp_world::PartSolid& s : part.solids) {
    if (s.kind == vpp_world::PartSolid::Kind::kCylinder) {
      const Eigen::Vector3d axis = s.to - s.from;
      geometry->push_back(std::make_shared<fcl::Cylinderd>(s.radius, axis.norm()));
      in_part->push_back(frameAlong(0.5 * (s.from + s.to), axis.normalized()));
    } else {
      geometry->push_back(convexPrism(s.vertices));
      in_part->push_back(Eigen::Isometry3d::Identity());
    }
  }
}

fcl::DistanceRequestd signedDistanceRequest() {
  fcl::DistanceRequestd request;
  request.enable_signed_distance = true;
  request.gjk_solver_type = fcl::GST_LIBCCD;
  return request;
}

// A robot shape as the model places it: its box, or its capsule (a sphere when it has no length).
std::unique_ptr<Object> placedShape(const WorldShape& w) {
  if (w.is_box) return std::make_unique<Object>(std::make_shared<fcl::Boxd>(2 * w.box.half), w.box.pose);
  const Eigen::Vector3d axis = w.capsule.b - w.capsule.a;
  if (axis.norm() < 1e-9)
    return std::make_unique<Object>(std::make_shared<fcl::Sphered>(w.capsule.radius),
                                    Eigen::Isometry3d(Eigen::Translation3d(w.capsule.a)));
  return std::make_unique<Object>(std::make_shared<fcl::Capsuled>(w.capsule.radius, axis.norm()),
                                  frameAlong(0.5 * (w.capsule.a + w.capsule.b), axis.normalized()));
}

class PartShape : public ExactShape {
 public:
  PartShape(const vpp_world::PartSpec& part, const Eigen::Isometry3d& world_T_part, double allowance)
      : allowance_(allowance), request_(signedDistanceRequest()) {
    std::vector<Geometry> geometry;
    std::vector<Eigen::Isometry3d> in_part;
    partSolids(part, &geometry, &in_part);
    for (size_t k = 0; k < geometry.size(); ++k) {
      solids_.push_back(std::make_unique<Object>(geometry[k], world_T_part * in_part[k]));
      solids_.back()->computeAABB();
    }
  }

  double distance(const WorldShape& shape, double box_distance) const override {
    const std::unique_ptr<Object> robot = placedShape(shape);
    robot->computeAABB();
    const fcl::AABBd& r = robot->getAABB();
    double best = std::numeric_limits<double>::infinity();
    for (const auto& solid : solids_) {
      const fcl::AABBd& a = solid->getAABB();
      if (aabbGap(r.min_, r.max_, a.min_, a.max_) >= best) continue;
      fcl::DistanceResultd result;
      best = std::min(best, fcl::distance(robot.get(), solid.get(), request_, result));
    }
    return std::max(box_distance, best - allowance_);
  }

 private:
  double allowance_;
  fcl::DistanceRequestd request_;
  std::vector<std::unique_ptr<Object>> solids_;
};

// An obstacle of the model: a box, a z-aligned cylinder, or the floor as a slab 20 m square and
// 1 m deep, its top at z = 0.
std::unique_ptr<Object> obstacleObject(const Solid& s) {
  if (s.type == Solid::Type::kBox)
    return std::make_unique<Object>(std::make_shared<fcl::Boxd>(2 * s.half), s.pose);
  if (s.type == Solid::Type::kCylinder)
    return std::make_unique<Object>(std::make_shared<fcl::Cylinderd>(s.half.x(), 2 * s.half.z()), s.pose);
  return std::make_unique<Object>(std::make_shared<fcl::Boxd>(20, 20, 1),
                                  Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.5)));
}

class HeldPartShape : public HeldShape {
 public:
  HeldPartShape(const vpp_world::PartSpec& part, const Eigen::Isometry3d& tool_T_part, double allowance)
      : allowance_(allowance), request_(signedDistanceRequest()) {
    partSolids(part, &geometry_, &in_tool_);
    for (auto& t : in_tool_) t = tool_T_part * t;
  }

  double distance(const Eigen::Isometry3d& world_T_tool, const Solid& obstacle,
                  double cube_distance) const override {
    return closest(world_T_tool, *obstacleObject(obstacle), cube_distance);
  }
  double distance(const Eigen::Isometry3d& world_T_tool, const WorldShape& shape,
                  double cube_distance) const override {
    return closest(world_T_tool, *placedShape(shape), cube_distance);
  }

 private:
  // The solids' objects are made per call from the shared geometry, whose local box FCL
  // recomputes as it makes them: one call at a time.
  double closest(const Eigen::Isometry3d& world_T_tool, Object& other, double cube_distance) const {
    const std::lock_guard<std::mutex> lock(mutex_);
    other.computeAABB();
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < geometry_.size(); ++k) {
      Object solid(geometry_[k], world_T_tool * in_tool_[k]);
      solid.computeAABB();
      const fcl::AABBd &a = solid.getAABB(), &b = other.getAABB();
      if (aabbGap(a.min_, a.max_, b.min_, b.max_) >= best) continue;
      fcl::DistanceResultd result;
      best = std::min(best, fcl::distance(&solid, &other, request_, result));
    }
    return std::max(cube_distance, best - allowance_);
  }

  double allowance_;
  fcl::DistanceRequestd request_;
  mutable std::mutex mutex_;
  std::vector<Geometry> geometry_;
  std::vector<Eigen::Isometry3d> in_tool_;
};

}  // namespace

std::shared_ptr<const HeldShape> heldPartShape(const vpp_world::PartSpec& part,
                                               const Eigen::Isometry3d& tool_T_part, double allowance) {
  return std::make_shared<HeldPartShape>(part, tool_T_part, allowance);
}

std::shared_ptr<const ExactShape> partShape(const vpp_world::PartSpec& part,
                                            const Eigen::Isometry3d& world_T_part, double allowance) {
  return std::make_shared<PartShape>(part, world_T_part, allowance);
}

struct FclWorld::Impl {
  const CollisionModel& model;
  const Kinematics& kin;
  // Robot shapes in the model's order, each with its pose in its link's frame.
  std::vector<std::unique_ptr<Object>> robot;
  std::vector<Eigen::Isometry3d> in_link;
  std::vector<std::unique_ptr<Object>> obstacles;
  std::vector<std::string> obstacle_names;
  std::vector<int> request_index;  // per obstacle: its index among the model's request obstacles, or -1
  // The part held: its solids, their poses in the tool frame, and the robot shapes they are checked against.
  std::vector<std::unique_ptr<Object>> held;
  std::vector<Eigen::Isometry3d> held_in_tool;
  std::vector<int> held_pairs;
  int held_cube = -1;  // the model's held cube shape (skipped while a part is held)
  int tool_link = -1;
  fcl::DistanceRequestd request = signedDistanceRequest();

  Impl(const CollisionModel& m, const Kinematics& k) : model(m), kin(k) {
    tool_link = kin.linkIndex("tool");
    for (const LinkShape& s : model.shapes()) {
      if (s.is_box) {
        robot.push_back(std::make_unique<Object>(std::make_shared<fcl::Boxd>(s.box_size)));
        in_link.push_back(s.box_origin);
      } else if ((s.b - s.a).norm() < 1e-9) {
        robot.push_back(std::make_unique<Object>(std::make_shared<fcl::Sphered>(s.radius)));
        in_link.push_back(Eigen::Isometry3d(Eigen::Translation3d(s.a)));
      } else {
        robot.push_back(
            std::make_unique<Object>(std::make_shared<fcl::Capsuled>(s.radius, (s.b - s.a).norm())));
        in_link.push_back(frameAlong(0.5 * (s.a + s.b), (s.b - s.a).normalized()));
      }
      if (s.name == "held_cube") held_cube = static_cast<int>(robot.size()) - 1;
    }
    const size_t scene = model.sceneObstacleCount();
    for (size_t o = 0; o < model.obstacles().size(); ++o) {
      addObstacle(obstacleObject(model.obstacles()[o]), model.obstacleNames()[o],
                  o >= scene ? static_cast<int>(o - scene) : -1);
    }
  }

  void addObstacle(std::unique_ptr<Object> object, const std::string& name, int request_k) {
    object->computeAABB();
    obstacles.push_back(std::move(object));
    obstacle_names.push_back(name);
    request_index.push_back(request_k);
  }
};

FclWorld::FclWorld(const CollisionModel& model, const Kinematics& kinematics)
    : impl_(std::make_unique<Impl>(model, kinematics)) {}

FclWorld::~FclWorld() = default;

size_t FclWorld::obstacleCount() const { return impl_->obstacles.size(); }

void FclWorld::dropRequestObstacles() {
  Impl& m = *impl_;
  for (size_t o = m.obstacles.size(); o-- > 0;) {
    if (m.request_index[o] < 0) continue;
    m.obstacles.erase(m.obstacles.begin() + o);
    m.obstacle_names.erase(m.obstacle_names.begin() + o);
    m.request_index.erase(m.request_index.begin() + o);
  }
}

void FclWorld::addPart(const vpp_world::PartSpec& part, const Eigen::Isometry3d& world_T_part,
                       const std::string& name) {
  std::vector<Geometry> geometry;
  std::vector<Eigen::Isometry3d> in_part;
  partSolids(part, &geometry, &in_part);
  for (size_t k = 0; k < geometry.size(); ++k)
    impl_->addObstacle(std::make_unique<Object>(geometry[k], world_T_part * in_part[k]),
                       name + "/" + std::to_string(k), -1);
}

void FclWorld::setHeldPart(const vpp_world::PartSpec* part, const Eigen::Isometry3d& tool_T_part) {
  Impl& m = *impl_;
  m.held.clear();
  m.held_in_tool.clear();
  m.held_pairs.clear();
  if (!part) return;
  if (m.held_cube < 0) throw std::invalid_argument("FclWorld: a held part needs the model's held cube set");
  for (const auto& [i, j] : m.model.selfPairs())
    if (j == m.held_cube) m.held_pairs.push_back(i);
  std::vector<Geometry> geometry;
  std::vector<Eigen::Isometry3d> in_part;
  partSolids(*part, &geometry, &in_part);
  for (size_t k = 0; k < geometry.size(); ++k) {
    m.held.push_back(std::make_unique<Object>(geometry[k]));
    m.held_in_tool.push_back(tool_T_part * in_part[k]);
  }
}

double FclWorld::clearance(const ArmVector& q, double cap, ClosestPair* worst) const {
  Impl& m = *impl_;
  thread_local std::vector<Eigen::Isometry3d> poses;
  m.kin.linkPoses(q, m.model.fingerOpening(), &poses);
  const auto& shapes = m.model.shapes();
  const bool part_held = !m.held.empty();
  for (size_t i = 0; i < m.robot.size(); ++i) {
    m.robot[i]->setTransform(poses[shapes[i].link] * m.in_link[i]);
    m.robot[i]->computeAABB();
  }
  for (size_t k = 0; k < m.held.size(); ++k) {
    m.held[k]->setTransform(poses[m.tool_link] * m.held_in_tool[k]);
    m.held[k]->computeAABB();
  }
  double best = cap;
  std::string first, second;
  int request_k = -1;
  const auto consider = [&](const Object& a, const Object& b, const std::string& na, const std::string& nb,
                            int rk) {
    const fcl::AABBd &x = a.getAABB(), &y = b.getAABB();
    if (aabbGap(x.min_, x.max_, y.min_, y.max_) >= std::max(best, 1e-12)) return;
    fcl::DistanceResultd r;
    const double d = fcl::distance(&a, &b, m.request, r);
    if (d < best) best = d, first = na, second = nb, request_k = rk;
  };
  for (size_t i = 0; i < m.robot.size(); ++i) {
    if (m.model.isStaticShape(i) || (part_held && static_cast<int>(i) == m.held_cube)) continue;
    for (size_t o = 0; o < m.obstacles.size(); ++o)
      consider(*m.robot[i], *m.obstacles[o], shapes[i].name, m.obstacle_names[o], m.request_index[o]);
  }
  for (size_t k = 0; k < m.held.size(); ++k)
    for (size_t o = 0; o < m.obstacles.size(); ++o)
      consider(*m.held[k], *m.obstacles[o], "held_part/" + std::to_string(k), m.obstacle_names[o],
               m.request_index[o]);
  for (const auto& [i, j] : m.model.selfPairs()) {
    if (part_held && j == m.held_cube) continue;
    consider(*m.robot[i], *m.robot[j], shapes[i].name, shapes[j].name, -1);
  }
  for (size_t k = 0; k < m.held.size(); ++k)
    for (int i : m.held_pairs) consider(*m.robot[i], *m.held[k], shapes[i].name, "held_part", -1);
  if (worst) {
    worst->distance = best;
    worst->first = first;
    worst->second = second;
    worst->request_obstacle = request_k;
  }
  return best;
}

}  // namespace vpp_motion
