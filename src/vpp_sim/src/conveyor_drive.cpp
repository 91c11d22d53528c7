#include "vpp_sim/conveyor_drive.h"

#include <algorithm>
#include <cmath>

namespace vpp_sim {

void ConveyorDrive::reset() {
  running_ = false;
  time_ = ramp_speed_ = velocity_ = position_ = 0;
}

void ConveyorDrive::advance(double dt) {
  const double target = running_ ? set_speed_ : 0.0;
  const double step = spec_.acceleration * dt;
  ramp_speed_ += std::clamp(target - ramp_speed_, -step, step);
  time_ += dt;
  velocity_ = ramp_speed_ * (1 + spec_.ripple * std::sin(2 * M_PI * time_ / spec_.ripple_period));
  position_ += velocity_ * dt;
}

void ConveyorFeeder::reset(uint32_t seed) {
  rng_.seed(seed);
  next_ = 0;
  drops_ = 0;  // the first drop as soon as the belt runs
}

double ConveyorFeeder::drawGap() {
  std::uniform_real_distribution<double> u(-1, 1);
  return std::max(0.01, gap_ + jitter_ * u(rng_));
}

std::optional<FeedDrop> ConveyorFeeder::due(double position) {
  if (position < next_ || (max_drops_ > 0 && drops_ >= max_drops_)) return std::nullopt;
  ++drops_;
  FeedDrop d;
  std::uniform_real_distribution<double> u(0, 1);
  const double total = spec_.marked_weight + spec_.tagged_weight + spec_.box_weight;
  const double k = u(rng_) * total;
  d.kind = k < spec_.marked_weight                         ? FeedDrop::Kind::kMarked
           : k < spec_.marked_weight + spec_.tagged_weight ? FeedDrop::Kind::kTagged
                                                           : FeedDrop::Kind::kBox;
  d.lateral = spec_.lateral_jitter * (2 * u(rng_) - 1);
  d.yaw = M_PI * (2 * u(rng_) - 1);
  // Gaps counted from where the last drop was due, so travel during a step does not add up.
  next_ = std::max(next_, position - gap_) + drawGap();
  return d;
}

}  // namespace vpp_sim
