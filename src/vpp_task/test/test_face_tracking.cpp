#include <gtest/gtest.h>

#include <cmath>

#include "vpp_task/face_tracking.h"

using vpp_task::FaceSighting;
using vpp_task::trackFace;

namespace {
FaceSighting seen(bool ok, double x, double y, double z,
                  const Eigen::Vector3d& face_z = Eigen::Vector3d::UnitZ()) {
  FaceSighting s;
  s.ok = ok;
  s.cube_centre = Eigen::Vector3d(x, y, z);
  s.face_z = face_z;
  return s;
}
}  // namespace

TEST(FaceTracking, KeepsTheCubeBeingServoedWhenTheLargestFaceIsAnotherCubes) {
  // Another cube, listed first (perception's largest), 8 cm away; ours moved 4 mm.
  const std::vector<FaceSighting> s = {seen(true, 0.08, 0, 0.2), seen(true, 0.004, 0, 0.2)};
  EXPECT_EQ(trackFace(s, Eigen::Vector3d(0, 0, 0.2), 0.03), 1);
}

TEST(FaceTracking, RefusesJumpsSideFacesAndFacesWithoutAPose) {
  const Eigen::Vector3d here(0, 0, 0.2);
  EXPECT_EQ(trackFace({seen(true, 0.05, 0, 0.2)}, here, 0.03), -1) << "too far: another cube";
  EXPECT_EQ(trackFace({seen(false, 0, 0, 0.2)}, here, 0.03), -1) << "no pose";
  EXPECT_EQ(trackFace({seen(true, 0, 0, 0.2, Eigen::Vector3d(1, 0, 0.2))}, here, 0.03), -1) << "a side face";
  EXPECT_EQ(trackFace({}, here, 0.03), -1);
  // A face 40 deg off the optical axis still counts as seen from the front.
  EXPECT_EQ(trackFace({seen(true, 0, 0, 0.2, Eigen::Vector3d(std::sin(0.7), 0, std::cos(0.7)))}, here, 0.03),
            0);
}

TEST(FaceTracking, ThePickSkipsCubesAlreadyPlacedAndFacesWithoutAPose) {
  Eigen::Isometry3d camera = Eigen::Isometry3d::Identity();
  camera.translation() = Eigen::Vector3d(0.6, 0, 0.6);
  camera.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();  // looking down
  // Largest first: a face without a pose, a cube at world (0.5, 0.18, 0.175), another at (0.6, 0.05, 0.175).
  const std::vector<FaceSighting> s = {seen(false, 0, 0, 0.4), seen(true, -0.1, -0.18, 0.425),
                                       seen(true, 0.0, -0.05, 0.425)};
  EXPECT_EQ(vpp_task::firstFaceAwayFrom(s, camera, {}, 0.03), 1) << "nothing placed: perception's choice";
  EXPECT_EQ(vpp_task::firstFaceAwayFrom(s, camera, {Eigen::Vector3d(0.5, 0.18, 0.175)}, 0.03), 2);
  EXPECT_EQ(vpp_task::firstFaceAwayFrom(s, camera, {Eigen::Vector3d(0.51, 0.18, 0.175)}, 0.03), 2)
      << "1 cm off the target still counts as the placed cube";
  EXPECT_EQ(vpp_task::firstFaceAwayFrom(
                s, camera, {Eigen::Vector3d(0.5, 0.18, 0.175), Eigen::Vector3d(0.6, 0.05, 0.175)}, 0.03),
            -1);
  EXPECT_EQ(vpp_task::firstFaceAwayFrom({}, camera, {}, 0.03), -1);
}
