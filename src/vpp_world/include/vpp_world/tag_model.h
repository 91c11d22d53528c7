// AprilTag targets, from config/tags.yaml: the family, the tagged objects (cubes and boxes,
// one tag per face) and the calibration board. The scene builder paints them and perception looks for them
// from this one description.
//
// A tag's frame (as the cube faces' report 1.2 frame): origin at the centre of the black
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

// Tagged objects are numbered cubes first (0..cube_count-1), then boxes. An object's size
// is along its body axes; a face's extents are along its face frame's x, y (in the face)
// and z (the depth, into the object).
struct TagSpec {
  std::string family = "tag36h11";        // the only family the detector is built for
  double cube_edge = 0.05;                // m, the tagged cubes' (cube.yaml's edge: the marked cube's body)
  double cube_tag_size = 0.04;            // m, the black square on each face
  int cube_count = 1;                     // tagged cubes (the simulator's pool holds them all)
  std::array<int, kNumFaces> cube_ids{};  // the first tagged cube's, indexed by CubeFace
  int box_count = 0;                      // tagged boxes, after the cubes
  Eigen::Vector3d box_size{0.04, 0.06, 0.03};     // m, along the box's body x, y, z
  std::array<int, kNumFaces> box_ids{};           // the first box's; box k's are these + 6 k
  std::array<double, kNumFaces> box_tag_sizes{};  // m, by face
  TagBoard board;

  int objectCount() const { return cube_count + box_count; }
  bool isBox(int object) const { return object >= cube_count; }
  Eigen::Vector3d objectSize(int object) const {
    return isBox(object) ? box_size : Eigen::Vector3d::Constant(cube_edge);
  }
  // Object `object`'s tag on `face`: the first cube's (box's) id plus 6 per cube (box).
  int tagId(int object, CubeFace face) const {
    const int f = static_cast<int>(face);
    return isBox(object) ? box_ids[f] + kNumFaces * (object - cube_count) : cube_ids[f] + kNumFaces * object;
  }
  double tagSize(int object, CubeFace face) const {
    return isBox(object) ? box_tag_sizes[static_cast<int>(face)] : cube_tag_size;
  }
  // "tagged cube k" or "tagged box k" (k counted among its kind), for messages.
  std::string objectName(int object) const {
    return isBox(object) ? "tagged box " + std::to_string(object - cube_count)
                         : "tagged cube " + std::to_string(object);
  }
  // Which tagged object, and which face of it, carries tag `id`; false when none does.
  bool findTag(int id, int* object, CubeFace* face) const;
  // The extents of the face carrying tag `id` (faceExtents); zero for an id on no object.
  Eigen::Vector3d faceSizeOfTag(int id) const;
};

// Reads and validates config/tags.yaml, and the tagged cubes' edge from cube.yaml beside
// it; throws ConfigError naming the key at fault.
TagSpec loadTagSpec(const std::string& yaml_path);

// The black square's corners in the tag frame, in the order M1..M4 (top-left, then
// clockwise as seen from outside: top-right, bottom-right, bottom-left).
std::array<Eigen::Vector3d, 4> tagCorners(double tag_size);

// A tag on an object's face, centred on it, in the object's body frame (the face's normal
// out, the tag image's up along the face's v axis); `size` along the body axes.
Eigen::Isometry3d objectTagFrame(const Eigen::Vector3d& size, CubeFace face);
inline Eigen::Isometry3d cubeTagFrame(double cube_edge, CubeFace face) {
  return objectTagFrame(Eigen::Vector3d::Constant(cube_edge), face);
}

// The extents of an object's face along the face frame below: x, y in the face, z the
// object's depth under it.
Eigen::Vector3d faceExtents(const Eigen::Vector3d& size, CubeFace face);

// A tagged face's frame (the marked cubes' report 1.2 frame: origin at a corner of the face,
// x and y along its edges, z into the object) in the frame of the tag on that face: the
// face's corner up and left of the tag image, its axes the tag's.
Eigen::Isometry3d faceInTagFrame(const Eigen::Vector3d& extents);
inline Eigen::Isometry3d cubeFaceInTagFrame(double cube_edge) {
  return faceInTagFrame(Eigen::Vector3d::Constant(cube_edge));
}

// The tag's corners M1..M4 in that face frame (the servo's features on a tagged object).
std::array<Eigen::Vector3d, 4> tagCornersInFaceFrame(double tag_size, const Eigen::Vector3d& extents);
// The same for the face carrying tag `id`.
std::array<Eigen::Vector3d, 4> tagCornersInFaceFrame(const TagSpec& tags, int id);

// A board's tag (index 0..count-1 along rows from the top-left) in the board frame (the
// tag frame convention: x along the columns, y down the rows, z into the board; origin at
// the board's centre).
Eigen::Isometry3d boardTagFrame(const TagBoard& board, int index);

}  // namespace vpp_world
