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
  double cube_edge = 0.05;                // m, the tagged cube
  double cube_tag_size = 0.04;            // m, the black square on each face
  std::array<int, kNumFaces> cube_ids{};  // indexed by CubeFace
  TagBoard board;
};

// Reads and validates config/tags.yaml; throws ConfigError naming the key at fault.
TagSpec loadTagSpec(const std::string& yaml_path);

// The black square's corners in the tag frame, in the order M1..M4 (top-left, then
// clockwise as seen from outside: top-right, bottom-right, bottom-left).
std::array<Eigen::Vector3d, 4> tagCorners(double tag_size);

// A tag on a cube face, in the cube's body frame (the face's normal out, the tag image's
// up along the face's v axis).
Eigen::Isometry3d cubeTagFrame(double cube_edge, CubeFace face);

// A board's tag (index 0..count-1 along rows from the top-left) in the board frame (the
// tag frame convention: x along the columns, y down the rows, z into the board; origin at
// the board's centre).
Eigen::Isometry3d boardTagFrame(const TagBoard& board, int index);

}  // namespace vpp_world
