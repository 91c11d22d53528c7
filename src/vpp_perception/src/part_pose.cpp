#include "vpp_perception/part_pose.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace vpp_perception {

namespace {
constexpr double kInlier = 0.003;            // m
constexpr double kFitSlack = 0.00005;        // m: fits this near the best one are alike to the depth
constexpr double kSeeThroughMargin = 0.005;  // m, as findDepthObjects's
constexpr double kSeeThroughCost = 0.005;    // m of mean distance for a part wholly seen through
// Hypotheses nearer each other than these are one.
constexpr double kDistinctMetres = 0.001;
constexpr double kDistinctRadians = 0.5 * M_PI / 180;
}  // namespace

DepthFit depthFit(const vpp_world::PartSpec& part, const Eigen::Isometry3d& world_T_part,
                  const std::vector<Eigen::Vector3d>& points) {
  DepthFit f;
  if (points.empty()) return f;
  const Eigen::Isometry3d part_T_world = world_T_part.inverse();
  int in = 0;
  double squares = 0;
  for (const auto& p : points) {
    const double d = std::abs(part.distance(part_T_world * p));
    f.mean_distance += d;
    squares += d * d;
    in += d <= kInlier;
  }
  const double n = points.size();
  f.mean_distance /= n;
  f.standard_error = std::sqrt(std::max(0.0, squares / n - f.mean_distance * f.mean_distance) / n);
  f.inlier_fraction = static_cast<double>(in) / points.size();
  return f;
}

PartPose refinePartPose(const DepthObject& object, const SupportPlane& plane,
                        const vpp_world::PartCatalogue& parts, PartTracker* tracker, const cv::Mat& grey,
                        const DepthView& depth, PoseSelection selection) {
  PartPose out;
  if (!object.known()) return out;
  const int part = object.hypotheses.front().part;
  const vpp_world::PartSpec& spec = parts.parts[part];
  const Eigen::Isometry3d camera_T_world = depth.world_T_camera.inverse();
  struct Candidate {
    int hypothesis;
    Eigen::Isometry3d world_T_part;
    DepthFit fit;
    double projection;
    bool tracked;
    PartTrackResult track;
    bool rested = false;
  };
  std::vector<Candidate> candidates;
  std::vector<Eigen::Isometry3d> tried;
  for (size_t i = 0; i < object.hypotheses.size() && static_cast<int>(tried.size()) < kRefinedHypotheses;
       ++i) {
    const PartHypothesis& h = object.hypotheses[i];
    if (h.part != part) continue;
    bool distinct = true;
    for (const auto& t : tried)
      distinct &=
          (t.translation() - h.world_T_part.translation()).norm() > kDistinctMetres ||
          Eigen::AngleAxisd(t.linear().transpose() * h.world_T_part.linear()).angle() > kDistinctRadians;
    if (!distinct) continue;
    tried.push_back(h.world_T_part);
    const double nan = std::numeric_limits<double>::quiet_NaN();
    candidates.push_back({static_cast<int>(i),
                          h.world_T_part,
                          depthFit(spec, h.world_T_part, object.cluster.points),
                          tracker ? tracker->projectionError(grey, camera_T_world * h.world_T_part) : nan,
                          false,
                          {}});
    if (!tracker) continue;
    const PartTrackResult r = tracker->refine(grey, &depth, camera_T_world * h.world_T_part);
    if (!r.ok) continue;
    const Eigen::Isometry3d tracked = depth.world_T_camera * r.camera_T_part;
    candidates.push_back({static_cast<int>(i), tracked, depthFit(spec, tracked, object.cluster.points),
                          r.projection_error_deg, true, r});
    Eigen::Isometry3d rested;
    if (!restOnPlane(spec.resting_faces[h.face], plane, tracked, kMaxRestTilt, &rested)) continue;
    candidates.push_back({static_cast<int>(i), rested, depthFit(spec, rested, object.cluster.points),
                          selection == PoseSelection::kEdgesAmongFits
                              ? tracker->projectionError(grey, camera_T_world * rested)
                              : nan,
                          true, r, true});
  }
  // The depth's fit, and what the camera sees through (a turn that swings the part over the
  // table it sees costs kSeeThroughCost a whole part seen through).
  std::vector<double> through(candidates.size());
  for (size_t k = 0; k < candidates.size(); ++k)
    through[k] = seeThroughFraction(spec, candidates[k].world_T_part, depth, kSeeThroughMargin);
  auto score = [&](const Candidate& c) {
    return c.fit.mean_distance + kSeeThroughCost * through[&c - &candidates[0]];
  };
  double best_fit = std::numeric_limits<double>::infinity();
  for (const auto& c : candidates) best_fit = std::min(best_fit, c.fit.mean_distance);
  const Candidate* best = &candidates.front();  // the least score
  for (const auto& c : candidates)
    if (score(c) < score(*best)) best = &c;
  // Fits within the best's standard error are alike to the depth: a rested pose among them wins.
  auto rests = [&](const Candidate& c) {
    return c.rested && score(c) <= score(*best) + best->fit.standard_error;
  };
  const Candidate* kept = nullptr;
  for (const auto& c : candidates) {
    if (selection == PoseSelection::kBestFit) {
      if (!kept || rests(c) > rests(*kept) || (rests(c) == rests(*kept) && score(c) < score(*kept)))
        kept = &c;
      continue;
    }
    if (c.fit.mean_distance > best_fit + kFitSlack) continue;
    const bool better = !kept || (std::isfinite(c.projection) &&
                                  (!std::isfinite(kept->projection) || c.projection < kept->projection));
    if (better) kept = &c;
  }
  out.part = part;
  out.hypothesis = kept->hypothesis;
  out.world_T_part = kept->world_T_part;
  out.camera_T_part = camera_T_world * kept->world_T_part;
  out.fit = kept->fit;
  out.tracked = kept->tracked;
  out.rested = kept->rested;
  out.projection_error_deg = kept->projection;
  out.track = kept->track;
  return out;
}

}  // namespace vpp_perception
