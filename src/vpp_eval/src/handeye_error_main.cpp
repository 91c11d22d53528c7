// handeye_error: a hand-eye calibration file against the simulator's true camera mount
// (the URDF's nominal one moved by the camera_mount_error the simulator ran with). This is
// evaluation code: it reads the truth no product node may read.
//   handeye_error --urdf U --config DIR --mount FILE [--mount-error "tx ty tz r p y"] [--summary JSON]
// Prints the error; with --summary adds err_mm, err_deg (and the truth) to that JSON object.
#include <cstdio>
#include <fstream>
#include <sstream>

#include "vpp_perception/handeye.h"
#include "vpp_sim/sim_options.h"
#include "vpp_world/camera_mount.h"
#include "vpp_world/json.h"
#include "vpp_world/tool_args.h"

int main(int argc, char** argv) {
  const vpp_world::ToolArgs args(argc, argv);
  if (!args.require({"--urdf", "--config", "--mount"},
                    "handeye_error --urdf U --config DIR --mount FILE [--mount-error \"tx ty tz r p y\"] "
                    "[--summary JSON]"))
    return 2;
  try {
    vpp_sim::CameraMountError e =
        vpp_sim::loadSimOptions(args.get("--config") + "/sim.yaml").camera_mount_error;
    if (!args.get("--mount-error", "").empty()) e = vpp_sim::parseCameraMountError(args.get("--mount-error"));
    const vpp_world::CameraMount nominal = vpp_world::nominalCameraMount(args.get("--urdf"));
    const vpp_world::CameraMount got = vpp_world::loadCameraMount(args.get("--mount"));
    const Eigen::Isometry3d truth = nominal.hand_T_optical * e.transform();
    const double err_mm = vpp_perception::translationErrorMm(got.hand_T_optical, truth);
    const double err_deg = vpp_perception::rotationErrorDeg(got.hand_T_optical, truth);
    const double off_mm = vpp_perception::translationErrorMm(nominal.hand_T_optical, truth);
    const double off_deg = vpp_perception::rotationErrorDeg(nominal.hand_T_optical, truth);
    std::printf(
        "hand-eye: %d poses, residual %.4f mm %.5f deg; against the true mount %.4f mm, %.5f deg "
        "(the nominal mount was %.3f mm, %.3f deg off)\n",
        got.poses, got.residual_mm, got.residual_deg, err_mm, err_deg, off_mm, off_deg);
    const std::string summary = args.get("--summary", "");
    if (!summary.empty()) {
      std::ifstream in(summary);
      std::stringstream text;
      text << in.rdbuf();
      std::string json = text.str();
      const size_t end = json.rfind('}');
      if (end == std::string::npos) throw std::runtime_error(summary + ": not a JSON object");
      std::ostringstream mount_error;
      mount_error << e.translation_mm.transpose() << " " << e.rotation_deg.transpose();
      // The node's summary object gains these members, written by the one JSON writer.
      const std::string added = vpp_world::Json::object()
                                    .set("err_mm", err_mm)
                                    .set("err_deg", err_deg)
                                    .set("nominal_off_mm", off_mm)
                                    .set("nominal_off_deg", off_deg)
                                    .set("mount_error", mount_error.str())
                                    .dump(0);
      json.insert(end, ", " + added.substr(1, added.size() - 2));
      std::ofstream(summary) << json;
    }
  } catch (const std::exception& ex) {
    std::fprintf(stderr, "handeye_error: %s\n", ex.what());
    return 1;
  }
  return 0;
}
