#include "vpp_motion/kinematics.h"

#include <algorithm>
#include <cmath>
#include <kdl/tree.hpp>
#include <kdl_parser/kdl_parser.hpp>
#include <map>

#include "vpp_world/config_error.h"

namespace vpp_motion {

namespace {

Eigen::Isometry3d toEigen(const KDL::Frame& f) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = f.M(r, c);
    out.translation()(r) = f.p(r);
  }
  return out;
}

Eigen::Vector3d toEigen(const KDL::Vector& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }

}  // namespace

// The URDF's tree flattened parents-first. A link's value: an arm joint angle, half the
// finger opening for the prismatic fingers, or nothing. The KDL segments are copied into
// plain constants: KDL::Joint::pose caches its last result in mutable members, so calling
// it from several threads (the roadmap's edge checks) would race.
struct Kinematics::Impl {
  struct Link {
    std::string name;
    int parent = -1;
    KDL::Segment segment;  // joint to this link from the parent
    int arm_joint = -1;
    bool finger = false;
    enum class Motion { kFixed, kRotation, kTranslation } motion = Motion::kFixed;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ(), origin = Eigen::Vector3d::Zero();  // in the parent
    Eigen::Isometry3d tip = Eigen::Isometry3d::Identity();                              // joint to link

    // KDL's Segment::pose: the joint's motion about (along) its axis through its origin,
    // then the fixed transform to the link.
    Eigen::Isometry3d pose(double value) const {
      Eigen::Isometry3d j = Eigen::Isometry3d::Identity();
      if (motion == Motion::kRotation) {
        j.linear() = Eigen::AngleAxisd(value, axis).toRotationMatrix();
        j.translation() = origin - j.linear() * origin;
      } else if (motion == Motion::kTranslation) {
        j.translation() = axis * value;
      }
      return j * tip;
    }
  };
  std::vector<Link> links;
  std::vector<std::string> names;
  std::map<std::string, int> index;
  std::vector<int> tip_path;  // link indices root .. tip
};

Kinematics::Kinematics(const std::string& urdf, const std::string& tip) : impl_(new Impl) {
  limits_ = vpp_world::loadJointLimits(urdf, vpp_world::armJointNames());
  const std::string urdf_path = vpp_world::urdfName(urdf);
  KDL::Tree tree;
  if (!(vpp_world::isUrdfText(urdf) ? kdl_parser::treeFromString(urdf, tree)
                                    : kdl_parser::treeFromFile(urdf, tree)))
    throw vpp_world::ConfigError(urdf_path + ": kdl_parser failed");
  const auto& arm = vpp_world::armJointNames();
  // Breadth-first from the root so parents precede children.
  std::vector<KDL::SegmentMap::const_iterator> queue{tree.getRootSegment()};
  for (size_t i = 0; i < queue.size(); ++i) {
    const auto it = queue[i];
    Impl::Link link;
    link.name = it->first;
    link.segment = it->second.segment;
    const auto parent = it->second.parent;
    link.parent = (i == 0) ? -1 : impl_->index.at(parent->first);
    const std::string& joint = link.segment.getJoint().getName();
    const auto a = std::find(arm.begin(), arm.end(), joint);
    if (a != arm.end() && link.segment.getJoint().getType() != KDL::Joint::None)
      link.arm_joint = static_cast<int>(a - arm.begin());
    link.finger = link.arm_joint < 0 && link.segment.getJoint().getType() != KDL::Joint::None;
    const KDL::Joint& kdl_joint = link.segment.getJoint();
    if (kdl_joint.getType() == KDL::Joint::RotAxis) {
      link.motion = Impl::Link::Motion::kRotation;
    } else if (kdl_joint.getType() == KDL::Joint::TransAxis) {
      link.motion = Impl::Link::Motion::kTranslation;
    } else if (kdl_joint.getType() != KDL::Joint::None) {
      throw vpp_world::ConfigError(urdf_path + ": joint '" + joint +
                                   "' is neither fixed, revolute about an axis nor prismatic");
    }
    if (link.motion != Impl::Link::Motion::kFixed) {
      link.axis = toEigen(kdl_joint.JointAxis());
      link.origin = toEigen(kdl_joint.JointOrigin());
    }
    // What the segment adds beyond the joint's motion: pose(0) with the joint at zero.
    link.tip = toEigen(link.segment.pose(0.0));
    impl_->index[link.name] = static_cast<int>(impl_->links.size());
    impl_->names.push_back(link.name);
    impl_->links.push_back(link);
    for (const auto& child : it->second.children) queue.push_back(child);
  }
  const auto tip_it = impl_->index.find(tip);
  if (tip_it == impl_->index.end()) throw vpp_world::ConfigError(urdf_path + ": no link '" + tip + "'");
  for (int l = tip_it->second; l >= 0; l = impl_->links[l].parent) impl_->tip_path.push_back(l);
  std::reverse(impl_->tip_path.begin(), impl_->tip_path.end());
  int found = 0;
  for (int l : impl_->tip_path) found += impl_->links[l].arm_joint >= 0;
  if (found != vpp_world::kArmJoints)
    throw vpp_world::ConfigError(urdf_path + ": the path to '" + tip + "' does not cross the 7 arm joints");
  // Joint origin spacing at q = 0 (the distances are the same at any q).
  std::vector<Eigen::Isometry3d> poses;
  linkPoses(ArmVector{}, 0.0, &poses);
  std::vector<Eigen::Vector3d> origins;
  for (int l : impl_->tip_path) {
    const auto& link = impl_->links[l];
    if (link.arm_joint >= 0) {
      const Eigen::Isometry3d parent = poses[link.parent];
      origins.push_back(parent * link.origin);
    }
  }
  origins.push_back(poses[tip_it->second].translation());
  for (size_t i = 0; i + 1 < origins.size(); ++i)
    joint_spacing_.push_back((origins[i + 1] - origins[i]).norm());
}

Kinematics::~Kinematics() = default;

const std::vector<std::string>& Kinematics::linkNames() const { return impl_->names; }

int Kinematics::linkIndex(const std::string& name) const {
  const auto it = impl_->index.find(name);
  return it == impl_->index.end() ? -1 : it->second;
}

int Kinematics::parentLink(int link) const { return impl_->links.at(link).parent; }
int Kinematics::armJointOfLink(int link) const { return impl_->links.at(link).arm_joint; }

bool Kinematics::withinLimits(const ArmVector& q, double slack) const {
  for (int i = 0; i < vpp_world::kArmJoints; ++i) {
    if (!std::isfinite(q[i]) || q[i] < limits_[i].lower - slack || q[i] > limits_[i].upper + slack)
      return false;
  }
  return true;
}

ArmVector Kinematics::randomConfiguration(std::mt19937* rng) const {
  ArmVector q;
  for (int i = 0; i < vpp_world::kArmJoints; ++i)
    q[i] = std::uniform_real_distribution<double>(limits_[i].lower, limits_[i].upper)(*rng);
  return q;
}

ArmVector Kinematics::clampToLimits(const ArmVector& q) const {
  ArmVector out;
  for (int i = 0; i < vpp_world::kArmJoints; ++i)
    out[i] = std::clamp(q[i], limits_[i].lower, limits_[i].upper);
  return out;
}

void Kinematics::linkPoses(const ArmVector& q, double finger_opening,
                           std::vector<Eigen::Isometry3d>* poses) const {
  poses->resize(impl_->links.size());
  for (size_t i = 0; i < impl_->links.size(); ++i) {
    const auto& link = impl_->links[i];
    const double value = link.arm_joint >= 0 ? q[link.arm_joint] : (link.finger ? 0.5 * finger_opening : 0.0);
    const Eigen::Isometry3d local = link.pose(value);
    (*poses)[i] = link.parent < 0 ? local : (*poses)[link.parent] * local;
  }
}

Eigen::Isometry3d Kinematics::tipPose(const ArmVector& q) const {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  for (int l : impl_->tip_path) {
    const auto& link = impl_->links[l];
    f = f * link.pose(link.arm_joint >= 0 ? q[link.arm_joint] : 0.0);
  }
  return f;
}

void Kinematics::tipPoseAndJacobian(const ArmVector& q, Eigen::Isometry3d* pose, Jacobian* jac) const {
  Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axes[vpp_world::kArmJoints], points[vpp_world::kArmJoints];
  for (int l : impl_->tip_path) {
    const auto& link = impl_->links[l];
    if (link.arm_joint >= 0) {
      // The joint's axis and a point on it, in world, before the joint turns.
      axes[link.arm_joint] = f.linear() * link.axis;
      points[link.arm_joint] = f * link.origin;
    }
    f = f * link.pose(link.arm_joint >= 0 ? q[link.arm_joint] : 0.0);
  }
  *pose = f;
  const Eigen::Vector3d tip = pose->translation();
  for (int i = 0; i < vpp_world::kArmJoints; ++i) {
    jac->block<3, 1>(0, i) = axes[i].cross(tip - points[i]);
    jac->block<3, 1>(3, i) = axes[i];
  }
}

Eigen::Matrix<double, 6, 1> poseError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& current) {
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = target.translation() - current.translation();
  const Eigen::AngleAxisd aa(target.linear() * current.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

bool Kinematics::attempt(const Eigen::Isometry3d& target, ArmVector* q_io, const IkOptions& o,
                         IkResult* r) const {
  using Vec7 = Eigen::Matrix<double, 7, 1>;
  Vec7 q = Eigen::Map<const Vec7>(q_io->data());
  Vec7 lo, hi;
  for (int i = 0; i < 7; ++i) lo[i] = limits_[i].lower, hi[i] = limits_[i].upper;
  const Vec7 mid = 0.5 * (lo + hi), range = hi - lo;
  auto eval = [&](const Vec7& x, Eigen::Isometry3d* pose, Jacobian* J) {
    ArmVector a;
    Eigen::Map<Vec7>(a.data()) = x;
    tipPoseAndJacobian(a, pose, J);
    return poseError(target, *pose);
  };
  Eigen::Isometry3d pose;
  Jacobian J;
  Eigen::Matrix<double, 6, 1> e = eval(q, &pose, &J);
  double cost = e.squaredNorm();
  double lambda = 1e-4;
  for (int it = 0; it < o.max_iterations; ++it) {
    ++r->iterations;
    if (e.head<3>().norm() < o.position_tolerance && e.tail<3>().norm() < o.orientation_tolerance) {
      Eigen::Map<Vec7>(q_io->data()) = q;
      r->position_error = e.head<3>().norm();
      r->orientation_error = e.tail<3>().norm();
      return true;
    }
    // Damped least squares; the null-space term pulls joints towards mid-range.
    const Eigen::Matrix<double, 6, 6> A =
        J * J.transpose() + lambda * Eigen::Matrix<double, 6, 6>::Identity();
    const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(A);
    Vec7 dq = J.transpose() * ldlt.solve(e);
    const Vec7 grad = -(q - mid).cwiseQuotient(range.cwiseProduct(range)) * 4.0;
    const Vec7 proj = grad - J.transpose() * ldlt.solve(J * grad);
    // Faded out near the solution so it cannot stall the last digits.
    dq += o.null_space_gain * std::min(1.0, 10.0 * std::sqrt(cost)) * proj;
    const Vec7 q_new = (q + dq).cwiseMax(lo).cwiseMin(hi);
    Eigen::Isometry3d pose_new;
    Jacobian J_new;
    const Eigen::Matrix<double, 6, 1> e_new = eval(q_new, &pose_new, &J_new);
    const double cost_new = e_new.squaredNorm();
    if (cost_new < cost) {
      q = q_new, e = e_new, J = J_new, cost = cost_new;
      lambda = std::max(lambda * 0.1, 1e-9);
    } else {
      lambda *= 10.0;
      if (lambda > 1e3) break;  // stuck (a limit or a local minimum): restart
    }
  }
  return false;
}

IkResult Kinematics::solveIk(const Eigen::Isometry3d& target, const ArmVector& initial_guess,
                             const IkOptions& options, std::mt19937* rng) const {
  IkResult r;
  if (!target.matrix().allFinite()) return r;
  for (int a = 0; a < options.max_attempts; ++a) {
    ArmVector q;
    if (a == 0) {
      q = clampToLimits(initial_guess);
    } else {
      q = randomConfiguration(rng);
    }
    r.attempts = a + 1;
    if (attempt(target, &q, options, &r)) {
      r.ok = true;
      r.q = q;
      return r;
    }
  }
  return r;
}

std::vector<ArmVector> Kinematics::solveIkMany(const Eigen::Isometry3d& target,
                                               const ArmVector& initial_guess, int count,
                                               const IkOptions& options, std::mt19937* rng) const {
  std::vector<ArmVector> found;
  const int tries = std::max(count * 4, options.max_attempts);
  for (int a = 0; a < tries && static_cast<int>(found.size()) < count; ++a) {
    ArmVector q;
    if (a == 0) {
      q = clampToLimits(initial_guess);
    } else {
      q = randomConfiguration(rng);
    }
    IkResult r;
    if (!attempt(target, &q, options, &r)) continue;
    const bool distinct = std::none_of(found.begin(), found.end(),
                                       [&](const ArmVector& f) { return linfDistance(f, q) < 0.1; });
    if (distinct) found.push_back(q);
  }
  std::sort(found.begin(), found.end(), [&](const ArmVector& a, const ArmVector& b) {
    return l2Distance(a, initial_guess) < l2Distance(b, initial_guess);
  });
  return found;
}

double linfDistance(const ArmVector& a, const ArmVector& b) {
  double m = 0;
  for (size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

double l2Distance(const ArmVector& a, const ArmVector& b) {
  double s = 0;
  for (size_t i = 0; i < a.size(); ++i) s += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(s);
}

}  // namespace vpp_motion
