// rostest (conveyor.test): from_conveyor goals on the belt at 0.15 m/s. Ground truth (the cubes'
// poses, the robot's scene contacts) is read by the test only.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/SceneContacts.h>
#include <vpp_msgs/SpawnCubes.h>

#include <Eigen/Geometry>
#include <atomic>
#include <thread>

#include "task_test_util.h"

using namespace vpp_test;

namespace {

const vpp_world::ConveyorSpec& belt() {
  static const auto s = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml", true);
  return s.conveyor;
}

// One cube on the belt's centre line, `s` m from its upstream end, turned `yaw`.
void putOnBelt(double s, double yaw) {
  ASSERT_TRUE(ros::service::waitForService("sim/spawn_cubes", ros::Duration(60)));
  vpp_msgs::SpawnCubes spawn;
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = belt().surfacePoint(s, 0, 0.025 + 0.0005);
  p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  spawn.request.poses.push_back(tf2::toMsg(p));
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
}

uint64_t sceneContacts(std::string* last = nullptr) {
  const auto m =
      ros::topic::waitForMessage<vpp_msgs::SceneContacts>("ground_truth/scene_contacts", ros::Duration(30));
  if (m && last) *last = m->last;
  return m ? m->count : 0;
}

vpp_msgs::PickPlaceGoal oneFromBelt() {
  vpp_msgs::PickPlaceGoal g;
  g.from_conveyor = true;
  g.count = 1;
  g.use_target = true;
  g.target.x = 0.45, g.target.y = -0.05, g.target.z = 0.175;
  g.yaw = 0.3;
  return g;
}

void expectPlaced(const vpp_msgs::PickPlaceGoal& g) {
  const auto cubes = truth();
  const auto judged =
      vpp_eval::judgePlacement(cubes, cube(), Eigen::Vector3d(g.target.x, g.target.y, g.target.z), g.yaw);
  EXPECT_TRUE(vpp_eval::placed(judged))
      << judged.err_m * 1e3 << " mm, " << judged.yaw_err * 180 / M_PI << " deg";
}

// Where the arm works the belt carries the cube at its speed: the arm meets it, servoes on it
// on the move and places it.
TEST(Conveyor, ACubeOnTheMovingBeltIsPickedAndPlaced) {
  const uint64_t contacts = sceneContacts();
  putOnBelt(0.20, 0.6);
  const auto g = oneFromBelt();
  const auto r = sendAndWait(g);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->success) << r->message;
  EXPECT_EQ(r->cubes_placed, 1);
  ASSERT_FALSE(r->cube_outcomes.empty());
  EXPECT_EQ(r->cube_outcomes.back(), vpp_msgs::PickPlaceResult::SUCCEEDED);
  expectPlaced(g);
  std::string last;
  EXPECT_EQ(sceneContacts(&last), contacts) << "the robot touched the belt or a fixture: " << last;
}

// A cube that comes into view too late to meet before the window's end (put on the belt once
// the arm watches, where the camera sees it last) is let go and reported (LET_GO), never
// chased: no grasp is tried.
TEST(Conveyor, ACubeTooLateToReachIsLetGoAndReported) {
  std::atomic<bool> put{false};
  std::thread putter;
  const auto r = sendAndWait(oneFromBelt(), [&](const vpp_msgs::PickPlaceFeedback& f) {
    if (f.state == "detect" && !put.exchange(true)) putter = std::thread([] { putOnBelt(0.64, 0.0); });
  });
  if (putter.joinable()) putter.join();
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->success);
  EXPECT_EQ(r->error_code, vpp_msgs::PickPlaceResult::NO_OBJECT_SEEN) << r->message;
  ASSERT_EQ(r->cube_outcomes.size(), 1u);
  EXPECT_EQ(r->cube_outcomes[0], vpp_msgs::PickPlaceResult::LET_GO);
  EXPECT_NE(r->cube_messages[0].find("too late"), std::string::npos) << r->cube_messages[0];
  EXPECT_EQ(r->pick_attempts, 0);
}

// The belt stops while the arm descends on the cube: the encoder shows it, the cube is still
// taken and placed.
TEST(Conveyor, TheBeltStoppedMidDescentAndTheCubeStillTaken) {
  putOnBelt(0.20, -0.4);
  std::atomic<bool> stopped{false};
  ros::NodeHandle nh;
  ros::ServiceClient run = nh.serviceClient<std_srvs::SetBool>("conveyor/run");
  ASSERT_TRUE(run.waitForExistence(ros::Duration(30)));
  std::thread stopper;
  const auto g = oneFromBelt();
  const auto r = sendAndWait(g, [&](const vpp_msgs::PickPlaceFeedback& f) {
    if (f.state == "servo" && !stopped.exchange(true))
      stopper = std::thread([&] {
        // About the middle of the descent: the alignment takes some 0.3 s, the descent 0.8 s.
        ros::Duration(0.8).sleep();
        std_srvs::SetBool stop;
        stop.request.data = false;
        EXPECT_TRUE(run.call(stop));
      });
  });
  if (stopper.joinable()) stopper.join();
  std_srvs::SetBool start;
  start.request.data = true;
  run.call(start);
  ASSERT_TRUE(r);
  EXPECT_TRUE(stopped);
  EXPECT_TRUE(r->success) << r->message;
  expectPlaced(g);
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_conveyor_task");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
