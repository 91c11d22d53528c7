// rostest (parts.test): the whole system picks parts without markers by depth and their CAD
// models (PickPlace's `object`); an object no part matches is reported and never picked.
// Ground truth is read by the test only.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/DetectParts.h>
#include <vpp_msgs/SpawnCubes.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <string>

#include "task_test_util.h"
#include "vpp_task/part_grasp.h"
#include "vpp_world/part_model.h"

using namespace vpp_test;

namespace {

constexpr double kTableTop = 0.15;  // m, scene.yaml's table: a cube's centre at 0.175

const vpp_world::PartCatalogue& parts() {
  static const auto c = vpp_world::loadPartCatalogue(VPP_CONFIG_DIR "/parts.yaml");
  return c;
}

geometry_msgs::Pose pose(const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = q.toRotationMatrix();
  t.translation() = p;
  return tf2::toMsg(t);
}

// Part `name` resting on its face of outward normal `normal`, at (x, y) on the table, turned `yaw`.
geometry_msgs::Pose partPose(const std::string& name, const Eigen::Vector3d& normal, double x, double y,
                             double yaw) {
  for (const auto& f : parts().find(name)->resting_faces)
    if (f.normal.dot(normal) > 0.999)
      return pose({x, y, kTableTop + f.origin_height + 0.001},
                  Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * f.orientation());
  ADD_FAILURE() << name << " rests on no face of normal " << normal.transpose();
  return {};
}

void spawn(vpp_msgs::SpawnCubes& s) {
  ASSERT_TRUE(ros::service::waitForService("sim/spawn_cubes", ros::Duration(60)));
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", s));
  ASSERT_TRUE(s.response.success) << s.response.message;
  ros::Duration(1.0).sleep();
}

std::map<std::string, Eigen::Isometry3d> truthByName() {
  std::vector<std::string> names;
  const auto poses = vpp_eval::groundTruthCubes(300, &names);
  std::map<std::string, Eigen::Isometry3d> out;
  for (size_t i = 0; i < poses.size(); ++i) out[names[i]] = poses[i];
  return out;
}

// The part lies on the same face as it was spawned on, its grasp (the box the task picks it
// by) over `target` within 1 cm, turned `yaw` within 5 deg (NaN: any yaw, a standing cylinder).
void expectPlaced(const std::string& name, const Eigen::Isometry3d& truth, const Eigen::Vector3d& normal,
                  const Eigen::Vector3d& target, double yaw) {
  const vpp_world::PartSpec& p = *parts().find(name);
  EXPECT_LT((truth.linear() * normal).z(), -0.99) << name << " lies on another face";
  const vpp_task::PartGraspBox g = vpp_task::partGraspBox(p, truth, kTableTop);
  ASSERT_TRUE(g.ok) << g.why;
  EXPECT_LT((g.face.centre().head<2>() - target.head<2>()).norm(), 0.01)
      << name << " at " << g.face.centre().transpose();
  if (std::isfinite(yaw)) {
    EXPECT_LT(std::abs(std::remainder(vpp_task::faceYaw(g.face.pose) - yaw, 2 * M_PI)), 5 * M_PI / 180);
  }
}

}  // namespace

// The first case: the L-bracket on its side, its upright leg the one to take.
TEST(Parts, AnLBracketLyingOnItsSideIsPickedAndPlaced) {
  vpp_msgs::SpawnCubes s;
  const Eigen::Vector3d side(0, -1, 0);
  s.request.poses = {partPose("l_bracket", side, 0.57, -0.04, 2.2)};
  s.request.parts = {"l_bracket"};
  spawn(s);
  vpp_msgs::PickPlaceGoal goal = goalAt("table_spot", 0.3);
  goal.object = "l_bracket";
  const auto r = sendAndWait(goal);
  ASSERT_TRUE(r);
  ASSERT_TRUE(r->success) << r->message;
  EXPECT_EQ(r->error_code, vpp_msgs::PickPlaceResult::SUCCEEDED);
  const auto truth = truthByName();
  ASSERT_TRUE(truth.count("l_bracket_0"));
  expectPlaced("l_bracket", truth.at("l_bracket_0"), side, scene().places.at("table_spot"), 0.3);
}

// A cylinder among a marked cube and a tagged cube, which no part matches: perception reports
// those two as unknown objects, the goal naming the cylinder moves it alone, and a goal naming a
// part not on the table is refused as nothing seen, the arm back at q_ob and nothing moved.
TEST(Parts, OnlyTheCylinderMovesAmongObjectsNoPartMatches) {
  vpp_msgs::SpawnCubes s;
  const Eigen::Vector3d upright(0, 0, -1);
  s.request.poses = {
      pose({0.61, 0.07, 0.176}, Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()))),
      pose({0.47, -0.09, 0.176}, Eigen::Quaterniond::Identity()),
      partPose("cylinder", upright, 0.53, -0.01, 0)};
  s.request.tagged = 1;
  s.request.parts = {"cylinder"};
  spawn(s);
  const auto before = truthByName();
  ASSERT_EQ(before.size(), 3u);

  vpp_msgs::PickPlaceGoal goal = goalAt("table_spot", -0.5);
  goal.object = "cylinder";
  const auto r = sendAndWait(goal);
  ASSERT_TRUE(r);
  ASSERT_TRUE(r->success) << r->message;
  const auto after = truthByName();
  for (const auto& [name, t] : before) {
    if (name.rfind("cylinder", 0) == 0) {
      expectPlaced("cylinder", after.at(name), upright, scene().places.at("table_spot"),
                   std::nan(""));  // any yaw
      continue;
    }
    EXPECT_LT((after.at(name).translation() - t.translation()).norm(), 0.002) << name << " was moved";
  }

  // From q_ob, where the task left the arm: the two cubes are objects of no known kind.
  vpp_msgs::DetectParts d;
  d.request.timeout = 5;
  ASSERT_TRUE(ros::service::call("perception/detect_parts", d));
  ASSERT_TRUE(d.response.success) << d.response.message;
  // Each cube is seen, as an object of no known kind.
  for (const auto& [name, t] : after) {
    if (name.rfind("cube", 0) != 0) continue;
    bool seen_unknown = false;
    for (const auto& o : d.response.detections.objects)
      seen_unknown |= o.kind.empty() && std::hypot(o.footprint_centre.x - t.translation().x(),
                                                   o.footprint_centre.y - t.translation().y()) < 0.02;
    EXPECT_TRUE(seen_unknown) << name << " not reported as an unknown object";
  }

  goal.object = "hex_prism";
  const auto refused = sendAndWait(goal);
  ASSERT_TRUE(refused);
  EXPECT_FALSE(refused->success);
  EXPECT_EQ(refused->error_code, vpp_msgs::PickPlaceResult::NO_OBJECT_SEEN) << refused->message;
  const auto last = truthByName();
  for (const auto& [name, t] : after)
    EXPECT_LT((last.at(name).translation() - t.translation()).norm(), 0.002) << name << " was moved";
  EXPECT_LT(maxDistanceFromObserve(armJoints()), 0.01);

  goal.object = "no_such_part";
  const auto invalid = sendAndWait(goal);
  ASSERT_TRUE(invalid);
  EXPECT_EQ(invalid->error_code, vpp_msgs::PickPlaceResult::INVALID_GOAL) << invalid->message;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_parts");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
