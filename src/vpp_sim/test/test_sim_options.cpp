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

TEST(SimOptions, RefusesAGripperSpeedOutsideThe2F85Rating) {
  const std::string path = "/tmp/vpp_sim_options_speed_test.yaml";
  std::ifstream in(VPP_CONFIG_DIR "/sim.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("gripper_speed: "), 19, "gripper_speed: 0.5 #");
  std::ofstream(path) << text;
  try {
    vpp_sim::loadSimOptions(path);
    FAIL() << "a 0.5 m/s gripper speed was accepted";
  } catch (const vpp_world::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("0.02..0.15 m/s"), std::string::npos) << e.what();
  }
}

TEST(SimOptions, RefusesAGripForceOutsideThe2F85Range) {
  const std::string path = "/tmp/vpp_sim_options_test.yaml";
  std::ifstream in(VPP_CONFIG_DIR "/sim.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text.replace(text.find("gripper_force: "), 17, "gripper_force: 300 #");
  std::ofstream(path) << text;
  try {
    vpp_sim::loadSimOptions(path);
    FAIL() << "a 300 N grip force was accepted";
  } catch (const vpp_world::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("20 to 235 N"), std::string::npos) << e.what();
  }
}
