// perception_node's private parameters, declared once (README table generated from here).
#pragma once

#include <vector>

#include "vpp_perception/segmentation.h"
#include "vpp_ros/param_spec.h"

namespace vpp_perception {

inline std::vector<vpp_ros::ParamSpec> perceptionNodeParams() {
  using namespace vpp_ros::param;
  return {
      required("cube_config", "the cube's geometry and markings, config/cube.yaml"),
      text("tag_config", "",
           "config/tags.yaml: AprilTags are detected, on perception/tags, while someone subscribes, and for "
           "detect requests (empty: no tags)"),
      choice("pose_method", "visp", {"visp", "posit", "posit_baseline", "ippe"},
             "face pose from its four corners: ViSP's planar pose, coplanar POSIT, the report's POSIT, "
             "OpenCV's IPPE"),
      choice("segmentation", "chromaticity", {"chromaticity", "blue_channel"},
             "blue-face mask: chromaticity b/(r+g+b), or the report's blue-channel threshold"),
      choice("corners", "subpixel", {"subpixel", "harris"},
             "corner method: sub-pixel line fits, or the report's Harris"),
      number("chroma_threshold", SegmentationOptions{}.chroma_threshold, 0.34, 0.99, "",
             "chromaticity a blue pixel exceeds (above grey's 1/3, below pure blue)"),
      text("parts_config", "",
           "config/parts.yaml: parts without markers are served on perception/detect_parts from the "
           "registered "
           "depth (empty: no parts)"),
      text("part_models", "", "folder of the parts' ViSP .cao models (empty: parts/ beside ~parts_config)"),
      text("world_frame", "world", "frame the support plane and the parts' world poses are in (tf)"),
      text("camera_frame", "", "frame of the detections (empty: the image's frame_id)"),
      flag("publish_debug_image", true,
           "publish the overlay on perception/debug_image (only while subscribed)"),
      number("debug_image_rate", 0, 0, 1000, "Hz", "overlays per second of image time (0: every frame)"),
      number("debug_image_scale", 1, 0.05, 1, "", "overlay size, of the camera's"),
  };
}

}  // namespace vpp_perception
