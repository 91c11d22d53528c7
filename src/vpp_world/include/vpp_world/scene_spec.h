// The world around the robot (config/scene.yaml): obstacles, place targets, spawn
// regions, the cube pool and the overview camera. Read by the MuJoCo scene builder and
// by the planner's collision model, so no obstacle is typed twice.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "vpp_world/conveyor_spec.h"

namespace vpp_world {

// A solid primitive in the world frame. Composite obstacles (a bowl) are expanded into
// primitives named "<obstacle>/<part>" when the scene is loaded.
struct Primitive {
  enum class Type { kBox, kCylinder };
  std::string name;
  Type type = Type::kBox;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  // full extents, box only
  double radius = 0.0;                                 // cylinder only
  double length = 0.0;                                 // cylinder only, along its z
  std::array<double, 4> rgba{{0.5, 0.5, 0.5, 1.0}};
};

struct SpawnRegion {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  double z = 0;  // resting height of a cube's centre
};

struct CubePlacement {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  double yaw = 0.0;
};

struct OverviewCamera {
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  Eigen::Vector3d lookat = Eigen::Vector3d::Zero();
  double fovy_deg = 45.0;
  int width = 1280;
  int height = 960;
};

struct SceneSpec {
  std::vector<Primitive> obstacles;
  std::map<std::string, Eigen::Vector3d> places;
  // m above a place its pre-place is, where the scene says (otherwise the task's own).
  std::map<std::string, double> place_approach;
  std::map<std::string, SpawnRegion> spawn_regions;
  int cube_pool = 0;
  Eigen::Vector3d parking_origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d parking_step = Eigen::Vector3d::Zero();
  std::vector<CubePlacement> initial_cubes;
  OverviewCamera overview;
  std::array<double, 4> floor_rgba{{0.5, 0.5, 0.5, 1.0}};
  ConveyorSpec conveyor;  // read always; in the scene (enabled, its obstacles added) only on demand

  // Where pool cube i waits while unused.
  Eigen::Vector3d parkingPosition(int i) const { return parking_origin + i * parking_step; }
  // The heights a cube of `edge` can rest at, its centre over `xy` (world): on the floor and
  // on every obstacle under that point at least an edge across (a table, a shelf board; not a
  // wall); ascending, those within 1 cm of another merged.
  std::vector<double> restHeightsUnder(const Eigen::Vector2d& xy, double edge) const;
  // The first obstacle (by name) the straight line from `from` to `to` passes through, or
  // empty: what hides `to` from a camera at `from`. Sampled every 2 mm, so a corner clipped
  // by less is missed.
  std::string hiding(const Eigen::Vector3d& from, const Eigen::Vector3d& to) const;
  // The floor near `xy` where a cube of `edge` lies in the open: its footprint (at any yaw)
  // under no obstacle, found on 16 rays out from `xy` in 1 cm steps up to `reach`; `xy` itself
  // when its floor is open. Empty when none is.
  std::optional<Eigen::Vector2d> nearestOpenFloor(const Eigen::Vector2d& xy, double edge,
                                                  double reach = 0.4) const;
};

// Reads and validates config/scene.yaml; throws ConfigError naming the key at fault. With
// `with_conveyor` the conveyor is in the scene: its belt, legs and tray are obstacles, the pool
// holds conveyor.cube_pool marked cubes, and the table starts empty (the belt crosses it).
SceneSpec loadSceneSpec(const std::string& yaml_path, bool with_conveyor = false);

}  // namespace vpp_world
