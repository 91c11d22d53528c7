#include "vpp_perception/handeye.h"

#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/vision/vpHandEyeCalibration.h>

#include <cmath>
#include <iostream>
#include <sstream>

#include "visp_pose.h"

namespace vpp_perception {
namespace {}  // namespace

double translationErrorMm(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return 1e3 * (a.translation() - b.translation()).norm();
}

double rotationErrorDeg(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() * 180 / M_PI;
}

void handEyeResiduals(const std::vector<HandEyeSample>& samples, const Eigen::Isometry3d& hand_T_camera,
                      double* residual_mm, double* residual_deg) {
  std::vector<Eigen::Isometry3d> targets;
  Eigen::Vector3d mean_t = Eigen::Vector3d::Zero();
  Eigen::Vector4d sum_q = Eigen::Vector4d::Zero();
  for (const HandEyeSample& s : samples) {
    targets.push_back(s.base_T_hand * hand_T_camera * s.camera_T_target);
    mean_t += targets.back().translation() / samples.size();
    Eigen::Quaterniond q(targets.back().linear());
    if (!targets.empty() && sum_q.dot(q.coeffs()) < 0) q.coeffs() *= -1;
    sum_q += q.coeffs();
  }
  Eigen::Isometry3d mean = Eigen::Isometry3d::Identity();
  mean.translation() = mean_t;
  mean.linear() = Eigen::Quaterniond(sum_q.normalized()).toRotationMatrix();
  double t2 = 0, r2 = 0;
  for (const Eigen::Isometry3d& t : targets) {
    t2 += std::pow(translationErrorMm(t, mean), 2);
    r2 += std::pow(rotationErrorDeg(t, mean), 2);
  }
  *residual_mm = std::sqrt(t2 / targets.size());
  *residual_deg = std::sqrt(r2 / targets.size());
}

HandEyeResult calibrateEyeInHand(const std::vector<HandEyeSample>& samples) {
  HandEyeResult r;
  r.poses = static_cast<int>(samples.size());
  if (samples.size() < 3) {
    r.why = "hand-eye calibration needs at least 3 poses, got " + std::to_string(samples.size());
    return r;
  }
  std::vector<vpHomogeneousMatrix> cMo, rMe;
  for (const HandEyeSample& s : samples) {
    if (!s.base_T_hand.matrix().allFinite() || !s.camera_T_target.matrix().allFinite()) {
      r.why = "a sample is not finite";
      return r;
    }
    cMo.push_back(toVisp(s.camera_T_target));
    rMe.push_back(toVisp(s.base_T_hand));
  }
  vpHomogeneousMatrix eMc;
  int status = -1;
  {
    // ViSP 3.5 prints every pose's residual on std::cout: keep it off the caller's output.
    std::ostringstream quiet;
    std::streambuf* const out = std::cout.rdbuf(quiet.rdbuf());
    try {
      status = vpHandEyeCalibration::calibrate(cMo, rMe, eMc);
    } catch (const std::exception& e) {
      r.why = std::string("ViSP: ") + e.what();
    }
    std::cout.rdbuf(out);
  }
  if (!r.why.empty()) return r;
  if (status != 0) {
    r.why = "ViSP's hand-eye calibration did not converge (the poses' rotations may be too alike)";
    return r;
  }
  r.hand_T_camera = fromVisp(eMc);
  if (!r.hand_T_camera.matrix().allFinite()) {
    r.why = "ViSP's hand-eye calibration gave a non-finite mount";
    return r;
  }
  handEyeResiduals(samples, r.hand_T_camera, &r.residual_mm, &r.residual_deg);
  r.ok = true;
  return r;
}

Eigen::Isometry3d handEyeView(const Eigen::Vector3d& target, int i, int n, const Eigen::Matrix3d& down,
                              double softer) {
  const double golden = M_PI * (3 - std::sqrt(5.0));
  const double f = n > 1 ? static_cast<double>(i) / (n - 1) : 0.5;
  const double tilt = (15 + 25 * f) * (1 - 0.4 * softer) * M_PI / 180, azimuth = i * golden;
  const double distance = 0.3 + 0.1 * std::fmod(i * 0.618034, 1.0);
  const double roll = (1 - softer) * 25 * M_PI / 180 * std::sin(2.3 * i + 0.5);
  const Eigen::Vector3d dir(std::sin(tilt) * std::cos(azimuth), std::sin(tilt) * std::sin(azimuth),
                            std::cos(tilt));
  Eigen::Isometry3d v = Eigen::Isometry3d::Identity();
  v.translation() = target + distance * dir;
  v.linear() = Eigen::Quaterniond::FromTwoVectors(down.col(2), -dir).toRotationMatrix() * down *
               Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ());
  return v;
}

std::vector<Eigen::Isometry3d> handEyeViews(const Eigen::Vector3d& target, int n,
                                            const Eigen::Matrix3d& down) {
  std::vector<Eigen::Isometry3d> views;
  for (int i = 0; i < n; ++i) views.push_back(handEyeView(target, i, n, down, 0));
  return views;
}

}  // namespace vpp_perception
