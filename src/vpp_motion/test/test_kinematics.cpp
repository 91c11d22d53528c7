#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <random>

#include "vpp_motion/kinematics.h"
#include "vpp_world/task_config.h"

namespace {

vpp_motion::ArmVector randomQ(const vpp_motion::Kinematics& k, std::mt19937* rng) {
  return k.randomConfiguration(rng);
}

}  // namespace

TEST(Kinematics, TipPoseMatchesKdlsOwnSolverAndKnownPoses) {
  const vpp_motion::Kinematics kin(VPP_URDF);
  KDL::Tree tree;
  ASSERT_TRUE(kdl_parser::treeFromFile(VPP_URDF, tree));
  KDL::Chain chain;
  ASSERT_TRUE(tree.getChain("world", "tool", chain));
  KDL::ChainFkSolverPos_recursive fk(chain);
  std::mt19937 rng(1);
  for (int n = 0; n < 500; ++n) {
    const auto q = randomQ(kin, &rng);
    KDL::JntArray jq(7);
    for (int i = 0; i < 7; ++i) jq(i) = q[i];
    KDL::Frame f;
    ASSERT_GE(fk.JntToCart(jq, f), 0);
    const Eigen::Isometry3d mine = kin.tipPose(q);
    for (int r = 0; r < 3; ++r) {
      EXPECT_NEAR(mine.translation()[r], f.p(r), 1e-12);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(mine.linear()(r, c), f.M(r, c), 1e-12);
    }
  }
  // FACTS.md: flange at (0, 0, 1.306) at q = 0; the tool is 0.125 m further along z.
  EXPECT_NEAR(kin.tipPose({}).translation().z(), 1.306 + 0.125, 1e-9);
  std::vector<Eigen::Isometry3d> links;
  kin.linkPoses({}, 0.085, &links);
  EXPECT_NEAR(links[kin.linkIndex("iiwa_link_ee")].translation().z(), 1.306, 1e-9);
  EXPECT_NEAR(links[kin.linkIndex("gripper_finger_left")].translation().y(), 0.0425, 1e-12);
}

TEST(Kinematics, JacobianMatchesFiniteDifferences) {
  const vpp_motion::Kinematics kin(VPP_URDF);
  std::mt19937 rng(2);
  for (int n = 0; n < 50; ++n) {
    const auto q = randomQ(kin, &rng);
    Eigen::Isometry3d pose;
    vpp_motion::Jacobian J;
    kin.tipPoseAndJacobian(q, &pose, &J);
    for (int i = 0; i < 7; ++i) {
      auto qp = q;
      qp[i] += 1e-7;
      const auto e = vpp_motion::poseError(kin.tipPose(qp), pose) / 1e-7;
      for (int r = 0; r < 6; ++r) EXPECT_NEAR(J(r, i), e[r], 1e-5);
    }
  }
}

TEST(Kinematics, IkRoundTripsWithinLimits) {
  const vpp_motion::Kinematics kin(VPP_URDF);
  std::mt19937 rng(4), ik_rng(5);
  const vpp_motion::ArmVector q_ob = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
  int solved = 0;
  const int n = 300;
  for (int k = 0; k < n; ++k) {
    const Eigen::Isometry3d target = kin.tipPose(randomQ(kin, &rng));
    const auto r = kin.solveIk(target, q_ob, {}, &ik_rng);
    if (!r.ok) continue;
    ++solved;
    EXPECT_TRUE(kin.withinLimits(r.q));
    const auto e = vpp_motion::poseError(target, kin.tipPose(r.q));
    EXPECT_LT(e.head<3>().norm(), 1e-4);
    EXPECT_LT(e.tail<3>().norm(), 0.01 * M_PI / 180);
  }
  EXPECT_GE(solved, n - 1);
}

TEST(Kinematics, IkPrefersTheSeedsNeighbourhoodAndRefusesTheUnreachable) {
  const vpp_motion::Kinematics kin(VPP_URDF);
  std::mt19937 rng(6);
  const vpp_motion::ArmVector q{0.3, 0.5, -0.2, -1.2, 0.4, 0.9, -0.5};
  auto seed = q;
  for (double& v : seed) v += 0.05;
  const auto r = kin.solveIk(kin.tipPose(q), seed, {}, &rng);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.attempts, 1);
  EXPECT_LT(vpp_motion::linfDistance(r.q, q), 0.2);
  const auto many = kin.solveIkMany(kin.tipPose(q), seed, 4, {}, &rng);
  ASSERT_GE(many.size(), 2u);
  EXPECT_LE(vpp_motion::l2Distance(many[0], seed), vpp_motion::l2Distance(many[1], seed));
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0, 0.5);  // beyond the 0.82 m reach
  vpp_motion::IkOptions few;
  few.max_attempts = 5;
  EXPECT_FALSE(kin.solveIk(far, seed, few, &rng).ok);
}

// The motion node's rule for a measured start (an arm holding at a limit reads a hair
// beyond it): within the slack it passes and is clamped onto the limit; NaN never passes.
TEST(Kinematics, LimitSlackAdmitsAHairBeyondAndClampsOntoTheLimit) {
  const vpp_motion::Kinematics kin(VPP_URDF);
  vpp_motion::ArmVector q{};
  q[5] = kin.limits()[5].upper + 0.005;
  q[6] = kin.limits()[6].lower - 0.004;
  EXPECT_FALSE(kin.withinLimits(q));
  EXPECT_TRUE(kin.withinLimits(q, 0.01));
  const auto clamped = kin.clampToLimits(q);
  EXPECT_EQ(clamped[5], kin.limits()[5].upper);
  EXPECT_EQ(clamped[6], kin.limits()[6].lower);
  EXPECT_EQ(clamped[0], 0.0);
  EXPECT_TRUE(kin.withinLimits(clamped));
  q[5] = kin.limits()[5].upper + 0.02;
  EXPECT_FALSE(kin.withinLimits(q, 0.01));
  q[5] = std::nan("");
  EXPECT_FALSE(kin.withinLimits(q, 0.01));
  EXPECT_FALSE(kin.withinLimits(q, 1e9));
}
