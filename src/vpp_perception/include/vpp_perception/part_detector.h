// Parts and unknown objects in one registered colour + depth frame: findDepthObjects' clusters
// and hypotheses, each known one of the kinds asked refined by refinePartPose (one
// PartTracker per kind, built on first use from config/parts/<name>.cao). ROS-free.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "vpp_perception/depth_objects.h"
#include "vpp_perception/part_pose.h"

namespace vpp_perception {

struct PartObservation {
  DepthCluster cluster;
  int part = -1;  // into the catalogue; -1: an unknown object
  int face = -1;  // its resting face
  Eigen::Isometry3d world_T_part = Eigen::Isometry3d::Identity();
  DepthFit fit;
  bool refined = false, tracked = false;
};

struct PartScene {
  bool plane_found = false;
  SupportPlane plane;
  std::vector<PartObservation> objects;  // known first (best fit first), then unknown
  double refine_seconds = 0;             // wall time in the tracker
};

// Objects carrying a tag are tagged objects, not parts without markers (a tagged box has a
// plain box's shape): whether the cluster's footprint, grown by 5 mm, and its height above
// `plane` (plus 5 mm) hold one of the decoded tags' centres (`tags`, world).
bool carriesTag(const DepthCluster& cluster, const SupportPlane& plane,
                const std::vector<Eigen::Vector3d>& tags);

class PartDetector {
 public:
  // `model_dir` holds <name>.cao for every part of `parts`.
  PartDetector(vpp_world::PartCatalogue parts, std::string model_dir, DepthObjectOptions options = {});
  ~PartDetector();
  // `refine`: the kinds refined (empty: all). `grey` is the colour frame registered to `view`.
  // `tag_centres` (world): the decoded tags in the frame; objects carrying one (carriesTag) are
  // unknown, and not refined.
  PartScene detect(const cv::Mat& grey, const DepthView& view, const std::vector<std::string>& refine,
                   uint32_t seed = 1, const std::vector<Eigen::Vector3d>& tag_centres = {});
  const vpp_world::PartCatalogue& parts() const { return parts_; }
  const DepthObjectOptions& options() const { return options_; }

 private:
  PartTracker& trackerFor(int part, const vpp_world::PinholeIntrinsics& k);

  vpp_world::PartCatalogue parts_;
  std::string model_dir_;
  DepthObjectOptions options_;
  vpp_world::PinholeIntrinsics trackers_k_{};
  std::map<int, std::unique_ptr<PartTracker>> trackers_;
};

}  // namespace vpp_perception
