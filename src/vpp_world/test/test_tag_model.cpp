// config/tags.yaml and the tag frames.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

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

TEST(TagModel, TaggedBoxesComeAfterTheCubesWithTheirOwnFacesAndTagSizes) {
  const TagSpec t = loadTagSpec(VPP_CONFIG_DIR "/tags.yaml");
  ASSERT_GT(t.box_count, 0);
  const int box = t.cube_count;  // the first box
  EXPECT_TRUE(t.isBox(box));
  EXPECT_FALSE(t.isBox(box - 1));
  EXPECT_EQ(t.objectSize(box), t.box_size);
  // The top face of a box lying flat: its x and y sides, its depth the height.
  const Eigen::Vector3d top = faceExtents(t.box_size, CubeFace::kPosZ);
  EXPECT_NEAR(top.z(), t.box_size.z(), 1e-12);
  EXPECT_NEAR(top.x() * top.y(), t.box_size.x() * t.box_size.y(), 1e-12);
  for (int f = 0; f < kNumFaces; ++f) {
    const auto face = static_cast<CubeFace>(f);
    const Eigen::Vector3d e = faceExtents(t.box_size, face);
    EXPECT_NEAR(e.x() * e.y() * e.z(), t.box_size.prod(), 1e-15);
    // The tag frame on the face's centre, half the depth out along the normal.
    const Eigen::Isometry3d tag = objectTagFrame(t.box_size, face);
    EXPECT_NEAR(tag.translation().norm(), e.z() / 2, 1e-12);
    EXPECT_NEAR(tag.linear().col(2).dot(tag.translation().normalized()), -1, 1e-12);
    // The face frame's far corner is the face's opposite corner, and the object's centre
    // lies half the extents in.
    const Eigen::Isometry3d face_frame = tag * faceInTagFrame(e);
    EXPECT_LT((face_frame * (0.5 * e)).norm(), 1e-12) << faceName(face);
    int object = -1;
    CubeFace found = CubeFace::kPosX;
    ASSERT_TRUE(t.findTag(t.tagId(box + 1, face), &object, &found));
    EXPECT_EQ(object, box + 1);
    EXPECT_EQ(found, face);
    EXPECT_EQ(t.faceSizeOfTag(t.tagId(box, face)), e);
    // The corners lie on the face, the tag's size apart.
    const auto c = tagCornersInFaceFrame(t, t.tagId(box, face));
    EXPECT_NEAR((c[1] - c[0]).norm(), t.tagSize(box, face), 1e-12);
    for (const auto& p : c)
      EXPECT_TRUE(p.x() > 0 && p.x() < e.x() && p.y() > 0 && p.y() < e.y() && p.z() == 0);
  }
  EXPECT_EQ(t.faceSizeOfTag(t.board.first_id), Eigen::Vector3d::Zero());
}

TEST(TagModel, ABoxTagTooLargeForItsFaceIsRefused) {
  const std::string dir = std::string(testing::TempDir());
  std::ofstream(dir + "cube.yaml") << std::ifstream(VPP_CONFIG_DIR "/cube.yaml").rdbuf();
  std::stringstream repo;
  repo << std::ifstream(VPP_CONFIG_DIR "/tags.yaml").rdbuf();
  std::string text = repo.str();
  std::ofstream(dir + "tags.yaml") << text;
  EXPECT_EQ(loadTagSpec(dir + "tags.yaml").box_count, 2);
  // A 30 mm face side holds a tag of at most 24 mm.
  const std::string from = "px: 0.020", to = "px: 0.026";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), to);
  std::ofstream(dir + "tags.yaml") << text;
  try {
    loadTagSpec(dir + "tags.yaml");
    ADD_FAILURE() << "a 26 mm tag on a 30 mm side was taken";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("px"), std::string::npos) << e.what();
  }
}
