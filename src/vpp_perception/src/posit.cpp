// Coplanar POSIT (Oberkampf, DeMenthon and Davis, "Iterative pose estimation using
// coplanar feature points", CVIU 63(3), 1996), written from the paper: both solutions of
// each iteration are kept as two branches, each iterated to convergence, and the branch
// with the smaller reprojection error wins. Also the report's constrained variant.
#include <Eigen/Dense>
#include <cmath>

#include "pose_internal.h"

namespace vpp_perception {
namespace {

struct Candidate {
  bool ok = false;
  Eigen::Matrix3d r;
  Eigen::Vector3d t;  // of the reference point M0 in the camera
};

// From I and J (scaled camera axes in object coordinates) to a rotation and translation.
Candidate poseFromIJ(const Eigen::Vector3d& I, const Eigen::Vector3d& J, const Eigen::Vector2d& x0) {
  Candidate c;
  const double ni = I.norm(), nj = J.norm();
  if (ni < 1e-12 || nj < 1e-12) return c;
  const double s = 0.5 * (ni + nj);  // f / Z0 with f = 1 (normalised coordinates)
  Eigen::Vector3d i = I / ni, j = J / nj;
  Eigen::Vector3d k = i.cross(j).normalized();
  j = k.cross(i);  // orthonormal rows
  c.r.row(0) = i;
  c.r.row(1) = j;
  c.r.row(2) = k;
  const double z0 = 1.0 / s;
  c.t = Eigen::Vector3d(x0.x() * z0, x0.y() * z0, z0);
  c.ok = z0 > 0;
  return c;
}

double imageError(const Candidate& c, const std::vector<Eigen::Vector3d>& object,
                  const std::vector<Eigen::Vector2d>& x) {
  double e = 0;
  for (size_t n = 0; n < object.size(); ++n) {
    const Eigen::Vector3d p = c.r * object[n] + c.t;
    if (p.z() <= 0) return 1e18;
    e += (p.head<2>() / p.z() - x[n]).squaredNorm();
  }
  return e;
}

}  // namespace

// object: points relative to the reference point (object[0] = 0), x: normalised image points.
std::vector<PoseResult> positCoplanar(const std::vector<Eigen::Vector3d>& object,
                                      const std::vector<Eigen::Vector2d>& x, bool seed_variant) {
  std::vector<PoseResult> results;
  const size_t n = object.size();
  Eigen::MatrixXd a(n - 1, 3);
  for (size_t m = 1; m < n; ++m) a.row(m - 1) = object[m].transpose();
  // Object matrix B = A+; the plane's unit normal u spans A's null space.
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(a, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d u = svd.matrixV().col(2);
  Eigen::Vector3d sv = svd.singularValues();
  Eigen::Matrix3d inv_s = Eigen::Matrix3d::Zero();
  for (int k = 0; k < 2; ++k) inv_s(k, k) = 1.0 / sv[k];
  const Eigen::MatrixXd b = svd.matrixV() * inv_s * svd.matrixU().leftCols(3).transpose();  // 3 x (n-1)
  const Eigen::Vector2d x0 = x[0];

  auto solve = [&](const Eigen::VectorXd& eps, Candidate out[2]) {
    Eigen::VectorXd xp(n - 1), yp(n - 1);
    for (size_t m = 1; m < n; ++m) {
      xp[m - 1] = x[m].x() * (1 + eps[m]) - x0.x();
      yp[m - 1] = x[m].y() * (1 + eps[m]) - x0.y();
    }
    const Eigen::Vector3d i0 = b * xp, j0 = b * yp;
    if (seed_variant) {
      // Seed Eq. 6: I = I0 + [0 0 l1], J = J0 + [0 0 l2] with |l1| = |l2| = sqrt(|I0 . J0|),
      // signs making I . J = 0; |I| = |J| is not enforced.
      const double dot = i0.dot(j0), l = std::sqrt(std::abs(dot));
      const double s2 = dot >= 0 ? -1 : 1;
      out[0] = poseFromIJ(i0 + l * u, j0 + s2 * l * u, x0);
      out[1] = poseFromIJ(i0 - l * u, j0 - s2 * l * u, x0);
      return;
    }
    // I = I0 + lambda u, J = J0 + mu u with |I| = |J| and I . J = 0:
    // (lambda + i mu)^2 = (|J0|^2 - |I0|^2) - 2 i I0 . J0.
    const double re = j0.squaredNorm() - i0.squaredNorm(), im = -2 * i0.dot(j0);
    const double rho = std::sqrt(std::sqrt(re * re + im * im));
    const double theta = 0.5 * std::atan2(im, re);
    const double lambda = rho * std::cos(theta), mu = rho * std::sin(theta);
    out[0] = poseFromIJ(i0 + lambda * u, j0 + mu * u, x0);
    out[1] = poseFromIJ(i0 - lambda * u, j0 - mu * u, x0);
  };

  // Two branches from the first iteration's two solutions.
  Candidate first[2];
  solve(Eigen::VectorXd::Zero(n), first);
  for (int branch = 0; branch < 2; ++branch) {
    Candidate c = first[branch];
    if (!c.ok) continue;
    // Near a fronto-parallel view the square root in lambda, mu makes the fixed point
    // unstable: keep the best pose the branch reached, stop when it no longer improves.
    Candidate branch_best = c;
    double branch_error = imageError(c, object, x);
    int since_better = 0;
    int it = 1;
    for (; it < 200 && since_better < 8; ++it) {
      Eigen::VectorXd eps(n);
      const Eigen::Vector3d k = c.r.row(2).transpose();
      for (size_t m = 0; m < n; ++m) eps[m] = object[m].dot(k) / c.t.z();
      Candidate next[2];
      solve(eps, next);
      // Within the branch keep the solution that fits the image better.
      const double e0 = next[0].ok ? imageError(next[0], object, x) : 1e18;
      const double e1 = next[1].ok ? imageError(next[1], object, x) : 1e18;
      const Candidate& pick = e0 <= e1 ? next[0] : next[1];
      if (!pick.ok) break;
      const double change = (pick.r - c.r).norm() + (pick.t - c.t).norm();
      c = pick;
      const double e = std::min(e0, e1);
      if (e < branch_error) {
        branch_error = e;
        branch_best = c;
        since_better = 0;
      } else {
        ++since_better;
      }
      if (change < 1e-14) break;
    }
    if (!branch_best.ok) continue;
    // The branch's start (scaled orthography) is kept too: where the iteration is unstable
    // it is the better seed for the final refinement.
    PoseResult start;
    start.ok = true;
    start.camera_T_face.linear() = first[branch].r;
    start.camera_T_face.translation() = first[branch].t;
    results.push_back(start);
    PoseResult r;
    r.ok = true;
    r.iterations = it;
    r.camera_T_face.linear() = branch_best.r;
    r.camera_T_face.translation() = branch_best.t;
    results.push_back(r);
  }
  return results;
}

}  // namespace vpp_perception

namespace vpp_perception {

// Gauss-Newton on the reprojection error in normalised coordinates, from a close pose.
void polishPose(const std::vector<Eigen::Vector3d>& model, const std::vector<Eigen::Vector2d>& x,
                Eigen::Isometry3d* pose) {
  auto residual = [&](const Eigen::Isometry3d& t) {
    Eigen::VectorXd r(2 * model.size());
    for (size_t i = 0; i < model.size(); ++i) {
      const Eigen::Vector3d c = t * model[i];
      r.segment<2>(2 * i) = c.head<2>() / c.z() - x[i];
    }
    return r;
  };
  auto perturb = [](const Eigen::Isometry3d& t, const Eigen::Matrix<double, 6, 1>& d) {
    Eigen::Isometry3d out = t;
    const double angle = d.head<3>().norm();
    if (angle > 0)
      out.linear() = Eigen::AngleAxisd(angle, d.head<3>() / angle).toRotationMatrix() * t.linear();
    out.translation() += d.tail<3>();
    return out;
  };
  for (int it = 0; it < 20; ++it) {
    const Eigen::VectorXd r0 = residual(*pose);
    Eigen::MatrixXd j(r0.size(), 6);
    for (int k = 0; k < 6; ++k) {
      Eigen::Matrix<double, 6, 1> d = Eigen::Matrix<double, 6, 1>::Zero();
      d[k] = 1e-7;
      j.col(k) = (residual(perturb(*pose, d)) - residual(perturb(*pose, -d))) / 2e-7;
    }
    const Eigen::Matrix<double, 6, 1> step = -(j.transpose() * j).ldlt().solve(j.transpose() * r0);
    const Eigen::Isometry3d next = perturb(*pose, step);
    if (residual(next).squaredNorm() > r0.squaredNorm()) break;
    *pose = next;
    if (step.norm() < 1e-15) break;
  }
}

}  // namespace vpp_perception
