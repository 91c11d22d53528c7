// pick_place_demo: `make demo`'s driver and judge. Sends the task three goals (the cubes
// of the default scene into the bowl, onto the shelf and onto the table spot), then reads
// the simulator's ground truth, as evaluation code may (the task never does), and writes
// <out_dir>/summary.json: per goal the task's own verdict and phase times, and the
// placement error measured from ground truth, judged as the benchmark judges it.
//   params: ~out_dir, ~config_dir
#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/ObjectPoses.h>
#include <vpp_msgs/PickPlaceAction.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "vpp_eval/ground_truth.h"
#include "vpp_eval/placement_judge.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/json.h"
#include "vpp_world/scene_spec.h"

using vpp_world::jsonNumber;
using vpp_world::jsonString;

int main(int argc, char** argv) {
  ros::init(argc, argv, "pick_place_demo");
  ros::NodeHandle nh, pnh("~");
  std::string out_dir, config_dir;
  if (!pnh.getParam("out_dir", out_dir) || !pnh.getParam("config_dir", config_dir)) {
    ROS_FATAL("pick_place_demo: set ~out_dir and ~config_dir");
    return 1;
  }
  const auto scene = vpp_world::loadSceneSpec(config_dir + "/scene.yaml");
  const auto cube = vpp_world::loadCubeSpec(config_dir + "/cube.yaml");
  actionlib::SimpleActionClient<vpp_msgs::PickPlaceAction> task("pick_place", true);
  if (!task.waitForServer(ros::Duration(120))) {
    ROS_FATAL("pick_place_demo: no pick_place action server");
    return 1;
  }
  const std::vector<std::pair<std::string, double>> goals = {
      {"bowl", 0.5}, {"shelf", 0.0}, {"table_spot", 0.3}};
  std::vector<vpp_msgs::PickPlaceResult> results;
  const double start = ros::Time::now().toSec();
  for (const auto& [region, yaw] : goals) {
    vpp_msgs::PickPlaceGoal g;
    g.region = region;
    g.yaw = yaw;
    task.sendGoal(g);
    if (!task.waitForResult(ros::Duration(600))) {
      vpp_msgs::PickPlaceResult r;
      r.message = "no result in 600 s";
      results.push_back(r);
      continue;
    }
    results.push_back(*task.getResult());
    ROS_INFO("pick_place_demo: %s: %s (%s), %.1f s", region.c_str(),
             results.back().success ? "placed" : "failed", results.back().message.c_str(),
             results.back().total_time);
  }
  const double total = ros::Time::now().toSec() - start;
  const std::vector<Eigen::Isometry3d> cubes = vpp_eval::groundTruthCubes();
  std::ostringstream j;
  j << "{\n  \"goals\": [\n";
  int placed = 0;
  for (size_t k = 0; k < goals.size(); ++k) {
    const auto& r = results[k];
    const Eigen::Vector3d target = scene.places.at(goals[k].first);
    const auto judged = vpp_eval::judgePlacement(cubes, cube, target, goals[k].second);
    placed += r.success && vpp_eval::placed(judged);
    j << "    {\"region\": " << jsonString(goals[k].first) << ", \"yaw\": " << jsonNumber(goals[k].second)
      << ", \"task_success\": " << (r.success ? "true" : "false")
      << ", \"placed\": " << (vpp_eval::placed(judged) ? "true" : "false")
      << ", \"message\": " << jsonString(r.message)
      << ", \"place_err_mm\": " << jsonNumber(judged.err_m * 1e3)
      << ", \"yaw_err_deg\": " << jsonNumber(judged.yaw_err * 180 / M_PI)
      << ", \"total_s\": " << jsonNumber(r.total_time);
    const char* names[] = {"perception_s", "planning_s", "execution_s", "manipulation_s", "servoing_s"};
    for (size_t p = 0; p < r.phase_time.size() && p < 5; ++p)
      j << ", \"" << names[p] << "\": " << jsonNumber(r.phase_time[p]);
    j << ", \"ibvs_iterations\": " << r.ibvs_iterations
      << ", \"ibvs_final_rms_px\": " << jsonNumber(r.ibvs_final_rms_px) << "}"
      << (k + 1 < goals.size() ? "," : "") << "\n";
  }
  j << "  ],\n  \"placed\": " << placed << ", \"goals_sent\": " << goals.size()
    << ", \"simulated_s\": " << jsonNumber(total) << "\n}\n";
  std::ofstream(out_dir + "/summary.json") << j.str();
  ROS_INFO("pick_place_demo: %d of %zu cubes placed (1 cm, 5 deg, flat); %s/summary.json", placed,
           goals.size(), out_dir.c_str());
  return placed == static_cast<int>(goals.size()) ? 0 : 1;
}
