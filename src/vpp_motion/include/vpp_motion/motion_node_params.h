// motion_node's private parameters, declared once (README table generated from here).
#pragma once

#include <vector>

#include "vpp_motion/planner_names.h"
#include "vpp_ros/param_spec.h"

namespace vpp_motion {

inline std::vector<vpp_ros::ParamSpec> motionNodeParams() {
  using namespace vpp_ros::param;
  return join(
      {robotFiles("joint limits, links, collision shapes", "scene.yaml, sim.yaml's workspace box"),
       {
           choice("planner", "rrtconnect", plannerNames(), "planner of requests that name none"),
           flag("conveyor", false, "scene.yaml's conveyor (its belt, legs and tray) is in the scene"),
           number("timeout", 1.0, 0.001, 60, "s", "planning time limit of requests that give none"),
           number("margin", 0.02, 0, 0.2, "m",
                  "clearance of every planned configuration from obstacles and the robot"),
           number("acceleration", 8.0, 0.01, 10, "rad/s^2",
                  "joint acceleration limit of the timed trajectories (KUKA publishes none for the iiwa 14; "
                  "8 is 20 % "
                  "under the simulator's safety limit of 10, docs/results.md)"),
           number("velocity_margin", 0.97, 0.1, 1, "",
                  "of the URDF's velocity limits every trajectory is timed at: the simulated arm tracks its "
                  "setpoint's speed within 0.2 % (make bench-chaos measures it); a real controller's margin"),
           integer("baseline_prm_nodes", 2000, 10, 100000, "", "roadmap size N of the 2018 PRM replica"),
           integer("baseline_prm_neighbours", 50, 1, 1000, "", "neighbours K each roadmap node is joined to"),
           text("roadmap_dir", "", "where the replica's roadmap is cached (empty: not saved)"),
       }});
}

}  // namespace vpp_motion
