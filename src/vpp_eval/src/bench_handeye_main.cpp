// bench_handeye: how well eye-in-hand calibration finds a camera put off its nominal mount,
// by number of poses and pixel noise, in the simulator without ROS.
//   bench_handeye --urdf U --config DIR --out DIR [--mount-error "tx ty tz roll pitch yaw"]
//                 [--poses 6,8,12,20] [--noise 0,2] [--repeats R] [--seed S]
// For each pose count the views of vpp_perception::handEyeViews around the tag board
// (config/tags.yaml) are reached by IK, rendered, noised (Gaussian sigma px per pixel), the
// board's pose found from its tags, and the mount calibrated; the error is against the
// simulator's true mount (evaluation only). Writes <out>/handeye.csv and summary.json.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

#include "vpp_perception/handeye.h"
#include "vpp_perception/tags.h"
#include "vpp_sim/harness_ik.h"
#include "vpp_sim/simulator.h"
#include "vpp_sim/tag_textures.h"
#include "vpp_world/task_config.h"
#include "vpp_world/tool_args.h"

namespace {

std::vector<double> list(const std::string& s) {
  std::vector<double> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) v.push_back(std::stod(item));
  if (v.empty()) throw std::invalid_argument("empty list '" + s + "'");
  return v;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

struct View {
  cv::Mat rgb;
  Eigen::Isometry3d base_T_hand;
};

}  // namespace

int main(int argc, char** argv) {
  const vpp_world::ToolArgs args(argc, argv);
  if (!args.require(
          {"--urdf", "--config", "--out"},
          "bench_handeye --urdf U --config DIR --out DIR [--mount-error \"tx ty tz roll pitch yaw\"] "
          "[--poses 6,8,12,20] [--noise 0,2] [--repeats R] [--seed S]"))
    return 2;
  try {
    const std::string config = args.get("--config"), out = args.get("--out");
    const std::vector<double> pose_counts = list(args.get("--poses", "6,8,12,20"));
    const std::vector<double> noises = list(args.get("--noise", "0,2"));
    const int repeats = static_cast<int>(args.count("--repeats", "5"));
    const unsigned seed = static_cast<unsigned>(args.count("--seed", "1"));
    if (repeats < 1) throw std::invalid_argument("--repeats must be positive");
    vpp_sim::SceneInputs scene = vpp_sim::loadSceneInputs(args.get("--urdf"), config);
    scene.sim.camera_mount_error =
        vpp_sim::parseCameraMountError(args.get("--mount-error", "3 -3 2.65 1.2 -1.2 1"));
    const vpp_sim::ArmVector observe = vpp_world::loadTaskConfig(config + "/task.yaml").q_observe;
    scene.sim.controller.initial_arm = observe;
    const vpp_world::TagSpec tags = vpp_world::loadTagSpec(config + "/tags.yaml");
    const Eigen::Vector3d centre = vpp_sim::tagBoardCentre(scene);
    const vpp_sim::TagMjcf board = vpp_sim::tagBoardMjcf(tags, centre);
    scene.extra_assets += board.assets;
    scene.extra_worldbody += board.worldbody;
    vpp_sim::Simulator sim(scene);
    sim.spawnCubes({});
    const vpp_perception::Intrinsics k = vpp_perception::fromPinhole(sim.wristIntrinsics());
    const int hand = vpp_sim::bodyId(sim.model(), vpp_sim::kCameraMountParent);
    const int camera = vpp_sim::cameraId(sim.model(), vpp_sim::kWristCamera);
    const Eigen::Isometry3d truth = vpp_sim::bodyPose(sim.model(), sim.data(), hand).inverse() *
                                    vpp_sim::cameraOpticalPose(sim.model(), sim.data(), camera);
    // The nominal camera's straight-down orientation at q_observe (what the robot believes).
    const int optical = vpp_sim::bodyId(sim.model(), "camera_optical");
    const Eigen::Matrix3d down = vpp_sim::bodyPose(sim.model(), sim.data(), optical).linear();
    const vpp_perception::TagDetector detector;

    std::ofstream csv(out + "/handeye.csv");
    csv << "poses,noise_px,repeat,reached,used,residual_mm,residual_deg,err_mm,err_deg\n";
    std::ostringstream json;
    json << "{\"mount_error\": \"" << args.get("--mount-error", "3 -3 2.65 1.2 -1.2 1")
         << "\", \"true_offset_mm\": " << 1e3 * scene.sim.camera_mount_error.transform().translation().norm()
         << ", \"results\": [";
    std::printf(
        "| poses | noise px | reached | median used | median residual mm | median residual deg | "
        "median err mm | median err deg | max err mm | max err deg "
        "|\n|---|---|---|---|---|---|---|---|---|---|\n");
    bool first = true;
    for (double n_d : pose_counts) {
      const int n = static_cast<int>(n_d);
      std::vector<View> views;
      for (int i = 0; i < n; ++i) {
        // As handeye_node does: a view out of reach is tried without its roll, then less tilted.
        bool there = false;
        for (double softer : vpp_perception::kHandEyeFallbacks) {
          bool ok = false;
          const Eigen::Isometry3d want = vpp_perception::handEyeView(centre, i, n, down, softer);
          const vpp_sim::ArmVector q = vpp_sim::harnessIk(sim.model(), "camera_optical", want, observe, &ok);
          there = ok && sim.teleportArm(q).ok();
          if (there) break;
        }
        if (!there) continue;
        vpp_sim::RgbImage img;
        sim.renderWrist(&img);
        views.push_back({cv::Mat(img.height, img.width, CV_8UC3, img.data.data()).clone(),
                         vpp_sim::bodyPose(sim.model(), sim.data(), hand)});
      }
      for (double sigma : noises) {
        std::vector<double> err_mm, err_deg, res_mm, res_deg, used_v;
        std::mt19937 rng(seed);
        for (int rep = 0; rep < (sigma > 0 ? repeats : 1); ++rep) {
          std::vector<vpp_perception::HandEyeSample> samples;
          for (const View& v : views) {
            cv::Mat img = v.rgb.clone();
            if (sigma > 0) {
              cv::Mat noise(img.size(), CV_16SC3), wide;
              cv::theRNG().state = rng();
              cv::randn(noise, 0, sigma);
              img.convertTo(wide, CV_16SC3);
              wide += noise;
              wide.convertTo(img, CV_8UC3);
            }
            const auto found = detector.detect(img, k, vpp_perception::tagSizes(tags), {});
            const vpp_perception::BoardPose b = vpp_perception::estimateBoardPose(found, tags.board, k, 4);
            if (b.ok) samples.push_back({v.base_T_hand, b.camera_T_board});
          }
          const vpp_perception::HandEyeResult r = vpp_perception::calibrateEyeInHand(samples);
          const double e_mm = r.ok ? vpp_perception::translationErrorMm(r.hand_T_camera, truth) : -1;
          const double e_deg = r.ok ? vpp_perception::rotationErrorDeg(r.hand_T_camera, truth) : -1;
          csv << n << "," << sigma << "," << rep << "," << views.size() << "," << samples.size() << ","
              << r.residual_mm << "," << r.residual_deg << "," << e_mm << "," << e_deg << "\n";
          if (!r.ok) {
            std::printf("%d poses, sigma %.0f, repeat %d: %s\n", n, sigma, rep, r.why.c_str());
            continue;
          }
          err_mm.push_back(e_mm);
          err_deg.push_back(e_deg);
          res_mm.push_back(r.residual_mm);
          res_deg.push_back(r.residual_deg);
          used_v.push_back(static_cast<double>(samples.size()));
        }
        const double max_mm = err_mm.empty() ? -1 : *std::max_element(err_mm.begin(), err_mm.end());
        const double max_deg = err_deg.empty() ? -1 : *std::max_element(err_deg.begin(), err_deg.end());
        std::printf("| %d | %.0f | %zu | %.0f | %.3f | %.4f | %.4f | %.5f | %.4f | %.5f |\n", n, sigma,
                    views.size(), median(used_v), median(res_mm), median(res_deg), median(err_mm),
                    median(err_deg), max_mm, max_deg);
        json << (first ? "" : ",") << "\n  {\"poses\": " << n << ", \"noise_px\": " << sigma
             << ", \"reached\": " << views.size() << ", \"runs\": " << err_mm.size()
             << ", \"median_residual_mm\": " << median(res_mm)
             << ", \"median_residual_deg\": " << median(res_deg) << ", \"median_err_mm\": " << median(err_mm)
             << ", \"median_err_deg\": " << median(err_deg) << ", \"max_err_mm\": " << max_mm
             << ", \"max_err_deg\": " << max_deg << "}";
        first = false;
      }
    }
    json << "\n]}\n";
    std::ofstream(out + "/summary.json") << json.str();
    std::printf("wrote %s/{handeye.csv,summary.json}\n", out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_handeye: %s\n", e.what());
    return 1;
  }
  return 0;
}
