// The cube of report 1.2: geometry, colours and the object frame of each face, from
// config/cube.yaml. Everything that needs the cube (scene builder, perception,
// evaluation) asks this header, so the cube is described in one place.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>

namespace vpp_world {

// Faces named by their outward normal in the cube's body frame (origin at its centre).
enum class CubeFace { kPosX = 0, kNegX, kPosY, kNegY, kPosZ, kNegZ };
constexpr int kNumFaces = 6;
const char* faceName(CubeFace face);  // "px", "nx", ...

struct CubeSpec {
  double edge = 0.05;           // m
  double mass = 0.125;          // kg
  double border_width = 0.002;  // m
  double dot_radius = 0.004;    // m
  double dot_inset = 0.009;     // m, dot centre from both edges at its corner
  std::array<double, 4> face_rgba{};
  std::array<double, 4> mark_rgba{};
  std::array<double, 3> friction{};
  std::array<int, kNumFaces> dot_corner{};  // 0..3 per face, indexed by CubeFace
};

// Reads and validates config/cube.yaml; throws ConfigError naming the key at fault.
CubeSpec loadCubeSpec(const std::string& yaml_path);

// One face in the cube's body frame. Corners are the cube's own corners, numbered
// clockwise as seen from outside; corner 0 is at -u-v for the face's in-plane axes
// (u, v) with u x v = outward normal: px (y,z), nx (z,y), py (z,x), ny (x,z), pz (x,y),
// nz (y,x).
struct FaceGeometry {
  Eigen::Vector3d normal;                  // outward unit normal
  Eigen::Vector3d u, v;                    // in-plane axes, u x v = normal
  std::array<Eigen::Vector3d, 4> corners;  // clockwise from outside, corner 0 first
};
FaceGeometry faceGeometry(const CubeSpec& cube, CubeFace face);

// The object frame of report 1.2 for a face, in the cube's body frame: origin at M1, the
// corner nearest the face's dot; x toward M2 and y toward M4 (M1..M4 clockwise from
// outside); z = x cross y points into the cube, so a camera looking straight at the
// face sees the frame rotated only about its optical axis.
Eigen::Isometry3d faceFrame(const CubeSpec& cube, CubeFace face);

// Centre of the face's dot, in the cube's body frame.
Eigen::Vector3d dotCentre(const CubeSpec& cube, CubeFace face);

// Corners of the blue region (the face inside its red border) in the face frame,
// in the order M1..M4: what a detector of the blue face finds.
std::array<Eigen::Vector3d, 4> blueCornersInFaceFrame(const CubeSpec& cube);

// The cube's centre in the face frame: (e/2, e/2, e/2).
Eigen::Vector3d cubeCentreInFaceFrame(const CubeSpec& cube);

}  // namespace vpp_world
