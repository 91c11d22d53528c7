// Pose of a planar face from its four ordered corners (report 2.3), by several methods so
// the benchmark can set them side by side. Model points are in the face frame (z = 0);
// image points are pixels; the result is the face frame in the camera optical frame.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "vpp_perception/types.h"

namespace vpp_perception {

enum class PoseMethod {
  kVisp,           // ViSP vpPose: Lagrange's linear solution refined by virtual visual servoing
  kPosit,          // coplanar POSIT, Oberkampf, DeMenthon and Davis 1996: both branches, iterated,
                   // then a few Gauss-Newton steps (the iteration is unstable at fronto-parallel views)
  kPositBaseline,  // the report's variant (its Eq. 6): valid only when the camera looks straight at the face
  kIppe,           // OpenCV solvePnP, SOLVEPNP_IPPE_SQUARE (an independent cross-check)
};
const char* poseMethodName(PoseMethod m);  // "visp", "posit", "posit_baseline", "ippe"
bool parsePoseMethod(const std::string& name, PoseMethod* m);

struct PoseResult {
  bool ok = false;
  Eigen::Isometry3d camera_T_face = Eigen::Isometry3d::Identity();
  double reprojection_rms_px = 0;
  int iterations = 0;
};

// `model` are the face's model points in the face frame (z = 0), `image` their pixels.
// kIppe needs the model to be a square in the order M1..M4 of vpp_world's face frame.
PoseResult estimatePose(PoseMethod method, const std::array<Eigen::Vector3d, 4>& model, const Quad& image,
                        const Intrinsics& k);

// ViSP's vpPose (Lagrange, then virtual visual servoing) on any number (>= 4) of points
// of a planar or non-planar model; reprojection_rms_px filled in.
PoseResult estimatePoseVisp(const std::vector<Eigen::Vector3d>& model, const std::vector<Point2>& image,
                            const Intrinsics& k);

// RMS distance in pixels between the image points and the model projected with `pose`.
double reprojectionRms(const Eigen::Isometry3d& camera_T_face, const std::array<Eigen::Vector3d, 4>& model,
                       const Quad& image, const Intrinsics& k);

}  // namespace vpp_perception
