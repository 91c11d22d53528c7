// config/task.yaml: the observe configuration q_ob and the task's fixed waits and margins.
// Every user of q_ob (the task, the benchmarks, the tests) reads it from here.
#pragma once

#include <array>
#include <string>

namespace vpp_world {

struct TaskConfig {
  std::array<double, 7> q_observe{};   // rad
  double joint_state_max_age = 0.5;    // s: an older finger reading is no reading
  double hold_slip = 0.005;            // m: fingers this far inside the gap they closed at have lost it
  double arm_result_timeout = 120;     // s, wall: longest wait for one arm goal's result
  double gripper_result_timeout = 30;  // s: longest wait for one gripper goal's result
  double back_off = 0.05;              // m: retreat along the tool axis after a failed approach
  int detection_attempts = 3;          // detection calls per look before "no cube"
  double detection_timeout = 5;        // s, wall: at most this per detection call
  int servo_lost_frames = 10;          // frames in a row without the face before the servo fails
  double top_face_min_cos = 0.9;       // the servoed face's normal within ~25 deg of straight down
};

// Throws ConfigError naming the file and key when one is missing or out of range.
TaskConfig loadTaskConfig(const std::string& task_yaml);

}  // namespace vpp_world
