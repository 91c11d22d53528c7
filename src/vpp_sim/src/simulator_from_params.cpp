#include "simulator_from_params.h"

#include <ros/console.h>

#include "vpp_sim/gl_context.h"
#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/sim_options.h"
#include "vpp_sim/tag_textures.h"
#include "vpp_world/checkerboard.h"
#include "vpp_world/config_error.h"
#include "vpp_world/tag_model.h"

namespace vpp_sim {

std::unique_ptr<Simulator> makeSimulator(vpp_ros::ParamReader& params) {
  const std::string urdf = params.required("urdf"), config_dir = params.required("config_dir");
  SceneInputs scene = loadSceneInputs(urdf, config_dir, params.flag("conveyor"));
  // A calibration board on the table, centred in the spawn region (for camera_calibration's
  // tools; it has no collision).
  if (params.flag("checkerboard")) {
    vpp_world::Checkerboard b;
    b.square = params.number("checkerboard_square");
    const vpp_world::SpawnRegion& r = scene.scene.spawn_regions.at("table");
    scene.extra_worldbody =
        checkerboardMjcf(b, (r.x_min + r.x_max - (b.inner_cols + 1) * b.square) / 2,
                         (r.y_min + r.y_max - (b.inner_rows + 1) * b.square) / 2, r.z - scene.cube.edge / 2);
  }
  if (params.flag("tag_board")) {
    const TagMjcf board =
        tagBoardMjcf(vpp_world::loadTagSpec(config_dir + "/tags.yaml"), tagBoardCentre(scene));
    scene.extra_assets += board.assets;
    scene.extra_worldbody += board.worldbody;
  }
  const std::string mount_error = params.text("camera_mount_error");
  if (!mount_error.empty()) scene.sim.camera_mount_error = parseCameraMountError(mount_error);
  if (!scene.sim.camera_mount_error.zero())
    ROS_INFO("sim: the camera is off its nominal mount (the truth a hand-eye calibration should find)");
  auto sim = std::make_unique<Simulator>(scene, parseGlBackend(params.choice("gl_backend")));
  if (params.flag("empty_table")) sim->spawnCubes({});
  if (sim->hasConveyor()) {
    const auto& c = scene.scene.conveyor;
    const double speed = params.number("conveyor_speed"), gap = params.number("feed_gap"),
                 jitter = params.number("feed_gap_jitter");
    sim->setConveyorSpeed(speed >= 0 ? speed : c.speed);
    const double g = gap > 0 ? gap : c.gap, j = jitter >= 0 ? jitter : c.gap_jitter;
    if (j >= g) throw vpp_world::ConfigError("~feed_gap_jitter must be less than the gap");
    sim->setFeeder(params.flag("feeder"), static_cast<uint32_t>(params.integer("feed_seed")), g, j,
                   params.integer("feed_count"));
    ROS_INFO("sim: a conveyor at %.3f m/s, %s", sim->conveyor().setSpeed(),
             sim->feeding() ? ("fed every " + std::to_string(g) + " m +- " + std::to_string(j)).c_str()
                            : "no feeder");
  }
  return sim;
}

}  // namespace vpp_sim
