// rostest (clutter.test): the task among several cubes. The picked cube is the one every
// look of the pick saw, its neighbours are obstacles of the plans and stay where they are;
// ground truth is read by the test only.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/SpawnCubes.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <utility>

#include "task_test_util.h"
#include "vpp_eval/placement_judge.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/scene_spec.h"

using namespace vpp_test;

namespace {

// Shelf slot k of a row along -y, 7 cm apart, from the shelf's place (the all_cubes row).
Eigen::Vector3d shelfSlot(int k) { return scene().places.at("shelf") + Eigen::Vector3d(0, -0.07 * k, 0); }

}  // namespace

// Seed 33's three cubes: the pick's later looks once took a neighbour seen larger than the
// cube the first look chose, and the arm carried that one off.
TEST(Clutter, TheSeed33SceneIsClearedIntoARowOnTheShelf) { clearIntoShelfRow(3, 33); }

namespace {

// Three cubes in a row through (0.55, 0) along `axis`, centres 6.5 cm apart (2 cm between
// faces), turned 0.3, -0.2 and 0.7 rad.
void spawnRow(const Eigen::Vector3d& axis) {
  vpp_msgs::SpawnCubes spawn;
  const double yaws[] = {0.3, -0.2, 0.7};
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d c =
        Eigen::Vector3d(0.55, 0, scene().spawn_regions.at("table").z) + (k - 1) * 0.065 * axis;
    geometry_msgs::Pose p;
    p.position = tf2::toMsg(c);
    p.orientation = tf2::toMsg(Eigen::Quaterniond(Eigen::AngleAxisd(yaws[k], Eigen::Vector3d::UnitZ())));
    spawn.request.poses.push_back(p);
  }
  ASSERT_TRUE(ros::service::waitForService("sim/spawn_cubes", ros::Duration(60)));
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
  ros::Duration(0.5).sleep();
}

// One goal to shelf slot k: the cube carried (the one that moved most) is placed there, and
// every other cube still on the table moves less than 2 mm and 1 deg. Returns the result.
vpp_msgs::PickPlaceResultConstPtr placeWithoutDisturbing(int k) {
  const auto before = truth();
  EXPECT_EQ(before.size(), 3u);
  vpp_msgs::PickPlaceGoal goal;
  goal.use_target = true;
  goal.target = tf2::toMsg(shelfSlot(k));
  goal.yaw = 0.5;
  const auto r = sendAndWait(goal);
  const auto after = truth();
  EXPECT_TRUE(r && after.size() == before.size());
  if (!r || after.size() != before.size()) return r;
  size_t carried = 0;
  for (size_t i = 0; i < after.size(); ++i)
    if ((after[i].translation() - before[i].translation()).norm() >
        (after[carried].translation() - before[carried].translation()).norm())
      carried = i;
  for (size_t i = 0; i < after.size(); ++i) {
    if (r->success && i == carried) continue;  // on a failure nothing is carried
    // The cubes still on the table (those put down on the shelf are judged by their slot).
    if (before[i].translation().z() > scene().spawn_regions.at("table").z + 0.01) continue;
    const double moved = (after[i].translation() - before[i].translation()).norm();
    const double turned = Eigen::AngleAxisd(before[i].linear().transpose() * after[i].linear()).angle();
    EXPECT_LT(moved, 0.002) << "goal " << k << ": cube " << i << " was pushed";
    EXPECT_LT(turned, 1 * M_PI / 180) << "goal " << k << ": cube " << i << " was turned";
  }
  if (r->success) {
    for (int j = 0; j <= k; ++j)  // this one, and those before it still in their slots
      EXPECT_TRUE(vpp_eval::placed(vpp_eval::judgePlacement(after, cube(), shelfSlot(j), goal.yaw)))
          << "goal " << k << ", slot " << j;
  }
  return r;
}

}  // namespace

// A row along x: each cube's grasp across the row reaches the shelf, so all three are
// placed and the cubes still on the table do not move.
TEST(Clutter, CubesInARowSixAndAHalfCentimetresApartArePickedWithoutDisturbingTheOthers) {
  spawnRow(Eigen::Vector3d::UnitX());
  for (int k = 0; k < 3; ++k) {
    const auto r = placeWithoutDisturbing(k);
    ASSERT_TRUE(r);
    EXPECT_TRUE(r->success) << "goal " << k << ": " << r->message;
  }
}

// A row along y: with the shelf's yaw only the grasps along the row reach the place, and
// their fingers, open 2 cm beyond the edge, reach 42 mm from the cube's centre where the
// neighbour's face is about 40 mm away, by how the turned cubes settle: within a few
// millimetres either way. Refused, the goal names the neighbour; placed, the slot is judged.
// Either way no other cube moves (placeWithoutDisturbing).
TEST(Clutter, AGraspNearANeighbourIsRefusedOrPlacedAndNothingElseMoves) {
  spawnRow(Eigen::Vector3d::UnitY());
  const auto r = placeWithoutDisturbing(0);
  ASSERT_TRUE(r);
  if (!r->success) {
    EXPECT_NE(r->message.find("has a neighbour in the way of every grasp"), std::string::npos) << r->message;
  }
}

// Three cubes on the table, one stack goal: a tower at the table's left edge, each level
// within 2 mm (x, y) of the one below and resting on it.
TEST(Clutter, AStackGoalBuildsATowerOfThree) {
  vpp_msgs::SpawnCubes spawn;
  const double at[3][3] = {{0.50, -0.06, 0.4}, {0.62, 0.07, -1.1}, {0.46, 0.09, 2.0}};
  for (const auto& c : at) {
    geometry_msgs::Pose p;
    p.position = tf2::toMsg(Eigen::Vector3d(c[0], c[1], scene().spawn_regions.at("table").z));
    p.orientation = tf2::toMsg(Eigen::Quaterniond(Eigen::AngleAxisd(c[2], Eigen::Vector3d::UnitZ())));
    spawn.request.poses.push_back(p);
  }
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
  ros::Duration(0.5).sleep();
  vpp_msgs::PickPlaceGoal goal;
  goal.use_target = true;
  goal.stack = true;
  const Eigen::Vector3d base(0.40, 0.225, scene().spawn_regions.at("table").z);
  goal.target = tf2::toMsg(base);
  goal.yaw = 0.3;
  const auto r = sendAndWait(goal);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->success) << r->message;
  EXPECT_EQ(r->cubes_placed, 3);
  auto cubes = truth();
  ASSERT_EQ(cubes.size(), 3u);
  std::sort(cubes.begin(), cubes.end(), [](const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
    return a.translation().z() < b.translation().z();
  });
  EXPECT_LT((cubes[0].translation() - base).head<2>().norm(), 0.005) << "the tower's foot";
  for (int k = 1; k < 3; ++k) {
    const Eigen::Vector3d d = cubes[k].translation() - cubes[k - 1].translation();
    EXPECT_LT(d.head<2>().norm(), 0.002) << "level " << k << " is off the one below";
    EXPECT_NEAR(d.z(), cube().edge, 0.002) << "level " << k << " does not rest on the one below";
  }
}

// Two cubes; one onto_cube goal with a point 2 cm from one of them: the other is put on it,
// within 2 mm (x, y) and resting on it, and the cube below does not move.
TEST(Clutter, OntoCubePutsTheOtherCubeOnTheOneNearThePoint) {
  vpp_msgs::SpawnCubes spawn;
  const double z = scene().spawn_regions.at("table").z;
  const Eigen::Vector3d below(0.50, -0.06, z), other(0.60, 0.07, z);
  for (const auto& [c, yaw] : {std::make_pair(below, 0.3), std::make_pair(other, -0.8)}) {
    geometry_msgs::Pose p;
    p.position = tf2::toMsg(c);
    p.orientation = tf2::toMsg(Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ())));
    spawn.request.poses.push_back(p);
  }
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
  ros::Duration(0.5).sleep();
  const auto before = truth();
  ASSERT_EQ(before.size(), 2u);
  vpp_msgs::PickPlaceGoal goal;
  goal.use_target = true;
  goal.onto_cube = true;
  goal.target = tf2::toMsg(Eigen::Vector3d(below.x() + 0.02, below.y(), 0.0));
  goal.yaw = 0.3;
  const auto r = sendAndWait(goal);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->success) << r->message;
  const auto after = truth();
  ASSERT_EQ(after.size(), 2u);
  const int low = after[0].translation().z() < after[1].translation().z() ? 0 : 1;
  const Eigen::Vector3d d = after[1 - low].translation() - after[low].translation();
  EXPECT_LT((after[low].translation() - before[low].translation()).norm(), 0.002) << "the cube below moved";
  EXPECT_LT((before[low].translation() - below).norm(), 0.01)
      << "the lower cube is not the one near the point";
  EXPECT_LT(d.head<2>().norm(), 0.002) << "off the cube below";
  EXPECT_NEAR(d.z(), cube().edge, 0.002) << "not resting on the cube below";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_clutter");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
