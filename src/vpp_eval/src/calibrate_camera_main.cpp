// calibrate_camera: calibrates the wrist camera from simulated views of a checkerboard and
// compares with the camera model the simulator compiled.
//   calibrate_camera --urdf U --config DIR --out DIR [--gl auto|egl|osmesa]
// Writes <out>/calibration.json, <out>/wrist_camera.yaml (ROS's calibration format, as
// camera_calibration writes it and camera_info_manager reads it) and <out>/view_0.png;
// prints a table.
#include <camera_calibration_parsers/parse.h>
#include <sensor_msgs/CameraInfo.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "calibration_views.h"
#include "vpp_world/tool_args.h"

int main(int argc, char** argv) {
  const vpp_world::ToolArgs args(argc, argv);
  if (!args.require({"--urdf", "--config", "--out"},
                    "calibrate_camera --urdf U --config DIR --out DIR [--gl auto|egl|osmesa]"))
    return 2;
  try {
    const vpp_perception::Checkerboard board;
    vpp_world::PinholeIntrinsics truth;
    const std::vector<cv::Mat> views =
        vpp_perception::checkerboardViews(args.get("--urdf"), args.get("--config"), board,
                                          vpp_sim::parseGlBackend(args.get("--gl", "auto")), &truth);
    if (!views.empty()) {
      cv::Mat bgr;
      cv::cvtColor(views[0], bgr, cv::COLOR_RGB2BGR);
      cv::imwrite(args.get("--out") + "/view_0.png", bgr);
    }
    const vpp_perception::CalibrationResult r = vpp_perception::calibrateFromViews(views, board, true);
    if (!r.ok) throw std::runtime_error(r.message);
    const auto& k = r.intrinsics;
    auto rel = [](double est, double t) { return 100.0 * (est - t) / t; };
    std::printf("\nwrist camera calibration from %d of %zu simulated views (goal: within 0.1%%)\n",
                r.views_used, views.size());
    std::printf("| parameter | model | calibrated | error %% |\n|---|---|---|---|\n");
    std::printf("| fx | %.3f | %.3f | %+.4f |\n| fy | %.3f | %.3f | %+.4f |\n", truth.fx, k.fx,
                rel(k.fx, truth.fx), truth.fy, k.fy, rel(k.fy, truth.fy));
    std::printf("| cx | %.3f | %.3f | %+.4f |\n| cy | %.3f | %.3f | %+.4f |\n", truth.cx, k.cx,
                rel(k.cx, truth.cx), truth.cy, k.cy, rel(k.cy, truth.cy));
    std::printf("reprojection RMS %.3f px\n", r.rms_px);
    sensor_msgs::CameraInfo info;
    info.width = static_cast<uint32_t>(k.width);
    info.height = static_cast<uint32_t>(k.height);
    info.distortion_model = "plumb_bob";
    info.D.assign(k.distortion.begin(), k.distortion.end());
    info.K = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
    info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    info.P = {k.fx, 0, k.cx, 0, 0, k.fy, k.cy, 0, 0, 0, 1, 0};
    const std::string yaml = args.get("--out") + "/wrist_camera.yaml";
    if (!camera_calibration_parsers::writeCalibration(yaml, "wrist_camera", info))
      throw std::runtime_error("cannot write " + yaml);
    std::printf("ROS calibration file: %s\n", yaml.c_str());
    std::ofstream(args.get("--out") + "/calibration.json")
        << "{\"views\": " << r.views_used << ", \"rms_px\": " << r.rms_px
        << ",\n \"model\": {\"fx\": " << truth.fx << ", \"fy\": " << truth.fy << ", \"cx\": " << truth.cx
        << ", \"cy\": " << truth.cy << "},\n \"calibrated\": {\"fx\": " << k.fx << ", \"fy\": " << k.fy
        << ", \"cx\": " << k.cx << ", \"cy\": " << k.cy
        << "},\n \"error_percent\": {\"fx\": " << rel(k.fx, truth.fx) << ", \"fy\": " << rel(k.fy, truth.fy)
        << ", \"cx\": " << rel(k.cx, truth.cx) << ", \"cy\": " << rel(k.cy, truth.cy) << "}}\n";
  } catch (const std::exception& e) {
    std::fprintf(stderr, "calibrate_camera: %s\n", e.what());
    return 1;
  }
  return 0;
}
