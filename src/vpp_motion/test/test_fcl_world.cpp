#include <gtest/gtest.h>

#include <random>

#include "vpp_motion/fcl_world.h"
#include "vpp_motion/plan_queries.h"
#include "vpp_world/task_config.h"

namespace {

struct FclFixture : ::testing::Test {
  vpp_motion::Kinematics kin{VPP_URDF};
  vpp_world::SceneSpec scene = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");
  vpp_world::PartCatalogue parts = vpp_world::loadPartCatalogue(std::string(VPP_CONFIG_DIR) + "/parts.yaml");
  vpp_motion::CollisionModel model{kin, VPP_URDF, scene};
  const vpp_motion::ArmVector q_ob = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
  const double table_top = scene.spawn_regions.at("table").z - 0.025;

  // Configurations with the tool near the table (tool down, 0 to 15 cm above its top, over
  // its spawn region or within 8 cm of `near`), where the arm meets the table, its fixtures
  // and what lies on it.
  std::vector<vpp_motion::ArmVector> nearTheTable(int n, unsigned seed,
                                                  const Eigen::Vector3d* near = nullptr) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0, 1);
    vpp_world::SpawnRegion r = scene.spawn_regions.at("table");
    if (near)
      r.x_min = near->x() - 0.08, r.x_max = near->x() + 0.08, r.y_min = near->y() - 0.08,
      r.y_max = near->y() + 0.08;
    std::vector<vpp_motion::ArmVector> out;
    while (static_cast<int>(out.size()) < n) {
      const Eigen::Vector3d p(r.x_min + u(rng) * (r.x_max - r.x_min), r.y_min + u(rng) * (r.y_max - r.y_min),
                              table_top + 0.15 * u(rng));
      const auto ik = kin.solveIk(vpp_motion::toolDownPose(p, (u(rng) - 0.5) * M_PI), q_ob, {}, &rng);
      if (ik.ok) out.push_back(ik.q);
    }
    return out;
  }
};

// Off contact the two models compute the same distance (the model's box distances are lower
// bounds within its segment search's tolerance), and they agree on every verdict at the margin.
void expectAgreement(const vpp_motion::CollisionModel& model, const vpp_motion::FclWorld& fcl,
                     const std::vector<vpp_motion::ArmVector>& qs, int* checked) {
  for (const auto& q : qs) {
    vpp_motion::ClosestPair a, b;
    const double dm = model.clearance(q, 0.3, &a), df = fcl.clearance(q, 0.3, &b);
    if (dm >= 0 && dm < 0.3) {
      EXPECT_NEAR(dm, df, 1e-3) << a.first << " / " << a.second << " against " << b.first << " / "
                                << b.second;
      ++*checked;
    }
    if (std::abs(dm - 0.02) > 1e-3) {
      EXPECT_EQ(dm >= 0.02, df >= 0.02) << dm << " " << df;
    }
    if (dm < -1e-3) {
      EXPECT_LT(df, 0) << a.first << " / " << a.second;
    }
  }
}

// A part lying on the table at `yaw` on its first resting face.
Eigen::Isometry3d lyingAt(const vpp_world::PartSpec& part, double table_top, double yaw) {
  const vpp_world::RestingFace& face = part.resting_faces.front();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * face.orientation()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(0.55, 0.02, table_top + face.origin_height);
  return pose;
}

// The z-aligned frame of a prism's extrusion (its rings' centres) or a cylinder's axis, in world.
Eigen::Isometry3d axisFrame(const vpp_world::PartSolid& s, const Eigen::Isometry3d& pose, double* length) {
  Eigen::Vector3d from = s.from, to = s.to;
  if (s.kind == vpp_world::PartSolid::Kind::kConvexPrism) {
    const size_t n = s.vertices.size() / 2;
    from = to = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < n; ++i) from += s.vertices[i] / n, to += s.vertices[n + i] / n;
  }
  const Eigen::Vector3d axis = pose.linear() * (to - from);
  *length = axis.norm();
  Eigen::Isometry3d c = Eigen::Isometry3d::Identity();
  c.linear() =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
  c.translation() = pose * (0.5 * (from + to));
  return c;
}

}  // namespace

TEST_F(FclFixture, OnTheModelsOwnShapesFclGivesTheSameDistances) {
  const vpp_motion::FclWorld fcl(model, kin);
  std::mt19937 rng(3);
  std::vector<vpp_motion::ArmVector> qs = nearTheTable(150, 5);
  for (int i = 0; i < 150; ++i) qs.push_back(kin.randomConfiguration(&rng));
  int checked = 0;
  expectAgreement(model, fcl, qs, &checked);
  EXPECT_GT(checked, 100);
}

TEST_F(FclFixture, AHeldCubeIsTheSameInBoth) {
  model.setHeldCube(0.05);
  const vpp_motion::FclWorld fcl(model, kin);
  int checked = 0;
  expectAgreement(model, fcl, nearTheTable(150, 7), &checked);
  EXPECT_GT(checked, 50);
}

// A plain box and a cylinder lying on the table as FCL's convex solids give the distances of
// the same shapes as the model's box and cylinder obstacles, which FCL takes as they are: the
// solids are built right. The model's own distance is a lower bound (a box to a cylinder is
// to the cylinder's enclosing box).
TEST_F(FclFixture, APartsSolidsAreItsShape) {
  for (const char* name : {"plain_box", "cylinder"}) {
    const vpp_world::PartSpec* part = parts.find(name);
    ASSERT_TRUE(part);
    const Eigen::Isometry3d pose = lyingAt(*part, table_top, 0.4);
    const vpp_world::PartSolid& s = part->solids.front();
    vpp_motion::Solid stand_in;
    if (s.kind == vpp_world::PartSolid::Kind::kCylinder) {
      double length = 0;
      const Eigen::Isometry3d axis = axisFrame(s, pose, &length);
      stand_in = vpp_motion::makeCylinder(axis, s.radius, length);
    } else {
      Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
      for (const auto& v : s.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
      Eigen::Isometry3d c = pose;
      c.translation() = pose * (0.5 * (lo + hi));
      stand_in = vpp_motion::makeBox(c, hi - lo);
    }
    model.setRequestObstacles({stand_in}, {name});
    const vpp_motion::FclWorld as_model(model, kin);
    vpp_motion::FclWorld as_part(model, kin);
    as_part.dropRequestObstacles();
    as_part.addPart(*part, pose, name);
    int near = 0;
    const Eigen::Vector3d at = pose.translation();
    for (const auto& q : nearTheTable(120, 11, &at)) {
      vpp_motion::ClosestPair worst;
      const double d = as_part.clearance(q, 0.3, &worst), d_model = model.clearance(q, 0.3);
      EXPECT_NEAR(d, as_model.clearance(q, 0.3), 1e-4) << name;
      if (d_model >= 0) {
        EXPECT_LE(d_model, d + 1e-3) << name;
      }
      near += d < 0.3 && worst.second.rfind(name, 0) == 0;
    }
    EXPECT_GT(near, 20) << name;
  }
}

// A hexagonal prism lies between its inscribed and circumscribed cylinders: so do its distances.
TEST_F(FclFixture, AHexagonsDistancesLieBetweenItsCylinders) {
  const vpp_world::PartSpec* hex = parts.find("hex_prism");
  ASSERT_TRUE(hex);
  const Eigen::Isometry3d pose = lyingAt(*hex, table_top, 0.2);
  const vpp_world::PartSolid& s = hex->solids.front();
  double length = 0;
  const Eigen::Isometry3d axis = axisFrame(s, pose, &length);
  double outer = 0;
  for (const auto& v : s.vertices) outer = std::max(outer, (axis.inverse() * (pose * v)).head<2>().norm());
  const double inner = outer * std::cos(M_PI / 6);
  vpp_motion::CollisionModel in(kin, VPP_URDF, scene), out(kin, VPP_URDF, scene);
  in.setRequestObstacles({vpp_motion::makeCylinder(axis, inner, length)}, {"inscribed"});
  out.setRequestObstacles({vpp_motion::makeCylinder(axis, outer, length)}, {"circumscribed"});
  const vpp_motion::FclWorld fcl_in(in, kin), fcl_out(out, kin);
  vpp_motion::FclWorld fcl(model, kin);
  fcl.addPart(*hex, pose, "hex_prism");
  int between = 0;
  const Eigen::Vector3d at = pose.translation();
  for (const auto& q : nearTheTable(120, 13, &at)) {
    const double d = fcl.clearance(q, 0.3), d_in = fcl_in.clearance(q, 0.3),
                 d_out = fcl_out.clearance(q, 0.3);
    if (d_out < 0 || d_in >= 0.3) continue;
    EXPECT_GE(d, d_out - 1e-4);
    EXPECT_LE(d, d_in + 1e-4);
    between += d_in > d_out + 1e-4;
  }
  EXPECT_GT(between, 10);
}

// The model holds a part as the cube of its grasp box's largest side about the tool; a tee
// taken near the top of its standing pipe reaches 67 mm below the pads, the cube 42 mm. With
// the tee's foot 5 mm into the table the cube is 2 cm above it: only the tee's solids see it.
TEST_F(FclFixture, AHeldTeeIsItsSolidsNotTheCubeAboutThePads) {
  const vpp_world::PartSpec* tee = parts.find("t_fitting");
  ASSERT_TRUE(tee);
  model.setHeldCube(0.080);
  vpp_motion::FclWorld fcl(model, kin);
  // Part x (the pipe) along the tool's z (down), the fingers closing across it (tool y), the
  // grasp 27 mm from its middle at the pads' centre: the foot 67 mm below the tool.
  Eigen::Isometry3d tool_T_part = Eigen::Isometry3d::Identity();
  tool_T_part.linear().col(0) = Eigen::Vector3d::UnitZ();
  tool_T_part.linear().col(1) = Eigen::Vector3d::UnitY();
  tool_T_part.linear().col(2) = -Eigen::Vector3d::UnitX();
  tool_T_part.translation() = Eigen::Vector3d(0, 0, 0.027);
  fcl.setHeldPart(tee, tool_T_part);
  std::mt19937 rng(1);
  const auto ik = kin.solveIk(
      vpp_motion::toolDownPose(Eigen::Vector3d(0.55, 0.0, table_top + 0.067 - 0.005), 0.3), q_ob, {}, &rng);
  ASSERT_TRUE(ik.ok);
  vpp_motion::ClosestPair worst;
  EXPECT_GT(model.clearance(ik.q), 0.01);
  const double d = fcl.clearance(ik.q, 0.5, &worst);
  EXPECT_LT(d, 0) << worst.first << " / " << worst.second;
  EXPECT_NEAR(d, -0.005, 1e-3);
  EXPECT_EQ(worst.first.rfind("held_part", 0), 0u) << worst.first;
  EXPECT_EQ(worst.second.rfind("table", 0), 0u) << worst.second;
  // 1 cm higher the tee's foot is 5 mm clear of the table.
  const auto up = kin.solveIk(
      vpp_motion::toolDownPose(Eigen::Vector3d(0.55, 0.0, table_top + 0.067 + 0.005), 0.3), ik.q, {}, &rng);
  ASSERT_TRUE(up.ok);
  EXPECT_NEAR(fcl.clearance(up.q), 0.005, 1e-3);
  fcl.setHeldPart(nullptr);
  EXPECT_GT(fcl.clearance(ik.q), 0.01);
  // The cube centred where the tee is (27 mm below the pads, as vpp_task::heldCube gives it)
  // reaches its foot: the model sees it too.
  model.setHeldCube(0.080, Eigen::Vector3d(0, 0, 0.027));
  EXPECT_LT(model.clearance(ik.q), 0);
}

// A part's box with its solids as its exact shape (partShape): the model measures the solids
// where the box is near. With no allowance it gives FCL's own distances; with one it keeps
// that much more from the solids; never less than the box. Beside a tee's branch the box
// blocks air that the solids leave free.
TEST_F(FclFixture, APartsBoxIsMeasuredAsItsSolidsWhereNear) {
  const vpp_world::PartSpec* tee = parts.find("t_fitting");
  ASSERT_TRUE(tee);
  const Eigen::Isometry3d pose = lyingAt(*tee, table_top, 0.4);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const auto& p : tee->hullPoints()) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  Eigen::Isometry3d centre = pose;
  centre.translation() = pose * (0.5 * (lo + hi));
  const vpp_motion::Solid box = vpp_motion::makeBox(centre, hi - lo);
  vpp_motion::Solid solids = box, allowed = box;
  solids.exact = vpp_motion::partShape(*tee, pose, 0.0);
  allowed.exact = vpp_motion::partShape(*tee, pose, 0.003);
  vpp_motion::CollisionModel as_box(kin, VPP_URDF, scene), as_solids(kin, VPP_URDF, scene),
      with_allowance(kin, VPP_URDF, scene);
  as_box.setRequestObstacles({box}, {"tee"});
  as_solids.setRequestObstacles({solids}, {"tee"});
  with_allowance.setRequestObstacles({allowed}, {"tee"});
  vpp_motion::FclWorld fcl(model, kin);
  fcl.addPart(*tee, pose, "tee");
  int compared = 0, freed = 0;
  const Eigen::Vector3d at = pose.translation();
  for (const auto& q : nearTheTable(200, 17, &at)) {
    const double d_box = as_box.clearance(q, 0.3), d = as_solids.clearance(q, 0.3),
                 d_allowed = with_allowance.clearance(q, 0.3);
    EXPECT_GE(d, d_box - 1e-9);
    EXPECT_GE(d_allowed, d_box - 1e-9);
    EXPECT_LE(d_allowed, d + 1e-9);
    if (d >= 0 && d < 0.3) {
      EXPECT_NEAR(d, fcl.clearance(q, 0.3), 1e-3);
      ++compared;
    }
    freed += d_box < 0.02 && d_allowed >= 0.02;
    // Stepping along a move sees the same solids: no step from a state the box blocks and the
    // solids leave free is refused for the box.
    if (d_box < 0.005 && d_allowed >= 0.02) {
      EXPECT_GE(with_allowance.safeStep(q, vpp_motion::ArmVector{}, 0.01, 0.001, 1.0), 0.0);
    }
  }
  EXPECT_GT(compared, 50);
  EXPECT_GT(freed, 0);
}

// A tee held by its pipe as the held cube's own shape (heldPartShape): the model measures the
// tee's solids where the cube is near the scene or the arm. With no allowance it gives FCL's
// own distances for the held tee; it is never nearer than the cube; the air the cube covers
// beside the branch is free.
TEST_F(FclFixture, AHeldPartIsItsSolidsInsideItsCube) {
  const vpp_world::PartSpec* tee = parts.find("t_fitting");
  ASSERT_TRUE(tee);
  Eigen::Isometry3d tool_T_part = Eigen::Isometry3d::Identity();
  tool_T_part.linear().col(0) = Eigen::Vector3d::UnitZ();
  tool_T_part.linear().col(1) = Eigen::Vector3d::UnitY();
  tool_T_part.linear().col(2) = -Eigen::Vector3d::UnitX();
  tool_T_part.translation() = Eigen::Vector3d(0, 0, 0.027);
  model.setHeldCube(0.080, Eigen::Vector3d(0, 0, 0.027));
  vpp_motion::CollisionModel with_shape(kin, VPP_URDF, scene);
  with_shape.setHeldCube(0.080, Eigen::Vector3d(0, 0, 0.027));
  with_shape.setHeldShape(vpp_motion::heldPartShape(*tee, tool_T_part, 0.0));
  vpp_motion::FclWorld fcl(model, kin);
  fcl.setHeldPart(tee, tool_T_part);
  int compared = 0, freed = 0;
  for (const auto& q : nearTheTable(200, 19)) {
    const double d_cube = model.clearance(q, 0.3), d = with_shape.clearance(q, 0.3);
    EXPECT_GE(d, d_cube - 1e-9);
    if (d >= 0 && d < 0.3) {
      EXPECT_NEAR(d, fcl.clearance(q, 0.3), 1e-3);
      ++compared;
    }
    freed += d_cube < 0.02 && d >= 0.02;
    if (d_cube < 0.005 && d >= 0.02) {
      EXPECT_GE(with_shape.safeStep(q, vpp_motion::ArmVector{}, 0.01, 0.001, 1.0), 0.0);
    }
  }
  EXPECT_GT(compared, 50);
  EXPECT_GT(freed, 0);
  with_shape.setHeldCube(0);  // no cube: the shape is not used
  EXPECT_NEAR(with_shape.clearance(q_ob, 0.3),
              vpp_motion::CollisionModel(kin, VPP_URDF, scene).clearance(q_ob, 0.3), 1e-12);
}
