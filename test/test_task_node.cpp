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

TEST(Task, OneCubeAtARandomPoseIsPlacedInTheBowlWithin1cm) {
  ros::NodeHandle nh;
  ASSERT_TRUE(ros::service::waitForService("sim/spawn_cubes", ros::Duration(60)));
  vpp_msgs::SpawnCubes spawn;
  spawn.request.count = 1;
  spawn.request.region = "table";
  spawn.request.seed = 3;
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
  PickPlaceClient client("pick_place", true);
  ASSERT_TRUE(client.waitForServer(ros::Duration(60)));
  vpp_msgs::PickPlaceGoal goal;
  goal.region = "table_spot";
  goal.yaw = 0.3;
  client.sendGoal(goal);
  ASSERT_TRUE(client.waitForResult(ros::Duration(600)));
  const auto r = client.getResult();
  std::printf("result: %s, %s, total %.1f s, IBVS %d iterations, %.2f px\n",
              r->success ? "success" : "failure", r->message.c_str(), r->total_time, r->ibvs_iterations,
              r->ibvs_final_rms_px);
  ASSERT_TRUE(r->success) << r->message;
  const auto scene = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");
  const Eigen::Vector3d target = scene.places.at("table_spot");
  double best = 1e9;
  for (const auto& c : truth()) best = std::min(best, (c.translation() - target).norm());
  EXPECT_LT(best, 0.01);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_task_node");
  return RUN_ALL_TESTS();
}
