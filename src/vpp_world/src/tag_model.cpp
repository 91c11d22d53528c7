#include "vpp_world/tag_model.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "vpp_world/yaml_reader.h"

namespace vpp_world {

bool TagSpec::findTag(int id, int* object, CubeFace* face) const {
  for (int k = 0; k < objectCount(); ++k) {
    for (int f = 0; f < kNumFaces; ++f) {
      if (tagId(k, static_cast<CubeFace>(f)) != id) continue;
      if (object) *object = k;
      if (face) *face = static_cast<CubeFace>(f);
      return true;
    }
  }
  return false;
}

Eigen::Vector3d TagSpec::faceSizeOfTag(int id) const {
  int object = -1;
  CubeFace face = CubeFace::kPosZ;
  return findTag(id, &object, &face) ? faceExtents(objectSize(object), face) : Eigen::Vector3d::Zero();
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
  if (y.has("tagged_box")) {
    const YamlReader box = y.child("tagged_box");
    t.box_count = box.integer("count", 0, 16);
    const YamlReader size = box.child("size");
    t.box_size = Eigen::Vector3d(size.positive("x"), size.positive("y"), size.positive("z"));
    const YamlReader box_ids = box.child("ids"), sizes = box.child("tag_sizes");
    for (int f = 0; f < kNumFaces; ++f) {
      const auto face = static_cast<CubeFace>(f);
      t.box_ids[f] = box_ids.integer(faceName(face), 0, 586);
      t.box_tag_sizes[f] = sizes.positive(faceName(face));
      const Eigen::Vector3d e = faceExtents(t.box_size, face);
      if (t.box_tag_sizes[f] * 10 / 8 > std::min(e.x(), e.y()) + 1e-12)
        sizes.fail(faceName(face),
                   "leaves no white border on the face (tag_size * 10/8 must be <= its sides)");
    }
  }
  std::set<int> seen;
  for (int k = 0; k < t.objectCount(); ++k) {
    const std::string what = t.objectName(k);
    const YamlReader ids_of = t.isBox(k) ? y.child("tagged_box").child("ids") : ids;
    for (int f = 0; f < kNumFaces; ++f) {
      const int id = t.tagId(k, static_cast<CubeFace>(f));
      const std::string key = faceName(static_cast<CubeFace>(f));
      if (id > 586) ids_of.fail(key, "takes " + what + " beyond tag36h11's ids (0..586)");
      if (id >= t.board.first_id && id < t.board.first_id + t.board.count())
        ids_of.fail(key, "gives " + what + " a board tag's id");
      if (!seen.insert(id).second)
        ids_of.fail(key, "gives " + what + " an id another face has (object k's ids are the first's + 6 k)");
    }
  }
  return t;
}

std::array<Eigen::Vector3d, 4> tagCorners(double tag_size) {
  const double h = tag_size / 2;
  return {Eigen::Vector3d(-h, -h, 0), Eigen::Vector3d(h, -h, 0), Eigen::Vector3d(h, h, 0),
          Eigen::Vector3d(-h, h, 0)};
}

Eigen::Vector3d faceExtents(const Eigen::Vector3d& size, CubeFace face) {
  const FaceGeometry g = faceGeometry(CubeSpec{}, face);
  return Eigen::Vector3d(std::abs(g.u.dot(size)), std::abs(g.v.dot(size)), std::abs(g.normal.dot(size)));
}

Eigen::Isometry3d objectTagFrame(const Eigen::Vector3d& size, CubeFace face) {
  const FaceGeometry g = faceGeometry(CubeSpec{}, face);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  // x along u (image right), y against v (image down), z into the object.
  t.linear().col(0) = g.u;
  t.linear().col(1) = -g.v;
  t.linear().col(2) = -g.normal;
  t.translation() = faceExtents(size, face).z() / 2 * g.normal;
  return t;
}

Eigen::Isometry3d faceInTagFrame(const Eigen::Vector3d& extents) {
  return Eigen::Isometry3d(Eigen::Translation3d(-extents.x() / 2, -extents.y() / 2, 0));
}

std::array<Eigen::Vector3d, 4> tagCornersInFaceFrame(double tag_size, const Eigen::Vector3d& extents) {
  std::array<Eigen::Vector3d, 4> c = tagCorners(tag_size);
  const Eigen::Isometry3d tag_in_face = faceInTagFrame(extents).inverse();
  for (auto& p : c) p = tag_in_face * p;
  return c;
}

std::array<Eigen::Vector3d, 4> tagCornersInFaceFrame(const TagSpec& tags, int id) {
  int object = -1;
  CubeFace face = CubeFace::kPosZ;
  if (!tags.findTag(id, &object, &face))
    return tagCornersInFaceFrame(tags.cube_tag_size, Eigen::Vector3d::Zero());
  return tagCornersInFaceFrame(tags.tagSize(object, face), faceExtents(tags.objectSize(object), face));
}

Eigen::Isometry3d boardTagFrame(const TagBoard& board, int index) {
  const int c = index % board.cols, r = index / board.cols;
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d((c - (board.cols - 1) / 2.0) * board.pitch(),
                                    (r - (board.rows - 1) / 2.0) * board.pitch(), 0);
  return t;
}

}  // namespace vpp_world
