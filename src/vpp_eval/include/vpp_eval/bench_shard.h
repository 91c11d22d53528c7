// Evaluation only: what the benchmark nodes (bench_task, bench_chaos) share as one shard of
// a benchmark: its parameters, its goal regions, the wait for the cell it runs on.
#pragma once

#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>
#include <vpp_msgs/PickPlaceAction.h>

#include <string>
#include <vector>

#include "vpp_eval/csv.h"
#include "vpp_world/scene_spec.h"

namespace vpp_eval {

// Trials first, first + stride, ... (count of them) of the benchmark seeded `seed`.
struct ShardParams {
  std::string config_dir, out_csv;
  int seed = 1, first = 0, stride = 1, count = 0;
};

// ~config_dir, ~out_csv, ~seed, ~first >= 0, ~stride >= 1, ~count >= 0; false after a
// ROS_FATAL naming them.
inline bool readShardParams(ros::NodeHandle& pnh, const std::string& node, ShardParams* p) {
  if (!pnh.getParam("config_dir", p->config_dir) || !pnh.getParam("out_csv", p->out_csv) ||
      !pnh.getParam("seed", p->seed) || !pnh.getParam("first", p->first) ||
      !pnh.getParam("stride", p->stride) || !pnh.getParam("count", p->count) || p->stride < 1 ||
      p->count < 0 || p->first < 0) {
    ROS_FATAL("%s: set ~config_dir, ~out_csv, ~seed, ~first >= 0, ~stride >= 1, ~count >= 0", node.c_str());
    return false;
  }
  return true;
}

// ~regions: a comma-separated list of places of scene.yaml (default all three); false after
// a ROS_FATAL for an empty list or an unknown place.
inline bool readRegions(ros::NodeHandle& pnh, const vpp_world::SceneSpec& scene, const std::string& node,
                        std::vector<std::string>* regions) {
  std::string list;
  pnh.param<std::string>("regions", list, "table_spot,bowl,shelf");
  *regions = splitCommas(list);
  if (regions->empty()) {
    ROS_FATAL("%s: ~regions is empty", node.c_str());
    return false;
  }
  for (const auto& r : *regions)
    if (!scene.places.count(r)) {
      ROS_FATAL("%s: no place '%s' in scene.yaml", node.c_str(), r.c_str());
      return false;
    }
  return true;
}

// The simulator's sim/spawn_cubes and the task's action, each waited for up to 120 s; false
// after a ROS_FATAL.
template <class TaskClient>
bool awaitCell(TaskClient& task, const std::string& node) {
  if (!ros::service::waitForService("sim/spawn_cubes", ros::Duration(120)) ||
      !task.waitForServer(ros::Duration(120))) {
    ROS_FATAL("%s: the simulator or the task is not up", node.c_str());
    return false;
  }
  return true;
}

// The result of `goal`, sent to `task` and waited for up to `timeout_s` (wall); when none comes
// the goal is canceled and the result's message says so. `error_code`: the result's, -1 then.
inline vpp_msgs::PickPlaceResult resultOf(actionlib::SimpleActionClient<vpp_msgs::PickPlaceAction>& task,
                                          const vpp_msgs::PickPlaceGoal& goal, double timeout_s,
                                          int* error_code) {
  task.sendGoal(goal);
  vpp_msgs::PickPlaceResult r;
  *error_code = -1;
  if (task.waitForResult(ros::Duration(timeout_s))) {
    r = *task.getResult();
    *error_code = r.error_code;
  } else {
    task.cancelGoal();
    r.message = "no result in " + std::to_string(static_cast<int>(timeout_s)) + " s";
  }
  return r;
}

}  // namespace vpp_eval
