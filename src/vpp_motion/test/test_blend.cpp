#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "vpp_motion/blend.h"
#include "vpp_motion/cartesian.h"
#include "vpp_motion/plan_queries.h"
#include "vpp_world/task_config.h"

namespace {

using vpp_motion::ArmVector;

const ArmVector kObserve = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;

struct Blending : ::testing::Test {
  vpp_motion::Kinematics kin{VPP_URDF};
  vpp_motion::TimingLimits limits = vpp_motion::timingLimits(kin, 8.0, 0.97);

  ArmVector moved(ArmVector q, int joint, double by) const {
    q[joint] += by;
    return q;
  }
  vpp_motion::ChainMove move(const ArmVector& from, const ArmVector& to) const {
    return {{from, to}, limits};
  }
};

const vpp_motion::RegionCheck kAllFree = [](int, const ArmVector&) { return true; };

void expectWithinLimits(const vpp_motion::Chain& c, const vpp_motion::TimingLimits& limits) {
  const auto check = vpp_motion::checkTiming(c.traj, limits);
  EXPECT_LE(check.velocity_ratio, 1 + 1e-6);
  EXPECT_LE(check.acceleration_ratio, 1 + 1e-6);
  // As a controller gets it: times to the nanosecond (ros::Duration). Knots 10 us apart
  // once made that 11 rad/s^2 in the simulator.
  auto sent = c.traj;
  for (auto& p : sent) p.t = std::round(p.t * 1e9) * 1e-9;
  EXPECT_LE(vpp_motion::checkTiming(sent, limits).acceleration_ratio, 1.001);
  for (double v : c.traj.front().qd) EXPECT_EQ(v, 0);
  for (double v : c.traj.back().qd) EXPECT_NEAR(v, 0, 1e-12);
}

}  // namespace

TEST_F(Blending, TheSumIsExactAtEveryTimeAndAZeroOverlapIsTheTwoMovesInTurn) {
  const auto a = vpp_motion::timeParameterize({kObserve, moved(kObserve, 1, 0.3)}, limits);
  const ArmVector mid = a.back().q;
  const auto b = vpp_motion::timeParameterize({mid, moved(moved(mid, 0, 0.8), 3, -0.2)}, limits);
  for (const double overlap : {0.0, 0.07, 0.15}) {
    const auto sum = vpp_motion::superpose(a, b, overlap);
    const double shift = a.back().t - overlap;
    EXPECT_NEAR(sum.back().t, shift + b.back().t, 1e-12);
    for (double t = 0; t <= sum.back().t; t += 0.0037) {
      const ArmVector got = vpp_motion::sampleTrajectory(sum, t);
      const ArmVector qa = vpp_motion::sampleTrajectory(a, t),
                      qb = vpp_motion::sampleTrajectory(b, t - shift);
      for (int i = 0; i < 7; ++i) ASSERT_NEAR(got[i], qa[i] + qb[i] - mid[i], 1e-9) << "t " << t;
    }
  }
}

TEST_F(Blending, MovesOfDifferentJointsOverlapAndStayWithinTheLimits) {
  // Up on the shoulder, then round on the base: no joint brakes while another accelerates
  // the same way, so the second move starts well before the first has stopped.
  const ArmVector up = moved(kObserve, 1, -0.25), round = moved(up, 0, 1.0);
  const auto c = vpp_motion::blendChain({move(kObserve, up), move(up, round)}, kAllFree);
  const auto apart = vpp_motion::blendChain({move(kObserve, up), move(up, round)}, kAllFree, false);
  ASSERT_EQ(c.overlaps.size(), 1u);
  EXPECT_EQ(apart.overlaps[0], 0);
  std::printf("different joints: %.3f s in turn, %.3f s blended (overlap %.3f s)\n", apart.traj.back().t,
              c.traj.back().t, c.overlaps[0]);
  EXPECT_GT(c.overlaps[0], 0.1);
  EXPECT_LT(c.traj.back().t, apart.traj.back().t - 0.1);
  expectWithinLimits(c, limits);
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(c.traj.back().q[i], round[i], 1e-9);
  EXPECT_NEAR(c.move_ends[1], c.traj.back().t, 1e-12);
}

// Random pairs of moves: blended, never slower than in turn, within the limits, at rest at
// both ends and exactly where the second move ends; the moves' ends in order.
TEST_F(Blending, AnyPairIsNeverSlowerThanInTurnAndStaysWithinTheLimits) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  double saved = 0;
  for (int n = 0; n < 60; ++n) {
    ArmVector mid = kObserve, end;
    for (int i = 0; i < 7; ++i) mid[i] += (n % 3 == 0 && i % 2 == 0) ? 0 : u(rng);
    end = mid;
    for (int i = 0; i < 7; ++i) end[i] += u(rng);
    const std::vector<vpp_motion::ChainMove> moves{move(kObserve, mid), move(mid, end)};
    const auto c = vpp_motion::blendChain(moves, kAllFree);
    const auto apart = vpp_motion::blendChain(moves, kAllFree, false);
    ASSERT_LE(c.traj.back().t, apart.traj.back().t + 1e-9) << "pair " << n;
    expectWithinLimits(c, limits);
    for (int i = 0; i < 7; ++i) ASSERT_NEAR(c.traj.back().q[i], end[i], 1e-9);
    ASSERT_LE(c.move_ends[0], c.move_ends[1]);
    ASSERT_NEAR(c.move_ends[1], c.traj.back().t, 1e-12);
    saved += apart.traj.back().t - c.traj.back().t;
  }
  std::printf("60 random pairs: %.3f s saved a pair on average\n", saved / 60);
  EXPECT_GT(saved / 60, 0.05);
}

TEST_F(Blending, AnOverlapTheCheckRefusesIsShortenedAndNoneIsPlayedRestToRest) {
  const ArmVector up = moved(kObserve, 1, -0.25), round = moved(up, 0, 1.0);
  const std::vector<vpp_motion::ChainMove> moves{move(kObserve, up), move(up, round)};
  const auto none =
      vpp_motion::blendChain(moves, [](int region, const ArmVector&) { return region % 2 == 0; });
  EXPECT_EQ(none.overlaps[0], 0);
  EXPECT_EQ(none.regionAt(none.move_ends[0] - 1e-3), 0);
  EXPECT_EQ(none.regionAt(none.move_ends[0] + 1e-3), 2);
  // The base may turn 0.2 rad while the shoulder still rises: less overlap than when free.
  const auto free = vpp_motion::blendChain(moves, kAllFree);
  const auto some = vpp_motion::blendChain(
      moves, [&](int region, const ArmVector& q) { return region % 2 == 0 || q[0] - kObserve[0] < 0.02; });
  std::printf("overlap free %.3f s, limited %.3f s\n", free.overlaps[0], some.overlaps[0]);
  EXPECT_GT(some.overlaps[0], 0);
  EXPECT_LT(some.overlaps[0], free.overlaps[0]);
  EXPECT_LT(
      vpp_motion::firstBlockedTime(
          some, [&](int region, const ArmVector& q) { return region % 2 == 0 || q[0] - kObserve[0] < 0.02; }),
      0);
  const double mid = some.move_ends[0] - 0.5 * some.overlaps[0];
  EXPECT_EQ(some.regionAt(mid), 1);
}

// The task's lift (10 cm off the table), transit and put-down (10 cm onto the shelf or the
// table spot, 24 cm into the bowl), each planned as the motion node plans it, from three
// grasps on the table: blended, each is quicker than in turn, and every configuration is
// clear (alone, as its own move's check; in an overlap, holding the cube 2 cm clear).
TEST(BlendingInTheScene, TheLiftTransitAndPutDownAreQuickerBlendedAndStayClear) {
  vpp_motion::Kinematics kin{VPP_URDF};
  const auto scene = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");
  vpp_motion::CollisionModel model{kin, VPP_URDF, scene};
  const auto limits = vpp_motion::timingLimits(kin, 8.0, 0.97);
  std::mt19937 rng(3);
  vpp_motion::CartesianOptions line;
  line.margin = 0;
  const auto free = [&](int region, const ArmVector& q) {
    model.setHeldCube(region == 2 || region % 2 == 1 ? 0.05 : 0.0);
    return model.isFree(q, region % 2 == 1 ? 0.02 : region == 2 ? 0.005 : 0.0);
  };
  struct Place {
    const char* name;
    Eigen::Vector3d tool;  // at the put-down's end
    double above;
  };
  const std::vector<Place> places{{"shelf", {0.30, 0.62, 0.367}, 0.10},
                                  {"table_spot", {0.50, 0.18, 0.176}, 0.10},
                                  {"bowl", {0.42, -0.52, 0.034}, 0.24}};
  double saved = 0;
  int cases = 0;
  for (const Eigen::Vector2d& at :
       {Eigen::Vector2d(0.45, -0.10), Eigen::Vector2d(0.55, 0.05), Eigen::Vector2d(0.65, 0.12)}) {
    const ArmVector grasp =
        kin.solveIkMany(vpp_motion::toolDownPose({at.x(), at.y(), 0.176}, 0.3), kObserve, 1, {}, &rng).at(0);
    const auto lift = vpp_motion::planCartesian(kin, model, grasp,
                                                vpp_motion::toolDownPose({at.x(), at.y(), 0.276}, 0.3), line);
    ASSERT_EQ(lift.code, vpp_motion::MotionError::kOk) << lift.message;
    for (const Place& place : places) {
      // The cube turns onto itself a quarter at a time: of the four put-downs, the quickest
      // to reach, as the task chooses.
      ArmVector preplace{};
      double yaw = 0, quickest = 1e9;
      for (int quarter = 0; quarter < 4; ++quarter) {
        const double y = 0.3 + quarter * M_PI / 2;
        const auto q =
            kin.solveIkMany(vpp_motion::toolDownPose(place.tool + Eigen::Vector3d(0, 0, place.above), y),
                            lift.path.back(), 1, {}, &rng);
        if (q.empty()) continue;
        double t = 0;
        for (int i = 0; i < 7; ++i)
          t = std::max(t, std::abs(q[0][i] - lift.path.back()[i]) / limits.velocity[i]);
        if (t < quickest) quickest = t, preplace = q[0], yaw = y;
      }
      ASSERT_LT(quickest, 1e9) << place.name;
      const auto down =
          vpp_motion::planCartesian(kin, model, preplace, vpp_motion::toolDownPose(place.tool, yaw), line);
      ASSERT_EQ(down.code, vpp_motion::MotionError::kOk) << place.name << ": " << down.message;
      const std::vector<vpp_motion::ChainMove> moves{
          {lift.path, limits}, {{lift.path.back(), preplace}, limits}, {down.path, limits}};
      const auto blended = vpp_motion::blendChain(moves, free);
      const auto apart = vpp_motion::blendChain(moves, free, false);
      std::printf("grasp (%.2f, %.2f) to the %s: in turn %.3f s, blended %.3f s (overlaps %.2f, %.2f s)\n",
                  at.x(), at.y(), place.name, apart.traj.back().t, blended.traj.back().t, blended.overlaps[0],
                  blended.overlaps[1]);
      EXPECT_LE(blended.traj.back().t, apart.traj.back().t + 1e-9);
      expectWithinLimits(blended, limits);
      EXPECT_LT(vpp_motion::firstBlockedTime(blended, free), 0) << place.name;
      for (int i = 0; i < 7; ++i) EXPECT_NEAR(blended.traj.back().q[i], down.path.back()[i], 1e-9);
      saved += apart.traj.back().t - blended.traj.back().t;
      ++cases;
    }
  }
  std::printf("%.3f s saved a motion on average\n", saved / cases);
  EXPECT_GT(saved / cases, 0.1);
}
