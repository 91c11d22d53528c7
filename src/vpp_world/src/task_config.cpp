#include "vpp_world/task_config.h"

#include "vpp_world/yaml_reader.h"

namespace vpp_world {

TaskConfig loadTaskConfig(const std::string& task_yaml) {
  const YamlReader y(task_yaml);
  TaskConfig c;
  c.q_observe = y.fixed<7>("q_observe");
  c.joint_state_max_age = y.positive("joint_state_max_age");
  c.hold_slip = y.positive("hold_slip");
  c.arm_result_timeout = y.positive("arm_result_timeout");
  c.gripper_result_timeout = y.positive("gripper_result_timeout");
  c.back_off = y.positive("back_off");
  c.detection_attempts = y.integer("detection_attempts", 1, 100);
  c.detection_timeout = y.positive("detection_timeout");
  c.servo_lost_frames = y.integer("servo_lost_frames", 1, 1000);
  c.top_face_min_cos = y.number("top_face_min_cos");
  if (!(c.top_face_min_cos > 0 && c.top_face_min_cos <= 1)) y.fail("top_face_min_cos", "must be in (0, 1]");
  return c;
}

}  // namespace vpp_world
