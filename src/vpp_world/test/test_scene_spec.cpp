#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "vpp_world/config_error.h"
#include "vpp_world/scene_spec.h"

using namespace vpp_world;

namespace {

std::string writeTemp(const std::string& text) {
  char name[] = "/tmp/vpp_scene_XXXXXX";
  const int fd = mkstemp(name);
  close(fd);
  std::ofstream(name) << text;
  return name;
}

std::string errorOf(const std::string& yaml) {
  const std::string path = writeTemp(yaml);
  try {
    loadSceneSpec(path);
  } catch (const ConfigError& e) {
    std::remove(path.c_str());
    return e.what();
  }
  std::remove(path.c_str());
  return "";
}

}  // namespace

TEST(SceneSpec, LoadsTheProjectScene) {
  const SceneSpec s = loadSceneSpec(VPP_CONFIG_DIR "/scene.yaml");
  ASSERT_GE(s.obstacles.size(), 5u);
  EXPECT_EQ(s.obstacles[0].name, "table");
  EXPECT_EQ(s.places.count("bowl"), 1u);
  EXPECT_EQ(s.places.count("shelf"), 1u);
  // The bowl below the table top is entered from higher up; the others from the task's height.
  EXPECT_NEAR(s.place_approach.at("bowl"), 0.24, 1e-12);
  EXPECT_EQ(s.place_approach.count("shelf") + s.place_approach.count("table_spot"), 0u);
  EXPECT_EQ(s.spawn_regions.count("table"), 1u);
  EXPECT_GE(s.cube_pool, static_cast<int>(s.initial_cubes.size()));
  // The bowl is expanded into a bottom and its wall pieces.
  int bowl_parts = 0;
  for (const auto& p : s.obstacles) bowl_parts += p.name.rfind("bowl/", 0) == 0;
  EXPECT_EQ(bowl_parts, 1 + 16);
}

TEST(SceneSpec, CubesInitiallyRestOnTheTable) {
  const SceneSpec s = loadSceneSpec(VPP_CONFIG_DIR "/scene.yaml");
  const Primitive& table = s.obstacles[0];
  const double top = table.pose.translation().z() + table.box_size.z() / 2;
  for (const auto& c : s.initial_cubes) EXPECT_NEAR(c.pos.z(), top + 0.025, 1e-9);
  EXPECT_NEAR(s.spawn_regions.at("table").z, top + 0.025, 1e-9);
}

TEST(SceneSpec, BadInputNamesTheKey) {
  EXPECT_NE(errorOf("obstacles: 3\n").find("'obstacles' must be a list"), std::string::npos);
  EXPECT_NE(errorOf("obstacles:\n  - {name: a, type: cone, pos: [0,0,0], rgba: [1,1,1,1]}\n")
                .find("'obstacles[0].type' must be box, cylinder or bowl"),
            std::string::npos);
  EXPECT_NE(errorOf("obstacles:\n  - {name: a, type: box, pos: [0,0], rgba: [1,1,1,1]}\n")
                .find("'obstacles[0].pos' must have 3 numbers"),
            std::string::npos);
  EXPECT_NE(errorOf("obstacles:\n  - {name: a, type: box, pos: [0,0,0], size: [1,-1,1], rgba: [1,1,1,1]}\n")
                .find("must be positive"),
            std::string::npos);
  EXPECT_NE(errorOf("obstacles: []\nplaces:\n  bowl: {pos: [0, 0, 0], approach: -0.1}\n")
                .find("'places.bowl.approach' must be > 0"),
            std::string::npos);
  EXPECT_NE(errorOf("[1, 2]\n").find("expected a map"), std::string::npos);
  EXPECT_NE(errorOf("a: [\n").find("not valid YAML"), std::string::npos);
}
