#include "vpp_task/grasp_choice.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "vpp_task/grasp.h"

namespace vpp_task {

double jointLimitMargin(const vpp_motion::Kinematics& kin, const vpp_motion::ArmVector& q) {
  double m = 1e9;
  for (size_t j = 0; j < q.size(); ++j)
    m = std::min({m, q[j] - kin.limits()[j].lower, kin.limits()[j].upper - q[j]});
  return m;
}

LineConfigs straightLineConfigs(const vpp_motion::Kinematics& tool, const Eigen::Isometry3d& from_pose,
                                const Eigen::Isometry3d& to_pose, const vpp_motion::ArmVector& seed) {
  LineConfigs out;
  std::mt19937 rng(1);
  const vpp_motion::IkOptions any;
  const auto at_to = tool.solveIk(to_pose, seed, any, &rng);
  if (!at_to.ok) return out;
  const auto at_from = tool.solveIk(from_pose, at_to.q, any, &rng);
  if (!at_from.ok) return out;
  out.from = at_from.q;
  out.to = at_to.q;
  out.limit_margin = std::min(jointLimitMargin(tool, out.from), jointLimitMargin(tool, out.to));
  // Walk the line from `from` as the Cartesian planner does: each step from the last.
  vpp_motion::IkOptions follow;
  follow.max_attempts = 1;
  const double length = (to_pose.translation() - from_pose.translation()).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.01)));
  const Eigen::Quaterniond r0(from_pose.linear()), r1(to_pose.linear());
  vpp_motion::ArmVector q = out.from;
  for (int s = 1; s <= steps; ++s) {
    const double f = static_cast<double>(s) / steps;
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = r0.slerp(f, r1).toRotationMatrix();
    p.translation() = (1 - f) * from_pose.translation() + f * to_pose.translation();
    const auto r = tool.solveIk(p, q, follow, &rng);
    if (!r.ok) return out;
    for (size_t j = 0; j < q.size(); ++j)
      if (std::abs(r.q[j] - q[j]) > 0.2) return out;
    q = r.q;
    out.limit_margin = std::min(out.limit_margin, jointLimitMargin(tool, q));
  }
  out.to = q;
  out.ok = true;
  return out;
}

double jointTravelTime(const vpp_motion::Kinematics& kin, const vpp_motion::ArmVector& from,
                       const vpp_motion::ArmVector& to) {
  double t = 0;
  for (size_t j = 0; j < from.size(); ++j)
    t = std::max(t, std::abs(to[j] - from[j]) / kin.limits()[j].velocity);
  return t;
}

namespace {

// The configurations at `pick` (or the place) and every centimetre up to `approach` above
// it keep the clearance. `why`, when one does not: the closest pair there.
bool fingersClear(const vpp_motion::Kinematics& tool, const Eigen::Isometry3d& pick,
                  const vpp_motion::ArmVector& at_pick, double approach, const FingerCheck& f,
                  const char* where, std::string* why) {
  vpp_motion::IkOptions follow;
  follow.max_attempts = 1;
  std::mt19937 rng(1);
  vpp_motion::ArmVector q = at_pick;
  for (double up = 0; up <= approach + 1e-9; up += 0.01) {
    if (up > 0) {
      const auto r = tool.solveIk(backOff(pick, up), q, follow, &rng);
      if (!r.ok) return true;  // the approach is planned and checked by the motion node
      q = r.q;
    }
    if (!f.model->isFree(q, f.clearance)) {
      vpp_motion::ClosestPair worst;
      f.model->clearance(q, 0.5, &worst);
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s %.1f mm from %s, %.0f mm above the %s", worst.first.c_str(),
                    worst.distance * 1e3, worst.second.c_str(), up * 1e3, where);
      *why = buf;
      return false;
    }
  }
  return true;
}

}  // namespace

GraspChoice chooseGrasp(const vpp_motion::Kinematics& tool, const ObjectFace& face, double grasp_offset,
                        const PlaceGeometry& place, const Eigen::Vector3d& preferred_x,
                        const vpp_motion::ArmVector& seed, const FingerCheck& fingers, bool wide) {
  constexpr double kEnoughMargin = 0.3;  // rad: farther from every limit than this is as good
  // s: transits this close count as equal, so the look from the pre-grasp, a little off the
  // first, keeps the grasp the arm went there for.
  constexpr double kSameTransit = 0.1;
  GraspChoice best;
  double best_turn = -2;
  for (int k = 0; k < 4; ++k) {
    // Quarter turns of the face frame about its normal give the grasps.
    if (!closesAcross(face, k, wide)) continue;
    Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
    grasp.linear() =
        face.pose.linear() * Eigen::AngleAxisd(k * M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    grasp.translation() = face.centre();
    std::mt19937 rng(1);
    const auto at_pick = tool.solveIk(backOff(grasp, grasp_offset), seed, vpp_motion::IkOptions{}, &rng);
    if (!at_pick.ok) continue;
    const Eigen::Isometry3d put = backOff(
        placeToolPose(grasp.inverse() * face.pose, face.size, place.target, place.yaw), place.tool_offset);
    const LineConfigs line = straightLineConfigs(tool, backOff(put, place.above), put, seed);
    if (!line.ok) continue;
    if (fingers.model) {
      fingers.model->setFingerOpening(fingers.pick_opening);
      bool clear = fingersClear(tool, backOff(grasp, grasp_offset), at_pick.q, fingers.approach, fingers,
                                "pick", &best.blocked_by);
      fingers.model->setFingerOpening(fingers.place_opening);
      clear = clear && fingersClear(tool, put, line.to, place.above, fingers, "place", &best.blocked_by);
      if (!clear) {
        ++best.blocked;
        continue;
      }
    }
    // Both ends count (A4 near its limit at a close pick is the same for every grasp).
    const double pick_margin = jointLimitMargin(tool, at_pick.q);
    const double score = std::min(pick_margin, kEnoughMargin) + std::min(line.limit_margin, kEnoughMargin);
    const double turn = grasp.linear().col(0).dot(preferred_x.normalized());
    const double transit = jointTravelTime(tool, seed, at_pick.q) +
                           jointTravelTime(tool, at_pick.q, line.from) + jointTravelTime(tool, line.to, seed);
    const bool tie = score > best.score - 1e-9;
    if (!best.ok || score > best.score + 1e-9 || (tie && transit < best.transit_s - kSameTransit) ||
        (tie && std::abs(transit - best.transit_s) <= kSameTransit && turn > best_turn)) {
      best.ok = true;
      best.grasp = grasp;
      best.place = line;
      best.pick_margin = pick_margin;
      best.score = score;
      best.transit_s = transit;
      best_turn = turn;
    }
  }
  return best;
}

}  // namespace vpp_task
