// Helpers of the whole-system rostests (test_task_node, test_faults, test_params): goals
// sent to the task, cubes spawned, the arm's joints; ground truth is read by tests only.
#pragma once

#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <vpp_msgs/PickPlaceAction.h>
#include <vpp_msgs/SpawnCubes.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "vpp_task/ground_truth.h"
#include "vpp_world/robot_limits.h"
#include "vpp_world/yaml_reader.h"

namespace vpp_test {

using PickPlaceClient = actionlib::SimpleActionClient<vpp_msgs::PickPlaceAction>;
using FeedbackCallback = std::function<void(const vpp_msgs::PickPlaceFeedback&)>;

inline std::vector<Eigen::Isometry3d> truth() { return vpp_task_eval::groundTruthCubes(); }

// The arm's joint positions, from the simulator's joint states.
inline std::vector<double> armJoints() {
  const auto m = ros::topic::waitForMessage<sensor_msgs::JointState>("joint_states", ros::Duration(300));
  std::vector<double> q;
  if (!m) return q;
  for (const auto& name : vpp_world::armJointNames())
    for (size_t k = 0; k < m->name.size(); ++k)
      if (m->name[k] == name) q.push_back(m->position[k]);
  return q;
}

inline double maxDistanceFromObserve(const std::vector<double>& q) {
  const auto q_ob = vpp_world::YamlReader(std::string(VPP_CONFIG_DIR) + "/task.yaml").numbers("q_observe", 7);
  double d = 0;
  for (size_t i = 0; i < q.size() && i < q_ob.size(); ++i) d = std::max(d, std::abs(q[i] - q_ob[i]));
  return q.size() == 7 ? d : 1e9;
}

// Sends a goal and waits for its result; `on_feedback` sees every feedback message.
inline vpp_msgs::PickPlaceResultConstPtr sendAndWait(const vpp_msgs::PickPlaceGoal& goal,
                                                     const FeedbackCallback& on_feedback = {}) {
  PickPlaceClient client("pick_place", true);
  EXPECT_TRUE(client.waitForServer(ros::Duration(60)));
  client.sendGoal(goal, PickPlaceClient::SimpleDoneCallback(), PickPlaceClient::SimpleActiveCallback(),
                  [&](const vpp_msgs::PickPlaceFeedbackConstPtr& f) {
                    if (on_feedback) on_feedback(*f);
                  });
  EXPECT_TRUE(client.waitForResult(ros::Duration(600)));
  return client.getResult();
}

inline void spawnRandom(int count, unsigned seed) {
  ASSERT_TRUE(ros::service::waitForService("sim/spawn_cubes", ros::Duration(60)));
  vpp_msgs::SpawnCubes spawn;
  spawn.request.count = count;
  spawn.request.region = "table";
  spawn.request.seed = seed;
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
  ros::Duration(0.5).sleep();
}

}  // namespace vpp_test
