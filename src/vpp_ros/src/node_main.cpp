#include "vpp_ros/node_main.h"

#include <ros/ros.h>

#include <exception>

namespace vpp_ros {

int runNode(int argc, char** argv, const NodeMain& node, const NodeFactory& make) {
  ros::init(argc, argv, node.name);
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(node.threads);
  if (node.spin_while_starting) spinner.start();
  StartedNode started;
  try {
    ParamReader params(pnh, node.name, node.params);
    started = make(nh, pnh, params);
    params.warnUnknown();
  } catch (const std::exception& e) {
    ROS_FATAL("%s: cannot start: %s", node.name.c_str(), e.what());
    return 1;
  }
  if (!node.spin_while_starting) spinner.start();
  if (started.run) {
    started.run();
  } else {
    ros::waitForShutdown();
  }
  return 0;
}

}  // namespace vpp_ros
