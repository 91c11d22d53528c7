#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "vpp_task/grasp.h"
#include "vpp_task/grasp_choice.h"
#include "vpp_world/camera_model.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/scene_spec.h"
#include "vpp_world/task_config.h"

namespace {

const vpp_motion::ArmVector kObserve = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
constexpr double kGraspOffset = 0.01, kClearance = 0.002, kAbove = 0.10;
constexpr double kAcceleration = 8.0;  // rad/s^2, the motion node's default

// A cube on the floor in front of the shelf (where a knocked cube lands, turned `yaw`), the
// whole scene as a set checked to the lowest pre-grasp, and a place on the table.
struct FloorCubeBesideTheShelf {
  vpp_task::ObjectFace face;
  vpp_task::PlaceGeometry place;
  vpp_task::FingerCheck check;
  std::unique_ptr<vpp_motion::CollisionModel> robot;
};

// The arm's least clearance (m) to the whole scene at `q` and backing off from there along the
// approach to 14 cm, on its IK branch.
double approachClearance(const vpp_motion::Kinematics& tool, const vpp_motion::CollisionModel& world,
                         const vpp_motion::ArmVector& q) {
  vpp_motion::IkOptions follow;
  follow.max_attempts = 1;
  std::mt19937 rng(1);
  const Eigen::Isometry3d pick = tool.tipPose(q);
  double least = world.clearance(q);
  vpp_motion::ArmVector at = q;
  for (double up = 0.01; up <= 0.14 + 1e-9; up += 0.01) {
    const auto r = tool.solveIk(vpp_task::backOff(pick, up), at, follow, &rng);
    if (!r.ok) break;
    at = r.q;
    least = std::min(least, world.clearance(at));
  }
  return least;
}

struct GraspChoiceTest : ::testing::Test {
  vpp_motion::Kinematics tool{VPP_URDF, "tool"};
  vpp_world::CubeSpec cube = vpp_world::loadCubeSpec(std::string(VPP_CONFIG_DIR) + "/cube.yaml");
  vpp_world::SceneSpec scene = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");

  Eigen::Isometry3d topFace(double x, double y, double yaw) const {
    Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
    body.translation() = Eigen::Vector3d(x, y, scene.spawn_regions.at("table").z);
    body.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return body * vpp_world::faceFrame(cube, vpp_world::CubeFace::kPosZ);
  }

  // A cube's top face at a random pose over the table's spawn region, and a place for it
  // (table spot, shelf and bowl in turn, a random yaw, each place's approach as the task's).
  std::pair<Eigen::Isometry3d, vpp_task::PlaceGeometry> randomCase(std::mt19937& rng, int t) const {
    const auto& region = scene.spawn_regions.at("table");
    std::uniform_real_distribution<double> ux(region.x_min, region.x_max), uy(region.y_min, region.y_max),
        uyaw(-M_PI, M_PI);
    const Eigen::Isometry3d face = topFace(ux(rng), uy(rng), uyaw(rng));
    const std::string place = std::vector<std::string>{"table_spot", "shelf", "bowl"}[t % 3];
    vpp_task::PlaceGeometry g;
    g.target = scene.places.at(place);
    g.yaw = uyaw(rng);
    g.tool_offset = kGraspOffset + kClearance;
    g.above = scene.place_approach.count(place) ? scene.place_approach.at(place) : kAbove;
    return {face, g};
  }

  FloorCubeBesideTheShelf floorCubeBesideTheShelf(double yaw, double x = 0.514, double y = 0.448) const;

  // The put-down pose of the tool for a grasp, as the task computes it.
  Eigen::Isometry3d putDown(const Eigen::Isometry3d& grasp, const Eigen::Isometry3d& face,
                            const vpp_task::PlaceGeometry& g) const {
    return vpp_task::backOff(vpp_task::placeToolPose(grasp.inverse() * face, cube.edge, g.target, g.yaw),
                             g.tool_offset);
  }

  // One grasp with its put-down on the IK branch nearest `line_seed`, as chooseGrasp weighs
  // it (ok false: it does not reach).
  struct Option {
    bool ok = false;
    double pick_margin = 0, line_margin = 0, transit = 0;
    bool clear() const { return std::min(pick_margin, line_margin) >= vpp_task::kClearOfLimits; }
  };
  Option optionOf(const Eigen::Isometry3d& grasp, const Eigen::Isometry3d& face,
                  const vpp_task::PlaceGeometry& g, bool seeded_at_pick) const {
    std::mt19937 rng(1);
    Option o;
    const auto pick = tool.solveIk(vpp_task::backOff(grasp, kGraspOffset), kObserve, {}, &rng);
    if (!pick.ok) return o;
    const Eigen::Isometry3d put = putDown(grasp, face, g);
    const auto line = vpp_task::straightLineConfigs(tool, vpp_task::backOff(put, g.above), put,
                                                    seeded_at_pick ? pick.q : kObserve);
    if (!line.ok) return o;
    o.ok = true;
    o.pick_margin = vpp_task::jointLimitMargin(tool, pick.q);
    o.line_margin = line.limit_margin;
    o.transit = vpp_task::jointTravelTime(tool, kObserve, pick.q, kAcceleration) +
                vpp_task::jointTravelTime(tool, pick.q, line.from, kAcceleration) +
                vpp_task::jointTravelTime(tool, line.to, kObserve, kAcceleration);
    return o;
  }
  // Grasp k of the face (a quarter turn k about its normal), at the cube's centre.
  Eigen::Isometry3d graspK(const Eigen::Isometry3d& face, int k) const {
    Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
    grasp.linear() = face.linear() * Eigen::AngleAxisd(k * M_PI / 2, Eigen::Vector3d::UnitZ());
    grasp.translation() = vpp_task::cubeCentre(face, cube.edge);
    return grasp;
  }
};

}  // namespace

TEST_F(GraspChoiceTest, TheLineConfigsSitAtBothEndsAndAnUnreachableLineIsRefused) {
  const Eigen::Isometry3d start = tool.tipPose(kObserve);
  const Eigen::Isometry3d end = vpp_task::backOff(start, -0.10);  // 10 cm further down
  const auto line = vpp_task::straightLineConfigs(tool, start, end, kObserve);
  ASSERT_TRUE(line.ok);
  EXPECT_LT((tool.tipPose(line.from).translation() - start.translation()).norm(), 1e-5);
  EXPECT_LT((tool.tipPose(line.to).translation() - end.translation()).norm(), 1e-5);
  EXPECT_GT(line.limit_margin, 0);
  EXPECT_LE(line.limit_margin, vpp_task::jointLimitMargin(tool, line.from) + 1e-12);
  EXPECT_LE(line.limit_margin, vpp_task::jointLimitMargin(tool, line.to) + 1e-12);
  Eigen::Isometry3d far = start;
  far.translation() = Eigen::Vector3d(1.5, 0, 0.3);
  EXPECT_FALSE(vpp_task::straightLineConfigs(tool, start, far, kObserve).ok);
}

// Random cubes over the table's spawn region, random targets in every place: a grasp
// is always found, it grasps the face (tool into the face at the cube's centre), its
// put-down ends where the task puts the cube, and it is clear of the joint limits whenever
// one of the grasps is.
TEST_F(GraspChoiceTest, EveryTableCubeReachesEveryPlaceAndTheChoiceKeepsFromTheLimits) {
  std::mt19937 rng(7);
  int near_limit_before = 0, none_clear = 0, trials = 300;
  double least_margin = 1e9;
  for (int t = 0; t < trials; ++t) {
    const auto [face, g] = randomCase(rng, t);
    const Eigen::Vector3d preferred_x = tool.tipPose(kObserve).linear().col(0);
    const auto choice =
        vpp_task::chooseGrasp(tool, {face, Eigen::Vector3d::Constant(cube.edge)}, kGraspOffset, g,
                              preferred_x, kObserve, {}, false, kAcceleration);
    ASSERT_TRUE(choice.ok) << "trial " << t << " cube at "
                           << vpp_task::cubeCentre(face, cube.edge).transpose();
    EXPECT_LT((choice.grasp.translation() - vpp_task::cubeCentre(face, cube.edge)).norm(), 1e-12);
    EXPECT_GT(choice.grasp.linear().col(2).dot(face.linear().col(2)), 1 - 1e-12);  // into the face
    const Eigen::Isometry3d put = putDown(choice.grasp, face, g);
    EXPECT_LT((tool.tipPose(choice.place.to).translation() - put.translation()).norm(), 1e-5);
    EXPECT_LT((tool.tipPose(choice.place.from).translation() - vpp_task::backOff(put, g.above).translation())
                  .norm(),
              1e-5);
    bool any_clear = false;
    for (int k = 0; k < 4; ++k)
      for (const bool at_pick : {false, true})
        any_clear = any_clear || optionOf(graspK(face, k), face, g, at_pick).clear();
    const bool chosen_clear =
        std::min(choice.pick_margin, choice.place.limit_margin) >= vpp_task::kClearOfLimits;
    if (any_clear) {
      EXPECT_TRUE(chosen_clear) << "trial " << t << ": a grasp clear of the limits was passed over";
    }
    none_clear += !any_clear;
    // How near the limits the put-down came with the least-turn grasp, and with the choice.
    const auto least_turn = vpp_task::graspToolPose(face, cube.edge, preferred_x);
    const Eigen::Isometry3d put_naive = putDown(least_turn, face, g);
    const auto line_naive =
        vpp_task::straightLineConfigs(tool, vpp_task::backOff(put_naive, g.above), put_naive, kObserve);
    near_limit_before += !line_naive.ok || line_naive.limit_margin < 0.1;
    least_margin = std::min(least_margin, choice.place.limit_margin);
  }
  std::printf(
      "grasp choice: least put-down joint-limit margin %.3f rad; with the least-turn grasp < 0.1 rad "
      "(or none) in %d of %d; no grasp clear of the limits in %d\n",
      least_margin, near_limit_before, trials, none_clear);
  EXPECT_GT(least_margin, 0.2);
}

// Of the grasps clear of the limits (each put-down on either IK branch), the choice is the
// quickest (q_ob to the pick, to the pre-place, back to q_ob, at the joints' velocity and
// acceleration limits) within the 0.1 s that counts as equal.
TEST_F(GraspChoiceTest, OfTheGraspsClearOfTheLimitsTheChoiceIsTheQuickest) {
  std::mt19937 rng(11);
  double chosen_sum = 0, worst_sum = 0;
  const int trials = 150;
  for (int t = 0; t < trials; ++t) {
    const auto [face, g] = randomCase(rng, t);
    const auto choice =
        vpp_task::chooseGrasp(tool, {face, Eigen::Vector3d::Constant(cube.edge)}, kGraspOffset, g,
                              tool.tipPose(kObserve).linear().col(0), kObserve, {}, false, kAcceleration);
    ASSERT_TRUE(choice.ok) << "trial " << t;
    if (std::min(choice.pick_margin, choice.place.limit_margin) < vpp_task::kClearOfLimits) continue;
    double worst = 0;
    for (int k = 0; k < 4; ++k) {
      for (const bool at_pick : {false, true}) {
        const Option o = optionOf(graspK(face, k), face, g, at_pick);
        if (!o.ok || !o.clear()) continue;
        EXPECT_GE(o.transit, choice.transit_s - 0.1 - 1e-9) << "trial " << t << ", grasp " << k;
        worst = std::max(worst, o.transit);
      }
    }
    chosen_sum += choice.transit_s;
    worst_sum += worst;
  }
  std::printf("grasp choice: mean transit %.2f s chosen, %.2f s the slowest grasp clear of the limits\n",
              chosen_sum / trials, worst_sum / trials);
  EXPECT_LT(chosen_sum, worst_sum);
}

// The table's spawn region is where the task can work from q_ob: a cube anywhere in it, at
// any yaw and on any face, is wholly inside the wrist camera's image (5 px clear of the
// border: perception refuses a face cut by it), the first look needing no search.
TEST_F(GraspChoiceTest, EveryCubeInTheSpawnRegionIsWhollyInViewFromTheObservePose) {
  const vpp_motion::Kinematics camera_kin(VPP_URDF, "camera_optical");
  const auto spec = vpp_world::loadCameraSpec(std::string(VPP_CONFIG_DIR) + "/camera.yaml");
  const auto k = vpp_world::intrinsicsFromFovy(spec.fovy_deg, spec.width, spec.height);
  const Eigen::Isometry3d camera = camera_kin.tipPose(kObserve);
  const auto& r = scene.spawn_regions.at("table");
  double least_clearance = 1e9;
  for (double x : {r.x_min, r.x_max})
    for (double y : {r.y_min, r.y_max})
      for (double yaw = 0; yaw < M_PI / 2; yaw += M_PI / 36)
        for (double dx : {-1.0, 1.0})
          for (double dy : {-1.0, 1.0})
            for (double dz : {-1.0, 1.0}) {
              // Every face down gives the same corners (a cube): only yaw matters.
              const Eigen::Vector3d corner =
                  Eigen::Vector3d(x, y, r.z) + Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                                                   (0.5 * cube.edge * Eigen::Vector3d(dx, dy, dz));
              const Eigen::Vector2d px = vpp_world::project(k, camera.inverse() * corner);
              least_clearance =
                  std::min({least_clearance, px.x(), px.y(), spec.width - px.x(), spec.height - px.y()});
            }
  std::printf("spawn region: the nearest cube corner is %.1f px inside the image border\n", least_clearance);
  EXPECT_GT(least_clearance, 5.0);
}

// A cube touching a neighbour along y can only be grasped with its fingers along x; placed
// beside a cube put down 6.9 cm away along where those fingers then point, the release's
// opening decides: fingers open 2 cm beyond the edge reach 42 mm from the centre, 2 mm from
// the neighbour (refused, at the place), 1 cm beyond it 37 mm (chosen).
TEST_F(GraspChoiceTest, ThePlaceIsCheckedAtTheReleasesOpeningAgainstTheCubesPutDown) {
  const Eigen::Isometry3d face = topFace(0.55, 0.0, 0.0);
  const Eigen::Vector3d centre = vpp_task::cubeCentre(face, cube.edge);
  vpp_task::PlaceGeometry g;
  g.target = scene.places.at("table_spot");
  g.yaw = 0.3;
  g.tool_offset = kGraspOffset + kClearance;
  g.above = kAbove;
  vpp_motion::CollisionModel fingers(tool, VPP_URDF, vpp_world::SceneSpec{});
  const auto box = [&](const Eigen::Vector3d& at, double yaw) {
    Eigen::Isometry3d pose(Eigen::Translation3d{at});
    pose.rotate(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
    return vpp_motion::makeBox(pose, Eigen::Vector3d::Constant(cube.edge));
  };
  const auto touching = box(centre + Eigen::Vector3d(0, cube.edge + 0.0005, 0), 0.0);
  vpp_task::FingerCheck check;
  check.model = &fingers;
  check.sets = {{{touching}, {"touching neighbour"}, 0.003, false, 1}};
  check.pick_opening = cube.edge + 0.02;
  check.place_opening = cube.edge + 0.02;
  check.approach = cube.edge + 0.02;
  const auto alone = vpp_task::chooseGrasp(tool, {face, Eigen::Vector3d::Constant(cube.edge)}, kGraspOffset,
                                           g, Eigen::Vector3d::UnitX(), kObserve, check);
  ASSERT_TRUE(alone.ok) << alone.blocked_by;
  EXPECT_EQ(alone.blocked, 2) << "the two grasps with fingers along y";
  EXPECT_LT(std::abs(alone.grasp.linear().col(1).y()), 0.2) << "the fingers close along x";
  const Eigen::Vector3d finger_axis_at_place = tool.tipPose(alone.place.to).linear().col(1);
  check.sets = {{{touching, box(g.target + 0.069 * finger_axis_at_place, g.yaw)},
                 {"touching neighbour", "cube put down"},
                 0.003,
                 false,
                 2}};
  const auto wide = vpp_task::chooseGrasp(tool, {face, Eigen::Vector3d::Constant(cube.edge)}, kGraspOffset, g,
                                          Eigen::Vector3d::UnitX(), kObserve, check);
  EXPECT_FALSE(wide.ok);
  EXPECT_EQ(wide.blocked, 4);
  EXPECT_EQ(wide.blocked_kind, vpp_task::Blocker::kNeighbour) << wide.blocked_by;
  // The same solids counted as fixtures: what blocks is said by the set, not by a name.
  check.sets[0].neighbours = 0;
  EXPECT_EQ(vpp_task::chooseGrasp(tool, {face, Eigen::Vector3d::Constant(cube.edge)}, kGraspOffset, g,
                                  Eigen::Vector3d::UnitX(), kObserve, check)
                .blocked_kind,
            vpp_task::Blocker::kFixture);
  check.sets[0].neighbours = 2;
  check.place_opening = cube.edge + 0.01;
  const auto narrow = vpp_task::chooseGrasp(tool, {face, Eigen::Vector3d::Constant(cube.edge)}, kGraspOffset,
                                            g, Eigen::Vector3d::UnitX(), kObserve, check);
  EXPECT_TRUE(narrow.ok) << narrow.blocked_by;
}

FloorCubeBesideTheShelf GraspChoiceTest::floorCubeBesideTheShelf(double yaw, double x, double y) const {
  FloorCubeBesideTheShelf c;
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation() = Eigen::Vector3d(x, y, 0.5 * cube.edge);
  body.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  c.face = {body * vpp_world::faceFrame(cube, vpp_world::CubeFace::kPosZ),
            Eigen::Vector3d::Constant(cube.edge)};
  c.place.target = scene.places.at("table_spot");
  c.place.yaw = 0.3;
  c.place.tool_offset = kGraspOffset + kClearance;
  c.place.above = kAbove;
  c.robot = std::make_unique<vpp_motion::CollisionModel>(tool, VPP_URDF, vpp_world::SceneSpec{});
  vpp_task::ObstacleSet fixtures{{}, {}, 0.0, true};
  for (const auto& p : scene.obstacles) {
    fixtures.solids.push_back(p.type == vpp_world::Primitive::Type::kBox
                                  ? vpp_motion::makeBox(p.pose, p.box_size)
                                  : vpp_motion::makeCylinder(p.pose, p.radius, p.length));
    fixtures.names.push_back(p.name);
  }
  c.check.model = c.robot.get();
  c.check.sets = {fixtures};
  c.check.approach = cube.edge + 0.01;
  c.check.pregrasp = 0.14;
  c.check.pick_opening = c.check.place_opening = cube.edge + 0.01;
  return c;
}

// A cube on the floor in front of the shelf: from straight above,
// a link meets the shelf at every grasp that reaches the place; tilted 0.3 rad about its
// closing axis, a grasp clears the scene on the whole approach from the lowest pre-grasp.
TEST_F(GraspChoiceTest, ATiltedGraspReachesAFloorCubeTheShelfBlocksFromAbove) {
  const FloorCubeBesideTheShelf c = floorCubeBesideTheShelf(2.87);
  const auto from_above = vpp_task::chooseGrasp(tool, c.face, kGraspOffset, c.place, Eigen::Vector3d::UnitX(),
                                                kObserve, c.check, false, kAcceleration, {0.0});
  EXPECT_FALSE(from_above.ok);
  EXPECT_GT(from_above.blocked, 0);
  EXPECT_NE(from_above.blocked_by.find("shelf_"), std::string::npos) << from_above.blocked_by;
  EXPECT_EQ(from_above.blocked_kind, vpp_task::Blocker::kFixture) << from_above.blocked_by;
  const auto tilted = vpp_task::chooseGrasp(tool, c.face, kGraspOffset, c.place, Eigen::Vector3d::UnitX(),
                                            kObserve, c.check, false, kAcceleration, {0.0, 0.3, -0.3});
  ASSERT_TRUE(tilted.ok) << tilted.blocked_by;
  EXPECT_NEAR(std::abs(tilted.tilt), 0.3, 1e-12);
  // Independently: the arm at the pick and 14 cm back along the approach is clear of the
  // whole scene (the planner's model, the floor with it).
  EXPECT_LT((tool.tipPose(tilted.pick_q).translation() -
             vpp_task::backOff(tilted.grasp, kGraspOffset).translation())
                .norm(),
            1e-5);
  EXPECT_GT(approachClearance(tool, vpp_motion::CollisionModel(tool, VPP_URDF, scene), tilted.pick_q), 0);
}

// Of the same cube's landings turned every 15 deg, the grasps chosen on another IK branch
// than the one nearest q_ob: their approach clears the scene, the nearest branch's does not.
TEST_F(GraspChoiceTest, AGraspOnAnotherBranchIsChosenOnlyWhereTheNearestMeetsTheScene) {
  const vpp_motion::CollisionModel world(tool, VPP_URDF, scene);
  int other = 0;
  for (int k = 0; k < 24; ++k) {
    const FloorCubeBesideTheShelf c = floorCubeBesideTheShelf(k * M_PI / 12);
    const auto g =
        vpp_task::chooseGrasp(tool, c.face, kGraspOffset, c.place, Eigen::Vector3d::UnitX(), kObserve,
                              c.check, false, kAcceleration, {0.0, 0.3, -0.3, 0.6, -0.6});
    if (!g.ok) continue;
    std::mt19937 rng(1);
    const auto nearest = tool.solveIk(vpp_task::backOff(g.grasp, kGraspOffset), kObserve, {}, &rng);
    ASSERT_TRUE(nearest.ok);
    EXPECT_GT(approachClearance(tool, world, g.pick_q), 0) << "turned " << k * 15 << " deg";
    if (!g.other_branch) continue;
    ++other;
    EXPECT_GT(vpp_motion::linfDistance(nearest.q, g.pick_q), 0.1);
    EXPECT_LE(approachClearance(tool, world, nearest.q), 0) << "turned " << k * 15 << " deg";
  }
  EXPECT_GT(other, 0) << "no landing needed another branch";
}

// Backing off from a pick: every step on the line, 1 cm apart, the last at the distance asked.
TEST_F(GraspChoiceTest, BackingOffFollowsTheApproachToTheDistanceAsked) {
  const Eigen::Isometry3d grasp =
      vpp_task::graspToolPose(topFace(0.55, 0.05, 0.4), cube.edge, Eigen::Vector3d::UnitX());
  const Eigen::Isometry3d pick = vpp_task::backOff(grasp, kGraspOffset);
  std::mt19937 rng(1);
  const auto at = tool.solveIk(pick, kObserve, {}, &rng);
  ASSERT_TRUE(at.ok);
  const auto line = vpp_task::backingOff(tool, pick, at.q, 0.145);
  ASSERT_EQ(line.size(), 16u);
  EXPECT_DOUBLE_EQ(line.back().first, 0.145);
  for (size_t i = 1; i < line.size(); ++i) {
    EXPECT_LT(
        (tool.tipPose(line[i].second).translation() - vpp_task::backOff(pick, line[i].first).translation())
            .norm(),
        1e-5);
    EXPECT_LE(vpp_motion::linfDistance(line[i].second, line[i - 1].second), 0.2);
  }
}

// The same landing turned 12.5 deg: from the nearest grasp's lowest pre-grasp, where the
// planned move to it ends, the arm is nearer the shelf than the motion node's 2 cm margin,
// and the node would refuse it. Kept at the pre-grasp, the margin picks another grasp, whose
// pre-grasp keeps it on the whole scene.
TEST_F(GraspChoiceTest, TheLowestPreGraspKeepsThePlannersMargin) {
  const vpp_motion::CollisionModel world(tool, VPP_URDF, scene);
  const auto preGraspClearance = [&](const vpp_task::GraspChoice& g, double pregrasp) {
    const auto up = vpp_task::backingOff(tool, vpp_task::backOff(g.grasp, kGraspOffset), g.pick_q, pregrasp);
    EXPECT_NEAR(up.back().first, pregrasp, 1e-9);
    return world.clearance(up.back().second);
  };
  FloorCubeBesideTheShelf c = floorCubeBesideTheShelf(12.5 * M_PI / 180);
  const std::vector<double> tilts{0.0, 0.3, -0.3, 0.6, -0.6};
  const auto at_no_margin =
      vpp_task::chooseGrasp(tool, c.face, kGraspOffset, c.place, Eigen::Vector3d::UnitX(), kObserve, c.check,
                            false, kAcceleration, tilts);
  ASSERT_TRUE(at_no_margin.ok) << at_no_margin.blocked_by;
  EXPECT_LT(preGraspClearance(at_no_margin, c.check.pregrasp), 0.02);
  c.check.pregrasp_clearance = 0.02;
  const auto kept = vpp_task::chooseGrasp(tool, c.face, kGraspOffset, c.place, Eigen::Vector3d::UnitX(),
                                          kObserve, c.check, false, kAcceleration, tilts);
  ASSERT_TRUE(kept.ok) << kept.blocked_by;
  EXPECT_GE(preGraspClearance(kept, c.check.pregrasp), 0.02);
  EXPECT_GT(approachClearance(tool, world, kept.pick_q), 0);
  EXPECT_GT(Eigen::AngleAxisd(kept.grasp.linear().transpose() * at_no_margin.grasp.linear()).angle(), 0.1);
  // Nearer the shelf's side, and turned 32.5 deg:
  // a grasp is chosen only when its pre-grasp may be nearer than the margin.
  FloorCubeBesideTheShelf d = floorCubeBesideTheShelf(32.5 * M_PI / 180, 0.503, 0.466);
  d.check.pregrasp_clearance = 0.02;
  EXPECT_FALSE(vpp_task::chooseGrasp(tool, d.face, kGraspOffset, d.place, Eigen::Vector3d::UnitX(), kObserve,
                                     d.check, false, kAcceleration, tilts)
                   .ok);
  d.check.pregrasp_clearance = 0;
  const auto near = vpp_task::chooseGrasp(tool, d.face, kGraspOffset, d.place, Eigen::Vector3d::UnitX(),
                                          kObserve, d.check, false, kAcceleration, tilts);
  ASSERT_TRUE(near.ok) << near.blocked_by;
  EXPECT_LT(preGraspClearance(near, d.check.pregrasp), 0.02);
}
