#include "vpp_world/cube_model.h"

#include "vpp_world/yaml_reader.h"

namespace vpp_world {
namespace {

const char* const kFaceNames[kNumFaces] = {"px", "nx", "py", "ny", "pz", "nz"};

}  // namespace

const char* faceName(CubeFace face) { return kFaceNames[static_cast<int>(face)]; }

CubeSpec loadCubeSpec(const std::string& yaml_path) {
  const YamlReader y(yaml_path);
  CubeSpec c;
  c.edge = y.positive("edge");
  c.mass = y.positive("mass");
  c.border_width = y.positive("border_width");
  c.dot_radius = y.positive("dot_radius");
  c.dot_inset = y.positive("dot_inset");
  c.face_rgba = y.rgba("face_rgba");
  c.mark_rgba = y.rgba("mark_rgba");
  c.friction = y.fixed<3>("friction");
  if (2 * c.border_width >= c.edge) y.fail("border_width", "must be less than half the edge");
  // The dot must sit inside the blue region, apart from the border, so that it shows
  // as a hole in the blue face (report 2.2).
  if (c.dot_inset - c.dot_radius <= c.border_width) {
    y.fail("dot_inset", "must keep the dot clear of the border (dot_inset - dot_radius > border_width)");
  }
  if (c.dot_inset + c.dot_radius >= c.edge / 2) y.fail("dot_inset", "puts the dot past the face centre");
  const YamlReader corners = y.child("dot_corner");
  for (int f = 0; f < kNumFaces; ++f) c.dot_corner[f] = corners.integer(kFaceNames[f], 0, 3);
  return c;
}

FaceGeometry faceGeometry(const CubeSpec& cube, CubeFace face) {
  using V = Eigen::Vector3d;
  FaceGeometry g;
  switch (face) {
    case CubeFace::kPosX:
      g.normal = V::UnitX();
      g.u = V::UnitY();
      g.v = V::UnitZ();
      break;
    case CubeFace::kNegX:
      g.normal = -V::UnitX();
      g.u = V::UnitZ();
      g.v = V::UnitY();
      break;
    case CubeFace::kPosY:
      g.normal = V::UnitY();
      g.u = V::UnitZ();
      g.v = V::UnitX();
      break;
    case CubeFace::kNegY:
      g.normal = -V::UnitY();
      g.u = V::UnitX();
      g.v = V::UnitZ();
      break;
    case CubeFace::kPosZ:
      g.normal = V::UnitZ();
      g.u = V::UnitX();
      g.v = V::UnitY();
      break;
    case CubeFace::kNegZ:
      g.normal = -V::UnitZ();
      g.u = V::UnitY();
      g.v = V::UnitX();
      break;
  }
  const double h = cube.edge / 2;
  const V c = h * g.normal;
  // Clockwise seen from outside (normal toward the viewer, u right, v up).
  g.corners = {c + h * (-g.u - g.v), c + h * (-g.u + g.v), c + h * (g.u + g.v), c + h * (g.u - g.v)};
  return g;
}

Eigen::Isometry3d faceFrame(const CubeSpec& cube, CubeFace face) {
  const FaceGeometry g = faceGeometry(cube, face);
  const int k = cube.dot_corner[static_cast<int>(face)];
  const Eigen::Vector3d m1 = g.corners[k];
  const Eigen::Vector3d m2 = g.corners[(k + 1) % 4];
  const Eigen::Vector3d m4 = g.corners[(k + 3) % 4];
  const Eigen::Vector3d x = (m2 - m1).normalized();
  const Eigen::Vector3d y = (m4 - m1).normalized();
  Eigen::Matrix3d r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = x.cross(y);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = r;
  t.translation() = m1;
  return t;
}

Eigen::Vector3d dotCentre(const CubeSpec& cube, CubeFace face) {
  return faceFrame(cube, face) * Eigen::Vector3d(cube.dot_inset, cube.dot_inset, 0);
}

std::array<Eigen::Vector3d, 4> blueCornersInFaceFrame(const CubeSpec& cube) {
  const double b = cube.border_width;
  const double e = cube.edge;
  return {Eigen::Vector3d(b, b, 0), Eigen::Vector3d(e - b, b, 0), Eigen::Vector3d(e - b, e - b, 0),
          Eigen::Vector3d(b, e - b, 0)};
}

Eigen::Vector3d cubeCentreInFaceFrame(const CubeSpec& cube) {
  return Eigen::Vector3d::Constant(cube.edge / 2);
}

}  // namespace vpp_world
