// libFuzzer target: the perception core (vpp_perception::detectCubes) on random images.
// The bytes decide the image size, the intrinsics, the background, up to four cube-like
// quadrilaterals in the cube's face colour with borders and a dot in its mark colour
// (so the corner, ordering and pose stages are reached, not only segmentation), noise,
// the pose method, and now and then a wrong size or encoding, which must be refused
// with std::invalid_argument. Besides not crashing, it checks the detector's promises:
// statuses in range; `chosen` is -1 exactly when no face is valid, else a valid face;
// a valid face has finite corners inside the image, a finite pose in front of the
// camera with an orthonormal rotation, and a reprojection error within the bound.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "fuzz_input.h"
#include "vpp_perception/detector.h"
#include "vpp_world/cube_model.h"

using vpp_fuzz::FuzzInput;
using namespace vpp_perception;

namespace {

vpp_world::CubeSpec g_cube;
// VPP_FUZZ_STATS=1: at exit, how many faces of each status the inputs produced (to see
// that the corner, ordering and pose stages are reached).
long g_status_count[7] = {};
void printStats() {
  std::fprintf(
      stderr,
      "fuzz_perception: faces by status (ok, cut, no dot, ambiguous, not quad, edge-on, pose failed):");
  for (long c : g_status_count) std::fprintf(stderr, " %ld", c);
  std::fprintf(stderr, "\n");
}

[[noreturn]] void fail(const char* what, double a = 0, double b = 0) {
  std::fprintf(stderr, "fuzz_perception: invariant broken: %s (%g, %g)\n", what, a, b);
  std::abort();
}

cv::Scalar rgb(const std::array<double, 4>& c) { return cv::Scalar(c[0] * 255, c[1] * 255, c[2] * 255); }

void drawFace(FuzzInput& in, cv::Mat& img) {
  const double w = img.cols, h = img.rows;
  const cv::Point2d c(in.range(-0.1, 1.1) * w, in.range(-0.1, 1.1) * h);
  const double r = in.range(3, 0.6 * std::min(w, h));
  const double a0 = in.range(0, 2 * M_PI);
  std::vector<cv::Point> quad;
  for (int k = 0; k < 4; ++k) {
    const double a = a0 + k * M_PI / 2 + in.range(-0.4, 0.4);
    const double rk = r * in.range(0.6, 1.4);
    quad.emplace_back(
        cv::Point(static_cast<int>(c.x + rk * std::cos(a)), static_cast<int>(c.y + rk * std::sin(a))));
  }
  const uint8_t style = in.byte();
  cv::fillConvexPoly(img, quad, rgb(g_cube.face_rgba));
  if (style & 1) cv::polylines(img, quad, true, rgb(g_cube.mark_rgba), 1 + (style >> 6));
  if (style & 2) {
    const int corner = (style >> 2) & 3;
    const cv::Point2d p = 0.78 * cv::Point2d(quad[corner]) + 0.22 * c;
    cv::circle(img, cv::Point(static_cast<int>(p.x), static_cast<int>(p.y)),
               std::max(1, static_cast<int>(r * 0.12)), rgb(g_cube.mark_rgba), cv::FILLED);
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* dir = std::getenv("VPP_CONFIG_DIR");
  g_cube = vpp_world::loadCubeSpec(std::string(dir ? dir : VPP_CONFIG_DIR) + "/cube.yaml");
  if (std::getenv("VPP_FUZZ_STATS")) std::atexit(printStats);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  FuzzInput in(data, size);
  const int width = 16 + in.byte() % 240, height = 16 + in.byte() % 240;
  Intrinsics k;
  k.width = width;
  k.height = height;
  k.fx = in.range(20, 2000);
  k.fy = in.byte() < 200 ? k.fx : in.range(20, 2000);
  k.cx = (width - 1) / 2.0 + in.range(-10, 10);
  k.cy = (height - 1) / 2.0 + in.range(-10, 10);

  DetectorOptions o;
  o.pose_method = static_cast<PoseMethod>(in.byte() % 4);  // visp, posit, posit_baseline, ippe
  o.segmentation.min_area_px = in.range(20, 400);

  const uint8_t shape = in.byte();
  cv::Mat img(height, width, CV_8UC3, cv::Scalar(in.byte(), in.byte(), in.byte()));
  const int faces = in.byte() % 5;
  for (int f = 0; f < faces; ++f) drawFace(in, img);
  // Noise: the rest of the bytes as (pixel, value) pairs.
  while (in.remaining() >= 4) {
    const int idx = in.word() % (width * height);
    img.data[idx * 3 + in.byte() % 3] = in.byte();
  }

  if (shape < 8) {  // a frame that does not match CameraInfo, or of another encoding
    cv::Mat bad =
        shape < 4 ? cv::Mat(height + 1, width, CV_8UC3, cv::Scalar::all(0)) : cv::Mat(height, width, CV_8UC1);
    try {
      detectCubes(bad, k, g_cube, o);
    } catch (const std::invalid_argument&) {
      return 0;
    }
    fail("a frame of the wrong size or encoding was not refused", shape);
  }

  const Detections d = detectCubes(img, k, g_cube, o);
  int valid = 0;
  for (const FaceDetection& f : d.faces) {
    const int s = static_cast<int>(f.status);
    if (s < 0 || s > static_cast<int>(FaceStatus::kPoseFailed)) fail("status out of range", s);
    ++g_status_count[s];
    if (f.status != FaceStatus::kOk) continue;
    ++valid;
    for (const Point2& c : f.corners) {
      if (!std::isfinite(c.x()) || !std::isfinite(c.y())) fail("valid face with a non-finite corner");
      if (c.x() < -1 || c.y() < -1 || c.x() > width || c.y() > height)
        fail("valid face corner outside", c.x(), c.y());
    }
    for (const Eigen::Isometry3d* T : {&f.camera_T_face, &f.camera_T_cube}) {
      const Eigen::Matrix3d R = T->linear();
      if (!T->matrix().allFinite()) fail("valid face with a non-finite pose");
      if ((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() > 1e-6)
        fail("pose rotation not orthonormal");
    }
    if (!(f.camera_T_face.translation().z() > 0))
      fail("valid face behind the camera", f.camera_T_face.translation().z());
    if (!(f.reprojection_rms_px <= o.max_reprojection_px + 1e-9))
      fail("reprojection beyond the bound", f.reprojection_rms_px);
  }
  if (valid != d.valid()) fail("valid() disagrees with the statuses", valid, d.valid());
  if ((d.chosen < 0) != (valid == 0))
    fail("chosen must be -1 exactly when no face is valid", d.chosen, valid);
  if (d.chosen >= 0 &&
      (d.chosen >= static_cast<int>(d.faces.size()) || d.faces[d.chosen].status != FaceStatus::kOk))
    fail("chosen is not a valid face", d.chosen);
  return 0;
}
