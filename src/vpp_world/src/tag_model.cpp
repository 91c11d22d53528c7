#include "vpp_world/tag_model.h"

#include "vpp_world/yaml_reader.h"

namespace vpp_world {

TagSpec loadTagSpec(const std::string& yaml_path) {
  const YamlReader y(yaml_path);
  TagSpec t;
  t.family = y.text("family");
  if (t.family != "tag36h11") y.fail("family", "must be tag36h11 (got '" + t.family + "')");
  const YamlReader cube = y.child("tagged_cube");
  t.cube_edge = cube.positive("edge");
  t.cube_tag_size = cube.positive("tag_size");
  // The tag's white border (one cell of the 10 of a 36h11 tag) must fit on the face.
  if (t.cube_tag_size * 10 / 8 > t.cube_edge + 1e-12)
    cube.fail("tag_size", "leaves no white border on the face (tag_size * 10/8 must be <= edge)");
  const YamlReader ids = cube.child("ids");
  for (int f = 0; f < kNumFaces; ++f) t.cube_ids[f] = ids.integer(faceName(static_cast<CubeFace>(f)), 0, 586);
  const YamlReader b = y.child("board");
  t.board.cols = b.integer("cols", 1, 20);
  t.board.rows = b.integer("rows", 1, 20);
  t.board.tag_size = b.positive("tag_size");
  t.board.gap = b.positive("gap");
  if (t.board.gap < t.board.tag_size / 4)
    b.fail("gap", "must leave each tag its white border (gap >= tag_size / 4)");
  t.board.first_id = b.integer("first_id", 0, 586 - t.board.count() + 1);
  for (int f = 0; f < kNumFaces; ++f) {
    if (t.cube_ids[f] >= t.board.first_id && t.cube_ids[f] < t.board.first_id + t.board.count())
      ids.fail(faceName(static_cast<CubeFace>(f)), "is also a board tag's id");
    for (int g = 0; g < f; ++g) {
      if (t.cube_ids[f] == t.cube_ids[g])
        ids.fail(faceName(static_cast<CubeFace>(f)), "repeats another face's id");
    }
  }
  return t;
}

std::array<Eigen::Vector3d, 4> tagCorners(double tag_size) {
  const double h = tag_size / 2;
  return {Eigen::Vector3d(-h, -h, 0), Eigen::Vector3d(h, -h, 0), Eigen::Vector3d(h, h, 0),
          Eigen::Vector3d(-h, h, 0)};
}

Eigen::Isometry3d cubeTagFrame(double cube_edge, CubeFace face) {
  CubeSpec cube;
  cube.edge = cube_edge;
  const FaceGeometry g = faceGeometry(cube, face);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  // x along u (image right), y against v (image down), z into the cube.
  t.linear().col(0) = g.u;
  t.linear().col(1) = -g.v;
  t.linear().col(2) = -g.normal;
  t.translation() = cube_edge / 2 * g.normal;
  return t;
}

Eigen::Isometry3d boardTagFrame(const TagBoard& board, int index) {
  const int c = index % board.cols, r = index / board.cols;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d((c - (board.cols - 1) / 2.0) * board.pitch(),
                                    (r - (board.rows - 1) / 2.0) * board.pitch(), 0);
  return t;
}

}  // namespace vpp_world
