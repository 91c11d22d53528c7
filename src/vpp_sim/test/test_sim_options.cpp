#include <gtest/gtest.h>

#include <fstream>

#include "vpp_sim/sim_options.h"
#include "vpp_world/config_error.h"

TEST(SimOptions, LoadsTheProjectOptions) {
  const vpp_sim::SimOptions o = vpp_sim::loadSimOptions(VPP_CONFIG_DIR "/sim.yaml");
  EXPECT_DOUBLE_EQ(o.timestep, 0.001);
  EXPECT_GE(o.gripper_force, 20);
  EXPECT_LE(o.gripper_force, 235);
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
