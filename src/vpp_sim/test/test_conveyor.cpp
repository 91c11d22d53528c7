// The conveyor: its drive and feeder alone, and the belt carrying cubes in the MuJoCo cell.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_test_util.h"
#include "vpp_sim/conveyor_drive.h"
#include "vpp_sim/mjcf_builder.h"

namespace {

using vpp_sim::ConveyorDrive;
using vpp_sim::ConveyorFeeder;
using vpp_sim::FeedDrop;

vpp_world::ConveyorSpec spec() {
  return vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR, true).scene.conveyor;
}

TEST(ConveyorDrive, RampsToItsSpeedRipplesAboutItAndStops) {
  vpp_world::ConveyorSpec s = spec();
  s.acceleration = 0.5;
  s.ripple = 0.05;
  ConveyorDrive d(s);
  d.setSpeed(0.2);
  const double dt = 0.001;
  for (int i = 0; i < 1000; ++i) d.advance(dt);
  EXPECT_DOUBLE_EQ(d.position(), 0.0) << "a belt not started stays";
  d.run(true);
  for (int i = 0; i < 400; ++i) d.advance(dt);  // the ramp: 0.4 s
  const double after_ramp = d.position();
  EXPECT_NEAR(after_ramp, 0.5 * 0.5 * 0.4 * 0.4, 0.002);
  double lo = 1, hi = 0;
  for (int i = 0; i < 7000; ++i) {  // ten ripple periods
    d.advance(dt);
    lo = std::min(lo, d.velocity()), hi = std::max(hi, d.velocity());
  }
  EXPECT_NEAR(d.position() - after_ramp, 0.2 * 7.0, 0.003) << "the ripple averages out over whole periods";
  EXPECT_NEAR(hi, 0.21, 0.0005);
  EXPECT_NEAR(lo, 0.19, 0.0005);
  d.run(false);
  for (int i = 0; i < 399; ++i) d.advance(dt);
  EXPECT_GT(d.velocity(), 0.0);
  for (int i = 0; i < 2; ++i) d.advance(dt);
  EXPECT_DOUBLE_EQ(d.velocity(), 0.0) << "at rest after speed / acceleration";
}

TEST(ConveyorFeeder, DropsAtItsGapsAndDrawsKindsByWeight) {
  vpp_world::ConveyorSpec s = spec();
  s.marked_weight = 2, s.tagged_weight = 1, s.box_weight = 1;
  ConveyorFeeder f(s, 7);
  f.setGap(0.10, 0.03);
  std::vector<double> at;
  int kinds[3] = {0, 0, 0};
  for (double x = 0; x < 200; x += 0.0005) {
    if (const auto d = f.due(x)) {
      at.push_back(x);
      ++kinds[static_cast<int>(d->kind)];
      EXPECT_LE(std::abs(d->lateral), s.lateral_jitter);
      EXPECT_LE(std::abs(d->yaw), M_PI);
    }
  }
  ASSERT_GT(at.size(), 1500u);
  EXPECT_DOUBLE_EQ(at.front(), 0.0) << "the first drop as the belt starts";
  double sum = 0;
  for (size_t k = 1; k < at.size(); ++k) {
    const double gap = at[k] - at[k - 1];
    EXPECT_GE(gap, 0.07 - 0.0006);
    EXPECT_LE(gap, 0.13 + 0.0006);
    sum += gap;
  }
  EXPECT_NEAR(sum / (at.size() - 1), 0.10, 0.003);
  const double n = at.size();
  EXPECT_NEAR(kinds[0] / n, 0.5, 0.05);
  EXPECT_NEAR(kinds[1] / n, 0.25, 0.05);
  EXPECT_NEAR(kinds[2] / n, 0.25, 0.05);
  // The same seed, the same drops.
  ConveyorFeeder g(s, 7);
  g.setGap(0.10, 0.03);
  std::vector<double> again;
  for (double x = 0; x < 200; x += 0.0005)
    if (g.due(x)) again.push_back(x);
  EXPECT_EQ(again, at);
}

class ConveyorCell : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    sim_ = new vpp_sim::Simulator(vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR, true),
                                  vpp_sim_test::kTestGl);
  }
  static void TearDownTestSuite() { delete sim_; }
  void SetUp() override {
    sim_->reset();
    sim_->setFeeder(false, 1, spec().gap, 0);
  }
  static Eigen::Vector3d position(const std::string& body) {
    for (const auto& c : sim_->cubePoses())
      if (c.name == body) return c.position;
    ADD_FAILURE() << body << " is not in the scene";
    return Eigen::Vector3d::Zero();
  }
  static vpp_sim::Simulator* sim_;
};
vpp_sim::Simulator* ConveyorCell::sim_ = nullptr;

TEST_F(ConveyorCell, TheBeltCarriesACubeAtItsSpeedAndStopsWithIt) {
  const auto& c = sim_->scene().scene.conveyor;
  ASSERT_TRUE(sim_->hasConveyor());
  EXPECT_TRUE(sim_->cubePoses().empty()) << "the table starts empty with the conveyor";
  const double half = sim_->scene().cube.edge / 2;
  // One cube on the belt where the arm works, one on the table beside it.
  const Eigen::Vector3d on_belt = c.surfacePoint(0.40, 0, half + 0.0005);
  const Eigen::Vector3d on_table(0.45, 0.0, 0.175 + 0.0005);
  ASSERT_TRUE(
      sim_->spawnCubes({{"", on_belt, Eigen::Quaterniond(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()))},
                        {"", on_table, Eigen::Quaterniond::Identity()}})
          .ok());
  vpp_sim_test::runFor(sim_, 0.3);
  const Eigen::Vector3d rest = position("cube_0");
  EXPECT_LT((rest - on_belt).norm(), 0.002) << "a belt at rest carries nothing";
  sim_->setConveyorSpeed(0.2);
  sim_->runConveyor(true);
  vpp_sim_test::runFor(sim_, 0.5);  // the ramp (0.4 s) and a little
  const Eigen::Vector3d p0 = position("cube_0");
  const double s0 = sim_->conveyor().position();
  vpp_sim_test::runFor(sim_, 1.0);
  const Eigen::Vector3d p1 = position("cube_0");
  const double travel = sim_->conveyor().position() - s0;
  EXPECT_NEAR(travel, 0.2, 0.005);
  const Eigen::Vector3d moved = p1 - p0;
  EXPECT_NEAR(moved.dot(c.direction()), travel, 0.001) << "no slip once carried";
  EXPECT_LT((moved - moved.dot(c.direction()) * c.direction()).norm(), 0.001) << "no drift across";
  EXPECT_NEAR(p1.z(), rest.z(), 0.0005) << "upright on the belt";
  EXPECT_LT((position("cube_1") - on_table).norm(), 0.002) << "the table's cube is not carried";
  sim_->runConveyor(false);
  vpp_sim_test::runFor(sim_, 0.5);
  const Eigen::Vector3d stopped = position("cube_0");
  vpp_sim_test::runFor(sim_, 0.5);
  EXPECT_LT((position("cube_0") - stopped).norm(), 0.0005) << "at rest with the belt";
  EXPECT_EQ(sim_->sceneContacts().count(), 0) << sim_->sceneContacts().last();
}

TEST_F(ConveyorCell, TheFeederDropsCubesThatFallIntoTheTray) {
  const auto& c = sim_->scene().scene.conveyor;
  sim_->setFeeder(true, 3, 0.30, 0.05);
  sim_->setConveyorSpeed(0.3);
  sim_->runConveyor(true);
  // The belt's length and the fall: the first cube in the tray after about 1.3 / 0.3 s.
  vpp_sim_test::runFor(sim_, 3.0);
  EXPECT_EQ(sim_->conveyorCounts().in_tray, 0);
  const int64_t fed_early = sim_->conveyorCounts().fed;
  EXPECT_GE(fed_early, 3);
  for (const auto& p : sim_->cubePoses()) {
    const Eigen::Vector3d in = c.pose.inverse() * p.position;
    EXPECT_LT(std::abs(in.y()), c.lateral_jitter + 0.002) << p.name << " stays on its line";
    EXPECT_NEAR(in.z(), sim_->scene().cube.edge / 2, 0.001) << p.name << " lies on the belt";
  }
  vpp_sim_test::runFor(sim_, 6.0);
  const auto& n = sim_->conveyorCounts();
  EXPECT_GE(n.in_tray, 4);
  EXPECT_EQ(n.feed_skipped, 0) << "the pool holds what the belt carries";
  EXPECT_EQ(static_cast<int64_t>(sim_->cubePoses().size()), n.fed - n.in_tray)
      << "every cube fed is on the belt or was counted in the tray";
  EXPECT_FALSE(n.last_in_tray.empty());
  // A reset stops the belt and clears the counts.
  sim_->reset();
  EXPECT_FALSE(sim_->conveyor().running());
  EXPECT_EQ(sim_->conveyorCounts().fed, 0);
  EXPECT_TRUE(sim_->cubePoses().empty());
}

// Eighteen cubes 7 cm apart on the belt (more contacts than MuJoCo's default list holds):
// every one carried to the tray, none through the belt.
TEST_F(ConveyorCell, AFullBeltOfCubesStaysOnIt) {
  const auto& c = sim_->scene().scene.conveyor;
  sim_->setFeeder(true, 5, 0.07, 0.0);
  sim_->setConveyorSpeed(0.3);
  sim_->runConveyor(true);
  double lowest = 1;
  size_t most = 0;
  for (int k = 0; k < 60; ++k) {
    vpp_sim_test::runFor(sim_, 0.1);
    const auto poses = sim_->cubePoses();
    most = std::max(most, poses.size());
    for (const auto& p : poses) {
      const Eigen::Vector3d in = c.pose.inverse() * p.position;
      if (std::abs(in.x()) < c.length / 2 - 0.03) lowest = std::min(lowest, in.z());
    }
  }
  EXPECT_GE(most, 17u);
  EXPECT_EQ(sim_->conveyorCounts().feed_skipped, 0);
  EXPECT_NEAR(lowest, sim_->scene().cube.edge / 2, 0.002) << "a cube sank into the belt";
  EXPECT_EQ(sim_->data()->warning[mjWARN_CONTACTFULL].number, 0);
  EXPECT_EQ(sim_->data()->warning[mjWARN_CNSTRFULL].number, 0);
}

TEST(ConveyorScene, IsInTheSceneOnlyWhenAskedFor) {
  const auto plain = vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR);
  const auto with = vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR, true);
  EXPECT_FALSE(plain.scene.conveyor.enabled);
  EXPECT_TRUE(with.scene.conveyor.enabled);
  EXPECT_EQ(with.scene.obstacles.size(),
            plain.scene.obstacles.size() + with.scene.conveyor.obstacles().size());
  EXPECT_EQ(vpp_sim::buildSceneMjcf(plain).find(vpp_sim::kConveyorJoint), std::string::npos);
  EXPECT_NE(vpp_sim::buildSceneMjcf(with).find(vpp_sim::kConveyorJoint), std::string::npos);
  // The feed point is out of the arm's reach (iiwa 14: 0.82 m from the shoulder), the
  // tray beyond the belt's end and on the floor.
  const auto& c = with.scene.conveyor;
  EXPECT_GT(c.surfacePoint(c.feed_at).head<2>().norm(), 0.85);
  EXPECT_GT((c.trayCentre() - c.surfacePoint(0)).dot(c.direction()), c.length);
  EXPECT_DOUBLE_EQ(c.trayCentre().z(), 0.0);
}

}  // namespace
