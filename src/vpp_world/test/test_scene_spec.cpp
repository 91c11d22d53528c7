#include <gtest/gtest.h>

#include <cmath>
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

// Over the table its top; over the shelf both boards; in the bowl its bottom (8 mm above the
// floor: one height); between them the floor alone; never a wall's top.
TEST(SceneSpec, RestHeightsUnderAPointAreTheFloorAndTheSurfacesAboveIt) {
  const SceneSpec s = loadSceneSpec(VPP_CONFIG_DIR "/scene.yaml");
  const auto under = [&](double x, double y) { return s.restHeightsUnder(Eigen::Vector2d(x, y), 0.05); };
  const std::vector<double> table = under(0.6, 0.0), shelf = under(0.3, 0.62), bowl = under(0.42, -0.52);
  ASSERT_EQ(table.size(), 2u);
  EXPECT_NEAR(table[0], 0.025, 1e-12);
  EXPECT_NEAR(table[1], s.spawn_regions.at("table").z, 1e-12);
  ASSERT_EQ(shelf.size(), 3u);
  EXPECT_NEAR(shelf[1], 0.185, 1e-12);
  EXPECT_NEAR(shelf[2], s.places.at("shelf").z(), 1e-12);
  ASSERT_EQ(bowl.size(), 1u);
  EXPECT_NEAR(bowl[0], 0.025, 1e-12);
  EXPECT_EQ(under(0.5, 0.38).size(), 1u) << "between the table and the shelf";
  EXPECT_EQ(under(0.3, 0.83).size(), 1u) << "the shelf's side wall, 2 cm thick";
}

// The shelf's boards hide the floor under them; its side hides what is beyond it; nothing
// hides the table's top from above it.
TEST(SceneSpec, WhatHidesAPointIsTheFirstObstacleOnTheLineToIt) {
  const SceneSpec s = loadSceneSpec(VPP_CONFIG_DIR "/scene.yaml");
  EXPECT_EQ(s.hiding({0.6, 0.0, 0.6}, {0.6, 0.0, 0.175}), "");
  EXPECT_EQ(s.hiding({0.3, 0.62, 0.8}, {0.3, 0.62, 0.025}), "shelf_board_top");
  EXPECT_EQ(s.hiding({0.38, 0.34, 0.46}, {0.476, 0.51, 0.025}), "shelf_side_right");
  EXPECT_EQ(s.hiding({0.45, 0.26, 0.46}, {0.476, 0.51, 0.025}), "") << "seen past the side's front";
  // 2 mm steps find the bowl's 8 mm wall crossed at right angles.
  EXPECT_EQ(s.hiding({0.42, -0.40, 0.04}, {0.42, -0.52, 0.04}).rfind("bowl/wall_", 0), 0u);
  // A line with a NaN or infinite end hides its end: never taken for a clear view.
  EXPECT_EQ(s.hiding({NAN, 0.0, 0.6}, {0.6, 0.0, 0.175}), "a line that is not finite");
  EXPECT_EQ(s.hiding({0.6, 0.0, 0.6}, {0.6, INFINITY, 0.175}), "a line that is not finite");
}

// Under the shelf the nearest open floor is just past its boards' front or back edge; in the
// open, and in the bowl, the point itself; past the wall's reach, none.
TEST(SceneSpec, TheNearestOpenFloorIsBesideWhatCoversIt) {
  const SceneSpec s = loadSceneSpec(VPP_CONFIG_DIR "/scene.yaml");
  const double e = 0.05, r = e / std::sqrt(2.0);
  const auto open = [&](double x, double y) { return s.nearestOpenFloor(Eigen::Vector2d(x, y), e); };
  ASSERT_TRUE(open(0.6, 0.5));
  EXPECT_LT((*open(0.6, 0.5) - Eigen::Vector2d(0.6, 0.5)).norm(), 1e-12);
  ASSERT_TRUE(open(0.42, -0.52));
  EXPECT_LT((*open(0.42, -0.52) - Eigen::Vector2d(0.42, -0.52)).norm(), 1e-12) << "the bowl is not over it";
  const auto under_shelf = open(0.36, 0.59);
  ASSERT_TRUE(under_shelf);
  EXPECT_NEAR(under_shelf->y(), 0.59, 1e-9);
  EXPECT_GE(under_shelf->x(), 0.45 + r);
  EXPECT_LT(under_shelf->x(), 0.45 + r + 0.01);
  EXPECT_FALSE(s.nearestOpenFloor(Eigen::Vector2d(0.6, 0.0), e, 0.1)) << "the table is 0.5 m across";
}

TEST(SceneSpec, TheConveyorIsInTheSceneOnDemand) {
  const SceneSpec plain = loadSceneSpec(VPP_CONFIG_DIR "/scene.yaml");
  const SceneSpec with = loadSceneSpec(VPP_CONFIG_DIR "/scene.yaml", true);
  EXPECT_FALSE(plain.conveyor.enabled);
  ASSERT_TRUE(with.conveyor.enabled);
  EXPECT_TRUE(with.initial_cubes.empty()) << "the belt crosses the table";
  EXPECT_EQ(with.cube_pool, with.conveyor.cube_pool);
  // The belt's top is where a cube on it rests, and the belt is a surface under its line.
  const ConveyorSpec& c = with.conveyor;
  const Eigen::Vector3d mid = c.surfacePoint(c.length / 2);
  const std::vector<double> rest = with.restHeightsUnder(mid.head<2>(), 0.05);
  EXPECT_NEAR(rest.back(), mid.z() + 0.025, 1e-9);
  EXPECT_NEAR(c.direction().y(), 1.0, 1e-6) << "scene.yaml: the travel is along +y";
  EXPECT_EQ(with.hiding(mid + Eigen::Vector3d(0, 0, 0.3), mid + Eigen::Vector3d(0, 0, 0.01)), "");
  EXPECT_EQ(with.hiding(mid + Eigen::Vector3d(0, 0, 0.3), mid - Eigen::Vector3d(0, 0, 0.01)), kConveyorBelt);
}

TEST(SceneSpec, ABadConveyorNamesItsKey) {
  std::ifstream in(VPP_CONFIG_DIR "/scene.yaml");
  const std::string yaml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string y = yaml;
    const size_t at = y.find(from, y.find("conveyor:"));
    EXPECT_NE(at, std::string::npos) << from;
    return errorOf(y.replace(at, from.size(), to));
  };
  EXPECT_EQ(with("gap: 0.25", "gap: 0.25"), "") << "the project's conveyor loads";
  EXPECT_NE(with("gap_jitter: 0.0", "gap_jitter: 0.3").find("'conveyor.feeder.gap_jitter' must be within"),
            std::string::npos);
  EXPECT_NE(with("speed: 0.10", "speed: 3").find("'conveyor.speed' must be within 0..1"), std::string::npos);
  EXPECT_NE(with("marked: 1", "marked: 0").find("'conveyor.feeder.weights'"), std::string::npos);
  EXPECT_NE(with("at: 0.06", "at: 2.0").find("'conveyor.feeder.at' must be on the belt"), std::string::npos);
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
