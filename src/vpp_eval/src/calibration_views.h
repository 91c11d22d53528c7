// Simulated views of a checkerboard for calibrating the wrist camera (a harness shared by
// calibrate_camera and its test): the board lies on the table, the arm is put by IK at
// camera poses around it. Ground truth (the compiled camera) is evaluation only.
#pragma once

#include <cmath>
#include <vector>

#include "vpp_perception/calibration.h"
#include "vpp_sim/harness_ik.h"
#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/simulator.h"
#include "vpp_world/task_config.h"

namespace vpp_perception {

// Views of the board from distances 0.3 to 0.45 m, tilted 0 to 45 deg all around (tilted
// views separate the focal length from the distance).
inline std::vector<cv::Mat> checkerboardViews(const std::string& urdf, const std::string& config,
                                              const Checkerboard& board, vpp_sim::GlBackend gl,
                                              vpp_world::PinholeIntrinsics* truth) {
  vpp_sim::SceneInputs scene = vpp_sim::loadSceneInputs(urdf, config);
  const Eigen::Vector3d origin(0.48, -0.08, 0.15);
  scene.extra_worldbody = vpp_sim::checkerboardMjcf(board, origin.x(), origin.y(), origin.z());
  const vpp_sim::ArmVector observe = vpp_world::loadTaskConfig(config + "/task.yaml").q_observe;
  scene.sim.controller.initial_arm = observe;
  vpp_sim::Simulator sim(scene, gl);
  sim.spawnCubes({});  // no cubes in the way
  *truth = sim.wristIntrinsics();
  const Eigen::Isometry3d down = sim.wristCameraPose();
  const Eigen::Vector3d centre = origin + Eigen::Vector3d((board.inner_cols + 1) * board.square / 2,
                                                          (board.inner_rows + 1) * board.square / 2, 0);
  std::vector<cv::Mat> views;
  const double tilts[] = {0, 20, 35, 45};
  const double distances[] = {0.3, 0.45};
  for (double d : distances) {
    for (double tilt_deg : tilts) {
      for (int a = 0; a < (tilt_deg == 0 ? 2 : 4); ++a) {
        const double tilt = tilt_deg * M_PI / 180, azimuth = a * M_PI / 2 + 0.3;
        const Eigen::Vector3d dir(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth),
                                  std::cos(tilt));
        Eigen::Isometry3d want = Eigen::Isometry3d::Identity();
        want.translation() = centre + d * dir;
        // Turn the straight-down camera to look along -dir, then roll it a little.
        want.linear() = Eigen::Quaterniond::FromTwoVectors(down.linear().col(2), -dir).toRotationMatrix() *
                        down.linear() * Eigen::AngleAxisd(0.25 * (a - 1.5), Eigen::Vector3d::UnitZ());
        bool ok = false;
        const vpp_sim::ArmVector q = vpp_sim::harnessIk(sim.model(), "camera_optical", want, observe, &ok);
        if (!ok || !sim.teleportArm(q).ok()) continue;
        vpp_sim::RgbImage img;
        sim.renderWrist(&img);
        views.push_back(cv::Mat(img.height, img.width, CV_8UC3, img.data.data()).clone());
      }
    }
  }
  return views;
}

}  // namespace vpp_perception
