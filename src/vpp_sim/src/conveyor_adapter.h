// sim_node's conveyor interface: the belt's encoder (conveyor/joint_states, one joint, m and
// m/s), its start and stop (conveyor/run, std_srvs/SetBool) and its ground truth
// (ground_truth/conveyor). Ticked by the simulation loop under its lock.
#pragma once

#include <ros/ros.h>
#include <std_srvs/SetBool.h>

#include <mutex>

#include "vpp_sim/simulator.h"

namespace vpp_sim_node {

class ConveyorAdapter {
 public:
  // `running`: the belt's state at start and after every reset.
  ConveyorAdapter(ros::NodeHandle& nh, vpp_sim::Simulator* sim, std::mutex* sim_mutex, bool running,
                  double truth_rate);
  void tick(double t);  // after a step, the lock held
  void afterReset();    // the lock held

 private:
  bool onRun(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res);
  vpp_sim::Simulator& sim_;
  std::mutex& mutex_;
  bool running_at_start_;
  double encoder_period_, truth_period_, next_encoder_ = 0, next_truth_ = 0;
  ros::Publisher encoder_pub_, truth_pub_;
  ros::ServiceServer run_srv_;
};

}  // namespace vpp_sim_node
