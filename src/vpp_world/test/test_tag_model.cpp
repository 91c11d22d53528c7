// config/tags.yaml and the tag frames.
#include <gtest/gtest.h>

#include <fstream>

#include "vpp_world/config_error.h"
#include "vpp_world/tag_model.h"

using namespace vpp_world;

TEST(TagModel, TheRepositorysTagsLoadAndTheirFramesFaceOut) {
  const TagSpec t = loadTagSpec(VPP_CONFIG_DIR "/tags.yaml");
  EXPECT_EQ(t.family, "tag36h11");
  for (int f = 0; f < kNumFaces; ++f) {
    const Eigen::Isometry3d tag = cubeTagFrame(t.cube_edge, static_cast<CubeFace>(f));
    // z into the cube, the origin on the face's centre.
    EXPECT_NEAR(tag.translation().norm(), t.cube_edge / 2, 1e-12);
    EXPECT_NEAR(tag.linear().col(2).dot(tag.translation().normalized()), -1, 1e-12);
    EXPECT_NEAR(tag.linear().determinant(), 1, 1e-12);
  }
  const auto c = tagCorners(0.04);
  EXPECT_NEAR((c[1] - c[0]).normalized().dot(Eigen::Vector3d::UnitX()), 1, 1e-12);  // M1 -> M2 along x
  EXPECT_NEAR((c[3] - c[0]).normalized().dot(Eigen::Vector3d::UnitY()), 1, 1e-12);  // M1 -> M4 along y
  EXPECT_NEAR((c[2] - c[0]).norm(), 0.04 * std::sqrt(2.0), 1e-12);
  // The board's tags around its centre, a pitch apart.
  const Eigen::Vector3d a = boardTagFrame(t.board, 0).translation(),
                        b = boardTagFrame(t.board, 1).translation();
  EXPECT_NEAR((b - a).norm(), t.board.pitch(), 1e-12);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < t.board.count(); ++i) sum += boardTagFrame(t.board, i).translation();
  EXPECT_LT(sum.norm(), 1e-12);
}

TEST(TagModel, BadTagConfigsAreRefusedNamingTheKey) {
  const std::string path = std::string(testing::TempDir()) + "tags.yaml";
  // The tagged cubes' edge comes from the cube.yaml beside tags.yaml.
  std::ofstream(std::string(testing::TempDir()) + "cube.yaml")
      << std::ifstream(VPP_CONFIG_DIR "/cube.yaml").rdbuf();
  const std::string good =
      "family: tag36h11\ntagged_cube:\n  count: 3\n  tag_size: 0.04\n  ids: {px: 0, nx: 1, py: 2, ny: 3, "
      "pz: 4, nz: "
      "5}\nboard:\n  cols: 4\n  rows: 3\n  tag_size: 0.04\n  gap: 0.012\n  first_id: 100\n";
  std::ofstream(path) << good;
  EXPECT_NO_THROW(loadTagSpec(path));
  const struct {
    std::string from, to, key;
  } bad[] = {{"tag36h11", "tag16h5", "family"},
             {"tag_size: 0.04\n  ids", "tag_size: 0.045\n  ids", "tag_size"},
             {"nz: 5", "nz: 4", "nz"},
             {"nz: 5", "nz: 6", "px"},  // tagged cube 1's px: the clash is found there
             {"count: 3", "count: 17", "count"},
             {"first_id: 100", "first_id: 0", "px"},
             {"first_id: 100", "first_id: 14", "py"},  // tagged cube 2's
             {"gap: 0.012", "gap: 0.005", "gap"}};
  for (const auto& b : bad) {
    std::string text = good;
    text.replace(text.find(b.from), b.from.size(), b.to);
    std::ofstream(path) << text;
    try {
      loadTagSpec(path);
      ADD_FAILURE() << b.to << " was taken";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(b.key), std::string::npos) << e.what();
    }
  }
}
