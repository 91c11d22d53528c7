// rostest of the whole system (task.test): the task picks the cube perception chooses
// and places it; the test alone reads the simulator's ground truth to judge where it went.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/ObjectPoses.h>
#include <vpp_msgs/PickPlaceAction.h>
#include <vpp_msgs/SpawnCubes.h>

#include <Eigen/Geometry>
#include <cmath>

#include "vpp_world/cube_model.h"
#include "vpp_world/scene_spec.h"

namespace {

using PickPlaceClient = actionlib::SimpleActionClient<vpp_msgs::PickPlaceAction>;

std::vector<Eigen::Isometry3d> truth() {
  const auto m = ros::topic::waitForMessage<vpp_msgs::ObjectPoses>("ground_truth/cubes", ros::Duration(10));
  std::vector<Eigen::Isometry3d> out;
  if (!m) return out;
  for (const auto& p : m->poses) {
    Eigen::Isometry3d t;
    tf2::fromMsg(p, t);
    out.push_back(t);
  }
  return out;
}

}  // namespace

// Spawns one cube at a random pose, asks for it at `region` with `yaw`, and checks with
// ground truth that it is there within 1 cm and 5 deg (the grasped face is the top one, so
// the placed cube's yaw is that of its top face's x axis).
void pickAndPlace(unsigned seed, const std::string& region, double yaw) {
  ASSERT_TRUE(ros::service::waitForService("sim/spawn_cubes", ros::Duration(60)));
  vpp_msgs::SpawnCubes spawn;
  spawn.request.count = 1;
  spawn.request.region = "table";
  spawn.request.seed = seed;
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
  ASSERT_EQ(spawn.response.poses.size(), 1u);
  ros::Duration(1.0).sleep();
  const auto now = truth();
  ASSERT_EQ(now.size(), 1u);
  Eigen::Vector3d spawned;
  tf2::fromMsg(spawn.response.poses[0].position, spawned);
  ASSERT_LT((now[0].translation() - spawned).norm(), 0.002)
      << "the spawned cube did not stay where it was put";
  PickPlaceClient client("pick_place", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(60)));
  vpp_msgs::PickPlaceGoal goal;
  goal.region = region;
  goal.yaw = yaw;
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(600)));
  const auto r = client.getResult();
  ASSERT_TRUE(r->success) << r->message;
  const auto scene = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");
  const auto cube = vpp_world::loadCubeSpec(std::string(VPP_CONFIG_DIR) + "/cube.yaml");
  const Eigen::Vector3d target = scene.places.at(region);
  const auto cubes = truth();
  ASSERT_EQ(cubes.size(), 1u);
  const double err = (cubes[0].translation() - target).norm();
  const Eigen::Vector3d x =
      (cubes[0] * vpp_world::faceFrame(cube, vpp_world::CubeFace::kPosZ)).linear().col(0);
  const double yaw_err = std::abs(std::remainder(std::atan2(x.y(), x.x()) - yaw, 2 * M_PI));
  std::printf(
      "%s: placed %.1f mm and %.2f deg from the target; cycle %.1f s simulated (perception %.2f, planning "
      "%.2f, execution %.2f, manipulation %.2f, servoing %.2f); IBVS %d iterations to %.2f px\n",
      region.c_str(), err * 1e3, yaw_err * 180 / M_PI, r->total_time, r->phase_time[0], r->phase_time[1],
      r->phase_time[2], r->phase_time[3], r->phase_time[4], r->ibvs_iterations, r->ibvs_final_rms_px);
  EXPECT_LT(err, 0.01);
  EXPECT_LT(yaw_err, 5 * M_PI / 180);
  EXPECT_LT(r->ibvs_final_rms_px, 0.5);
}

TEST(Task, ACubeAtARandomPoseIsPlacedOnTheTableSpot) { pickAndPlace(3, "table_spot", 0.3); }

TEST(Task, ACubeAtARandomPoseIsPlacedInTheBowl) { pickAndPlace(6, "bowl", -0.5); }

TEST(Task, ACubeAtARandomPoseIsPlacedOnTheShelf) { pickAndPlace(8, "shelf", 1.2); }

TEST(Task, AnUnknownTargetIsRefusedBeforeTheArmMoves) {
  PickPlaceClient client("pick_place", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(60)));
  vpp_msgs::PickPlaceGoal goal;
  goal.region = "garage";
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(60)));
  EXPECT_FALSE(client.getResult()->success);
  EXPECT_NE(client.getResult()->message.find("garage"), std::string::npos) << client.getResult()->message;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_task_node");
  ros::NodeHandle nh;  // keeps the node up between tests (it shuts down with its last handle)
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
