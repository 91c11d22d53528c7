// Helpers of the whole-system rostests (test_task_node, test_faults, test_params): goals
// sent to the task, cubes spawned, the arm's joints; ground truth is read by tests only.
#pragma once

#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/PickPlaceAction.h>
#include <vpp_msgs/SpawnCubes.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "vpp_eval/ground_truth.h"
#include "vpp_eval/node_pid.h"
#include "vpp_eval/placement_judge.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/robot_limits.h"
#include "vpp_world/scene_spec.h"
#include "vpp_world/task_config.h"

namespace vpp_test {

using PickPlaceClient = actionlib::SimpleActionClient<vpp_msgs::PickPlaceAction>;
using FeedbackCallback = std::function<void(const vpp_msgs::PickPlaceFeedback&)>;

using vpp_eval::nodePid;

inline std::vector<Eigen::Isometry3d> truth() { return vpp_eval::groundTruthCubes(); }

// The configs the system runs on (config/), read once.
inline const vpp_world::SceneSpec& scene() {
  static const auto s = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");
  return s;
}
inline const vpp_world::CubeSpec& cube() {
  static const auto c = vpp_world::loadCubeSpec(std::string(VPP_CONFIG_DIR) + "/cube.yaml");
  return c;
}

// A goal to a place of scene.yaml, the placed cube's top face turned `yaw`.
inline vpp_msgs::PickPlaceGoal goalAt(const std::string& region, double yaw) {
  vpp_msgs::PickPlaceGoal g;
  g.region = region;
  g.yaw = yaw;
  return g;
}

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

// The arm is where `before` (armJoints()) saw it, within 1 mrad a joint.
inline void expectArmUnmoved(const std::vector<double>& before) {
  const auto after = armJoints();
  ASSERT_EQ(before.size(), after.size());
  for (size_t i = 0; i < before.size(); ++i) EXPECT_NEAR(before[i], after[i], 1e-3) << "the arm did not move";
}

inline double maxDistanceFromObserve(const std::vector<double>& q) {
  const auto q_ob = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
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
  spawn.request.rng_seed = seed;
  ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn));
  ASSERT_TRUE(spawn.response.success) << spawn.response.message;
  ros::Duration(0.5).sleep();
}

// Spawns `count` random cubes (seed `seed`) and clears them with one all_cubes goal into a
// row on the shelf, 7 cm apart along -y; checks with ground truth that every slot holds a
// cube, flat and turned as asked, and returns the result.
inline vpp_msgs::PickPlaceResultConstPtr clearIntoShelfRow(int count, unsigned seed) {
  spawnRandom(count, seed);
  vpp_msgs::PickPlaceGoal goal;
  goal.region = "shelf";
  goal.yaw = 0.5;
  goal.all_cubes = true;
  goal.row_step.y = -0.07;
  const auto r = sendAndWait(goal);
  EXPECT_TRUE(r);
  if (!r) return r;
  EXPECT_TRUE(r->success) << r->message;
  EXPECT_EQ(r->cubes_placed, count);
  const auto scene = vpp_world::loadSceneSpec(std::string(VPP_CONFIG_DIR) + "/scene.yaml");
  const auto cube = vpp_world::loadCubeSpec(std::string(VPP_CONFIG_DIR) + "/cube.yaml");
  const auto cubes = truth();
  EXPECT_EQ(cubes.size(), static_cast<size_t>(count));
  for (int k = 0; k < count; ++k) {
    const Eigen::Vector3d slot = scene.places.at("shelf") + Eigen::Vector3d(0, -0.07 * k, 0);
    const auto judged = vpp_eval::judgePlacement(cubes, cube, slot, goal.yaw);
    EXPECT_TRUE(vpp_eval::placed(judged))
        << "slot " << k << ": " << judged.err_m * 1e3 << " mm, " << judged.yaw_err * 180 / M_PI << " deg";
  }
  return r;
}

// Spawns one cube at a random pose, asks for it at `region` with `yaw`, and checks with
// ground truth that it is placed (vpp_eval::placed; the grasped face is the top one,
// so the placed cube's yaw is that of its top face's x axis).
inline void pickAndPlace(unsigned seed, const std::string& region, double yaw) {
  ASSERT_TRUE(ros::service::waitForService("sim/spawn_cubes", ros::Duration(60)));
  vpp_msgs::SpawnCubes spawn;
  spawn.request.count = 1;
  spawn.request.region = "table";
  spawn.request.rng_seed = seed;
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
  const auto judged = vpp_eval::judgePlacement(cubes, cube, target, yaw);
  const double err = judged.err_m, yaw_err = judged.yaw_err;
  std::printf(
      "%s: placed %.1f mm and %.2f deg from the target; cycle %.1f s simulated (perception %.2f, planning "
      "%.2f, execution %.2f, manipulation %.2f, servoing %.2f); IBVS %d iterations to %.2f px\n",
      region.c_str(), err * 1e3, yaw_err * 180 / M_PI, r->total_time, r->phase_time[0], r->phase_time[1],
      r->phase_time[2], r->phase_time[3], r->phase_time[4], r->ibvs_iterations, r->ibvs_final_rms_px);
  EXPECT_TRUE(vpp_eval::placed(judged))
      << err * 1e3 << " mm, " << yaw_err * 180 / M_PI << " deg" << (judged.upright ? "" : ", not flat");
  EXPECT_LT(r->ibvs_final_rms_px, 0.5);
  EXPECT_GE(r->verified_err, 0) << "the task looked at the target";
  EXPECT_LT(r->verified_err, 0.01);
}

}  // namespace vpp_test
