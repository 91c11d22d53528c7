// The simulator's conveyor: the belt's surface moved by its drive, the feeder's drops taken
// from the parked pool, and what falls off the downstream end counted in the tray and parked.
#include <cmath>

#include "vpp_sim/simulator.h"

namespace vpp_sim {

void Simulator::initConveyor() {
  const auto& spec = scene_.scene.conveyor;
  if (!spec.enabled) return;
  const int j = mj_name2id(model_.get(), mjOBJ_JOINT, kConveyorJoint);
  if (j < 0) throw std::runtime_error(std::string("the scene has no ") + kConveyorJoint);
  belt_qpos_ = model_->jnt_qposadr[j];
  belt_dof_ = model_->jnt_dofadr[j];
  belt_ = ConveyorDrive(spec);
  feeder_ = ConveyorFeeder(spec, feed_seed_);
}

void Simulator::resetConveyor() {
  belt_.reset();
  feeder_.reset(feed_seed_);
  conveyor_counts_ = ConveyorCounts{};
}

void Simulator::setFeeder(bool on, uint32_t seed, double gap, double gap_jitter, int64_t max_drops) {
  feeding_ = on;
  feed_seed_ = seed;
  feeder_.reset(seed);
  feeder_.setGap(gap, gap_jitter);
  feeder_.setMaxDrops(max_drops);
}

void Simulator::driveConveyor() {
  if (belt_qpos_ < 0) return;
  belt_.advance(timestep());
  data_->qpos[belt_qpos_] = std::fmod(belt_.position(), kConveyorWrap);
  data_->qvel[belt_dof_] = belt_.velocity();
  if (!feeding_) return;
  if (const auto drop = feeder_.due(belt_.position())) feed(*drop);
}

void Simulator::feed(const FeedDrop& drop) {
  const auto& spec = scene_.scene.conveyor;
  // The first parked slot of the kind drawn.
  int slot = -1;
  for (int i = 0; i < scene_.firstPartSlot() && slot < 0; ++i) {
    if (cube_active_[i]) continue;
    const int t = scene_.taggedObject(i);
    const FeedDrop::Kind kind = t < 0                  ? FeedDrop::Kind::kMarked
                                : scene_.tags.isBox(t) ? FeedDrop::Kind::kBox
                                                       : FeedDrop::Kind::kTagged;
    if (kind == drop.kind) slot = i;
  }
  if (slot < 0) {
    ++conveyor_counts_.feed_skipped;
    return;
  }
  const int t = scene_.taggedObject(slot);
  const double half = 0.5 * (t < 0 ? scene_.cube.edge : scene_.tags.objectSize(t).z());
  const Eigen::Vector3d at = spec.surfacePoint(spec.feed_at, drop.lateral, spec.drop_height + half);
  placeObject(slot, at, Eigen::Quaterniond(Eigen::AngleAxisd(drop.yaw, Eigen::Vector3d::UnitZ())));
  for (int k = 0; k < 3; ++k) data_->qvel[cube_dof_[slot] + k] = belt_.velocity() * spec.direction()[k];
  setCubeActive(slot, true);
  ++conveyor_counts_.fed;
}

void Simulator::collectTray() {
  if (belt_qpos_ < 0) return;
  const auto& spec = scene_.scene.conveyor;
  const Eigen::Vector3d tray = spec.trayCentre();
  const Eigen::Matrix3d axes = spec.pose.linear();
  for (int i = 0; i < scene_.poolSize(); ++i) {
    if (!cube_active_[i]) continue;
    const double* q = data_->qpos + cube_qpos_[i];
    const Eigen::Vector3d in = axes.transpose() * (Eigen::Vector3d(q[0], q[1], q[2]) - tray);
    const bool inside = std::abs(in.x()) < spec.tray_size.x() / 2 + spec.tray_wall &&
                        std::abs(in.y()) < spec.tray_size.y() / 2 + spec.tray_wall &&
                        in.z() < spec.tray_size.z();
    if (!inside) continue;
    setCubeActive(i, false);
    placeObject(i, scene_.scene.parkingPosition(i), Eigen::Quaterniond::Identity());
    ++conveyor_counts_.in_tray;
    conveyor_counts_.last_in_tray = scene_.bodyName(i);
  }
}

}  // namespace vpp_sim
