// Where the tool goes to grasp a cube by a face, and to put it down where asked.
// Frames: the face frame is the seed's object frame (perception's CubeFace.face_pose):
// origin M1, x toward M2, y toward M4, z into the cube. The tool frame (URDF `tool`): the
// pads' centre, z the approach direction, fingers closing along y.
#pragma once

#include <Eigen/Geometry>

namespace vpp_task {

// The tool grasping the cube by `face` (in world): z into the face, pads' centre at the
// cube's centre, x along one of the face's edges: of the four choices (90 deg apart, the
// cube is symmetric under them) the one nearest `preferred_x` (world), so the wrist turns
// least.
Eigen::Isometry3d graspToolPose(const Eigen::Isometry3d& face, double edge,
                                const Eigen::Vector3d& preferred_x);

// The same tool pose moved back `distance` against its approach direction.
Eigen::Isometry3d backOff(const Eigen::Isometry3d& tool, double distance);

// The tool pose that puts a cube held as `tool_to_face` (the face in the tool frame) with
// its centre at `centre` (world), the grasped face up, the face's x axis at `yaw` about
// world z.
Eigen::Isometry3d placeToolPose(const Eigen::Isometry3d& tool_to_face, double edge,
                                const Eigen::Vector3d& centre, double yaw);

// The face frame's x axis as a yaw about world z (rad).
double faceYaw(const Eigen::Isometry3d& face);

// The cube's centre from a face frame.
Eigen::Vector3d cubeCentre(const Eigen::Isometry3d& face, double edge);

// A face frame (seed convention) on the cube's upward face, from any face frame of the
// same cube: the cube axis nearest world +z is the top normal, an edge of the given face
// the x axis. Which corner is M1 is not known from another face (the dot is on the top
// face): the second look, from above, finds it.
Eigen::Isometry3d topFace(const Eigen::Isometry3d& any_face, double edge);

}  // namespace vpp_task
