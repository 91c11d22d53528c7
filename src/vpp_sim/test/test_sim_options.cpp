#include <gtest/gtest.h>

#include <fstream>

#include "vpp_sim/sim_options.h"
#include "vpp_world/config_error.h"

TEST(SimOptions, LoadsTheProjectOptions) {
  const vpp_sim::SimOptions o = vpp_sim::loadSimOptions(VPP_CONFIG_DIR "/sim.yaml");
  EXPECT_DOUBLE_EQ(o.timestep, 0.001);
  EXPECT_GE(o.gripper_force, 20);
  EXPECT_LE(o.gripper_force, 235);
  // The controller's and the safety limits' parts come from the same file and loader.
  EXPECT_DOUBLE_EQ(o.controller.gripper_speed, 0.15);
  EXPECT_DOUBLE_EQ(o.controller.start_tolerance, 0.02);
  EXPECT_DOUBLE_EQ(o.safety.max_acceleration, 10);
  EXPECT_DOUBLE_EQ(o.safety.workspace_max.z(), 1.5);
  EXPECT_DOUBLE_EQ(o.validation().max_acceleration, o.safety.max_acceleration);
  EXPECT_DOUBLE_EQ(o.validation().start_tolerance, o.controller.start_tolerance);
}

// The refusal of the project's sim.yaml with `key`'s value replaced by `value`, or "" when
// the file was accepted.
std::string refusal(const std::string& key, const std::string& value) {
  const std::string path = "/tmp/vpp_sim_options_" + key + "_test.yaml";
  std::ifstream in(VPP_CONFIG_DIR "/sim.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find(key + ": ");
  text.replace(at, text.find('\n', at) - at, key + ": " + value);
  std::ofstream(path) << text;
  try {
    vpp_sim::loadSimOptions(path);
  } catch (const vpp_world::ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(SimOptions, RefusesAGripperSpeedOutsideThe2F85Rating) {
  const std::string why = refusal("gripper_speed", "0.5");
  EXPECT_NE(why.find("0.02..0.15 m/s"), std::string::npos) << "refusal: '" << why << "'";
}

TEST(SimOptions, RefusesAMulticcdSettingOtherThanEnableOrDisable) {
  const std::string why = refusal("part_multiccd", "yes");
  EXPECT_NE(why.find("must be enable or disable"), std::string::npos) << "refusal: '" << why << "'";
  EXPECT_EQ(refusal("part_multiccd", "disable"), "");
}

TEST(SimOptions, RefusesAGripForceOutsideThe2F85Range) {
  const std::string why = refusal("gripper_force", "300");
  EXPECT_NE(why.find("20 to 235 N"), std::string::npos) << "refusal: '" << why << "'";
}
