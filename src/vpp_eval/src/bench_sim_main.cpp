// bench_sim: real-time factor of the physics alone and with the wrist camera streaming,
// milliseconds per frame, memory. ROS-free: the same Simulator the node runs.
//   bench_sim --urdf URDF --config DIR --out DIR [--seconds S] [--gl auto|egl|osmesa]
// Writes <out>/sim.csv, <out>/frames.csv and <out>/summary.json; prints a table.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "vpp_sim/depth_sensor.h"
#include "vpp_sim/simulator.h"
#include "vpp_world/json.h"
#include "vpp_world/task_config.h"
#include "vpp_world/tool_args.h"

namespace {

using Clock = std::chrono::steady_clock;

double rssMb() {
  std::ifstream f("/proc/self/status");
  std::string key;
  while (f >> key) {
    if (key == "VmRSS:") {
      double kb = 0;
      f >> kb;
      return kb / 1024.0;
    }
    std::getline(f, key);
  }
  return -1;
}

// The arm swinging between two configurations, so the physics has work to do.
void keepMoving(vpp_sim::Simulator* sim, const vpp_sim::ArmVector& a, bool* toward_observe) {
  if (sim->trajectoryStatus().state == vpp_sim::TrajectoryStatus::State::kActive) return;
  const vpp_sim::ArmVector b = {0.8, 0.4, 0.2, -1.2, 0.3, 1.2, 0.5};
  const vpp_sim::ArmVector& q = *toward_observe ? a : b;
  vpp_sim::JointTrajectory t;
  t.joint_names = vpp_world::armJointNames();
  t.points.push_back(vpp_sim::TrajectoryPoint{std::vector<double>(q.begin(), q.end()), {}, 2.0});
  sim->followTrajectory(t, nullptr);
  *toward_observe = !*toward_observe;
}

}  // namespace

int main(int argc, char** argv) {
  const vpp_world::ToolArgs args(argc, argv);
  if (!args.require({"--urdf", "--config", "--out"},
                    "bench_sim --urdf URDF --config DIR --out DIR [--seconds S] [--gl auto|egl|osmesa]"))
    return 2;
  try {
    const double seconds = args.number("--seconds", "20.0");
    if (!(seconds > 0)) throw std::invalid_argument("--seconds must be positive");
    const std::string config = args.get("--config"), out = args.get("--out");
    const vpp_sim::ArmVector observe = vpp_world::loadTaskConfig(config + "/task.yaml").q_observe;
    vpp_sim::Simulator sim(vpp_sim::loadSceneInputs(args.get("--urdf"), config),
                           vpp_sim::parseGlBackend(args.get("--gl", "auto")));
    bool toward = true;

    // Physics alone (one thread), the arm moving and three cubes on the table.
    const int64_t n = static_cast<int64_t>(seconds / sim.timestep());
    auto t0 = Clock::now();
    for (int64_t i = 0; i < n; ++i) {
      keepMoving(&sim, observe, &toward);
      sim.step();
    }
    const double physics_wall = std::chrono::duration<double>(Clock::now() - t0).count();
    const double rtf_physics = seconds / physics_wall;

    // With the camera at its rate (1024 x 1024, rendered every 1/rate s of simulated time).
    const double camera_seconds = std::max(2.0, seconds / 4);
    const double period = 1.0 / sim.scene().camera.rate_hz;
    vpp_sim::RgbImage frame;
    sim.renderWrist(&frame);  // GL warm-up, not timed
    std::vector<double> frame_ms;
    double next = sim.time();
    const int64_t m = static_cast<int64_t>(camera_seconds / sim.timestep());
    t0 = Clock::now();
    for (int64_t i = 0; i < m; ++i) {
      keepMoving(&sim, observe, &toward);
      sim.step();
      if (sim.time() + 1e-9 >= next) {
        const auto f0 = Clock::now();
        sim.renderWrist(&frame);
        frame_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - f0).count());
        next += period;
      }
    }
    const double camera_wall = std::chrono::duration<double>(Clock::now() - t0).count();
    const double rtf_camera = camera_seconds / camera_wall;
    std::vector<double> sorted = frame_ms;
    std::sort(sorted.begin(), sorted.end());
    const double median = sorted[sorted.size() / 2];
    const double p95 = sorted[std::min(sorted.size() - 1, sorted.size() * 95 / 100)];
    // The registered depth beside each frame (config/camera.yaml's sensor model), 30 frames.
    vpp_sim::DepthImage ideal, depth;
    vpp_sim::DepthSensor sensor(sim.scene().camera.depth, sim.wristIntrinsics(), 1);
    std::vector<double> depth_frame_ms, sensor_ms;
    for (int i = 0; i < 30; ++i) {
      for (int k = 0; k < 33; ++k) sim.step();
      const auto f0 = Clock::now();
      sim.renderWrist(&frame, &ideal);
      const auto f1 = Clock::now();
      sensor.apply(ideal, frame, &depth);
      depth_frame_ms.push_back(std::chrono::duration<double, std::milli>(f1 - f0).count());
      sensor_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - f1).count());
    }
    std::sort(depth_frame_ms.begin(), depth_frame_ms.end());
    std::sort(sensor_ms.begin(), sensor_ms.end());
    const double depth_median = depth_frame_ms[depth_frame_ms.size() / 2];
    const double sensor_median = sensor_ms[sensor_ms.size() / 2];
    const double rss = rssMb();
    const std::string renderer = sim.rendererName();

    std::printf("\nvpp_sim benchmark (%s)\n", renderer.c_str());
    std::printf("| metric | value | unit |\n|---|---|---|\n");
    std::printf("| rtf_physics (%.0f s simulated, 1 thread) | %.1f | x real time |\n", seconds, rtf_physics);
    std::printf("| rtf_camera (%.0f s, camera at %.0f Hz) | %.2f | x real time |\n", camera_seconds,
                1 / period, rtf_camera);
    std::printf("| frame_ms median (%zu frames, 1024x1024) | %.1f | ms |\n", frame_ms.size(), median);
    std::printf("| frame_ms p95 | %.1f | ms |\n", p95);
    std::printf("| frame_ms with depth, median (30 frames) | %.1f | ms |\n", depth_median);
    std::printf("| depth sensor model, median | %.1f | ms |\n", sensor_median);
    std::printf("| step_us (physics) | %.1f | us |\n", physics_wall / n * 1e6);
    std::printf("| rss_mb | %.0f | MiB |\n", rss);

    std::ofstream csv(out + "/sim.csv");
    csv << "metric,value,unit\n"
        << "rtf_physics," << rtf_physics << ",x\n"
        << "rtf_camera," << rtf_camera << ",x\n"
        << "frame_ms_median," << median << ",ms\n"
        << "frame_ms_p95," << p95 << ",ms\n"
        << "depth_frame_ms_median," << depth_median << ",ms\n"
        << "depth_sensor_ms_median," << sensor_median << ",ms\n"
        << "step_us," << physics_wall / n * 1e6 << ",us\n"
        << "rss_mb," << rss << ",MiB\n";
    std::ofstream frames(out + "/frames.csv");
    frames << "frame,ms\n";
    for (size_t i = 0; i < frame_ms.size(); ++i) frames << i << "," << frame_ms[i] << "\n";
    std::ofstream json(out + "/summary.json");
    json << vpp_world::Json::object()
                .set("rtf_physics", rtf_physics)
                .set("rtf_camera", rtf_camera)
                .set("frame_ms", median)
                .set("frame_ms_p95", p95)
                .set("depth_frame_ms", depth_median)
                .set("depth_sensor_ms", sensor_median)
                .set("rss_mb", rss)
                .set("simulated_s", seconds)
                .set("renderer", renderer)
                .dump();
    std::printf("wrote %s/{sim.csv,frames.csv,summary.json}\n", out.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_sim: %s\n", e.what());
    return 1;
  }
  return 0;
}
