// The robot's contacts with the scene, for evaluation's "no collision" (bench-task counts
// them; the task never sees them): a robot geom touching a fixture or the floor, a robot
// geom other than a finger touching a cube, and a held cube (one touching both fingers)
// touching another cube. Each pair of bodies counts once each time it starts touching. A
// held cube touching a surface is a put-down or a pick, not counted; stacking goals put a
// held cube on another on purpose.
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace vpp_sim {

class SceneContactMonitor {
 public:
  // `robot_body`: any body of the robot (its tree is the robot); `fingers`: the two finger
  // bodies; `cube_bodies`: every cube's body.
  SceneContactMonitor(const mjModel* m, int robot_body, const std::vector<int>& fingers,
                      const std::vector<int>& cube_bodies);
  // After a step: the contacts of `d` against the last step's.
  void update(const mjModel* m, const mjData* d);
  int64_t count() const { return count_; }
  const std::string& last() const { return last_; }  // "body vs body at t s" of the last new one

 private:
  enum class Kind { kWorld, kRobot, kFinger, kCube };
  std::vector<Kind> kind_;                           // per body
  std::vector<int> fingers_;                         // the two finger bodies
  std::vector<std::pair<int, int>> touching_, now_;  // body pairs, sorted
  std::vector<std::pair<int, int>> finger_touches_;  // (cube body, bits of the fingers on it)
  int64_t count_ = 0;
  std::string last_;
};

}  // namespace vpp_sim
