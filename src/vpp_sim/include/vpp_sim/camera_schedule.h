// Which of the wrist camera's due frames the simulator renders (ROS-free). Rendering costs
// far more wall time than physics, so frames are made only for someone: every due frame
// while a streaming subscriber is connected (one that never sent a frame demand: rviz, a
// bag, an image viewer), else only those an active demand asks for (stamped at or after its
// not_before). Subscribers and demands are named by their node (ROS caller id).
#pragma once

#include <map>
#include <string>

namespace vpp_sim {

class CameraSchedule {
 public:
  void subscriberConnected(const std::string& node);
  void subscriberDisconnected(const std::string& node);
  // A node's demand replaces its previous one.
  void demand(const std::string& node, bool active, double not_before);

  // Whether the frame due at simulated time t is rendered.
  bool wants(double t) const;
  // Whether a subscriber takes every frame.
  bool streaming() const;

 private:
  struct Demand {
    bool active = false;
    double not_before = 0;
  };
  std::map<std::string, int> subscribers_;  // node -> open connections
  std::map<std::string, Demand> demands_;   // node -> its last demand
};

}  // namespace vpp_sim
