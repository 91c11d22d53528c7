// Where the tool goes to grasp an object (a cube or a box) by a face, and to put it down
// where asked. Frames: the face frame is the report's object frame (perception's
// CubeFace.face_pose): origin M1, x toward M2, y toward M4, z into the object. The tool
// frame (URDF `tool`): the pads' centre, z the approach direction, fingers closing along y.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

namespace vpp_motion {
class ExactShape;  // vpp_motion/collision_model.h
}

namespace vpp_task {

// A face of an object in world, with the object's extents along the face frame's axes:
// the face's sides along x and y, the object's depth under it along z.
struct ObjectFace {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();  // m
  // m above the object's bottom where the pads' centre closes on it (a part's grasp); < 0: the
  // sequence's rule for a box (graspOffset)
  double grip_height = -1;
  // m above the object's bottom: a part grasp's centre, where the pads squeeze it (at or below
  // grip_height); < 0: a box, whose flat sides fill the pads
  double grasp_height = -1;
  // m: a part's farthest point from the box's centre, level (its footprint may reach beyond the
  // box, which is the grasp's); < 0: the object is its box
  double reach = -1;
  // A part: its kind and its pose (world; in the tool frame once held). A part's bounds
  // (partBounds) also carry its solids as the planner's exact shape of the box; a grasp box
  // (partGraspBox) does not, and need not hold the whole part. Empty: the object is its box.
  std::string part{};
  Eigen::Isometry3d part_pose = Eigen::Isometry3d::Identity();
  std::shared_ptr<const vpp_motion::ExactShape> exact{};
  // An object seen only as points: its height map (perception's), the columns it stands as: a
  // grid of height_cell squares over the footprint from its corner at -x, -y in the level frame
  // of the face's x, y to its left and z up; row-major, x fastest; m above the bottom.
  double height_cell = 0;
  int height_cells_x = 0;
  std::vector<float> heights{};
  Eigen::Vector3d centre() const { return pose * (0.5 * size); }
  // The fingers' span across the face's narrower side: what a grasp closes on.
  double graspWidth() const { return size.head<2>().minCoeff(); }
};

// A box of `size` centred at `centre` (world, axes along its edges) as one of its faces.
ObjectFace objectAt(const Eigen::Isometry3d& centre, const Eigen::Vector3d& size);

// The span the grasp turned `quarter_turns` * 90 deg about the face's normal from the face
// frame closes on (fingers along the turned y axis), and whether that is the narrower side
// (`wide`: the wider one; a square face's grasps are both).
double closingWidth(const ObjectFace& face, int quarter_turns);
bool closesAcross(const ObjectFace& face, int quarter_turns, bool wide);
inline bool closesAcrossNarrowSide(const ObjectFace& face, int quarter_turns) {
  return closesAcross(face, quarter_turns, false);
}

// The tool grasping the object by `face` (in world): z into the face, pads' centre at the
// object's centre, fingers closing across the face's narrower side (`wide`: its wider one),
// x along one of its edges: of those grasps (90 deg apart on a cube, 180 on a box) the one
// whose x is nearest `preferred_x` (world), so the wrist turns least.
Eigen::Isometry3d graspToolPose(const ObjectFace& face, const Eigen::Vector3d& preferred_x,
                                bool wide = false);
inline Eigen::Isometry3d graspToolPose(const Eigen::Isometry3d& face, double edge,
                                       const Eigen::Vector3d& preferred_x) {
  return graspToolPose(ObjectFace{face, Eigen::Vector3d::Constant(edge)}, preferred_x);
}

// The cube the planner holds for the object held as `in_tool` (its grasped face in the tool
// frame, with its extents), with its centre in the tool frame: a box about its own centre,
// which is off the pads when the grasp is (a cube's 1 cm, a part's gripped high by more);
// a part as the tool-frame box of its face's box widened to the square its reach spans.
struct HeldCube {
  double edge = 0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
};
HeldCube heldCube(const ObjectFace& in_tool);

// The same tool pose moved back `distance` against its approach direction.
Eigen::Isometry3d backOff(const Eigen::Isometry3d& tool, double distance);

// A grasp of `face` (graspToolPose) with its approach tilted `tilt` (rad) about the
// fingers' closing axis (tool y), so the pads stay on the same two faces, and moved back
// along it as far as the object's top edge comes nearer the palm: a cube tilted 0.6 rad is
// 35 mm deep from its centre toward the palm, not 25.
Eigen::Isometry3d tiltedGrasp(const Eigen::Isometry3d& grasp, double tilt, const ObjectFace& face);

// Whether the pads at `tilted_pick` (a tiltedGrasp of `face`, backed off to where the pads'
// centre closes) still cover the part's grasp centre (ObjectFace::grasp_height), 5 mm inside
// their edges: moved back, a tilted grasp of a round branch closes on it with the pads' corners
// only, and it squirts out. True for a box (grasp_height < 0).
bool tiltedGraspHolds(const ObjectFace& face, const Eigen::Isometry3d& tilted_pick);

// The tool pose that puts an object held as `tool_to_face` (the face, of extents `size`,
// in the tool frame) with its centre at `centre` (world), the grasped face up, the face's
// x axis at `yaw` about world z.
Eigen::Isometry3d placeToolPose(const Eigen::Isometry3d& tool_to_face, const Eigen::Vector3d& size,
                                const Eigen::Vector3d& centre, double yaw);
inline Eigen::Isometry3d placeToolPose(const Eigen::Isometry3d& tool_to_face, double edge,
                                       const Eigen::Vector3d& centre, double yaw) {
  return placeToolPose(tool_to_face, Eigen::Vector3d::Constant(edge), centre, yaw);
}

// Whether the footprints on the table (x-y) of two objects' top faces (topFace), the first's
// grown by `margin` (m) on every side, overlap: rectangles, each along its own face's edges.
bool footprintsCloserThan(const ObjectFace& a, const ObjectFace& b, double margin);

// Whether a disc on the table (`centre`, `radius`; m), grown by `margin`, overlaps the footprint
// of an object's top face (topFace).
bool discCloserThan(const Eigen::Vector2d& centre, double radius, const ObjectFace& b, double margin);

// The face frame's x axis as a yaw about world z (rad).
double faceYaw(const Eigen::Isometry3d& face);

// The cube's centre from a face frame.
Eigen::Vector3d cubeCentre(const Eigen::Isometry3d& face, double edge);

// A face frame (the report's convention) on the object's upward face, with that face's extents,
// from any face of the same object: the object axis nearest world +z is the top normal, an
// edge of the given face the x axis. Which corner is M1 is not known from another face
// (the dot or tag is on the top face): the second look, from above, finds it.
ObjectFace topFace(const ObjectFace& any_face);
inline Eigen::Isometry3d topFace(const Eigen::Isometry3d& any_face, double edge) {
  return topFace(ObjectFace{any_face, Eigen::Vector3d::Constant(edge)}).pose;
}

}  // namespace vpp_task
