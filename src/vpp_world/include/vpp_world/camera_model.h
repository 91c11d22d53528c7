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

// The registered depth stream's sensor: a stereo pair whose left imager is the colour
// camera (as a RealSense D405's), its right one `baseline` along the optical x.
struct DepthSensorSpec {
  double min_range = 0.07;          // m: nearer reads no depth
  double max_range = 1.0;           // m: farther reads no depth
  double baseline = 0.018;          // m
  double focal_px = 650.0;          // px: the depth imager's focal length, the noise's scale
  double subpixel_rms = 0.08;       // px: the disparity's RMS error
  double grazing_deg = 78.0;        // surfaces seen this obliquely or more read no depth
  double dark_luminance = 0.04;     // 0..1: colour pixels this dark ...
  double dark_hole_fraction = 0.5;  // ... read no depth with this probability
  // The depth's standard deviation at range z (m): a disparity error of subpixel_rms px.
  double sigma(double z) const { return z * z * subpixel_rms / (focal_px * baseline); }
};

struct CameraSpec {
  double fovy_deg = 60.0;
  int width = 1024;
  int height = 1024;
  double rate_hz = 30.0;
  DepthSensorSpec depth;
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
