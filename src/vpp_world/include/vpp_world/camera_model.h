// The wrist camera's pinhole model (config/camera.yaml, report 3.1.3).
//
// Pixel convention (that of ROS CameraInfo and OpenCV): pixel (u, v) has its centre at
// integer coordinates, u to the right, v down, (0, 0) the centre of the top-left pixel.
// The image spans [-0.5, width - 0.5] x [-0.5, height - 0.5], so a symmetric frustum
// puts the principal point at ((width - 1) / 2, (height - 1) / 2).
// Points are in the REP-103 optical frame: z forward, x right, y down.
#pragma once

#include <Eigen/Core>
#include <string>

namespace vpp_world {

struct CameraSpec {
  double fovy_deg = 60.0;
  int width = 1024;
  int height = 1024;
  double rate_hz = 30.0;
};

// Reads and validates config/camera.yaml; throws ConfigError naming the key at fault.
CameraSpec loadCameraSpec(const std::string& yaml_path);

struct PinholeIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
};

// Intrinsics of an ideal camera with vertical angle of view `fovy_deg` and square
// pixels (as MuJoCo renders): fy = (height / 2) / tan(fovy / 2), fx = fy.
PinholeIntrinsics intrinsicsFromFovy(double fovy_deg, int width, int height);

// Pixel of a point in the optical frame; the point must have z > 0.
Eigen::Vector2d project(const PinholeIntrinsics& k, const Eigen::Vector3d& p_optical);

}  // namespace vpp_world
