// Which face in a new frame is the one being servoed on: with several cubes in view,
// perception's "chosen" face (the largest) can jump from cube to cube between frames.
#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace vpp_task {

// One face perception saw, in the camera frame.
struct FaceSighting {
  bool ok = false;              // status ok (pose valid)
  Eigen::Vector3d cube_centre;  // m
  Eigen::Vector3d face_z;       // the face frame's z axis (into the cube)
};

// The ok sighting seen from the front (its z within 45 deg of the optical axis) whose cube
// centre is nearest `previous_centre`, if within `max_jump`; -1 if none.
int trackFace(const std::vector<FaceSighting>& sightings, const Eigen::Vector3d& previous_centre,
              double max_jump);

// The first ok sighting (perception lists them largest first, so with nothing placed this
// is its own choice) whose cube centre, taken to world by `camera_in_world`, is farther
// than `radius` from every point of `placed` (cubes the task has put down and must not
// pick again); -1 if none.
int firstFaceAwayFrom(const std::vector<FaceSighting>& sightings, const Eigen::Isometry3d& camera_in_world,
                      const std::vector<Eigen::Vector3d>& placed, double radius);

}  // namespace vpp_task
