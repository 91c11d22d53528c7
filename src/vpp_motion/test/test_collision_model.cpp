#include <gtest/gtest.h>

#include <random>
#include <tuple>

#include "vpp_motion/collision_model.h"
#include "vpp_motion/plan_queries.h"
#include "vpp_world/task_config.h"

namespace {

struct Fixture : ::testing::Test {
  vpp_motion::Kinematics kin{VPP_URDF};
  vpp_world::SceneSpec scene = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");
  vpp_motion::CollisionModel model{kin, VPP_URDF, scene};
  const vpp_motion::ArmVector q_ob = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
};

}  // namespace

TEST_F(Fixture, ObserveConfigurationIsFreeWithTheDefaultMargin) {
  vpp_motion::ClosestPair worst;
  const double c = model.clearance(q_ob, 0.5, &worst);
  std::printf("q_ob clearance %.4f m (%s vs %s)\n", c, worst.first.c_str(), worst.second.c_str());
  EXPECT_GT(c, 0.02);
  EXPECT_TRUE(model.isFree(q_ob, 0.02));
  EXPECT_TRUE(model.isFree({}, 0.02));
}

TEST_F(Fixture, ArmThroughTheTableIsFound) {
  // Reaching down at the table centre until the gripper is inside the table top.
  auto q = q_ob;
  q[1] = 1.2;
  vpp_motion::ClosestPair worst;
  const double c = model.clearance(q, 0.5, &worst);
  EXPECT_LT(c, 0);
  EXPECT_EQ(worst.second.rfind("table", 0), 0u) << worst.second;  // its top or its base
  EXPECT_FALSE(model.isFree(q, 0.02));
}

TEST_F(Fixture, GripperInsideTheShelfIsFound) {
  // The tool at the shelf's middle, between its boards.
  std::mt19937 rng(1);
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = Eigen::Vector3d(0.30, 0.62, 0.24);
  target.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // z along +x
  const auto ik = kin.solveIk(target, q_ob, {}, &rng);
  ASSERT_TRUE(ik.ok);
  vpp_motion::ClosestPair worst;
  model.clearance(ik.q, 0.5, &worst);
  EXPECT_LT(worst.distance, 0.02);
  EXPECT_NE(worst.second.find("shelf"), std::string::npos) << worst.second;
}

TEST_F(Fixture, SelfCollisionIsFound) {
  // Elbow folded, wrist turned back: a finger in the robot's base, everything else above
  // the floor. An empty scene keeps obstacles out of the verdict.
  const vpp_motion::CollisionModel bare(kin, VPP_URDF, vpp_world::SceneSpec{});
  const vpp_motion::ArmVector q{-2.89, 1.52, 0.70, -2.09, -0.56, 1.53, 1.28};
  vpp_motion::ClosestPair worst;
  EXPECT_LT(bare.clearance(q, 0.5, &worst), -0.02);
  EXPECT_EQ(worst.first, "iiwa_link_0/0");
  EXPECT_NE(worst.second.find("gripper_finger"), std::string::npos) << worst.second;
  EXPECT_TRUE(bare.isFree(q_ob, 0.02));
  for (const auto& p : model.excludedPairs())
    std::printf("excluded: %s - %s\n", p.first.c_str(), p.second.c_str());
}

TEST_F(Fixture, HeldCubeAddsItsBox) {
  vpp_motion::ArmVector q = q_ob;
  const double without = model.clearance(q);
  model.setHeldCube(0.05);
  EXPECT_EQ(model.shapes().back().name, "held_cube");
  EXPECT_TRUE(model.shapes().back().is_box);
  EXPECT_LE(model.clearance(q), without);
  model.setHeldCube(0);
  EXPECT_NE(model.shapes().back().name, "held_cube");
  EXPECT_DOUBLE_EQ(model.clearance(q), without);
}

// The tool 6 cm above the table: a 5 cm cube held about the pads is more than 3 cm clear of
// it; the same cube centred 4 cm below the pads (an object gripped above its middle) is in it.
TEST_F(Fixture, AHeldCubeOffThePadsIsWhereItsCentreSays) {
  std::mt19937 rng(2);
  const double table_top = scene.spawn_regions.at("table").z - 0.025;
  Eigen::Isometry3d down = Eigen::Isometry3d::Identity();
  down.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  down.translation() = Eigen::Vector3d(0.55, 0.0, table_top + 0.06);
  const auto ik = kin.solveIk(down, q_ob, {}, &rng);
  ASSERT_TRUE(ik.ok);
  model.setHeldCube(0.05);
  EXPECT_GT(model.clearance(ik.q), 0.03);
  model.setHeldCube(0.05, Eigen::Vector3d(0, 0, 0.04));
  EXPECT_NEAR(model.heldCubeCentre().z(), 0.04, 1e-12);
  vpp_motion::ClosestPair worst;
  EXPECT_LT(model.clearance(ik.q, 0.5, &worst), 0);
  EXPECT_EQ(worst.first, "held_cube");
  EXPECT_EQ(worst.second.rfind("table", 0), 0u) << worst.second;
  model.setHeldCube(0);
  EXPECT_NEAR(model.heldCubeCentre().norm(), 0, 1e-12);
}

TEST_F(Fixture, ARequestsObstacleIsCheckedUntilReplaced) {
  // A cube under the tool at q_ob, 5 cm below it: found, named, and gone when replaced.
  const Eigen::Vector3d tool = kin.tipPose(q_ob).translation();
  const double without = model.clearance(q_ob);
  const auto cube =
      vpp_motion::makeBox(Eigen::Isometry3d(Eigen::Translation3d(tool - Eigen::Vector3d(0, 0, 0.05))),
                          Eigen::Vector3d::Constant(0.045));
  model.setRequestObstacles({cube}, {"cube 2"});
  EXPECT_EQ(model.requestObstacles(), 1u);
  vpp_motion::ClosestPair worst;
  EXPECT_LT(model.clearance(q_ob, 0.5, &worst), 0.04);
  EXPECT_EQ(worst.second, "cube 2");
  EXPECT_FALSE(model.isFree(q_ob, 0.04));
  EXPECT_LT(model.safeStep(q_ob, vpp_motion::ArmVector{0, 0.1}, 0.0, 1e-3, 1.0), 1.0)
      << "the step towards it is bounded by it";
  model.setRequestObstacles({}, {});
  EXPECT_EQ(model.requestObstacles(), 0u);
  EXPECT_DOUBLE_EQ(model.clearance(q_ob), without);
  EXPECT_EQ(model.obstacleNames().back(), "floor") << "the scene's obstacles are kept";
}

namespace {

// The points whose motion bounds every point of a shape: a capsule's ends, a box's corners.
std::vector<Eigen::Vector3d> keyPoints(const vpp_motion::WorldShape& w) {
  if (!w.is_box) return {w.capsule.a, w.capsule.b};
  const auto c = vpp_motion::boxCorners(w.box);
  return {c.begin(), c.end()};
}

// The tool 12.5 cm above a table point, pointing down, the fingers closing along world y.
vpp_motion::ArmVector toolDownAt(const vpp_motion::Kinematics& kin, const Eigen::Vector3d& p,
                                 const vpp_motion::ArmVector& seed) {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  target.translation() = p;
  target.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::mt19937 rng(2);
  const auto ik = kin.solveIk(target, seed, {}, &rng);
  EXPECT_TRUE(ik.ok);
  return ik.q;
}

}  // namespace

// A cube held at a table point and a neighbour cube 10 cm away along the fingers' axis: the
// URDF's 130 mm gripper box reaches 65 mm from the axis, so they are 10 mm apart (the old
// capsule around that box reached 119 mm). Across the axis at 7 cm, the box's 30 mm half
// width leaves 15 mm.
TEST_F(Fixture, TheGripperIsItsBoxNotTheCapsuleAroundIt) {
  const vpp_motion::CollisionModel bare(kin, VPP_URDF, vpp_world::SceneSpec{});
  const Eigen::Vector3d centre(0.5, 0.0, 0.2);  // in the air: the floor stays out of it
  const auto q = toolDownAt(kin, centre, q_ob);
  const Eigen::Matrix3d tool = kin.tipPose(q).linear();
  const Eigen::Vector3d finger_axis = tool.col(1), across = tool.col(0);
  for (const auto& [dir, spacing, expected] : {std::make_tuple(finger_axis, 0.10, 0.10 - 0.025 - 0.065),
                                               std::make_tuple(across, 0.07, 0.07 - 0.025 - 0.03)}) {
    vpp_motion::CollisionModel m(kin, VPP_URDF, vpp_world::SceneSpec{});
    m.setHeldCube(0.05);
    Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
    at.translation() = centre + spacing * dir;
    m.setRequestObstacles({vpp_motion::makeBox(at, Eigen::Vector3d::Constant(0.05))}, {"neighbour"});
    vpp_motion::ClosestPair worst;
    const double c = m.clearance(q, 0.5, &worst);
    std::printf("neighbour %.0f mm off: clearance %.4f m (%s vs %s)\n", spacing * 1e3, c, worst.first.c_str(),
                worst.second.c_str());
    EXPECT_EQ(worst.second, "neighbour");
    EXPECT_NEAR(c, expected, 1e-3) << worst.first;
  }
  EXPECT_TRUE(bare.isFree(q, 0.02));
}

TEST_F(Fixture, DisplacementBoundHoldsForEveryShapesExtremePoints) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  model.setHeldCube(0.05);
  for (int n = 0; n < 300; ++n) {
    vpp_motion::ArmVector q, dq;
    for (int i = 0; i < 7; ++i) q[i] = 2 * u(rng), dq[i] = 0.05 * u(rng);
    auto q2 = q;
    for (int i = 0; i < 7; ++i) q2[i] += dq[i];
    const auto w1 = model.worldShapes(q), w2 = model.worldShapes(q2);
    const double bound = model.displacementBound(dq);
    for (size_t k = 0; k < w1.size(); ++k) {
      const auto p1 = keyPoints(w1[k]), p2 = keyPoints(w2[k]);
      for (size_t m = 0; m < p1.size(); ++m) EXPECT_LE((p1[m] - p2[m]).norm(), bound + 1e-12);
    }
  }
}

// The simulator's workspace box (config/sim.yaml): with it, the arm reaching behind the
// base past x = -0.5 m is in collision with the box's wall; without it, that is free.
TEST_F(Fixture, TheWorkspaceBoxWallsAreObstaclesWhenGiven) {
  const auto box = vpp_world::loadWorkspaceBox(std::string(VPP_CONFIG_DIR) + "/sim.yaml");
  vpp_motion::CollisionModel boxed(kin, VPP_URDF, scene, &box);
  EXPECT_TRUE(boxed.isFree(q_ob, 0.02)) << "the observe pose is well inside";
  auto behind = q_ob;
  behind[0] = M_PI * 0.95;  // the flange about 0.6 m behind the base
  EXPECT_TRUE(model.isFree(behind, 0.02));
  vpp_motion::ClosestPair worst;
  EXPECT_LT(boxed.clearance(behind, 0.5, &worst), 0);
  EXPECT_EQ(worst.second, "workspace/x_min");
  EXPECT_FALSE(boxed.isFree(behind, 0.02));
  auto up = q_ob;
  up[1] = up[3] = up[5] = 0;  // standing straight up: the fingertips 20 mm past the tool
  auto low = box;
  low.max.z() = kin.tipPose(up).translation().z() + 0.04;  // a ceiling 20 mm above them
  vpp_motion::CollisionModel ceiling(kin, VPP_URDF, scene, &low);
  vpp_motion::ClosestPair top;
  const double c = ceiling.clearance(up, 0.5, &top);
  std::printf("straight up: %.3f m to %s\n", c, top.second.c_str());
  EXPECT_NEAR(c, 0.02, 1e-3);
  EXPECT_EQ(top.second, "workspace/z_max");
}

// An object seen only as points stands as the columns of its height map inside its box: a
// triangular wedge, 70 x 50 mm and 40 mm tall, leaves half its box empty. The model measures
// the columns where the box is near: as if they were the obstacles (in contact, each its own
// estimate of the depth), and never nearer than the box; a grid that does not fit the box, or a height that
// is not finite, gives no shape.
TEST_F(Fixture, AnObjectSeenAsPointsIsTheColumnsOfItsHeightMap) {
  const double table_top = scene.spawn_regions.at("table").z - 0.025, cell = 0.01;
  const Eigen::Isometry3d centre(Eigen::Translation3d(0.55, 0.0, table_top + 0.02) *
                                 Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  const vpp_motion::Solid box = vpp_motion::makeBox(centre, Eigen::Vector3d(0.07, 0.05, 0.04));
  const int nx = 7, ny = 5;
  std::vector<float> heights(nx * ny, 0.0f);
  std::vector<vpp_motion::Solid> columns;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      // The triangle's apex at the middle of the far side (+y), its base along -y.
      const double x = (i + 0.5) * cell - 0.035, y = (j + 0.5) * cell;
      if (std::abs(x) > 0.035 * (1 - y / 0.05) + 0.5 * cell) continue;
      heights[j * nx + i] = 0.04f;
      columns.push_back(vpp_motion::makeBox(centre * Eigen::Translation3d(x, y - 0.025, 0),
                                            Eigen::Vector3d(cell, cell, 0.04)));
    }
  ASSERT_GT(columns.size(), 10u);
  ASSERT_LT(columns.size(), 30u);
  vpp_motion::Solid seen = box;
  seen.exact = vpp_motion::columnsShape(box, cell, nx, ny, heights, 0.0);
  ASSERT_TRUE(seen.exact);
  vpp_motion::CollisionModel as_box(kin, VPP_URDF, scene), as_columns(kin, VPP_URDF, scene);
  as_box.setRequestObstacles({box}, {"wedge"});
  as_columns.setRequestObstacles(columns, {});
  model.setRequestObstacles({seen}, {"wedge"});
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0, freed = 0;
  for (int n = 0; n < 300; ++n) {
    const Eigen::Vector3d p = centre * Eigen::Vector3d(0.06 * u(rng), 0.06 * u(rng), 0.08 + 0.06 * u(rng));
    const auto ik = kin.solveIk(vpp_motion::toolDownPose(p, M_PI * u(rng)), q_ob, {}, &rng);
    if (!ik.ok) continue;
    const double d_box = as_box.clearance(ik.q, 0.3), d = model.clearance(ik.q, 0.3),
                 d_columns = as_columns.clearance(ik.q, 0.3);
    EXPECT_GE(d, d_box - 1e-9);
    if (d >= 0 && d < 0.3) {
      EXPECT_NEAR(d, d_columns, 1e-6);  // the segment searches stop within their tolerance
      ++compared;
    }
    EXPECT_EQ(d < 0, d_columns < 0) << "in contact in both or neither";  // depths are estimates
    freed += d_box < 0.02 && d >= 0.02;
  }
  EXPECT_GT(compared, 100);
  EXPECT_GT(freed, 0);
  EXPECT_FALSE(vpp_motion::columnsShape(box, cell, 9, 5, std::vector<float>(45, 0.04f), 0.0));
  heights[3] = std::nanf("");
  EXPECT_FALSE(vpp_motion::columnsShape(box, cell, nx, ny, heights, 0.0));
}
