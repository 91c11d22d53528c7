// The main() the project's nodes share: ros::init, the node's declared private parameters,
// the node built by a factory, callback threads until shutdown. A factory that throws
// (a missing required parameter, an unreadable config) stops the node with one ROS_FATAL
// line, "<name>: cannot start: <why>", and exit status 1.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "vpp_ros/param_reader.h"

namespace vpp_ros {

struct NodeMain {
  std::string name;               // ros::init's name and the log lines' ("vpp_motion")
  std::vector<ParamSpec> params;  // the node's declarations
  int threads = 2;                // callback threads
  // The factory waits for messages (so callbacks must already run while it builds the node).
  bool spin_while_starting = false;
};

// What a factory returns: the node, kept alive until main() returns, and the loop main()
// runs once it is built (empty: wait for shutdown).
struct StartedNode {
  std::shared_ptr<void> node;
  std::function<void()> run;
};

using NodeFactory =
    std::function<StartedNode(ros::NodeHandle& nh, ros::NodeHandle& pnh, ParamReader& params)>;

int runNode(int argc, char** argv, const NodeMain& node, const NodeFactory& make);

}  // namespace vpp_ros
