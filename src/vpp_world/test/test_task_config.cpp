#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "vpp_world/config_error.h"
#include "vpp_world/task_config.h"

TEST(TaskConfig, TheProjectsTaskYamlGivesQObAndTheTasksWaits) {
  const vpp_world::TaskConfig c = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml");
  EXPECT_NEAR(c.q_observe[1], M_PI / 6, 1e-12);  // the report's q_ob
  EXPECT_NEAR(c.q_observe[3], -M_PI / 3, 1e-12);
  EXPECT_NEAR(c.q_observe[5], M_PI / 2, 1e-12);
  EXPECT_GT(c.joint_state_max_age, 0);
  EXPECT_GE(c.detection_attempts, 1);
  EXPECT_GT(c.top_face_min_cos, 0);
  EXPECT_LE(c.top_face_min_cos, 1);
}

TEST(TaskConfig, AMissingOrBadKeyIsNamedWithItsFile) {
  const std::string path = ::testing::TempDir() + "/task_bad.yaml";
  std::ofstream(path) << "q_observe: [0, 0.5, 0, -1, 0, 1.5, 0]\njoint_state_max_age: -1\n";
  try {
    vpp_world::loadTaskConfig(path);
    FAIL() << "a negative age was accepted";
  } catch (const vpp_world::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("joint_state_max_age"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  std::ofstream(path) << "q_observe: [0, 0.5, 0]\n";
  EXPECT_THROW(vpp_world::loadTaskConfig(path), vpp_world::ConfigError);
  std::remove(path.c_str());
}
