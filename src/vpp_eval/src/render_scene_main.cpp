// render_scene: builds the scene from the URDF and config/, puts the arm at the observe
// configuration and writes what the wrist camera and the overview camera see.
//   render_scene --urdf URDF --config DIR --out DIR [--gl auto|egl|osmesa] [--conveyor 1]
// Writes <out>/wrist_observe.png, <out>/overview.png and <out>/scene.xml.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/mujoco_model.h"
#include "vpp_sim/offscreen_renderer.h"
#include "vpp_world/task_config.h"
#include "vpp_world/tool_args.h"

namespace {

void writePng(const std::string& path, const vpp_sim::RgbImage& img) {
  cv::Mat rgb(img.height, img.width, CV_8UC3, const_cast<uint8_t*>(img.data.data()));
  cv::Mat bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  if (!cv::imwrite(path, bgr)) throw std::runtime_error("cannot write " + path);
  std::printf("wrote %s (%dx%d)\n", path.c_str(), img.width, img.height);
}

}  // namespace

int main(int argc, char** argv) {
  const vpp_world::ToolArgs args(argc, argv);
  if (!args.require(
          {"--urdf", "--config", "--out"},
          "render_scene --urdf URDF --config CONFIG_DIR --out OUT_DIR [--gl auto|egl|osmesa] [--conveyor 1]"))
    return 2;
  try {
    const std::string config = args.get("--config"), out = args.get("--out");
    const vpp_sim::SceneInputs in =
        vpp_sim::loadSceneInputs(args.get("--urdf"), config, args.get("--conveyor", "0") == "1");
    const std::string xml = vpp_sim::buildSceneMjcf(in);
    std::ofstream(out + "/scene.xml") << xml;
    vpp_sim::ModelPtr model = vpp_sim::loadModelFromXml(xml);
    vpp_sim::DataPtr data = vpp_sim::makeData(model.get());

    const auto q_ob = vpp_world::loadTaskConfig(config + "/task.yaml").q_observe;
    vpp_sim::setArmPositions(model.get(), data.get(), std::vector<double>(q_ob.begin(), q_ob.end()));
    mj_forward(model.get(), data.get());

    vpp_sim::OffscreenRenderer renderer(model.get(), vpp_sim::parseGlBackend(args.get("--gl", "auto")));
    vpp_sim::RgbImage img;
    const auto t0 = std::chrono::steady_clock::now();
    renderer.render(model.get(), data.get(), vpp_sim::cameraId(model.get(), vpp_sim::kWristCamera),
                    in.camera.width, in.camera.height, &img);
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    writePng(out + "/wrist_observe.png", img);
    renderer.render(model.get(), data.get(), vpp_sim::cameraId(model.get(), vpp_sim::kOverviewCamera),
                    in.scene.overview.width, in.scene.overview.height, &img);
    writePng(out + "/overview.png", img);
    std::printf("renderer %s, first wrist frame %.1f ms\n", renderer.backend().c_str(), ms);
    // Steady-state frame time.
    const int kFrames = 10;
    const auto t1 = std::chrono::steady_clock::now();
    for (int i = 0; i < kFrames; ++i) {
      renderer.render(model.get(), data.get(), vpp_sim::cameraId(model.get(), vpp_sim::kWristCamera),
                      in.camera.width, in.camera.height, &img);
    }
    std::printf(
        "wrist frame %dx%d: %.1f ms (mean of %d)\n", img.width, img.height,
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count() / kFrames,
        kFrames);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_scene: %s\n", e.what());
    return 1;
  }
  return 0;
}
