// rostest of the whole system (task.test): the task picks the cube perception chooses
// and places it; the test alone reads the simulator's ground truth to judge where it went.
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/ObjectPoses.h>
#include <vpp_msgs/PickPlaceAction.h>
#include <vpp_msgs/SpawnCubes.h>

#include <Eigen/Geometry>
#include <cmath>

#include "vpp_task/ground_truth.h"
#include "vpp_task/placement_judge.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/robot_limits.h"
#include "vpp_world/scene_spec.h"
#include "vpp_world/yaml_reader.h"

namespace {

using PickPlaceClient = actionlib::SimpleActionClient<vpp_msgs::PickPlaceAction>;

std::vector<Eigen::Isometry3d> truth() { return vpp_task_eval::groundTruthCubes(); }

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
  // The top face's yaw: the grasped face stays on top.
  const auto judged = vpp_task_eval::judgePlacement(cubes, cube, target, yaw);
  const double err = judged.err_m, yaw_err = judged.yaw_err;
  EXPECT_TRUE(judged.upright);
  std::printf(
      "%s: placed %.1f mm and %.2f deg from the target; cycle %.1f s simulated (perception %.2f, planning "
      "%.2f, execution %.2f, manipulation %.2f, servoing %.2f); IBVS %d iterations to %.2f px\n",
      region.c_str(), err * 1e3, yaw_err * 180 / M_PI, r->total_time, r->phase_time[0], r->phase_time[1],
      r->phase_time[2], r->phase_time[3], r->phase_time[4], r->ibvs_iterations, r->ibvs_final_rms_px);
  EXPECT_LT(err, 0.01);
  EXPECT_LT(yaw_err, 5 * M_PI / 180);
  EXPECT_LT(r->ibvs_final_rms_px, 0.5);
  EXPECT_GE(r->verified_err, 0) << "the task looked at the target";
  EXPECT_LT(r->verified_err, 0.01);
}

TEST(Task, ACubeAtARandomPoseIsPlacedOnTheTableSpot) { pickAndPlace(3, "table_spot", 0.3); }

TEST(Task, ACubeAtARandomPoseIsPlacedInTheBowl) { pickAndPlace(6, "bowl", -0.5); }

TEST(Task, ACubeAtARandomPoseIsPlacedOnTheShelf) { pickAndPlace(8, "shelf", 1.2); }

// The arm's joint positions, from the simulator's joint states.
std::vector<double> armJoints() {
  const auto m = ros::topic::waitForMessage<sensor_msgs::JointState>("joint_states", ros::Duration(300));
  std::vector<double> q;
  if (!m) return q;
  for (const auto& name : vpp_world::armJointNames())
    for (size_t k = 0; k < m->name.size(); ++k)
      if (m->name[k] == name) q.push_back(m->position[k]);
  return q;
}

double maxDistanceFromObserve(const std::vector<double>& q) {
  const auto q_ob = vpp_world::YamlReader(std::string(VPP_CONFIG_DIR) + "/task.yaml").numbers("q_observe", 7);
  double d = 0;
  for (size_t i = 0; i < q.size() && i < q_ob.size(); ++i) d = std::max(d, std::abs(q[i] - q_ob[i]));
  return q.size() == 7 ? d : 1e9;
}

vpp_msgs::PickPlaceResultConstPtr sendAndWait(const vpp_msgs::PickPlaceGoal& goal) {
  PickPlaceClient client("pick_place", true);
  EXPECT_TRUE(client.waitForServer(ros::Duration(60)));
  client.sendGoal(goal);
  EXPECT_TRUE(client.waitForResult(ros::Duration(600)));
  return client.getResult();
}

void spawnRandom(int count, unsigned seed) {
  ASSERT_TRUE(ros::service::waitForService("sim/spawn_cubes", ros::Duration(60)));
  vpp_msgs::SpawnCubes spawn;
  spawn.request.count = count;
  spawn.request.region = "table";
  spawn.request.seed = seed;
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
  ros::Duration(0.5).sleep();
}

TEST(Task, ThreeCubesAreAllPlaced) {
  spawnRandom(3, 21);
  const std::vector<std::pair<std::string, double>> goals = {
      {"bowl", 0.4}, {"shelf", -0.3}, {"table_spot", 1.0}};
  for (const auto& [region, yaw] : goals) {
    vpp_msgs::PickPlaceGoal goal;
    goal.region = region;
    goal.yaw = yaw;
    const auto r = sendAndWait(goal);
    ASSERT_TRUE(r && r->success) << region << ": " << (r ? r->message : "no result");
  }
  const auto scene = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");
  const auto cubes = truth();
  ASSERT_EQ(cubes.size(), 3u);
  for (const auto& [region, yaw] : goals) {
    double nearest = 1e9;
    for (const auto& c : cubes)
      nearest = std::min(nearest, (c.translation() - scene.places.at(region)).norm());
    EXPECT_LT(nearest, 0.01) << region;
  }
}

TEST(Task, ATargetOutOfReachIsRefusedAndTheArmWaitsAtTheObservePose) {
  spawnRandom(1, 31);
  vpp_msgs::PickPlaceGoal goal;
  goal.use_target = true;
  goal.target.x = 1.6;  // beyond the iiwa 14's 0.82 m reach from joint 2
  goal.target.y = 0.0;
  goal.target.z = 0.3;
  const auto before = truth();
  const auto r = sendAndWait(goal);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->success);
  EXPECT_NE(r->message.find("out of reach"), std::string::npos) << r->message;
  EXPECT_LT(maxDistanceFromObserve(armJoints()), 0.01) << "the arm is back at q_ob";
  const auto after = truth();
  ASSERT_EQ(before.size(), 1u);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_LT((after[0].translation() - before[0].translation()).norm(), 0.002) << "the cube was not touched";
}

TEST(Task, WithTheCameraCoveredTheTaskSeesNoCubeAndDoesNotMoveBlindly) {
  spawnRandom(1, 41);
  std_srvs::SetBool cover;
  cover.request.data = true;
  ASSERT_TRUE(ros::service::call("sim/cover_camera", cover));
  vpp_msgs::PickPlaceGoal goal;
  goal.region = "bowl";
  const auto before = truth();
  const auto r = sendAndWait(goal);
  cover.request.data = false;
  ASSERT_TRUE(ros::service::call("sim/cover_camera", cover));
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->success);
  EXPECT_NE(r->message.find("no cube seen"), std::string::npos) << r->message;
  EXPECT_LT(maxDistanceFromObserve(armJoints()), 0.01) << "the arm went to q_ob to look, and no further";
  const auto after = truth();
  ASSERT_EQ(after.size(), 1u);
  EXPECT_LT((after[0].translation() - before[0].translation()).norm(), 0.002) << "the cube was not touched";
}

TEST(Task, AnUnknownRegionANaNTargetAndANaNYawAreRefusedBeforeTheArmMoves) {
  PickPlaceClient client("pick_place", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(60)));
  vpp_msgs::PickPlaceGoal goal;
  goal.region = "garage";
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(60)));
  EXPECT_FALSE(client.getResult()->success);
  EXPECT_NE(client.getResult()->message.find("garage"), std::string::npos) << client.getResult()->message;
  const auto before = armJoints();
  vpp_msgs::PickPlaceGoal nan_target;
  nan_target.use_target = true;
  nan_target.target.x = std::nan("");
  const auto r = sendAndWait(nan_target);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->success);
  EXPECT_NE(r->message.find("NaN"), std::string::npos) << r->message;
  vpp_msgs::PickPlaceGoal nan_yaw;
  nan_yaw.region = "bowl";
  nan_yaw.yaw = std::nan("");
  const auto r2 = sendAndWait(nan_yaw);
  ASSERT_TRUE(r2);
  EXPECT_FALSE(r2->success);
  EXPECT_NE(r2->message.find("yaw"), std::string::npos) << r2->message;
  const auto after = armJoints();
  ASSERT_EQ(before.size(), after.size());
  for (size_t i = 0; i < before.size(); ++i) EXPECT_NEAR(before[i], after[i], 1e-3) << "the arm did not move";
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_task_node");
  ros::NodeHandle nh;  // keeps the node up between tests (it shuts down with its last handle)
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
