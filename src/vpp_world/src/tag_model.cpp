#include "vpp_world/tag_model.h"

#include <set>

#include "vpp_world/yaml_reader.h"

namespace vpp_world {

bool TagSpec::findCubeTag(int id, int* cube, CubeFace* face) const {
  for (int k = 0; k < cube_count; ++k) {
    for (int f = 0; f < kNumFaces; ++f) {
      if (cubeTagId(k, static_cast<CubeFace>(f)) != id) continue;
      if (cube) *cube = k;
      if (face) *face = static_cast<CubeFace>(f);
      return true;
    }
  }
  return false;
}

TagSpec loadTagSpec(const std::string& yaml_path) {
  const YamlReader y(yaml_path);
  TagSpec t;
  t.family = y.text("family");
  if (t.family != "tag36h11") y.fail("family", "must be tag36h11 (got '" + t.family + "')");
  const YamlReader cube = y.child("tagged_cube");
  const size_t slash = yaml_path.rfind('/');
  t.cube_edge =
      loadCubeSpec((slash == std::string::npos ? "." : yaml_path.substr(0, slash)) + "/cube.yaml").edge;
  t.cube_count = cube.integer("count", 0, 16);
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
  std::set<int> seen;
  for (int k = 0; k < t.cube_count; ++k) {
    for (int f = 0; f < kNumFaces; ++f) {
      const int id = t.cubeTagId(k, static_cast<CubeFace>(f));
      const std::string key = faceName(static_cast<CubeFace>(f));
      if (id > 586)
        ids.fail(key, "takes tagged cube " + std::to_string(k) + " beyond tag36h11's ids (0..586)");
      if (id >= t.board.first_id && id < t.board.first_id + t.board.count())
        ids.fail(key, "gives tagged cube " + std::to_string(k) + " a board tag's id");
      if (!seen.insert(id).second)
        ids.fail(key, "gives tagged cube " + std::to_string(k) +
                          " an id another face has (cube k's ids are these + 6 k)");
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

Eigen::Isometry3d cubeFaceInTagFrame(double cube_edge) {
  return Eigen::Isometry3d(Eigen::Translation3d(-cube_edge / 2, -cube_edge / 2, 0));
}

std::array<Eigen::Vector3d, 4> cubeTagCornersInFaceFrame(const TagSpec& tags) {
  std::array<Eigen::Vector3d, 4> c = tagCorners(tags.cube_tag_size);
  const Eigen::Isometry3d tag_in_face = cubeFaceInTagFrame(tags.cube_edge).inverse();
  for (auto& p : c) p = tag_in_face * p;
  return c;
}

Eigen::Isometry3d boardTagFrame(const TagBoard& board, int index) {
  const int c = index % board.cols, r = index / board.cols;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d((c - (board.cols - 1) / 2.0) * board.pitch(),
                                    (r - (board.rows - 1) / 2.0) * board.pitch(), 0);
  return t;
}

}  // namespace vpp_world
