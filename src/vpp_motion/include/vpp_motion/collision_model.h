// The planner's collision model: every robot link's URDF collision geometry (boxes as
// boxes, cylinders and spheres as the capsules enclosing them), the held cube as a box at
// the tool, the scene's obstacles (scene.yaml) and the floor; signed distances between
// them, with self-collision between links that are not rigidly attached or adjacent.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vpp_motion/geometry.h"
#include "vpp_motion/kinematics.h"
#include "vpp_world/gripper_rating.h"
#include "vpp_world/scene_spec.h"
#include "vpp_world/workspace_box.h"

namespace vpp_motion {

// One collision shape of a link, in the link's frame: a capsule (a, b, radius) or a box
// (then a, b, radius are the capsule enclosing it, a cheap lower bound of its distances).
struct LinkShape {
  int link = -1;  // Kinematics link index
  int body = -1;  // the moving body it is rigidly attached to (collision groups)
  bool is_box = false;
  Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
  double radius = 0;
  Eigen::Isometry3d box_origin = Eigen::Isometry3d::Identity();
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // full extents
  std::string name;                                    // "<link>/<n>"
};

// A shape placed in the world at one configuration.
struct WorldShape {
  bool is_box = false;
  Capsule capsule;  // the shape, or the capsule enclosing the box
  Solid box;        // when is_box
  Eigen::Vector3d aabb_min = Eigen::Vector3d::Zero(), aabb_max = Eigen::Vector3d::Zero();
};

// A request obstacle's true shape inside its box (Solid::exact): signed distance from a
// robot shape as placed, and never less than the box's (`box_distance`), which encloses it.
class ExactShape {
 public:
  virtual ~ExactShape() = default;
  virtual double distance(const WorldShape& shape, double box_distance) const = 0;
};

// The held object's true shape inside the held cube (CollisionModel::setHeldShape), fixed in
// the tool frame: signed distances, the tool at `world_T_tool`, from an obstacle and from a
// robot shape as placed, never less than the cube's (`cube_distance`), which encloses it.
class HeldShape {
 public:
  virtual ~HeldShape() = default;
  virtual double distance(const Eigen::Isometry3d& world_T_tool, const Solid& obstacle,
                          double cube_distance) const = 0;
  virtual double distance(const Eigen::Isometry3d& world_T_tool, const WorldShape& shape,
                          double cube_distance) const = 0;
};

// An object seen only as points (no part) as columns in its box `box`: a grid of `cell` (m)
// squares over the box's x-y from its -x, -y corner, `cells_x` along x, row-major, x fastest,
// each `heights[k]` (m, clipped to the box) tall from the box's bottom; `allowance` (m) kept
// beyond the clearance asked. Null when the grid does not fit the box or a height is not finite.
std::shared_ptr<const ExactShape> columnsShape(const Solid& box, double cell, int cells_x, int cells_y,
                                               const std::vector<float>& heights, double allowance);

struct ClosestPair {
  double distance = 0;
  std::string first, second;  // shape and obstacle (or shape) names
  int request_obstacle = -1;  // `second`'s index among the request obstacles, when it is one
};

class CollisionModel {
 public:
  // Reads the links' <collision> geometry from the URDF and the obstacles from the scene.
  // With `workspace`, the box's walls (but its floor) are obstacles too ("workspace/x_min"
  // ...): the simulator refuses motions taking the flange or tool out of the box, and the
  // whole robot kept inside it at the margin is stricter than that.
  CollisionModel(const Kinematics& kinematics, const std::string& urdf_path,
                 const vpp_world::SceneSpec& scene, const vpp_world::WorkspaceBox* workspace = nullptr);

  // Planning conditions: the finger opening (m, pad to pad; default fully open) and a
  // held cube of this edge (0: none): a box at the tool frame, its faces along the tool's
  // axes (the pads square it), kHeldCubeSlack larger on every side for how it sits.
  void setFingerOpening(double opening);
  // The held cube centred at `centre` in the tool frame (its edges along the tool's axes):
  // an object gripped off its middle reaches further to one side of the pads.
  void setHeldCube(double edge, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());
  // The held object's own shape inside that cube, checked where the cube is near something
  // (nullptr: the cube is the object). Kept until replaced; unused while no cube is held.
  void setHeldShape(std::shared_ptr<const HeldShape> shape) { held_shape_ = std::move(shape); }
  double heldCubeEdge() const { return held_object_edge_; }
  const Eigen::Vector3d& heldCubeCentre() const { return held_object_centre_; }
  static constexpr double kHeldCubeSlack = 0.002;
  // Obstacles of one planning request (objects seen, such as cubes beside the one picked),
  // checked beside the scene's until the next call replaces them; empty removes them. A box
  // with an exact shape (Solid::exact) is measured against that shape where the box is near.
  void setRequestObstacles(const std::vector<Solid>& solids, const std::vector<std::string>& names);
  size_t requestObstacles() const { return obstacles_.size() - scene_obstacles_; }

  // Smallest signed distance over all checked pairs, capped at `cap` (pairs further than
  // that are not computed). `worst`, when given, names the closest pair.
  double clearance(const ArmVector& q, double cap = 0.5, ClosestPair* worst = nullptr) const;
  // clearance(q) >= margin, stopping at the first pair closer than that.
  bool isFree(const ArmVector& q, double margin) const;

  // An upper bound of how far any point of the robot (and held cube) moves along the
  // straight joint-space segment q -> q + dq: sum_i r_i |dq_i|, with r_i the largest
  // distance from joint i's axis any distal point can have.
  double displacementBound(const ArmVector& dq) const;
  const std::vector<double>& jointReach() const { return reach_; }

  // Conservative advancement, pair by pair: along q + t dq, how far t may grow before any
  // checked pair could come closer than `required`, given each shape's own bound of
  // travel (shapes near the base travel little). Returns a value >= `enough` as soon
  // as that is certain, and a negative one when some pair is already within
  // required + min_progress.
  double safeStep(const ArmVector& q, const ArmVector& dq, double required, double min_progress,
                  double enough) const;

  const std::vector<LinkShape>& shapes() const { return shapes_; }
  const std::vector<Solid>& obstacles() const { return obstacles_; }
  const std::vector<std::string>& obstacleNames() const { return obstacle_names_; }
  // Self pairs left out because they are within 3 cm at q = 0 (by design, as in an SRDF).
  const std::vector<std::pair<std::string, std::string>>& excludedPairs() const { return excluded_names_; }
  std::vector<WorldShape> worldShapes(const ArmVector& q) const;
  // What a mirror of this model in another library (fcl_world.h) needs to check the same pairs.
  const std::vector<std::pair<int, int>>& selfPairs() const { return self_pairs_; }
  bool isStaticShape(size_t i) const { return static_shape_[i]; }
  size_t sceneObstacleCount() const { return scene_obstacles_; }
  double fingerOpening() const { return finger_opening_; }

 private:
  void computeWorld(const ArmVector& q, std::vector<WorldShape>* out) const;
  double evaluate(const ArmVector& q, double cap, double stop_below, ClosestPair* worst) const;
  double obstacleDistance(const std::vector<WorldShape>& world, int shape, int obstacle, double enough) const;
  double selfDistance(const std::vector<WorldShape>& world, int i, int j, double enough) const;
  bool isHeldShape(int shape) const { return held_shape_ && held_object_edge_ > 0 && shape == held_index_; }
  void updateReach();
  // A link's body: the nearest link at or above it whose joint is an arm joint (or the root).
  int bodyOf(int link) const;

  const Kinematics& kin_;
  std::vector<LinkShape> shapes_;  // the held cube, when any, is the last
  std::vector<Solid> obstacles_;
  std::vector<std::string> obstacle_names_;
  // Obstacles of one scene entry (a bowl's parts) share a bounding box: tested first.
  struct ObstacleGroup {
    Eigen::Vector3d min, max;
    std::vector<int> members;
  };
  std::vector<ObstacleGroup> groups_;
  size_t scene_obstacles_ = 0, scene_groups_ = 0;  // the rest are the request's
  std::vector<std::pair<int, int>> self_pairs_;
  std::vector<std::pair<std::string, std::string>> excluded_names_;
  std::vector<bool> static_shape_;  // fixed to the world: never checked against obstacles
  std::vector<double> reach_;
  std::vector<ArmVector> shape_reach_;  // per shape: r_i of the joints it follows
  std::vector<int> shape_joint_;        // per shape: the last arm joint before it (-1: base)
  double finger_opening_ = vpp_world::kGripperStroke;
  double held_object_edge_ = 0;
  Eigen::Vector3d held_object_centre_ = Eigen::Vector3d::Zero();  // tool frame
  int tool_link_ = -1, held_body_ = -1;
  int held_index_ = -1;  // the held cube's shape, when one is held
  std::shared_ptr<const HeldShape> held_shape_;
  size_t robot_shapes_ = 0;
};

}  // namespace vpp_motion
