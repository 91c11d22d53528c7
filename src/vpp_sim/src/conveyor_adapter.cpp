#include "conveyor_adapter.h"

#include <sensor_msgs/JointState.h>
#include <vpp_msgs/ConveyorTruth.h>

#include <algorithm>

#include "vpp_sim/mjcf_builder.h"

namespace vpp_sim_node {

ConveyorAdapter::ConveyorAdapter(ros::NodeHandle& nh, vpp_sim::Simulator* sim, std::mutex* sim_mutex,
                                 bool running, double truth_rate)
    : sim_(*sim),
      mutex_(*sim_mutex),
      running_at_start_(running),
      encoder_period_(1.0 / sim->scene().scene.conveyor.encoder_rate),
      truth_period_(1.0 / truth_rate) {
  encoder_pub_ = nh.advertise<sensor_msgs::JointState>("conveyor/joint_states", 10);
  truth_pub_ = nh.advertise<vpp_msgs::ConveyorTruth>("ground_truth/conveyor", 10);
  run_srv_ = nh.advertiseService("conveyor/run", &ConveyorAdapter::onRun, this);
  sim_.runConveyor(running);
}

void ConveyorAdapter::afterReset() { sim_.runConveyor(running_at_start_); }

void ConveyorAdapter::tick(double t) {
  if (t + 1e-9 >= next_encoder_) {
    next_encoder_ = std::max(next_encoder_ + encoder_period_, t);
    sensor_msgs::JointState js;
    js.header.stamp = ros::Time(t);
    js.name = {vpp_sim::kConveyorJoint};
    js.position = {sim_.conveyor().position()};
    js.velocity = {sim_.conveyor().velocity()};
    encoder_pub_.publish(js);
  }
  if (t + 1e-9 >= next_truth_) {
    next_truth_ = std::max(next_truth_ + truth_period_, t);
    const vpp_sim::ConveyorCounts& c = sim_.conveyorCounts();
    vpp_msgs::ConveyorTruth m;
    m.header.stamp = ros::Time(t);
    m.header.frame_id = "world";
    m.running = sim_.conveyor().running();
    m.set_speed = sim_.conveyor().setSpeed();
    m.travel = sim_.conveyor().position();
    m.speed = sim_.conveyor().velocity();
    m.feeding = sim_.feeding();
    m.fed = c.fed;
    m.in_tray = c.in_tray;
    m.feed_skipped = c.feed_skipped;
    m.last_in_tray = c.last_in_tray;
    truth_pub_.publish(m);
  }
}

bool ConveyorAdapter::onRun(std_srvs::SetBool::Request& req, std_srvs::SetBool::Response& res) {
  std::lock_guard<std::mutex> lock(mutex_);
  sim_.runConveyor(req.data);
  res.success = true;
  res.message = req.data ? "conveyor started" : "conveyor stopping";
  ROS_INFO("vpp_sim: %s at %.3f s simulated (travel %.3f m)", res.message.c_str(), sim_.time(),
           sim_.conveyor().position());
  return true;
}

}  // namespace vpp_sim_node
