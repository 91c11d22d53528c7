#include "vpp_perception/tags.h"

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/detection/vpDetectorAprilTag.h>

#include <algorithm>
#include <cstring>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "vpp_perception/corners.h"
#include "vpp_perception/detector.h"
#include "vpp_perception/segmentation.h"

namespace vpp_perception {

const char* tagStatusName(TagStatus s) {
  switch (s) {
    case TagStatus::kOk:
      return "ok";
    case TagStatus::kUnknownId:
      return "unknown_id";
    case TagStatus::kCutByBorder:
      return "cut_by_border";
    case TagStatus::kTooSmall:
      return "too_small";
    case TagStatus::kPoseFailed:
      return "pose_failed";
  }
  return "?";
}

TagSizeOf tagSizes(const vpp_world::TagSpec& spec) {
  return [spec](int id) {
    int object = -1;
    vpp_world::CubeFace face = vpp_world::CubeFace::kPosZ;
    if (spec.findTag(id, &object, &face)) return spec.tagSize(object, face);
    if (id >= spec.board.first_id && id < spec.board.first_id + spec.board.count())
      return spec.board.tag_size;
    return 0.0;
  };
}

std::vector<TaggedCubeFace> taggedCubeFaces(const std::vector<TagDetection>& tags,
                                            const vpp_world::TagSpec& spec) {
  std::vector<TaggedCubeFace> out;
  for (const TagDetection& t : tags) {
    TaggedCubeFace f;
    if (!spec.findTag(t.id, &f.cube, nullptr)) continue;
    f.tag_id = t.id;
    f.status = t.status;
    f.corners = t.corners;
    f.reprojection_rms_px = t.reprojection_rms_px;
    // The shoelace area of the quadrilateral.
    for (int i = 0; i < 4; ++i) {
      const Point2 &a = t.corners[i], &b = t.corners[(i + 1) % 4];
      f.area_px += 0.5 * (a.x() * b.y() - b.x() * a.y());
    }
    f.area_px = std::abs(f.area_px);
    f.size = spec.faceSizeOfTag(t.id);
    f.camera_T_face = t.camera_T_tag * vpp_world::faceInTagFrame(f.size);
    f.camera_T_cube = f.camera_T_face;
    f.camera_T_cube.translation() = f.camera_T_face * (0.5 * f.size);
    out.push_back(f);
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const TaggedCubeFace& a, const TaggedCubeFace& b) { return a.area_px > b.area_px; });
  return out;
}

struct TagDetector::Impl {
  // detect() changes the detector's state: one detection at a time.
  mutable vpDetectorAprilTag detector{vpDetectorAprilTag::TAG_36h11,
                                      vpDetectorAprilTag::HOMOGRAPHY_VIRTUAL_VS};
};

TagDetector::TagDetector() : impl_(new Impl) {}
TagDetector::~TagDetector() = default;

namespace {

float darknessAt(const cv::Mat& gray, double u, double v) {
  const float g = bilinearAt(gray, 1, u, v, [](const uint8_t* p) { return static_cast<float>(p[0]); });
  if (g < 0) return -1;
  return std::max(0.0f, 255.0f - g);  // rounding must not make white "outside the image"
}

double shortestSide(const Quad& q) {
  double s = 1e18;
  for (int i = 0; i < 4; ++i) s = std::min(s, (q[(i + 1) % 4] - q[i]).norm());
  return s;
}

}  // namespace

std::vector<TagDetection> TagDetector::detect(const cv::Mat& rgb, const Intrinsics& k, const TagSizeOf& size,
                                              const TagOptions& o) const {
  if (rgb.type() != CV_8UC3 || rgb.cols != k.width || rgb.rows != k.height) {
    throw std::invalid_argument("detectTags: the image must be 8-bit RGB of " + std::to_string(k.width) +
                                "x" + std::to_string(k.height));
  }
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  vpImage<unsigned char> image(static_cast<unsigned>(gray.rows), static_cast<unsigned>(gray.cols));
  for (int r = 0; r < gray.rows; ++r) std::memcpy(image[r], gray.ptr<uint8_t>(r), gray.cols);
  vpDetectorAprilTag& det = impl_->detector;
  det.detect(image);
  const vpCameraParameters cam(k.fx, k.fy, k.cx, k.cy);
  std::vector<TagDetection> out;
  for (size_t i = 0; i < det.getNbObjects(); ++i) {
    TagDetection t;
    const std::vector<int> ids = det.getTagsId();
    t.id = ids[i];
    // The detector's corners run counter-clockwise from the upright tag's bottom-left;
    // M1..M4 run clockwise from its top-left.
    const std::vector<vpImagePoint> p = det.getPolygon(i);
    for (int m = 0; m < 4; ++m) t.corners[m] = Point2(p[3 - m].get_u(), p[3 - m].get_v());
    t.side_px = shortestSide(t.corners);
    t.tag_size = size(t.id);
    bool near_border = false;
    for (const Point2& c : t.corners) {
      near_border = near_border || c.x() < o.border_margin_px || c.y() < o.border_margin_px ||
                    c.x() > k.width - 1 - o.border_margin_px || c.y() > k.height - 1 - o.border_margin_px;
    }
    if (t.tag_size <= 0) {
      t.status = TagStatus::kUnknownId;
    } else if (near_border) {
      t.status = TagStatus::kCutByBorder;
    } else if (t.side_px < o.min_side_px) {
      t.status = TagStatus::kTooSmall;
    }
    if (t.status != TagStatus::kOk) {
      out.push_back(t);
      continue;
    }
    if (o.visp_tag_pose) {
      vpHomogeneousMatrix cMo;
      if (!det.getPose(i, t.tag_size, cam, cMo)) {
        t.status = TagStatus::kPoseFailed;
      } else {
        // ViSP's tag frame has y up and z out of the tag: half a turn about x to ours.
        Eigen::Isometry3d c_T_visp = Eigen::Isometry3d::Identity();
        for (int r = 0; r < 3; ++r) {
          for (int c = 0; c < 3; ++c) c_T_visp.linear()(r, c) = cMo[r][c];
          c_T_visp.translation()[r] = cMo[r][3];
        }
        t.camera_T_tag = c_T_visp * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
      }
    } else {
      if (o.refine_corners) {
        EdgeAcceptance accept;
        accept.min_contrast = 40;
        accept.reach_px = std::clamp(0.4 * t.side_px / 8, 1.0, 4.0);  // inside the black border's cell
        Quad refined;
        if (refineQuadEdges([&](double u, double v) { return darknessAt(gray, u, v); }, t.corners, accept,
                            &refined)) {
          t.corners = refined;
          t.refined = true;
        }
      }
      if (k.distorted()) t.corners = undistortQuad(t.corners, k);
      const PoseResult r = estimatePose(o.pose_method, vpp_world::tagCorners(t.tag_size), t.corners, k);
      if (!r.ok) t.status = TagStatus::kPoseFailed;
      t.camera_T_tag = r.camera_T_face;
    }
    if (t.status == TagStatus::kOk) {
      t.reprojection_rms_px =
          reprojectionRms(t.camera_T_tag, vpp_world::tagCorners(t.tag_size), t.corners, k);
      if (t.reprojection_rms_px > o.max_reprojection_px) t.status = TagStatus::kPoseFailed;
    }
    out.push_back(t);
  }
  return out;
}

BoardPose estimateBoardPose(const std::vector<TagDetection>& tags, const vpp_world::TagBoard& board,
                            const Intrinsics& k, int min_tags) {
  std::vector<Eigen::Vector3d> model;
  std::vector<Point2> image;
  BoardPose b;
  for (const TagDetection& t : tags) {
    const int index = t.id - board.first_id;
    if (t.status != TagStatus::kOk || index < 0 || index >= board.count()) continue;
    const Eigen::Isometry3d board_T_tag = vpp_world::boardTagFrame(board, index);
    const auto corners = vpp_world::tagCorners(board.tag_size);
    for (int m = 0; m < 4; ++m) {
      model.push_back(board_T_tag * corners[m]);
      image.push_back(t.corners[m]);
    }
    ++b.tags;
  }
  if (b.tags < min_tags) return b;
  const PoseResult r = estimatePoseVisp(model, image, k);
  b.ok = r.ok;
  b.camera_T_board = r.camera_T_face;
  b.reprojection_rms_px = r.reprojection_rms_px;
  return b;
}

}  // namespace vpp_perception
