// Evaluation only (make demo, make bench-task, rostests): the simulator's ground-truth
// cube poses. The task never includes this.
#pragma once

#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/ObjectPoses.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace vpp_eval {

// The active cubes' poses in world from the next ground_truth/cubes message; empty when
// none arrives. The timeout is in simulated seconds (ros::Time): the idle simulator runs
// about 13x real time, so 10 s was under a second of wall time on a loaded machine.
// With `names`, their body names beside them (cube_<pool slot>).
inline std::vector<Eigen::Isometry3d> groundTruthCubes(double timeout = 300,
                                                       std::vector<std::string>* names = nullptr) {
  std::vector<Eigen::Isometry3d> out;
  if (names) names->clear();
  const auto m =
      ros::topic::waitForMessage<vpp_msgs::ObjectPoses>("ground_truth/cubes", ros::Duration(timeout));
  if (!m) return out;
  for (size_t i = 0; i < m->poses.size(); ++i) {
    Eigen::Isometry3d t;
    tf2::fromMsg(m->poses[i], t);
    out.push_back(t);
    if (names) names->push_back(i < m->names.size() ? m->names[i] : "");
  }
  return out;
}

}  // namespace vpp_eval
