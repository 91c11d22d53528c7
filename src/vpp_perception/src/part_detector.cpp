#include "vpp_perception/part_detector.h"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace vpp_perception {

bool carriesTag(const DepthCluster& c, const SupportPlane& plane, const std::vector<Eigen::Vector3d>& tags) {
  constexpr double kMargin = 0.005;  // m
  for (const Eigen::Vector3d& t : tags) {
    const Eigen::Vector2d d = t.head<2>() - c.centre;
    const double along = std::cos(c.yaw) * d.x() + std::sin(c.yaw) * d.y();
    const double across = -std::sin(c.yaw) * d.x() + std::cos(c.yaw) * d.y();
    if (std::abs(along) <= 0.5 * c.length + kMargin && std::abs(across) <= 0.5 * c.width + kMargin &&
        plane.height(t) <= c.height + kMargin)
      return true;
  }
  return false;
}

PartDetector::PartDetector(vpp_world::PartCatalogue parts, std::string model_dir, DepthObjectOptions options)
    : parts_(std::move(parts)), model_dir_(std::move(model_dir)), options_(options) {}

PartDetector::~PartDetector() = default;

PartTracker& PartDetector::trackerFor(int part, const vpp_world::PinholeIntrinsics& k) {
  const bool same_k = k.fx == trackers_k_.fx && k.fy == trackers_k_.fy && k.cx == trackers_k_.cx &&
                      k.cy == trackers_k_.cy && k.width == trackers_k_.width &&
                      k.height == trackers_k_.height;
  if (!same_k) trackers_.clear(), trackers_k_ = k;
  auto& t = trackers_[part];
  if (!t)
    t = std::make_unique<PartTracker>(model_dir_ + "/" + parts_.parts[part].name + ".cao", k,
                                      PartTrackerOptions{});
  return *t;
}

PartScene PartDetector::detect(const cv::Mat& grey, const DepthView& view,
                               const std::vector<std::string>& refine, uint32_t seed,
                               const std::vector<Eigen::Vector3d>& tag_centres) {
  PartScene out;
  const DepthScene found = findDepthObjects(view, parts_, options_, seed);
  out.plane_found = found.plane_found;
  out.plane = found.plane;
  const auto start = std::chrono::steady_clock::now();
  std::vector<PartObservation> unknown;
  for (const DepthObject& o : found.objects) {
    PartObservation p;
    p.cluster = o.cluster;
    if (!o.known() || carriesTag(o.cluster, found.plane, tag_centres)) {
      unknown.push_back(std::move(p));
      continue;
    }
    const PartHypothesis& h = o.hypotheses.front();
    p.part = h.part;
    p.face = h.face;
    p.world_T_part = h.world_T_part;
    p.fit.mean_distance = h.mean_distance;
    p.fit.inlier_fraction = h.inlier_fraction;
    const std::string& name = parts_.parts[h.part].name;
    if (refine.empty() || std::find(refine.begin(), refine.end(), name) != refine.end()) {
      const PartPose kept = refinePartPose(o, found.plane, parts_, &trackerFor(h.part, view.k), grey, view);
      p.face = o.hypotheses[kept.hypothesis].face;
      p.world_T_part = kept.world_T_part;
      p.fit = kept.fit;
      p.refined = true;
      p.tracked = kept.tracked;
    }
    out.objects.push_back(std::move(p));
  }
  out.refine_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::stable_sort(out.objects.begin(), out.objects.end(),
                   [](const PartObservation& a, const PartObservation& b) {
                     return a.fit.mean_distance < b.fit.mean_distance;
                   });
  for (auto& u : unknown) out.objects.push_back(std::move(u));
  return out;
}

}  // namespace vpp_perception
