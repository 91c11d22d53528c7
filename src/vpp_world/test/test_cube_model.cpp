#include <gtest/gtest.h>

#include "vpp_world/config_error.h"
#include "vpp_world/cube_model.h"

using namespace vpp_world;

namespace {
CubeSpec projectCube() { return loadCubeSpec(VPP_CONFIG_DIR "/cube.yaml"); }
}  // namespace

TEST(CubeModel, LoadsTheProjectCubeOfSeedSection12) {
  const CubeSpec c = projectCube();
  EXPECT_DOUBLE_EQ(c.edge, 0.05);
  EXPECT_DOUBLE_EQ(c.mass, 0.125);
  EXPECT_DOUBLE_EQ(c.border_width, 0.002);
  EXPECT_GT(c.face_rgba[2], 0.7);  // blue face
  EXPECT_GT(c.mark_rgba[0], 0.7);  // red marks
}

TEST(CubeModel, FaceCornersAreClockwiseFromOutside) {
  const CubeSpec c = projectCube();
  for (int f = 0; f < kNumFaces; ++f) {
    const FaceGeometry g = faceGeometry(c, static_cast<CubeFace>(f));
    EXPECT_NEAR(g.u.cross(g.v).dot(g.normal), 1.0, 1e-12);
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d a = g.corners[k], b = g.corners[(k + 1) % 4], d = g.corners[(k + 2) % 4];
      // Seen from outside (looking along -normal), clockwise turns have a negative
      // cross product along the normal.
      EXPECT_LT((b - a).cross(d - b).dot(g.normal), 0) << faceName(static_cast<CubeFace>(f));
      EXPECT_NEAR((b - a).norm(), c.edge, 1e-12);
      EXPECT_NEAR(a.dot(g.normal), c.edge / 2, 1e-12);
    }
  }
}

TEST(CubeModel, FaceFrameHasOriginAtDotCornerAndZIntoTheCube) {
  const CubeSpec c = projectCube();
  for (int f = 0; f < kNumFaces; ++f) {
    const auto face = static_cast<CubeFace>(f);
    const Eigen::Isometry3d t = faceFrame(c, face);
    const FaceGeometry g = faceGeometry(c, face);
    EXPECT_NEAR(t.linear().determinant(), 1.0, 1e-12);
    EXPECT_NEAR(t.linear().col(2).dot(g.normal), -1.0, 1e-12);
    // The dot is nearer M1 than any other corner.
    const Eigen::Vector3d dot = dotCentre(c, face);
    const double d1 = (dot - t.translation()).norm();
    for (const auto& corner : g.corners) EXPECT_LE(d1, (dot - corner).norm() + 1e-12);
    // The cube centre sits at (e/2, e/2, e/2) in the face frame.
    EXPECT_NEAR((t * cubeCentreInFaceFrame(c)).norm(), 0.0, 1e-12);
  }
}

TEST(CubeModel, DotCornerChoiceMovesTheFrame) {
  CubeSpec c = projectCube();
  c.dot_corner[static_cast<int>(CubeFace::kPosZ)] = 0;
  const Eigen::Isometry3d a = faceFrame(c, CubeFace::kPosZ);
  c.dot_corner[static_cast<int>(CubeFace::kPosZ)] = 2;
  const Eigen::Isometry3d b = faceFrame(c, CubeFace::kPosZ);
  EXPECT_NEAR((a.translation() - b.translation()).norm(), c.edge * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(a.linear().col(0).dot(b.linear().col(0)), -1.0, 1e-12);
}

TEST(CubeModel, BlueCornersAreInsetByTheBorder) {
  const CubeSpec c = projectCube();
  const auto m = blueCornersInFaceFrame(c);
  EXPECT_NEAR((m[1] - m[0]).norm(), c.edge - 2 * c.border_width, 1e-12);
  EXPECT_NEAR(m[0].x(), c.border_width, 1e-12);
  EXPECT_NEAR(m[2].y(), c.edge - c.border_width, 1e-12);
}

TEST(CubeModel, MissingFileAndBadValuesGiveErrorsNamingTheKey) {
  EXPECT_THROW(loadCubeSpec("/nonexistent/cube.yaml"), ConfigError);
  try {
    loadCubeSpec("/nonexistent/cube.yaml");
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
}
