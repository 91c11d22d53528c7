#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>

#include <random>

#include "vpp_motion/baseline_prm.h"
#include "vpp_motion/cartesian.h"
#include "vpp_motion/path_check.h"
#include "vpp_motion/plan_queries.h"
#include "vpp_motion/planner.h"
#include "vpp_motion/time_parameterization.h"
#include "vpp_world/task_config.h"

namespace {

const vpp_motion::ArmVector kObserve = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;

// The tool pointing down at a point: the benchmark's own helper.
const auto& toolDown = vpp_motion::toolDownPose;

struct Planning : ::testing::Test {
  vpp_motion::Kinematics kin{VPP_URDF};
  vpp_world::SceneSpec scene = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");
  vpp_motion::CollisionModel model{kin, VPP_URDF, scene};
  vpp_motion::BaselinePrmParams prm_params = [] {
    vpp_motion::BaselinePrmParams p;
    p.nodes = 300;
    p.neighbours = 10;
    return p;
  }();
  vpp_motion::MotionPlanner planner{kin, model, prm_params};
};

}  // namespace

TEST_F(Planning, SegmentCheckIsGaplessAgainstDenseSampling) {
  // Segments the check accepts are free (at half the required clearance) at every one of
  // 2000 samples; segments through the table are refused.
  std::mt19937 rng(11);
  int accepted = 0, refused = 0;
  for (int n = 0; n < 200; ++n) {
    vpp_motion::ArmVector a = kObserve, b = kObserve;
    for (int i = 0; i < 7; ++i) {
      a[i] += std::uniform_real_distribution<double>(-0.8, 0.8)(rng);
      b[i] += std::uniform_real_distribution<double>(-0.8, 0.8)(rng);
    }
    a = kin.clampToLimits(a);
    b = kin.clampToLimits(b);
    const auto c = vpp_motion::checkSegment(model, a, b, 0.01);
    if (!c.free) {
      ++refused;
      continue;
    }
    ++accepted;
    for (int k = 0; k <= 2000; ++k) {
      vpp_motion::ArmVector q;
      for (int i = 0; i < 7; ++i) q[i] = a[i] + (b[i] - a[i]) * k / 2000.0;
      ASSERT_GE(model.clearance(q), 0.01 - 1e-9);
    }
  }
  EXPECT_GT(accepted, 20);
  EXPECT_GT(refused, 20);
}

TEST_F(Planning, RrtConnectPlansAroundTheTableAndTheResultIsFree) {
  const Eigen::Isometry3d pick = toolDown({0.55, 0.05, 0.40}, 0.4);
  vpp_motion::PlanOptions o;
  const auto r = planner.planToPose(kObserve, pick, o);
  ASSERT_EQ(r.code, vpp_motion::MotionError::kOk) << r.message;
  EXPECT_TRUE(vpp_motion::pathIsFree(model, r.path, 0.01));
  const auto e = vpp_motion::poseError(pick, kin.tipPose(r.path.back()));
  EXPECT_LT(e.head<3>().norm(), 1e-5);
  EXPECT_LE(vpp_motion::pathJointMotion(r.path), vpp_motion::pathJointMotion(r.raw) + 1e-9);
}

TEST_F(Planning, EveryPlannerSolvesAQueryToTheShelf) {
  model.setHeldCube(0.05);
  const Eigen::Isometry3d place = toolDown({0.30, 0.62, 0.47}, 0.0);
  const auto goal = kin.solveIk(place, kObserve, {}, &planner.rng());
  ASSERT_TRUE(goal.ok);
  for (const auto& name : vpp_motion::plannerNames()) {
    vpp_motion::PlanOptions o;
    o.planner = name;
    o.timeout_s = vpp_motion::isOptimizingPlanner(name) ? 0.3 : 5.0;
    o.direct_first = false;
    const auto r = planner.planToJoints(kObserve, goal.q, o);
    ASSERT_EQ(r.code, vpp_motion::MotionError::kOk) << name << ": " << r.message;
    EXPECT_TRUE(vpp_motion::pathIsFree(model, r.path, 0.01)) << name;
    EXPECT_LT(vpp_motion::linfDistance(r.path.front(), kObserve), 1e-9);
    EXPECT_LT(vpp_motion::linfDistance(r.path.back(), goal.q), 1e-9);
  }
}

// A goal the straight joint-space line reaches free of everything gets that line (two
// points), quicker once timed than what the planner and its smoothing make of it; where the
// line is blocked (through the table), the planner plans around.
TEST_F(Planning, AFreeStraightLineIsTakenAsItIsAndABlockedOneIsPlannedAround) {
  const auto pick = kin.solveIk(toolDown({0.60, -0.10, 0.40}, 0.5), kObserve, {}, &planner.rng());
  ASSERT_TRUE(pick.ok);
  vpp_motion::PlanOptions o;
  ASSERT_TRUE(vpp_motion::checkSegment(model, kObserve, pick.q, 0.5 * o.margin).free);
  const auto direct = planner.planToJoints(kObserve, pick.q, o);
  ASSERT_EQ(direct.code, vpp_motion::MotionError::kOk) << direct.message;
  ASSERT_EQ(direct.path.size(), 2u);
  o.direct_first = false;
  const auto planned = planner.planToJoints(kObserve, pick.q, o);
  ASSERT_EQ(planned.code, vpp_motion::MotionError::kOk) << planned.message;
  const auto limits = vpp_motion::timingLimits(kin, 8.0);
  const double t_direct = vpp_motion::timeParameterize(direct.path, limits).back().t;
  const double t_planned = vpp_motion::timeParameterize(planned.path, limits).back().t;
  std::printf("q_ob to a pre-grasp: straight line %.3f s, planned and smoothed %.3f s (%zu points)\n",
              t_direct, t_planned, planned.path.size());
  EXPECT_LE(t_direct, t_planned + 1e-9);

  // A reach to below the table top, turned about A1 out from under it either way (1.4 rad
  // one way, 1.6 the other): halfway, the straight line puts the tool into the table.
  const auto low = kin.solveIk(toolDown({0.60, 0.0, 0.05}, 0.0), kObserve, {}, &planner.rng());
  ASSERT_TRUE(low.ok);
  auto under = low, far = low;
  under.q[0] -= 1.4;
  far.q[0] += 1.6;
  ASSERT_TRUE(model.isFree(under.q, o.margin) && model.isFree(far.q, o.margin));
  o.direct_first = true;
  ASSERT_FALSE(vpp_motion::checkSegment(model, under.q, far.q, 0.5 * o.margin).free);
  const auto around = planner.planToJoints(under.q, far.q, o);
  ASSERT_EQ(around.code, vpp_motion::MotionError::kOk) << around.message;
  EXPECT_GT(around.path.size(), 2u);
  EXPECT_TRUE(vpp_motion::pathIsFree(model, around.path, 0.5 * o.margin - 1e-9));
}

TEST_F(Planning, BadRequestsGetTheirOwnCodes) {
  vpp_motion::PlanOptions o;
  auto nan_goal = kObserve;
  nan_goal[2] = std::nan("");
  EXPECT_EQ(planner.planToJoints(kObserve, nan_goal, o).code, vpp_motion::MotionError::kInvalidRequest);
  auto beyond = kObserve;
  beyond[1] = 2.5;
  EXPECT_EQ(planner.planToJoints(kObserve, beyond, o).code, vpp_motion::MotionError::kInvalidRequest);
  o.planner = "astar";
  EXPECT_EQ(planner.planToJoints(kObserve, kObserve, o).code, vpp_motion::MotionError::kInvalidRequest);
  o.planner = "rrtconnect";
  auto in_table = kObserve;
  in_table[1] = 1.2;
  EXPECT_EQ(planner.planToJoints(kObserve, in_table, o).code, vpp_motion::MotionError::kGoalInCollision);
  EXPECT_EQ(planner.planToJoints(in_table, kObserve, o).code, vpp_motion::MotionError::kStartInCollision);
  EXPECT_EQ(planner.planToPose(kObserve, toolDown({1.5, 0, 0.5}, 0), o).code,
            vpp_motion::MotionError::kUnreachable);
  EXPECT_EQ(planner.planToPose(kObserve, toolDown({0.6, 0.0, 0.10}, 0), o).code,
            vpp_motion::MotionError::kGoalInCollision);
}

TEST_F(Planning, BaselineRoadmapIsReloadedFromItsCache) {
  vpp_motion::BaselinePrmParams p = prm_params;
  p.cache_dir = ::testing::TempDir();
  p.scene_key = "test-" + std::to_string(::getpid());
  const auto built = vpp_motion::buildBaselineRoadmap(model, kin, p);
  EXPECT_FALSE(built.from_cache);
  EXPECT_EQ(built.nodes.size(), 300u);
  EXPECT_GT(built.edgeCount(), 300u);
  const auto loaded = vpp_motion::buildBaselineRoadmap(model, kin, p);
  EXPECT_TRUE(loaded.from_cache);
  ASSERT_EQ(loaded.nodes.size(), built.nodes.size());
  EXPECT_EQ(loaded.nodes[17], built.nodes[17]);
  EXPECT_EQ(loaded.edgeCount(), built.edgeCount());
  p.scene_key += "-changed";
  EXPECT_FALSE(vpp_motion::buildBaselineRoadmap(model, kin, p).from_cache);
}

TEST_F(Planning, BaselineRoadmapIsTheSameOnOneThreadAndOnFour) {
  // Edge checks run in parallel over one shared model: the result must not depend on it.
  vpp_motion::BaselinePrmParams p = prm_params;
  p.threads = 1;
  const auto one = vpp_motion::buildBaselineRoadmap(model, kin, p);
  p.threads = 4;
  const auto four = vpp_motion::buildBaselineRoadmap(model, kin, p);
  ASSERT_EQ(one.edges.size(), four.edges.size());
  for (size_t i = 0; i < one.edges.size(); ++i) ASSERT_EQ(one.edges[i], four.edges[i]) << "node " << i;
}

TEST_F(Planning, TimeParameterizationRespectsTheLimitsAndPassesThroughThePath) {
  const Eigen::Isometry3d pick = toolDown({0.45, -0.12, 0.40}, -0.9);
  const auto r = planner.planToPose(kObserve, pick, {});
  ASSERT_EQ(r.code, vpp_motion::MotionError::kOk) << r.message;
  const auto limits = vpp_motion::timingLimits(kin, 2.0);
  const auto traj = vpp_motion::timeParameterize(r.path, limits);
  ASSERT_GE(traj.size(), 2u);
  const auto check = vpp_motion::checkTiming(traj, limits);
  EXPECT_LE(check.velocity_ratio, 1 + 1e-6);
  EXPECT_LE(check.acceleration_ratio, 1 + 1e-6);
  std::printf(
      "path %zu pts, motion %.3f rad, linf %.3f, duration %.3f s, vr %.3f ar %.3f, raw-duration-floor %.3f\n",
      r.path.size(), vpp_motion::pathJointMotion(r.path), vpp_motion::pathLinfLength(r.path), traj.back().t,
      check.velocity_ratio, check.acceleration_ratio,
      2 * std::sqrt(vpp_motion::linfDistance(r.path.front(), r.path.back()) / 2.0));
  EXPECT_GT(check.velocity_ratio, 0.3);  // not needlessly slow
  for (double v : traj.front().qd) EXPECT_EQ(v, 0);
  for (double v : traj.back().qd) EXPECT_EQ(v, 0);
  EXPECT_LT(vpp_motion::linfDistance(traj.back().q, r.path.back()), 1e-12);
  // The spline between the knots stays free.
  for (double t = 0; t < traj.back().t; t += 0.002)
    ASSERT_GE(model.clearance(vpp_motion::sampleTrajectory(traj, t)), 0.005) << t;
}

// One joint, rest to rest: the bang-bang time, 2 sqrt(d / a) below v^2 / a and d / v + v / a
// above. A planned path's trajectory takes no less than its bound, and not much more.
TEST_F(Planning, TheTimeOptimalBoundIsBangBangOnOneJointAndBelowEveryTrajectory) {
  const auto limits = vpp_motion::timingLimits(kin, 8.0);
  const double v = limits.velocity[0], a = limits.acceleration[0];
  for (double d : {0.05, 0.2, 1.0, 2.5}) {
    auto q = kObserve;
    q[0] += d;
    const double expected = d < v * v / a ? 2 * std::sqrt(d / a) : d / v + v / a;
    EXPECT_NEAR(vpp_motion::timeOptimalDuration({kObserve, q}, limits), expected, 0.01 * expected) << d;
  }
  EXPECT_EQ(vpp_motion::timeOptimalDuration({kObserve}, limits), 0);
  for (const auto& goal : {toolDown({0.45, -0.12, 0.40}, -0.9), toolDown({0.30, 0.55, 0.45}, 1.2)}) {
    const auto r = planner.planToPose(kObserve, goal, {});
    ASSERT_EQ(r.code, vpp_motion::MotionError::kOk) << r.message;
    const double bound = vpp_motion::timeOptimalDuration(r.path, limits);
    const double timed = vpp_motion::timeParameterize(r.path, limits).back().t;
    std::printf("bound %.3f s, trajectory %.3f s\n", bound, timed);
    EXPECT_GT(bound, 0.1);
    EXPECT_GE(timed, bound - 1e-9);
    EXPECT_LT(timed, 1.5 * bound);
  }
}

// A curved path (a Cartesian line's IK waypoints turn a little at each one): the spline's
// accelerations at the turns are budgeted where they happen, so the trajectory keeps to the
// limits without a slow-down of all of it, at its bound; and a sharp corner (two moves
// joined) is passed at rest, at the corner itself.
TEST_F(Planning, CurvesAreTimedWhereTheyTurnAndCornersArePassedAtRest) {
  const auto limits = vpp_motion::timingLimits(kin, 8.0);
  std::vector<vpp_motion::ArmVector> arc;
  for (int k = 0; k <= 60; ++k) {
    auto q = kObserve;
    q[1] += 0.6 * std::sin(k * M_PI / 60);
    q[3] += 0.6 * (1 - std::cos(k * M_PI / 60));
    arc.push_back(q);
  }
  const auto traj = vpp_motion::timeParameterize(arc, limits);
  const auto check = vpp_motion::checkTiming(traj, limits);
  EXPECT_LE(check.velocity_ratio, 1 + 1e-6);
  EXPECT_LE(check.acceleration_ratio, 1 + 1e-6);
  const double bound = vpp_motion::timeOptimalDuration(arc, limits);
  std::printf("arc: bound %.3f s, trajectory %.3f s\n", bound, traj.back().t);
  EXPECT_LT(traj.back().t, 1.02 * bound);

  auto mid = kObserve, end = kObserve;
  mid[0] += 0.5;
  end[0] += 0.5, end[2] += 0.5;
  const auto joined = vpp_motion::timeParameterize({kObserve, mid, end}, limits);
  const auto at_corner = std::find_if(joined.begin(), joined.end(), [&](const auto& p) {
    return vpp_motion::linfDistance(p.q, mid) < 1e-12;
  });
  ASSERT_NE(at_corner, joined.end());
  for (double v : at_corner->qd) EXPECT_EQ(v, 0);
  EXPECT_LE(vpp_motion::checkTiming(joined, limits).acceleration_ratio, 1 + 1e-6);
}

TEST_F(Planning, TinyAndZeroMotionsGetShortTrajectories) {
  // A 1e-5 rad move once took 20000 s: both ends at rest and no knot between.
  const auto limits = vpp_motion::timingLimits(kin, 2.0);
  auto q2 = kObserve;
  q2[0] += 1e-5;
  const auto tiny = vpp_motion::timeParameterize({kObserve, q2}, limits);
  EXPECT_LT(tiny.back().t, 0.02);
  EXPECT_LE(vpp_motion::checkTiming(tiny, limits).acceleration_ratio, 1 + 1e-6);
  const auto none = vpp_motion::timeParameterize({kObserve, kObserve}, limits);
  ASSERT_EQ(none.size(), 2u);
  EXPECT_NEAR(none.back().t, 0.05, 1e-12);
}

TEST_F(Planning, CartesianApproachFollowsTheLineAndStopsAtTheTable) {
  const Eigen::Isometry3d above = toolDown({0.55, 0.05, 0.40}, 0.4);
  const auto q_above = kin.solveIk(above, kObserve, {}, &planner.rng());
  ASSERT_TRUE(q_above.ok);
  vpp_motion::CartesianOptions o;
  o.margin = 0.0;
  const auto down = vpp_motion::planCartesian(kin, model, q_above.q, toolDown({0.55, 0.05, 0.25}, 0.4), o);
  ASSERT_EQ(down.code, vpp_motion::MotionError::kOk) << down.message;
  EXPECT_GE(down.path.size(), 30u);
  for (const auto& q : down.path) {
    const Eigen::Vector3d p = kin.tipPose(q).translation();
    EXPECT_NEAR(p.x(), 0.55, 1e-5);
    EXPECT_NEAR(p.y(), 0.05, 1e-5);
  }
  // Through the table top (0.15 m): refused part-way, with the fraction reached.
  const auto through = vpp_motion::planCartesian(kin, model, q_above.q, toolDown({0.55, 0.05, 0.05}, 0.4), o);
  EXPECT_EQ(through.code, vpp_motion::MotionError::kCartesianBroken);
  EXPECT_GT(through.fraction, 0.3);
  EXPECT_LT(through.fraction, 1.0);
}

TEST_F(Planning, AStartJustInsideTheMarginIsPlannedOutOfAndOneDeepInsideIsRefused) {
  // Starts found by bisection between q_ob (free) and a shoulder into the table.
  vpp_motion::PlanOptions o;
  auto at_clearance = [&](double want) {
    double lo = M_PI / 6, hi = 1.2;  // joint 2: free at lo, in the table at hi
    vpp_motion::ArmVector q = kObserve;
    for (int k = 0; k < 60; ++k) {
      q[1] = (lo + hi) / 2;
      (model.clearance(q, 0.5) > want ? lo : hi) = q[1];
    }
    return q;
  };
  const vpp_motion::ArmVector hair = at_clearance(o.margin - 1e-4);
  ASSERT_LT(model.clearance(hair, 0.5), o.margin);
  const auto out = planner.planToJoints(hair, kObserve, o);
  ASSERT_EQ(out.code, vpp_motion::MotionError::kOk) << out.message;
  for (const auto& q : out.path) EXPECT_GE(model.clearance(q, 0.5), model.clearance(hair, 0.5) - 2e-4);
  const vpp_motion::ArmVector deep = at_clearance(0.4 * o.margin);
  const auto refused = planner.planToJoints(deep, kObserve, o);
  EXPECT_EQ(refused.code, vpp_motion::MotionError::kStartInCollision);
  EXPECT_NE(refused.message.find("below half the margin"), std::string::npos) << refused.message;
}

TEST_F(Planning, TheBaselinePrmHonoursOmplsTerminationStatusCodesAndPlannerData) {
  namespace ob = ompl::base;
  const ob::SpaceInformationPtr si = planner.simpleSetup(prm_params.margin)->getSpaceInformation();
  auto prm = std::make_shared<vpp_motion::BaselinePrmPlanner>(si, model, kin, prm_params);
  auto problem = [&](const vpp_motion::ArmVector& goal) {
    ob::ScopedState<> s(si->getStateSpace()), g(si->getStateSpace());
    for (int i = 0; i < 7; ++i) s[i] = kObserve[i], g[i] = goal[i];
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(s, g);
    prm->clear();
    prm->setProblemDefinition(pdef);
    prm->setup();
  };
  vpp_motion::ArmVector turned = kObserve;
  turned[0] += 0.8;
  ASSERT_TRUE(model.isFree(turned, prm_params.margin));
  problem(turned);
  EXPECT_EQ(prm->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
  problem(turned);
  EXPECT_EQ(prm->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
  // A goal inside the table joins no roadmap node: the goal is reported, not a timeout.
  vpp_motion::ArmVector in_table = kObserve;
  in_table[1] = 1.2;
  ASSERT_FALSE(model.isFree(in_table, 0));
  problem(in_table);
  EXPECT_EQ(prm->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::INVALID_GOAL);
  // The roadmap as OMPL's tools read it: every node, every edge both ways.
  ob::PlannerData data(si);
  prm->getPlannerData(data);
  EXPECT_GE(data.numVertices(), prm->roadmap().nodes.size());
  EXPECT_EQ(data.numEdges(), 2 * prm->roadmap().edgeCount());
}
