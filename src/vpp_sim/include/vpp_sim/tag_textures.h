// AprilTags in the MuJoCo scene: each tag is a thin visual plate whose texture is painted,
// after the model compiles, from the apriltag library's family codes (no image files).
// A texture named "<family>_id<N>" (tagTextureName) is a tag; loadModelFromXml paints
// every such texture before anything renders the model.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <string>

#include "vpp_world/tag_model.h"

namespace vpp_sim {

constexpr int kTagTexelsPerCell = 16;  // a 36h11 tag's 10 cells become 160 x 160 texels

std::string tagTextureName(const std::string& family, int id);

// Paints the tag textures of a compiled model; returns how many. Throws
// std::runtime_error for a family the apriltag library does not have or an id beyond it.
int paintTagTextures(mjModel* m);

// MJCF pieces for SceneInputs::extra_assets and ::extra_worldbody.
struct TagMjcf {
  std::string assets;
  std::string worldbody;
};

constexpr const char* kTaggedCubeRgba = "0.92 0.92 0.92 1";  // the tagged cubes' white

// Tagged object `cube`'s six tag plates (a cube's or a box's: geoms in its body frame,
// printed faces `proud` (m) out of its faces) and their textures.
TagMjcf taggedCubeFaces(const vpp_world::TagSpec& tags, int cube, double proud);

// The first tagged cube (ids and sizes from `tags`) as a fixture: a mocap body named
// `body` (Simulator::placeFixture moves it) at `pos` turned by `yaw` about z, visual only.
// No assets: the scene's pool cube has the same tags, and buildSceneMjcf writes them.
TagMjcf taggedCubeMjcf(const vpp_world::TagSpec& tags, const std::string& body, const Eigen::Vector3d& pos,
                       double yaw);

// Where the sim node's tag_board lies: the table spawn region's centre, the board's
// printed face 1.1 mm above the table (its 1 mm plate under it).
struct SceneInputs;
Eigen::Vector3d tagBoardCentre(const SceneInputs& scene);

// The calibration board lying flat, its tags' printed faces on the board frame's z = 0 at
// `centre` (the frame's x along the world's x, its y along the world's -y), a 1 mm white
// plate below them; visual only.
TagMjcf tagBoardMjcf(const vpp_world::TagSpec& tags, const Eigen::Vector3d& centre);

// One tag of any family the apriltag library has (`family` e.g. "tag16h5"), alone on a
// white square one cell wider on each side, facing +z at `pos`: a mocap body "tag_<id>",
// a fixture for tests.
TagMjcf singleTagMjcf(const std::string& family, int id, double tag_size, const Eigen::Vector3d& pos,
                      double yaw);

}  // namespace vpp_sim
