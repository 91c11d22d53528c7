// The four corners of a blue face region (report 2.2).
#pragma once

#include <functional>
#include <limits>
#include <opencv2/core.hpp>

#include "vpp_perception/segmentation.h"

namespace vpp_perception {

struct CornerOptions {
  enum class Method {
    kHarris,        // the report's: the 4 strongest Harris responses of the filled region (whole pixels)
    kSubpixelEdges  // default: each side's edge found to sub-pixel along its normal, lines fitted,
                    // intersected
  };
  Method method = Method::kSubpixelEdges;
  double min_side_px = 8;      // shorter sides: not a usable quad
  double edge_on_ratio = 0.2;  // shortest / longest side below this: seen nearly edge-on
};

// Which edge profiles count: the inside's mean level at least inside_min, the outside's
// at most outside_max, and the step between them at least min_contrast.
struct EdgeAcceptance {
  double inside_min = -std::numeric_limits<double>::infinity();
  double outside_max = std::numeric_limits<double>::infinity();
  double min_contrast = 0;
  double reach_px = 4;  // the profile runs this far inside and outside the rough side
};

// Refines a rough quad: along each side's normal, where `level(u, v)` (higher inside the
// quad than outside; negative: no sample there) crosses halfway between inside and
// outside; a line through those points; corners where the lines meet. False if a side
// has too few accepted profiles.
bool refineQuadEdges(const std::function<float(double, double)>& level, const Quad& rough,
                     const EdgeAcceptance& accept, Quad* out);

// Corners in the order they run around the outline (either direction); false if the
// outline is not a usable quadrilateral (`why` says which status).
bool findCorners(const FaceRegion& region, const cv::Mat& rgb, const SegmentationOptions& segmentation,
                 const CornerOptions& o, Quad* corners, FaceStatus* why);

}  // namespace vpp_perception
