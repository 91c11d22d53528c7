// The planner's collision model: every robot link as capsules enclosing the URDF's
// collision geometry, the held cube as a sphere, the scene's obstacles (scene.yaml) and
// the floor; signed distances between them, with self-collision between links that are
// not rigidly attached or adjacent.
#pragma once

#include <string>
#include <vector>

#include "vpp_motion/geometry.h"
#include "vpp_motion/kinematics.h"
#include "vpp_world/gripper_rating.h"
#include "vpp_world/scene_spec.h"
#include "vpp_world/workspace_box.h"

namespace vpp_motion {

struct LinkCapsule {
  int link = -1;  // Kinematics link index
  int body = -1;  // the moving body it is rigidly attached to (collision groups)
  Eigen::Vector3d a, b;
  double radius = 0;
  std::string name;  // "<link>/<n>"
};

struct ClosestPair {
  double distance = 0;
  std::string first, second;  // capsule and obstacle (or capsule) names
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
  // held cube of this edge (0: none), a sphere around its centre at the tool frame.
  void setFingerOpening(double opening);
  void setHeldCube(double edge);
  double heldCubeEdge() const { return held_cube_edge_; }
  // Obstacles of one planning request (objects seen, such as cubes beside the one picked),
  // checked beside the scene's until the next call replaces them; empty removes them.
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
  // checked pair could come closer than `required`, given each capsule's own bound of
  // travel (capsules near the base travel little). Returns a value >= `enough` as soon
  // as that is certain, and a negative one when some pair is already within
  // required + min_progress.
  double safeStep(const ArmVector& q, const ArmVector& dq, double required, double min_progress,
                  double enough) const;

  const std::vector<LinkCapsule>& capsules() const { return capsules_; }
  const std::vector<Solid>& obstacles() const { return obstacles_; }
  const std::vector<std::string>& obstacleNames() const { return obstacle_names_; }
  // Self pairs left out because they are within 3 cm at q = 0 (by design, as in an SRDF).
  const std::vector<std::pair<std::string, std::string>>& excludedPairs() const { return excluded_names_; }
  std::vector<Capsule> worldCapsules(const ArmVector& q) const;

 private:
  void computeWorld(const ArmVector& q, std::vector<Capsule>* out) const;
  double evaluate(const ArmVector& q, double cap, double stop_below, ClosestPair* worst) const;
  void updateReach();
  // A link's body: the nearest link at or above it whose joint is an arm joint (or the root).
  int bodyOf(int link) const;

  const Kinematics& kin_;
  std::vector<LinkCapsule> capsules_;  // the held cube, when any, is the last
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
  std::vector<bool> static_capsule_;  // fixed to the world: never checked against obstacles
  std::vector<double> reach_;
  std::vector<ArmVector> capsule_reach_;  // per capsule: r_i of the joints it follows
  std::vector<int> capsule_joint_;        // per capsule: the last arm joint before it (-1: base)
  double finger_opening_ = vpp_world::kGripperStroke;
  double held_cube_edge_ = 0;
  int tool_link_ = -1, held_body_ = -1;
  size_t robot_capsules_ = 0;
};

}  // namespace vpp_motion
