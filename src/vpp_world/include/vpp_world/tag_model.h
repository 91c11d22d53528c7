// AprilTag targets, from config/tags.yaml: the family, the tagged cube (one tag per face)
// and the calibration board. The scene builder paints them and perception looks for them
// from this one description.
//
// A tag's frame (as the cube faces' seed 1.2 frame): origin at the centre of the black
// square, x toward the tag image's right, y toward its bottom, z = x cross y into the
// object, so a camera looking straight at an upright tag sees the frame unrotated.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "vpp_world/cube_model.h"

namespace vpp_world {

struct TagBoard {
  int cols = 4, rows = 3;  // tags along the board's x and y
  double tag_size = 0.04;  // m, the black square's side
  double gap = 0.01;       // m, white between neighbouring tags' black squares
  int first_id = 100;      // ids run along rows from the top-left tag
  double pitch() const { return tag_size + gap; }
  int count() const { return cols * rows; }
};

struct TagSpec {
  std::string family = "tag36h11";        // the only family the detector is built for
  double cube_edge = 0.05;                // m, the tagged cubes' (cube.yaml's edge: the marked cube's body)
  double cube_tag_size = 0.04;            // m, the black square on each face
  int cube_count = 1;                     // tagged cubes (the simulator's pool holds them all)
  std::array<int, kNumFaces> cube_ids{};  // the first tagged cube's, indexed by CubeFace
  TagBoard board;

  // Tagged cube `cube`'s tag on `face`: the first cube's id plus 6 per cube.
  int cubeTagId(int cube, CubeFace face) const { return cube_ids[static_cast<int>(face)] + kNumFaces * cube; }
  // Which tagged cube, and which face of it, carries tag `id`; false when none does.
  bool findCubeTag(int id, int* cube, CubeFace* face) const;
};

// Reads and validates config/tags.yaml, and the tagged cubes' edge from cube.yaml beside
// it; throws ConfigError naming the key at fault.
TagSpec loadTagSpec(const std::string& yaml_path);

// The black square's corners in the tag frame, in the order M1..M4 (top-left, then
// clockwise as seen from outside: top-right, bottom-right, bottom-left).
std::array<Eigen::Vector3d, 4> tagCorners(double tag_size);

// A tag on a cube face, in the cube's body frame (the face's normal out, the tag image's
// up along the face's v axis).
Eigen::Isometry3d cubeTagFrame(double cube_edge, CubeFace face);

// A tagged cube's face frame (the marked cubes' seed 1.2 frame: origin at a corner of the
// face, x and y along its edges, z into the cube) in the frame of the tag on that face: the
// face's corner up and left of the tag image, its axes the tag's.
Eigen::Isometry3d cubeFaceInTagFrame(double cube_edge);

// The tag's corners M1..M4 in that face frame (the servo's features on a tagged cube).
std::array<Eigen::Vector3d, 4> cubeTagCornersInFaceFrame(const TagSpec& tags);

// A board's tag (index 0..count-1 along rows from the top-left) in the board frame (the
// tag frame convention: x along the columns, y down the rows, z into the board; origin at
// the board's centre).
Eigen::Isometry3d boardTagFrame(const TagBoard& board, int index);

}  // namespace vpp_world
