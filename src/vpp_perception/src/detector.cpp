#include "vpp_perception/detector.h"

#include <opencv2/calib3d.hpp>
#include <stdexcept>

namespace vpp_perception {

const char* statusName(FaceStatus s) {
  switch (s) {
    case FaceStatus::kOk:
      return "ok";
    case FaceStatus::kCutByBorder:
      return "cut_by_border";
    case FaceStatus::kNoDot:
      return "no_dot";
    case FaceStatus::kAmbiguousDot:
      return "ambiguous_dot";
    case FaceStatus::kNotQuad:
      return "not_quad";
    case FaceStatus::kEdgeOn:
      return "edge_on";
    case FaceStatus::kPoseFailed:
      return "pose_failed";
  }
  return "?";
}

namespace {

// Pixel centres are at integer coordinates, so the image spans [-0.5, size - 0.5].
bool insideImage(const Quad& q, int cols, int rows) {
  for (const Point2& c : q) {
    if (!(c.x() >= -0.5 && c.y() >= -0.5 && c.x() <= cols - 0.5 && c.y() <= rows - 0.5)) return false;
  }
  return true;
}

}  // namespace

Quad undistortQuad(const Quad& q, const Intrinsics& k) {
  std::vector<cv::Point2d> in, out;
  for (const auto& p : q) in.emplace_back(p.x(), p.y());
  const cv::Matx33d kmat(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  cv::undistortPoints(in, out, kmat, std::vector<double>(k.distortion.begin(), k.distortion.end()),
                      cv::noArray(), kmat);
  Quad r;
  for (int i = 0; i < 4; ++i) r[i] = Point2(out[i].x, out[i].y);
  return r;
}

int Detections::valid() const {
  int n = 0;
  for (const auto& f : faces) n += f.status == FaceStatus::kOk;
  return n;
}

Detections detectCubes(const cv::Mat& rgb, const Intrinsics& k, const vpp_world::CubeSpec& cube,
                       const DetectorOptions& o) {
  if (rgb.empty() || rgb.type() != CV_8UC3) throw std::invalid_argument("image must be 8-bit RGB");
  if (rgb.cols != k.width || rgb.rows != k.height) {
    throw std::invalid_argument("image is " + std::to_string(rgb.cols) + "x" + std::to_string(rgb.rows) +
                                ", the camera model " + std::to_string(k.width) + "x" +
                                std::to_string(k.height));
  }
  const std::array<Eigen::Vector3d, 4> model = vpp_world::blueCornersInFaceFrame(cube);
  const Eigen::Vector3d centre = vpp_world::cubeCentreInFaceFrame(cube);
  Detections out;
  out.dark = darkFrame(rgb);
  if (out.dark) return out;
  for (const FaceRegion& region : segmentBlueFaces(rgb, o.segmentation)) {
    FaceDetection f;
    f.area_px = region.area;
    f.dot = region.dot;
    Quad found;
    if (region.touches_border) {
      f.status = FaceStatus::kCutByBorder;
    } else if (!findCorners(region, rgb, o.segmentation, o.corners, &found, &f.status)) {
      // status set by findCorners
    } else if (!insideImage(found, rgb.cols, rgb.rows)) {
      // The outline clears the border but a corner fitted from its edges lies beyond it: the
      // corner is out of view.
      f.corners = found;
      f.status = FaceStatus::kCutByBorder;
    } else if (!region.has_dot) {
      f.corners = found;
      f.status = FaceStatus::kNoDot;
    } else if (!orderCorners(found, region.dot, o.ordering, &f.corners, &f.status)) {
      f.corners = found;
    } else {
      if (k.distorted()) f.corners = undistortQuad(f.corners, k);
      const PoseResult p = estimatePose(o.pose_method, model, f.corners, k);
      if (!p.ok || p.reprojection_rms_px > o.max_reprojection_px) {
        f.status = FaceStatus::kPoseFailed;
      } else {
        f.camera_T_face = p.camera_T_face;
        f.camera_T_cube = p.camera_T_face * Eigen::Translation3d(centre);
        f.reprojection_rms_px = p.reprojection_rms_px;
      }
    }
    if (f.status == FaceStatus::kOk && out.chosen < 0) out.chosen = static_cast<int>(out.faces.size());
    out.faces.push_back(f);
  }
  return out;
}

}  // namespace vpp_perception
