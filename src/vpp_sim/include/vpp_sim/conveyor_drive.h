// The conveyor's drive and feeder, ROS-free and physics-free: the belt's speed (set speed,
// start and stop ramps, ripple) and travel, and when and what the feeder drops. The simulator
// moves the belt's surface and the dropped objects by them.
#pragma once

#include <cstdint>
#include <optional>
#include <random>

#include "vpp_world/conveyor_spec.h"

namespace vpp_sim {

class ConveyorDrive {
 public:
  ConveyorDrive() = default;
  explicit ConveyorDrive(const vpp_world::ConveyorSpec& spec) : spec_(spec), set_speed_(spec.speed) {}

  // Starts (ramps up to the set speed) or stops (ramps down to rest) the belt.
  void run(bool on) { running_ = on; }
  bool running() const { return running_; }
  void setSpeed(double speed) { set_speed_ = speed; }  // m/s, >= 0
  double setSpeed() const { return set_speed_; }
  // At rest, travel 0, stopped; the ripple's phase from 0.
  void reset();
  void advance(double dt);
  double position() const { return position_; }  // m of travel since the reset, unwrapped
  double velocity() const { return velocity_; }  // m/s, ripple included

 private:
  vpp_world::ConveyorSpec spec_;
  double set_speed_ = 0;
  bool running_ = false;
  double time_ = 0, ramp_speed_ = 0, velocity_ = 0, position_ = 0;
};

// One drop of the feeder.
struct FeedDrop {
  enum class Kind { kMarked, kTagged, kBox } kind = Kind::kMarked;
  double lateral = 0;  // m, to the belt's left
  double yaw = 0;      // rad, about the world's z
};

class ConveyorFeeder {
 public:
  ConveyorFeeder() = default;
  ConveyorFeeder(const vpp_world::ConveyorSpec& spec, uint32_t seed)
      : spec_(spec), gap_(spec.gap), jitter_(spec.gap_jitter) {
    reset(seed);
  }
  // The draws from `seed`, the first drop due at once; the gap kept.
  void reset(uint32_t seed);
  void setGap(double gap, double jitter) { gap_ = gap, jitter_ = jitter; }
  void setMaxDrops(int64_t drops) { max_drops_ = drops; }  // after a reset (0: no limit)
  // The drop due at belt travel `position` (at most one a call), if any.
  std::optional<FeedDrop> due(double position);
  double nextDropAt() const { return next_; }  // m of belt travel

 private:
  double drawGap();
  vpp_world::ConveyorSpec spec_;
  std::mt19937 rng_;
  double gap_ = 0, jitter_ = 0, next_ = 0;
  int64_t max_drops_ = 0, drops_ = 0;
};

}  // namespace vpp_sim
