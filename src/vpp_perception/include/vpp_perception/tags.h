// AprilTag 36h11 detection and pose, ROS-free: ViSP's vpDetectorAprilTag finds and decodes
// the tags; each black square's sides are then refined to sub-pixel (refineQuadEdges) and
// its pose computed by the project's methods (pose.h), or taken from ViSP's own tag pose.
#pragma once

#include <functional>
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "vpp_perception/pose.h"
#include "vpp_perception/types.h"
#include "vpp_world/tag_model.h"

namespace vpp_perception {

enum class TagStatus {
  kOk = 0,
  kUnknownId,    // decoded, but no size is configured for its id: no pose
  kCutByBorder,  // a corner within border_margin_px of the image border
  kTooSmall,     // the black square's shortest side below min_side_px
  kPoseFailed,   // no pose, or one reprojecting worse than max_reprojection_px
};
const char* tagStatusName(TagStatus s);

struct TagOptions {
  PoseMethod pose_method = PoseMethod::kVisp;
  bool visp_tag_pose = false;  // ViSP's own pose (HOMOGRAPHY_VIRTUAL_VS on its corners) instead
  bool refine_corners = true;  // sub-pixel sides; off: the detector's corners as they come
  double min_side_px = 24;     // 3 px a cell of a 36h11 tag's 8
  double border_margin_px = 2;
  double max_reprojection_px = 2.0;
};

struct TagDetection {
  int id = -1;
  TagStatus status = TagStatus::kOk;
  double tag_size = 0;   // m, from the configuration (0: unknown id)
  Quad corners{};        // M1..M4 of vpp_world::tagCorners, in an ideal camera's pixels
  double side_px = 0;    // shortest side
  bool refined = false;  // the sides were refined to sub-pixel (else the detector's corners)
  Eigen::Isometry3d camera_T_tag = Eigen::Isometry3d::Identity();
  double reprojection_rms_px = 0;
};

// Tag sizes by id (m); 0 for an id the configuration does not know.
using TagSizeOf = std::function<double(int id)>;
TagSizeOf tagSizes(const vpp_world::TagSpec& spec);

class TagDetector {
 public:
  TagDetector();  // the tag36h11 family
  ~TagDetector();
  TagDetector(const TagDetector&) = delete;
  TagDetector& operator=(const TagDetector&) = delete;

  // `rgb` must be CV_8UC3 with the size in `k`; throws std::invalid_argument otherwise.
  // Every decoded tag is returned, with a status; an empty list: no tag of the family.
  std::vector<TagDetection> detect(const cv::Mat& rgb, const Intrinsics& k, const TagSizeOf& size,
                                   const TagOptions& o) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A tagged object's face (a tagged cube's or box's), from the tag on it, as perception
// reports the marked cubes' faces.
struct TaggedCubeFace {
  int tag_id = -1;
  int cube = -1;                                   // which tagged object (vpp_world::TagSpec::findTag)
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // the face's extents (vpp_world::faceExtents)
  TagStatus status = TagStatus::kOk;
  Quad corners{};      // the tag's M1..M4 (vpp_world::tagCornersInFaceFrame in the face frame)
  double area_px = 0;  // of the tag's black square
  Eigen::Isometry3d camera_T_face = Eigen::Isometry3d::Identity();  // vpp_world::faceInTagFrame
  Eigen::Isometry3d camera_T_cube = Eigen::Isometry3d::Identity();  // object centre, face axes
  double reprojection_rms_px = 0;
};

// The tags of `tags` that are on tagged objects, as faces, largest first (board tags and
// unknown ids are left out).
std::vector<TaggedCubeFace> taggedCubeFaces(const std::vector<TagDetection>& tags,
                                            const vpp_world::TagSpec& spec);

// The board's pose from every valid tag of it in view (all their corners in one ViSP
// virtual-visual-servoing pose); ok false with fewer than `min_tags`.
struct BoardPose {
  bool ok = false;
  int tags = 0;
  Eigen::Isometry3d camera_T_board = Eigen::Isometry3d::Identity();
  double reprojection_rms_px = 0;
};
BoardPose estimateBoardPose(const std::vector<TagDetection>& tags, const vpp_world::TagBoard& board,
                            const Intrinsics& k, int min_tags = 2);

}  // namespace vpp_perception
