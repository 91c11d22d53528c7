// The four corners of a blue face region (seed 2.2).
#pragma once

#include <opencv2/core.hpp>

#include "vpp_perception/segmentation.h"

namespace vpp_perception {

struct CornerOptions {
  enum class Method {
    kHarris,        // the seed's: the 4 strongest Harris responses of the filled region (whole pixels)
    kSubpixelEdges  // default: each side's edge found to sub-pixel along its normal, lines fitted,
                    // intersected
  };
  Method method = Method::kSubpixelEdges;
  double min_side_px = 8;      // shorter sides: not a usable quad
  double edge_on_ratio = 0.2;  // shortest / longest side below this: seen nearly edge-on
};

// Corners in the order they run around the outline (either direction); false if the
// outline is not a usable quadrilateral (`why` says which status).
bool findCorners(const FaceRegion& region, const cv::Mat& rgb, const SegmentationOptions& segmentation,
                 const CornerOptions& o, Quad* corners, FaceStatus* why);

}  // namespace vpp_perception
