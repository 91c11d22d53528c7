// The conveyor of config/scene.yaml (`conveyor:`): a belt that carries what lies on it, its
// drive (speed, ramp, ripple), the encoder that publishes its travel, the feeder that drops
// objects on it upstream and the tray its downstream end empties into. In the scene only with
// the launch argument conveyor:=true (loadSceneSpec's with_conveyor).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace vpp_world {

struct Primitive;

struct ConveyorSpec {
  bool enabled = false;
  // The belt frame: origin at the centre of the belt's top surface, x along its travel, z up.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  double length = 1.3, width = 0.14, thickness = 0.02;  // m: the belt
  double speed = 0.1;                                   // m/s: the drive's set speed
  double acceleration = 0.5;                            // m/s^2: start and stop ramps
  double ripple = 0.02;                                 // of the speed: the drive's ripple amplitude
  double ripple_period = 0.7;                           // s
  double encoder_rate = 83.3;                           // Hz: belt joint states a second
  // The feeder: drops an object `feed_at` m from the upstream end every `gap` m of belt travel
  // (gap_jitter: a uniform +-, so gaps are random), centred on the belt +-lateral_jitter, at a
  // random yaw, drop_height m above the belt; the kinds drawn with these weights.
  double feed_at = 0.06, gap = 0.25, gap_jitter = 0.0, lateral_jitter = 0.02, drop_height = 0.005;
  double marked_weight = 1, tagged_weight = 0, box_weight = 0;
  int cube_pool = 20;  // marked cubes in the pool while the conveyor is in the scene
  // The tray at the downstream end (on the floor, beyond it): inner size and wall.
  Eigen::Vector3d tray_size{0.20, 0.20, 0.08};
  double tray_wall = 0.01;
  std::array<double, 4> rgba{{0.15, 0.15, 0.17, 1}}, frame_rgba{{0.45, 0.45, 0.48, 1}};

  // World point of belt coordinate s (m from the upstream end along the travel), lateral l (m
  // to the belt's left), at height h above the belt's top.
  Eigen::Vector3d surfacePoint(double s, double lateral = 0, double height = 0) const;
  Eigen::Vector3d direction() const { return pose.linear().col(0); }  // of travel, world
  Eigen::Vector3d trayCentre() const;                                 // the tray's bottom centre, world
  // The belt, its legs and the tray as obstacles (the planner's and the scene's; the first is
  // the belt itself, named kConveyorBelt, whose contact the simulator makes a moving surface).
  std::vector<Primitive> obstacles() const;
};

constexpr const char* kConveyorBelt = "conveyor_belt";

}  // namespace vpp_world
