// bench_pose: the report's section 3.2 redone, then the general case it never tried.
//   bench_pose --urdf U --config DIR --out DIR [--trials N] [--seed S] [--mode pose|timing]
// pose:   camera fixed at q_observe, N cubes at random positions over the visible table and
//         random yaw; then N cubes on random faces with the camera tilted up to 30 deg; then
//         max(50, N/5) at q_observe for each robustness level (pixel noise sigma 2, 5, 10;
//         light x0.3, x0.6, x1.5; radial distortion k1 = +-0.05 in the intrinsics).
//         Every pose method on every frame: <out>/pose.csv, <out>/summary.json. At q_observe
//         and tilted, the tagged cube of config/tags.yaml at the same pose: apriltag_* rows.
// timing: the default pipeline (segmentation + corners + ViSP pose) per 1024 x 1024 frame,
//         one thread: <out>/timing.csv, <out>/summary.json.
// Ground truth comes from the simulator: this is evaluation code.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

#include "vpp_eval/percentile.h"
#include "vpp_perception/detector.h"
#include "vpp_perception/tags.h"
#include "vpp_sim/harness_ik.h"
#include "vpp_sim/simulator.h"
#include "vpp_sim/tag_textures.h"
#include "vpp_world/json.h"
#include "vpp_world/task_config.h"
#include "vpp_world/tool_args.h"

namespace {

using vpp_eval::percentile;

using vpp_perception::PoseMethod;
const PoseMethod kMethods[] = {PoseMethod::kVisp, PoseMethod::kPosit, PoseMethod::kPositBaseline,
                               PoseMethod::kIppe};
constexpr const char* kTaggedCube = "tagged_cube";
const Eigen::Isometry3d kParked(Eigen::Translation3d(2, 2, 0.1));

// The tag variants: the project's methods on the refined corners, and ViSP's own tag pose.
struct TagVariant {
  const char* name;
  PoseMethod method;
  bool visp_tag_pose;
};
const TagVariant kTagVariants[] = {{"apriltag_visp", PoseMethod::kVisp, false},
                                   {"apriltag_ippe", PoseMethod::kIppe, false},
                                   {"apriltag_visp_tag", PoseMethod::kVisp, true}};

struct Row {
  std::string method, scenario;
  int trial = 0;
  bool detected = false;
  double pos_mm = 0, xy_mm = 0, yaw_deg = 0, rot_deg = 0;
  Eigen::Vector3d true_t{0, 0, 0}, est_t{0, 0, 0};
};

cv::Mat frame(vpp_sim::Simulator* sim) {
  vpp_sim::RgbImage img;
  sim->renderWrist(&img);
  return cv::Mat(img.height, img.width, CV_8UC3, img.data.data()).clone();
}

Row compare(const Eigen::Isometry3d& estimate, const Eigen::Isometry3d& truth) {
  Row r;
  r.detected = true;
  const Eigen::Vector3d d = estimate.translation() - truth.translation();
  r.pos_mm = 1e3 * d.norm();
  r.xy_mm = 1e3 * d.head<2>().norm();
  const Eigen::Matrix3d rel = truth.linear().transpose() * estimate.linear();
  r.rot_deg = Eigen::AngleAxisd(rel).angle() * 180 / M_PI;
  r.yaw_deg = std::abs(std::atan2(rel(1, 0), rel(0, 0))) * 180 / M_PI;
  r.true_t = truth.translation();
  r.est_t = estimate.translation();
  return r;
}

// Compares a detection with the cube face whose normal it matches best.
Row evaluate(const vpp_perception::FaceDetection& f, const vpp_sim::CubePose& cube,
             const Eigen::Isometry3d& world_T_cam, const vpp_world::CubeSpec& spec) {
  const Eigen::Isometry3d cam_T_cube =
      world_T_cam.inverse() * Eigen::Translation3d(cube.position) * cube.orientation;
  double best = -2;
  Eigen::Isometry3d truth;
  for (int face = 0; face < vpp_world::kNumFaces; ++face) {
    const Eigen::Isometry3d t =
        cam_T_cube * vpp_world::faceFrame(spec, static_cast<vpp_world::CubeFace>(face));
    const double align = t.linear().col(2).dot(f.camera_T_face.linear().col(2));
    if (align > best) {
      best = align;
      truth = t;
    }
  }
  return compare(f.camera_T_face, truth);
}

// The largest tag with a pose, against the truth of the cube face carrying its id.
Row evaluateTag(const std::vector<vpp_perception::TagDetection>& tags, const Eigen::Isometry3d& world_T_cube,
                const Eigen::Isometry3d& world_T_cam, const vpp_world::TagSpec& spec) {
  const vpp_perception::TagDetection* best = nullptr;
  for (const auto& t : tags) {
    if (t.status == vpp_perception::TagStatus::kOk && (!best || t.side_px > best->side_px)) best = &t;
  }
  for (int f = 0; best && f < vpp_world::kNumFaces; ++f) {
    if (spec.cube_ids[f] != best->id) continue;
    const Eigen::Isometry3d truth =
        world_T_cam.inverse() * world_T_cube *
        vpp_world::cubeTagFrame(spec.cube_edge, static_cast<vpp_world::CubeFace>(f));
    return compare(best->camera_T_tag, truth);
  }
  return Row{};  // no tag, or one not on the cube: not detected
}

// A camera pose looking at `target` from `distance`, tilted `tilt` from straight down
// toward azimuth `azimuth`, keeping the image axes near those of q_observe.
Eigen::Isometry3d tiltedCamera(const Eigen::Vector3d& target, double distance, double tilt, double azimuth,
                               const Eigen::Isometry3d& observe_camera) {
  const Eigen::Vector3d dir(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth),
                            std::cos(tilt));
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = target + distance * dir;
  const Eigen::Vector3d z = -dir;
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(observe_camera.linear().col(2), z);
  t.linear() = turn.toRotationMatrix() * observe_camera.linear();
  return t;
}

// The scenario's table, printed, and its figures by method set in the object `json`.
void summarise(const std::vector<Row>& rows, const std::string& scenario, vpp_world::Json* json) {
  std::printf(
      "\n%s\n| method | detected | max pos mm | median pos mm | p95 pos mm | max xy mm | max yaw deg | "
      "median yaw deg |\n"
      "|---|---|---|---|---|---|---|---|\n",
      scenario.c_str());
  std::vector<std::string> methods;
  for (const Row& r : rows) {
    if (r.scenario == scenario && std::find(methods.begin(), methods.end(), r.method) == methods.end())
      methods.push_back(r.method);
  }
  for (const std::string& m : methods) {
    std::vector<double> pos, xy, yaw;
    int n = 0;
    for (const Row& r : rows) {
      if (r.scenario != scenario || r.method != m) continue;
      ++n;
      if (!r.detected) continue;
      pos.push_back(r.pos_mm);
      xy.push_back(r.xy_mm);
      yaw.push_back(r.yaw_deg);
    }
    const double rate = n ? static_cast<double>(pos.size()) / n : 0;
    std::printf("| %s | %.1f%% | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f |\n", m.c_str(), 100 * rate,
                percentile(pos, 1), percentile(pos, 0.5), percentile(pos, 0.95), percentile(xy, 1),
                percentile(yaw, 1), percentile(yaw, 0.5));
    json->set(m, vpp_world::Json::object()
                     .set("trials", n)
                     .set("detection_rate", rate)
                     .set("max_pos_mm", percentile(pos, 1))
                     .set("median_pos_mm", percentile(pos, 0.5))
                     .set("p95_pos_mm", percentile(pos, 0.95))
                     .set("max_xy_mm", percentile(xy, 1))
                     .set("max_yaw_deg", percentile(yaw, 1))
                     .set("median_yaw_deg", percentile(yaw, 0.5)));
  }
}

}  // namespace

int main(int argc, char** argv) {
  const vpp_world::ToolArgs args(argc, argv);
  if (!args.require(
          {"--urdf", "--config", "--out"},
          "bench_pose --urdf U --config DIR --out DIR [--trials N] [--seed S] [--mode pose|timing]"))
    return 2;
  try {
    const int trials = static_cast<int>(args.count("--trials", "1000"));
    const unsigned seed = static_cast<unsigned>(args.count("--seed", "1"));
    const std::string mode = args.get("--mode", "pose");
    if (trials <= 0) throw std::invalid_argument("--trials must be positive");
    if (mode != "pose" && mode != "timing") throw std::invalid_argument("--mode must be pose or timing");
    const std::string config = args.get("--config"), out = args.get("--out");
    vpp_sim::SceneInputs scene = vpp_sim::loadSceneInputs(args.get("--urdf"), config);
    const vpp_sim::ArmVector kObserve = vpp_world::loadTaskConfig(config + "/task.yaml").q_observe;
    scene.sim.controller.initial_arm = kObserve;
    const vpp_world::TagSpec tag_spec = vpp_world::loadTagSpec(config + "/tags.yaml");
    const vpp_sim::TagMjcf tagged = vpp_sim::taggedCubeMjcf(tag_spec, kTaggedCube, kParked.translation(), 0);
    scene.extra_assets += tagged.assets;
    scene.extra_worldbody += tagged.worldbody;
    vpp_sim::Simulator sim(scene);
    const vpp_perception::TagDetector tag_detector;
    const vpp_perception::Intrinsics k = vpp_perception::fromPinhole(sim.wristIntrinsics());
    const vpp_world::CubeSpec& cube = sim.scene().cube;
    const double z = sim.scene().scene.spawn_regions.at("table").z;
    const Eigen::Isometry3d observe_camera = sim.wristCameraPose();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> unit(-1, 1), yaw(-M_PI, M_PI), tilt(0, M_PI / 6);
    std::uniform_int_distribution<int> face(0, vpp_world::kNumFaces - 1);
    // The visible part of the table from q_observe with the whole cube in view: the camera
    // sees +-0.186 m at the cube's top face; 0.15 m keeps the cube's far corner inside.
    const double cx = observe_camera.translation().x(), cy = observe_camera.translation().y(), half = 0.15;

    if (mode == "timing") {
      std::vector<double> ms;
      for (int t = 0; t < trials; ++t) {
        const Eigen::Quaterniond q(Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()));
        sim.spawnCubes(
            {vpp_sim::CubePose{"", Eigen::Vector3d(cx + half * unit(rng), cy + half * unit(rng), z), q}});
        const cv::Mat img = frame(&sim);
        const auto t0 = std::chrono::steady_clock::now();
        const auto d = vpp_perception::detectCubes(img, k, cube, vpp_perception::DetectorOptions{});
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        (void)d;
      }
      std::ofstream csv(out + "/timing.csv");
      csv << "frame,ms\n";
      for (size_t i = 0; i < ms.size(); ++i) csv << i << "," << ms[i] << "\n";
      std::printf(
          "\nperception, default pipeline (chromaticity, sub-pixel corners, ViSP), 1024x1024, 1 thread\n"
          "| frames | median ms | p99 ms | max ms |\n|---|---|---|---|\n| %d | %.2f | %.2f | %.2f |\n",
          trials, percentile(ms, 0.5), percentile(ms, 0.99), percentile(ms, 1));
      std::ofstream(out + "/summary.json") << vpp_world::Json::object()
                                                  .set("frames", trials)
                                                  .set("median_ms", percentile(ms, 0.5))
                                                  .set("p99_ms", percentile(ms, 0.99))
                                                  .set("max_ms", percentile(ms, 1))
                                                  .dump();
      return 0;
    }

    // The report's own listed limitations (report 4.1), each a row at q_observe: pixel noise,
    // illumination, radial distortion carried in the intrinsics and undone by perception.
    struct Scenario {
      std::string name;
      bool tilted = false;
      double noise = 0, light = 1, k1 = 0;
      int trials = 0;
    };
    const int robust_trials = std::max(50, trials / 5);
    std::vector<Scenario> scenarios = {{"observe", false, 0, 1, 0, trials},
                                       {"tilted", true, 0, 1, 0, trials}};
    for (double sigma : {2.0, 5.0, 10.0})
      scenarios.push_back({"noise_" + std::to_string(int(sigma)), false, sigma, 1, 0, robust_trials});
    for (double light : {0.3, 0.6, 1.5}) {
      char name[32];
      std::snprintf(name, sizeof(name), "light_%.1f", light);
      scenarios.push_back({name, false, 0, light, 0, robust_trials});
    }
    for (double k1 : {0.05, -0.05}) {
      char name[32];
      std::snprintf(name, sizeof(name), "k1_%+.2f", k1);
      scenarios.push_back({name, false, 0, 1, k1, robust_trials});
    }
    std::vector<Row> rows;
    for (const Scenario& sc : scenarios) {
      const std::string scenario = sc.name;
      const bool tilted = sc.tilted;
      vpp_perception::Intrinsics kd = k;
      kd.distortion[0] = sc.k1;
      cv::Mat map_u, map_v;  // distorted pixel -> ideal pixel, to make the distorted image
      if (sc.k1 != 0) {
        std::vector<cv::Point2f> grid, ideal;
        for (int v = 0; v < k.height; ++v) {
          for (int u = 0; u < k.width; ++u) grid.emplace_back(static_cast<float>(u), static_cast<float>(v));
        }
        const cv::Matx33d kmat(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
        cv::undistortPoints(grid, ideal, kmat, std::vector<double>{sc.k1, 0, 0, 0, 0}, cv::noArray(), kmat);
        map_u.create(k.height, k.width, CV_32F);
        map_v.create(k.height, k.width, CV_32F);
        for (int v = 0; v < k.height; ++v) {
          for (int u = 0; u < k.width; ++u) {
            map_u.at<float>(v, u) = ideal[v * k.width + u].x;
            map_v.at<float>(v, u) = ideal[v * k.width + u].y;
          }
        }
      }
      std::mt19937 noise_rng(seed + 17);
      int skipped = 0;
      for (int t = 0; t < sc.trials; ++t) {
        const Eigen::Vector3d p(cx + half * unit(rng), cy + half * unit(rng), z);
        const int f = tilted ? face(rng) : static_cast<int>(vpp_world::CubeFace::kPosZ);
        const Eigen::Vector3d up = vpp_world::faceGeometry(cube, static_cast<vpp_world::CubeFace>(f)).normal;
        const Eigen::Quaterniond q = Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d::UnitZ()) *
                                     Eigen::Quaterniond::FromTwoVectors(up, Eigen::Vector3d::UnitZ());
        sim.spawnCubes({vpp_sim::CubePose{"", p, q}});
        if (tilted) {
          // The camera 0.3 m from the cube's top, tilted up to 30 deg, reached by IK.
          const Eigen::Isometry3d want = tiltedCamera(p + Eigen::Vector3d(0, 0, cube.edge / 2), 0.3,
                                                      tilt(rng), yaw(rng), observe_camera);
          bool ok = false;
          const vpp_sim::ArmVector q_arm =
              vpp_sim::harnessIk(sim.model(), "camera_optical", want, kObserve, &ok);
          if (!ok || !sim.teleportArm(q_arm).ok()) {
            ++skipped;
            --t;
            if (skipped > 10 * sc.trials) throw std::runtime_error("cannot reach tilted camera poses");
            continue;
          }
        } else {
          sim.teleportArm(kObserve);
        }
        cv::Mat img = frame(&sim);
        if (sc.light != 1) img.convertTo(img, CV_8UC3, sc.light);
        if (sc.noise > 0) {
          cv::Mat n(img.size(), CV_16SC3);
          cv::randn(n, 0, sc.noise);
          cv::Mat wide;
          img.convertTo(wide, CV_16SC3);
          wide += n;
          wide.convertTo(img, CV_8UC3);
        }
        if (sc.k1 != 0) {
          cv::Mat distorted;
          cv::remap(img, distorted, map_u, map_v, cv::INTER_LINEAR, cv::BORDER_REPLICATE);
          img = distorted;
        }
        const Eigen::Isometry3d world_T_cam = sim.wristCameraPose();
        const vpp_sim::CubePose truth = sim.cubePoses().at(0);
        for (PoseMethod m : kMethods) {
          vpp_perception::DetectorOptions o;
          o.pose_method = m;
          const auto d = vpp_perception::detectCubes(img, kd, cube, o);
          Row r;
          if (d.chosen >= 0) r = evaluate(d.faces[d.chosen], truth, world_T_cam, cube);
          r.method = vpp_perception::poseMethodName(m);
          r.scenario = scenario;
          r.trial = t;
          rows.push_back(r);
        }
        if (sc.name == "observe" || sc.name == "tilted") {
          // The same pose for the tagged cube (the marked one parked), the same camera.
          const Eigen::Isometry3d world_T_cube = Eigen::Translation3d(p) * q;
          sim.spawnCubes({});
          sim.placeFixture(kTaggedCube, world_T_cube);
          const cv::Mat tag_img = frame(&sim);
          for (const TagVariant& v : kTagVariants) {
            vpp_perception::TagOptions o;
            o.pose_method = v.method;
            o.visp_tag_pose = v.visp_tag_pose;
            Row r = evaluateTag(tag_detector.detect(tag_img, kd, vpp_perception::tagSizes(tag_spec), o),
                                world_T_cube, world_T_cam, tag_spec);
            r.method = v.name;
            r.scenario = scenario;
            r.trial = t;
            rows.push_back(r);
          }
          sim.placeFixture(kTaggedCube, kParked);
        }
      }
      if (skipped) std::printf("%s: %d camera poses not reachable, redrawn\n", scenario.c_str(), skipped);
    }
    std::ofstream csv(out + "/pose.csv");
    csv << "scenario,method,trial,detected,err_pos_mm,err_xy_mm,err_yaw_deg,err_rot_deg,true_x,true_y,true_z,"
           "est_x,est_y,est_z\n";
    for (const Row& r : rows) {
      csv << r.scenario << "," << r.method << "," << r.trial << "," << r.detected << "," << r.pos_mm << ","
          << r.xy_mm << "," << r.yaw_deg << "," << r.rot_deg << "," << r.true_t.x() << "," << r.true_t.y()
          << "," << r.true_t.z() << "," << r.est_t.x() << "," << r.est_t.y() << "," << r.est_t.z() << "\n";
    }
    // summary.json: keyed by method for the observe case, the same under "tilted", and
    // each robustness level under "robustness".
    vpp_world::Json summary = vpp_world::Json::object(), tilted = vpp_world::Json::object(),
                    robust = vpp_world::Json::object();
    summary.set("trials", trials).set("seed", seed);
    summarise(rows, "observe", &summary);
    summarise(rows, "tilted", &tilted);
    summary.set("tilted", tilted);
    for (size_t i = 2; i < scenarios.size(); ++i) {
      vpp_world::Json level = vpp_world::Json::object();
      summarise(rows, scenarios[i].name, &level);
      robust.set(scenarios[i].name, level);
    }
    summary.set("robustness", robust);
    std::ofstream(out + "/summary.json") << summary.dump();
    std::printf("wrote %s/{pose.csv,summary.json}\n", out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_pose: %s\n", e.what());
    return 1;
  }
  return 0;
}
