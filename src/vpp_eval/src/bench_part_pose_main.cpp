// bench_part_pose: the pose of parts without markers at q_observe, from the registered depth
// and ViSP's model-based tracker, against the simulator's ground truth (evaluation code).
//   bench_part_pose --urdf U --config DIR --out DIR [--trials N] [--seed S]
// For each part of config/parts.yaml, N trials: the part alone on the table at a random
// place and yaw, on a resting face drawn by kind; a frame and its depth (the sensor model of
// config/camera.yaml, drawn per trial). Rows per trial (<out>/part_pose.csv): the depth
// hypothesis alone ("depth"), the tracker from it with each feature set, and the pose kept
// by each of refinePartPose's selections ("kept": the default, the best depth fit;
// "kept_by_edges": the least projection error among fits alike).
// --visibility: the tracker's hidden-face test (PartTrackerOptions::Visibility), auto by default.
// <out>/summary.json: per part and method, the median and max position and angle errors (up to the part's
// symmetries), the right-part rate, and the per-frame times.
#include <chrono>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "vpp_eval/csv.h"
#include "vpp_eval/part_pose_error.h"
#include "vpp_eval/percentile.h"
#include "vpp_perception/part_pose.h"
#include "vpp_sim/depth_sensor.h"
#include "vpp_sim/simulator.h"
#include "vpp_world/json.h"
#include "vpp_world/task_config.h"
#include "vpp_world/tool_args.h"

namespace {

using vpp_eval::percentile;

using vpp_perception::PartFeatures;
const PartFeatures kFeatures[] = {PartFeatures::kEdges, PartFeatures::kEdgesKlt, PartFeatures::kEdgesDepth,
                                  PartFeatures::kEdgesKltDepth};

double ms(std::chrono::steady_clock::time_point t0) {
  return 1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Cell {
  int trials = 0, right = 0;
  std::vector<double> pos_mm, angle_deg, time_ms;
};

}  // namespace

int main(int argc, char** argv) {
  const vpp_world::ToolArgs args(argc, argv);
  if (!args.require({"--urdf", "--config", "--out"},
                    "bench_part_pose --urdf U --config DIR --out DIR [--trials N] [--seed S] "
                    "[--visibility auto|scanline|facing]"))
    return 2;
  const std::string config = args.get("--config"), out = args.get("--out");
  int trials = 0;
  uint32_t seed = 0;
  using Visibility = vpp_perception::PartTrackerOptions::Visibility;
  const std::map<std::string, Visibility> visibilities = {
      {"auto", Visibility::kAuto}, {"scanline", Visibility::kScanLine}, {"facing", Visibility::kFacing}};
  const std::string visibility_name = args.get("--visibility", "auto");
  try {
    trials = static_cast<int>(args.count("--trials", "20"));
    seed = static_cast<uint32_t>(args.count("--seed", "1"));
    if (!visibilities.count(visibility_name))
      throw std::invalid_argument("--visibility must be auto, scanline or facing, not '" + visibility_name +
                                  "'");
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "bench_part_pose: %s\n", e.what());
    return 2;
  }
  const Visibility visibility = visibilities.at(visibility_name);
  vpp_sim::SceneInputs scene = vpp_sim::loadSceneInputs(args.get("--urdf"), config);
  scene.sim.controller.initial_arm = vpp_world::loadTaskConfig(config + "/task.yaml").q_observe;
  vpp_sim::Simulator sim(scene, vpp_sim::GlBackend::kOsmesa);
  const vpp_world::PinholeIntrinsics k = sim.wristIntrinsics();
  const auto& parts = scene.parts;

  vpp_eval::CsvTable csv(
      out + "/part_pose.csv",
      {"part", "trial", "seed", "face_kind", "method", "found", "right_part", "pos_mm", "angle_deg", "fit_mm",
       "confidence", "time_ms", "edge_features", "klt_features", "depth_features"});
  std::map<std::string, std::map<std::string, Cell>> cells;  // part, method
  std::vector<double> detect_ms;
  for (size_t pi = 0; pi < parts.parts.size(); ++pi) {
    const vpp_world::PartSpec& part = parts.parts[pi];
    const auto symmetries = part.symmetries;
    const std::string cao = config + "/parts/" + part.name + ".cao";
    for (int t = 0; t < trials; ++t) {
      const uint32_t s = seed * 100003u + static_cast<uint32_t>(pi * 10007 + t);
      std::vector<vpp_sim::CubePose> placed;
      const vpp_sim::Verdict v = sim.spawnRandomCubes("table", 1, s, true, 0, &placed, 0, 0, {part.name});
      if (!v.ok()) {
        std::fprintf(stderr, "bench_part_pose: %s\n", v.message.c_str());
        return 1;
      }
      for (int i = 0; i < 500; ++i) sim.step();  // settled: 0.5 s
      const vpp_sim::CubePose truth_pose = sim.cubePoses().at(0);
      Eigen::Isometry3d truth = Eigen::Isometry3d::Identity();
      truth.translation() = truth_pose.position;
      truth.linear() = truth_pose.orientation.toRotationMatrix();
      int face_kind = -1;
      for (const auto& f : part.resting_faces)
        if ((truth.linear() * f.normal).z() < -0.99) face_kind = f.kind;
      vpp_sim::RgbImage rgb;
      vpp_sim::DepthImage ideal, depth;
      sim.renderWrist(&rgb, &ideal);
      vpp_sim::DepthSensor sensor(scene.camera.depth, k, s);
      sensor.apply(ideal, rgb, &depth);
      cv::Mat grey;
      cv::cvtColor(cv::Mat(rgb.height, rgb.width, CV_8UC3, rgb.data.data()), grey, cv::COLOR_RGB2GRAY);
      vpp_perception::DepthView view;
      view.width = depth.width, view.height = depth.height, view.metres = depth.metres.data(), view.k = k;
      view.world_T_camera = sim.wristCameraPose();
      auto t0 = std::chrono::steady_clock::now();
      const vpp_perception::DepthScene found = vpp_perception::findDepthObjects(view, parts, {}, s);
      detect_ms.push_back(ms(t0));
      // The object nearest the truth (alone on the table: the only one).
      const vpp_perception::DepthObject* object = nullptr;
      for (const auto& o : found.objects)
        if (o.known() &&
            (!object || (o.hypotheses[0].world_T_part.translation() - truth.translation()).norm() <
                            (object->hypotheses[0].world_T_part.translation() - truth.translation()).norm()))
          object = &o;
      auto row = [&](const std::string& method, const Eigen::Isometry3d* est, double time, int e, int kl,
                     int d) {
        Cell& c = cells[part.name][method];
        ++c.trials;
        const bool right = object && parts.parts[object->hypotheses[0].part].name == part.name;
        c.right += right;
        vpp_eval::PartPoseError err;
        vpp_perception::DepthFit fit;
        if (est && right) {
          err = vpp_eval::partPoseError(part, symmetries, *est, truth);
          fit = vpp_perception::depthFit(part, *est, object->cluster.points);
          c.pos_mm.push_back(1e3 * err.position);
          c.angle_deg.push_back(err.angle * 180 / M_PI);
          c.time_ms.push_back(time);
        }
        vpp_eval::CsvTable::Row r;
        r << part.name << t << s << face_kind << method << (est != nullptr) << right << 1e3 * err.position
          << err.angle * 180 / M_PI << 1e3 * fit.mean_distance << fit.inlier_fraction << time << e << kl << d;
        csv.write(r);
      };
      if (!object) {
        row("depth", nullptr, 0, 0, 0, 0);
        continue;
      }
      const Eigen::Isometry3d hyp = object->hypotheses[0].world_T_part;
      row("depth", &hyp, detect_ms.back(), 0, 0, 0);
      const vpp_world::PartSpec& seen = parts.parts[object->hypotheses[0].part];
      const std::string seen_cao = config + "/parts/" + seen.name + ".cao";
      for (const PartFeatures f : kFeatures) {
        vpp_perception::PartTrackerOptions opt;
        opt.features = f;
        opt.visibility = visibility;
        vpp_perception::PartTracker tracker(seen_cao, k, opt);
        t0 = std::chrono::steady_clock::now();
        const auto r = tracker.refine(grey, &view, view.world_T_camera.inverse() * hyp);
        const double time = ms(t0) / opt.passes;
        const Eigen::Isometry3d est = view.world_T_camera * r.camera_T_part;
        row(vpp_perception::featuresName(f), r.ok ? &est : nullptr, time, r.edge_features, r.klt_features,
            r.depth_features);
      }
      vpp_perception::PartTrackerOptions kept_options;
      kept_options.visibility = visibility;
      vpp_perception::PartTracker tracker(seen_cao, k, kept_options);
      for (const auto& [name, selection] :
           {std::pair<const char*, vpp_perception::PoseSelection>{"kept",
                                                                  vpp_perception::PoseSelection::kBestFit},
            {"kept_by_edges", vpp_perception::PoseSelection::kEdgesAmongFits}}) {
        t0 = std::chrono::steady_clock::now();
        const vpp_perception::PartPose kept =
            vpp_perception::refinePartPose(*object, found.plane, parts, &tracker, grey, view, selection);
        row(name, &kept.world_T_part, detect_ms.back() + ms(t0), kept.track.edge_features, 0,
            kept.track.depth_features);
      }
    }
    std::printf("%s: %d trials\n", part.name.c_str(), trials);
    std::fflush(stdout);
  }

  vpp_world::Json summary = vpp_world::Json::object();
  summary.set("trials_per_part", trials)
      .set("seed", static_cast<int>(seed))
      .set("visibility", visibility_name);
  summary.set("detect_ms_median", percentile(detect_ms, 0.5));
  vpp_world::Json by_part = vpp_world::Json::object();
  std::printf("\n%-10s %-16s %7s %9s %9s %9s %9s %9s\n", "part", "method", "right", "pos_med", "pos_max",
              "ang_med", "ang_max", "ms_med");
  for (const auto& [name, methods] : cells) {
    vpp_world::Json m = vpp_world::Json::object();
    for (const auto& [method, c] : methods) {
      m.set(method, vpp_world::Json::object()
                        .set("trials", c.trials)
                        .set("right_part", c.right)
                        .set("pos_err_mm_median", percentile(c.pos_mm, 0.5))
                        .set("pos_err_mm_max", percentile(c.pos_mm, 1.0))
                        .set("angle_err_deg_median", percentile(c.angle_deg, 0.5))
                        .set("angle_err_deg_max", percentile(c.angle_deg, 1.0))
                        .set("time_ms_median", percentile(c.time_ms, 0.5)));
      std::printf("%-10s %-16s %3d/%-3d %9.2f %9.2f %9.2f %9.2f %9.1f\n", name.c_str(), method.c_str(),
                  c.right, c.trials, percentile(c.pos_mm, 0.5), percentile(c.pos_mm, 1.0),
                  percentile(c.angle_deg, 0.5), percentile(c.angle_deg, 1.0), percentile(c.time_ms, 0.5));
    }
    by_part.set(name, m);
  }
  summary.set("parts", by_part);
  std::FILE* f = std::fopen((out + "/summary.json").c_str(), "w");
  if (!f) return 1;
  std::fputs(summary.dump().c_str(), f);
  std::fclose(f);
  std::printf("\nwrote %s/part_pose.csv and summary.json\n", out.c_str());
  return 0;
}
