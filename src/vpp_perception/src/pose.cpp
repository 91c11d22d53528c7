#include "vpp_perception/pose.h"

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpPoint.h>
#include <visp3/vision/vpPose.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "pose_internal.h"

namespace vpp_perception {

const char* poseMethodName(PoseMethod m) {
  switch (m) {
    case PoseMethod::kVisp:
      return "visp";
    case PoseMethod::kPosit:
      return "posit";
    case PoseMethod::kPositBaseline:
      return "posit_baseline";
    case PoseMethod::kIppe:
      return "ippe";
  }
  return "?";
}

bool parsePoseMethod(const std::string& name, PoseMethod* m) {
  for (PoseMethod c :
       {PoseMethod::kVisp, PoseMethod::kPosit, PoseMethod::kPositBaseline, PoseMethod::kIppe}) {
    if (name == poseMethodName(c)) {
      *m = c;
      return true;
    }
  }
  return false;
}

double reprojectionRms(const Eigen::Isometry3d& pose, const std::array<Eigen::Vector3d, 4>& model,
                       const Quad& image, const Intrinsics& k) {
  double e = 0;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d c = pose * model[i];
    if (c.z() <= 0) return 1e9;
    e += (k.project(c) - image[i]).squaredNorm();
  }
  return std::sqrt(e / 4);
}

PoseResult estimatePoseVisp(const std::vector<Eigen::Vector3d>& model, const std::vector<Point2>& image,
                            const Intrinsics& k) {
  PoseResult r;
  if (model.size() != image.size() || model.size() < 4) return r;
  vpPose pose;
  pose.setVvsEpsilon(1e-20);
  pose.setVvsIterMax(1000);
  for (size_t i = 0; i < model.size(); ++i) {
    vpPoint p(model[i].x(), model[i].y(), model[i].z());
    const Eigen::Vector2d x = k.normalise(image[i]);
    p.set_x(x.x());
    p.set_y(x.y());
    pose.addPoint(p);
  }
  vpHomogeneousMatrix cMo;
  try {
    r.ok = pose.computePose(vpPose::LAGRANGE_VIRTUAL_VS, cMo);
  } catch (const std::exception&) {
    r.ok = false;
  }
  if (!r.ok) return r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.camera_T_face.linear()(i, j) = cMo[i][j];
    r.camera_T_face.translation()[i] = cMo[i][3];
  }
  double e = 0;
  for (size_t i = 0; i < model.size(); ++i) {
    const Eigen::Vector3d c = r.camera_T_face * model[i];
    e += c.z() > 0 ? (k.project(c) - image[i]).squaredNorm() : 1e18;
  }
  r.reprojection_rms_px = std::sqrt(e / model.size());
  r.ok = r.camera_T_face.matrix().allFinite() && r.camera_T_face.translation().z() > 0;
  return r;
}

namespace {

PoseResult visp(const std::array<Eigen::Vector3d, 4>& model, const Quad& image, const Intrinsics& k) {
  return estimatePoseVisp(std::vector<Eigen::Vector3d>(model.begin(), model.end()),
                          std::vector<Point2>(image.begin(), image.end()), k);
}

PoseResult posit(const std::array<Eigen::Vector3d, 4>& model, const Quad& image, const Intrinsics& k,
                 bool seed) {
  std::vector<Eigen::Vector3d> object;
  std::vector<Eigen::Vector2d> x;
  for (int i = 0; i < 4; ++i) {
    object.push_back(model[i] - model[0]);
    x.push_back(k.normalise(image[i]));
  }
  const std::vector<Eigen::Vector3d> m(model.begin(), model.end());
  PoseResult best;
  double best_rms = 1e18;
  for (PoseResult r : positCoplanar(object, x, seed)) {
    // positCoplanar gives the frame at M0 with the face's axes: move it to the face frame.
    r.camera_T_face = r.camera_T_face * Eigen::Translation3d(-model[0]);
    // Full POSIT ends with a few Gauss-Newton steps on each branch: its iteration is
    // unstable right at a fronto-parallel view (see posit.cpp), where a branch can stop
    // short of the fixed point. The report's variant is left as the seed had it.
    if (!seed) polishPose(m, x, &r.camera_T_face);
    const double rms = reprojectionRms(r.camera_T_face, model, image, k);
    if (rms < best_rms) {
      best_rms = rms;
      best = r;
    }
  }
  return best;
}

// IPPE_SQUARE wants the square centred, corners in the order (-s/2, s/2), (s/2, s/2),
// (s/2, -s/2), (-s/2, -s/2): in the face frame's M1..M4 (x to M2, y to M4) that is M4,
// M3, M2, M1 around the centre.
PoseResult ippe(const std::array<Eigen::Vector3d, 4>& model, const Quad& image, const Intrinsics& k) {
  PoseResult r;
  const Eigen::Vector3d centre = 0.25 * (model[0] + model[1] + model[2] + model[3]);
  const double side = (model[1] - model[0]).norm();
  const double h = side / 2;
  std::vector<cv::Point3d> obj = {{-h, h, 0}, {h, h, 0}, {h, -h, 0}, {-h, -h, 0}};
  const int order[4] = {3, 2, 1, 0};
  std::vector<cv::Point2d> img;
  for (int i : order) img.emplace_back(image[i].x(), image[i].y());
  const cv::Matx33d kmat(k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1);
  cv::Vec3d rvec, tvec;
  try {
    r.ok = cv::solvePnP(obj, img, kmat, cv::noArray(), rvec, tvec, false, cv::SOLVEPNP_IPPE_SQUARE);
  } catch (const cv::Exception&) {
    r.ok = false;
  }
  if (!r.ok) return r;
  cv::Matx33d rm;
  cv::Rodrigues(rvec, rm);
  Eigen::Isometry3d square = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) square.linear()(i, j) = rm(i, j);
    square.translation()[i] = tvec[i];
  }
  // The square frame: origin at the centre, x along M1->M2, y along M1->M4 (the model's
  // own axes, which IPPE's corner order matches).
  r.camera_T_face = square * Eigen::Translation3d(-centre);
  return r;
}

}  // namespace

PoseResult estimatePose(PoseMethod method, const std::array<Eigen::Vector3d, 4>& model, const Quad& image,
                        const Intrinsics& k) {
  PoseResult r;
  switch (method) {
    case PoseMethod::kVisp:
      r = visp(model, image, k);
      break;
    case PoseMethod::kPosit:
      r = posit(model, image, k, false);
      break;
    case PoseMethod::kPositBaseline:
      r = posit(model, image, k, true);
      break;
    case PoseMethod::kIppe:
      r = ippe(model, image, k);
      break;
  }
  if (r.ok) {
    r.reprojection_rms_px = reprojectionRms(r.camera_T_face, model, image, k);
    if (!r.camera_T_face.matrix().allFinite() || r.camera_T_face.translation().z() <= 0) r.ok = false;
  }
  return r;
}

}  // namespace vpp_perception
