// The offscreen renderer against the camera model: a cube's blue face appears where the
// pinhole model of the compiled camera projects it.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "blue_face.h"
#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/mujoco_model.h"
#include "vpp_sim/offscreen_renderer.h"
#include "vpp_world/camera_model.h"
#include "vpp_world/task_config.h"

namespace {

bool blueFaceCentroid(const vpp_sim::RgbImage& img, Eigen::Vector2d* centroid) {
  const cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<uint8_t*>(img.data.data()));
  return vpp_test::blueFaceCentroid(rgb, centroid);
}

}  // namespace

TEST(Render, BlueFaceAppearsWhereTheCameraModelProjectsTheCube) {
  const auto in = vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR);
  vpp_sim::ModelPtr model = vpp_sim::loadModelFromXml(vpp_sim::buildSceneMjcf(in));
  const mjModel* m = model.get();
  vpp_sim::DataPtr data = vpp_sim::makeData(m);
  const auto q_ob = vpp_world::loadTaskConfig(VPP_CONFIG_DIR "/task.yaml").q_observe;
  vpp_sim::setArmPositions(m, data.get(), std::vector<double>(q_ob.begin(), q_ob.end()));
  for (int i = 0; i < in.firstPartSlot(); ++i) {  // the parts start parked
    vpp_sim::setCubePose(m, data.get(), i, in.scene.parkingPosition(i), Eigen::Quaterniond::Identity());
  }
  const int cam = vpp_sim::cameraId(m, vpp_sim::kWristCamera);
  const vpp_world::PinholeIntrinsics k =
      vpp_world::intrinsicsFromFovy(m->cam_fovy[cam], in.camera.width, in.camera.height);
  // One GL backend per process: each test binary is built for one (VPP_TEST_GL_BACKEND).
  vpp_sim::OffscreenRenderer renderer(m, vpp_sim::parseGlBackend(VPP_TEST_GL_BACKEND));
  std::printf("renderer: %s\n", renderer.backend().c_str());
  EXPECT_EQ(renderer.backend().rfind(VPP_TEST_GL_BACKEND, 0), 0u) << renderer.backend();

  const double top_z = in.scene.spawn_regions.at("table").z + in.cube.edge / 2;
  const struct {
    double x, y, yaw;
  } spots[] = {{0.545, 0.0, 0.0}, {0.47, 0.09, 0.5}, {0.62, -0.11, -1.2}, {0.60, 0.12, 2.6}};
  for (const auto& s : spots) {
    vpp_sim::setCubePose(m, data.get(), 0, {s.x, s.y, top_z - in.cube.edge / 2},
                         Eigen::Quaterniond(Eigen::AngleAxisd(s.yaw, Eigen::Vector3d::UnitZ())));
    mj_forward(m, data.get());
    vpp_sim::RgbImage img;
    renderer.render(m, data.get(), cam, in.camera.width, in.camera.height, &img);
    ASSERT_EQ(img.width, 1024);
    ASSERT_EQ(img.height, 1024);
    const Eigen::Isometry3d world_to_optical = vpp_sim::cameraOpticalPose(m, data.get(), cam).inverse();
    const Eigen::Vector2d expected =
        vpp_world::project(k, world_to_optical * Eigen::Vector3d(s.x, s.y, top_z));
    Eigen::Vector2d seen;
    ASSERT_TRUE(blueFaceCentroid(img, &seen)) << "no blue face at " << s.x << ", " << s.y;
    EXPECT_LT((seen - expected).norm(), 2.0)
        << "seen " << seen.transpose() << " expected " << expected.transpose();
  }
}

TEST(Render, UnknownBackendAndOversizedFramesAreRefused) {
  EXPECT_THROW(vpp_sim::parseGlBackend("vulkan"), std::invalid_argument);
  const auto in = vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR);
  vpp_sim::ModelPtr model = vpp_sim::loadModelFromXml(vpp_sim::buildSceneMjcf(in));
  vpp_sim::DataPtr data = vpp_sim::makeData(model.get());
  mj_forward(model.get(), data.get());
  vpp_sim::OffscreenRenderer renderer(model.get(), vpp_sim::parseGlBackend(VPP_TEST_GL_BACKEND));
  vpp_sim::RgbImage img;
  const int cam = vpp_sim::cameraId(model.get(), vpp_sim::kWristCamera);
  EXPECT_THROW(renderer.render(model.get(), data.get(), cam, 5000, 5000, &img), std::invalid_argument);
  EXPECT_THROW(renderer.render(model.get(), data.get(), 99, 64, 64, &img), std::invalid_argument);
  // The renderer still works after refusing.
  renderer.render(model.get(), data.get(), cam, 64, 64, &img);
  EXPECT_EQ(img.width, 64);
}
