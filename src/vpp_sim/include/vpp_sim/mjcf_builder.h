// Builds the MuJoCo 2.2 scene (MJCF text) from the URDF and the project's configs, so
// the robot is described once (the URDF) and the world once (config/*.yaml).
//
// Naming in the built model: every URDF link is a body and every URDF joint a joint of
// the same name; the wrist camera is "wrist_camera" (on body camera_optical), the
// overview camera "overview"; pool cube i is body "cube_<i>" with free joint
// "cube_<i>_joint" and collision geom "cube_<i>_box"; obstacle primitives keep their
// scene names. Visual geoms are in group 1 and never collide; URDF collision geoms are in
// group 3 (hidden in pictures); obstacles and cubes are in group 0. Pool part k of a part
// (config/parts.yaml) is body "<part>_<k>" with free joint "<part>_<k>_joint" and a geom per
// convex solid ("<part>_<k>_solid_<s>": a mesh of its corners, or a cylinder), which render
// in the part's matte colour.
//
// Contact filtering (kContact* bits): MuJoCo 2.2's box-box test sometimes returns a deep
// spurious contact for a cube resting flat on a box (about one random spawn in five was
// thrown off the table). So a cube's box touches only the robot; eight corner spheres
// ("cube_<i>_corner_<k>", inside the box, tangent to its faces) carry its contacts with
// the world and with other cubes (sphere-box and sphere-plane tests are exact), and twelve
// capsules along its edges ("cube_<i>_edge_<k>", as thin) its contacts with the world
// between the corners: without them a cube falling face-on onto a fixture's edge sank
// through it.
#pragma once

#include <string>

#include "vpp_sim/sim_options.h"
#include "vpp_world/camera_model.h"
#include "vpp_world/checkerboard.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/part_model.h"
#include "vpp_world/scene_spec.h"
#include "vpp_world/tag_model.h"

namespace vpp_sim {

struct SceneInputs {
  std::string urdf_path;
  vpp_world::CubeSpec cube;
  vpp_world::SceneSpec scene;
  vpp_world::CameraSpec camera;
  SimOptions sim;
  vpp_world::TagSpec tags;  // the tagged cubes and boxes of the pool (config/tags.yaml)
  // The parts without markers and the unknown objects (config/parts.yaml), pool_copies of each.
  vpp_world::PartCatalogue parts;
  // The pool: scene.cube_pool marked cubes, then the tagged objects (cubes, then boxes), then
  // the parts and the unknown objects (each kind's copies together, parts.pooled's order).
  int firstPartSlot() const { return scene.cube_pool + tags.objectCount(); }
  int poolSize() const { return firstPartSlot() + parts.pooledKinds() * parts.pool_copies; }
  // Which tagged object pool slot `i` holds (vpp_world::TagSpec's numbering); -1 for another.
  int taggedObject(int i) const {
    return i >= scene.cube_pool && i < firstPartSlot() ? i - scene.cube_pool : -1;
  }
  // Which part or unknown object (parts.pooled's index) pool slot `i` holds; -1 for a cube or a
  // tagged object.
  int partOf(int i) const {
    return i >= firstPartSlot() && i < poolSize() ? (i - firstPartSlot()) / parts.pool_copies : -1;
  }
  // Pool slot i's body: cube_<i> for a cube or a tagged object, <part>_<copy> for a part;
  // its free joint is the body's name + "_joint".
  std::string bodyName(int i) const;
  // MJCF written into <worldbody> as it is: fixtures of harnesses (a calibration board),
  // never part of the product's scene.
  std::string extra_worldbody;
  std::string extra_assets;  // written into <asset>: the fixtures' textures and materials
};

// Reads the URDF and {cube,scene,camera,sim,tags}.yaml from `config_dir`; throws
// vpp_world::ConfigError naming the file and key at fault. With `with_conveyor`, scene.yaml's
// conveyor is in the scene (vpp_world::loadSceneSpec).
SceneInputs loadSceneInputs(const std::string& urdf_path, const std::string& config_dir,
                            bool with_conveyor = false);

// The MJCF text of the whole scene; throws std::runtime_error if the URDF cannot be
// parsed or lacks what the scene needs (the 7 arm joints, the fingers, camera_optical).
std::string buildSceneMjcf(const SceneInputs& in);

// MJCF (for SceneInputs::extra_worldbody) of a board of (inner_cols + 1) x (inner_rows + 1)
// squares with a white margin of one square, lying on a surface at `origin` (the grid's
// corner, board x and y along the world's), visual only.
std::string checkerboardMjcf(const vpp_world::Checkerboard& board, double x, double y, double z);

// Names shared by the builder and the code that drives the model.
constexpr const char* kWristCamera = "wrist_camera";
constexpr const char* kOverviewCamera = "overview";
constexpr const char* kCameraMountParent = "gripper_base";  // the URDF's camera_joint's parent: the hand
constexpr const char* kFingerJoint = "gripper_finger_left_joint";
constexpr const char* kFingerMimicJoint = "gripper_finger_right_joint";
// contype / conaffinity: two geoms touch when one's contype shares a bit with the
// other's conaffinity.
constexpr int kContactWorld = 1;    // obstacles and floor
constexpr int kContactCubeBox = 2;  // a cube's box: the robot only
constexpr int kContactCorner = 4;   // a cube's corner spheres: world, other cubes
constexpr int kContactEdge = 8;     // a cube's edge capsules: world only
constexpr int kRobotContype = kContactWorld | kContactCubeBox, kRobotConaffinity = kRobotContype;
constexpr int kWorldContype = kContactWorld,
              kWorldConaffinity = kContactWorld | kContactCorner | kContactEdge;
constexpr int kEdgeContype = kContactEdge, kEdgeConaffinity = 0;
constexpr int kCubeBoxContype = kContactCubeBox, kCubeBoxConaffinity = kContactCorner;
constexpr int kCornerContype = kContactCorner, kCornerConaffinity = kContactCorner;
// A part's solids (meshes and cylinders: no box-box test) touch the world, the robot, cubes'
// corner spheres and other parts.
constexpr int kContactPart = 16;
constexpr int kPartContype = kContactPart, kPartConaffinity = kContactWorld | kContactCorner | kContactPart;
// The conveyor's moving surface touches the robot (whose conaffinity has kContactCubeBox),
// cubes' corners and edges, and parts; never the fixtures under it, nor cubes' boxes.
constexpr int kConveyorContype = kContactCubeBox,
              kConveyorConaffinity = kContactCorner | kContactEdge | kContactPart;
constexpr const char* kConveyorJoint = "conveyor_belt_joint";  // also the encoder's joint name
constexpr double kConveyorWrap = 0.01;                         // m
// The scene's contact list and constraint rows (a cube on a surface: 4 to 8 contacts of 4 rows);
// MuJoCo sizes its stack from the rows, about 5.4 njmax^2 numbers (1500: 97 MB a mjData).
constexpr int kMaxContacts = 400, kMaxConstraintRows = 1500;
std::string cubeBodyName(int i);
std::string cubeJointName(int i);
std::string armJointName(int i);  // i = 0..6 -> "iiwa_joint_1".."iiwa_joint_7"

}  // namespace vpp_sim
