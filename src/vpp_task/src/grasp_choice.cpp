#include "vpp_task/grasp_choice.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "format.h"
#include "vpp_task/grasp.h"

namespace vpp_task {

using detail::format;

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
                       const vpp_motion::ArmVector& to, double acceleration) {
  double t = 0;
  for (size_t j = 0; j < from.size(); ++j) {
    const double d = std::abs(to[j] - from[j]), v = kin.limits()[j].velocity, a = acceleration;
    if (!(a > 0))
      t = std::max(t, d / v);
    else
      t = std::max(t, d <= v * v / a ? 2 * std::sqrt(d / a) : d / v + v / a);
  }
  return t;
}

std::vector<std::pair<double, vpp_motion::ArmVector>> backingOff(const vpp_motion::Kinematics& tool,
                                                                 const Eigen::Isometry3d& pose,
                                                                 const vpp_motion::ArmVector& at,
                                                                 double distance) {
  vpp_motion::IkOptions follow;
  follow.max_attempts = 1;
  std::mt19937 rng(1);
  std::vector<std::pair<double, vpp_motion::ArmVector>> line{{0.0, at}};
  for (int k = 1; line.back().first < distance - 1e-9; ++k) {
    const double back = std::min(0.01 * k, distance);
    const auto r = tool.solveIk(backOff(pose, back), line.back().second, follow, &rng);
    if (!r.ok || vpp_motion::linfDistance(r.q, line.back().second) > 0.2) break;
    line.emplace_back(back, r.q);
  }
  return line;
}

namespace {

// The configurations at `pick` (or the place) and every centimetre up to `approach` above
// it keep each set's clearance, and up to `pregrasp` those of the sets checked to it. `why`,
// when one does not: the closest pair there. Returns the index of the first set not kept,
// -1 when every one is; `kind`, what it was too near. A line that leaves IK on its branch
// short of the pre-grasp keeps no set checked to it (the arm on that branch does not reach
// the pre-grasp); short of `approach`, the rest is the motion node's to plan and check.
int setNotKept(const vpp_motion::Kinematics& tool, const Eigen::Isometry3d& pick,
               const vpp_motion::ArmVector& at_pick, double approach, double pregrasp, const FingerCheck& f,
               const char* where, std::string* why, Blocker* kind) {
  const auto line = backingOff(tool, pick, at_pick, std::max(approach, pregrasp));
  const auto blockerOf = [](const ObstacleSet& set, const vpp_motion::ClosestPair& worst) {
    return worst.request_obstacle >= 0 && static_cast<size_t>(worst.request_obstacle) < set.neighbours
               ? Blocker::kNeighbour
               : Blocker::kFixture;
  };
  for (size_t i = 0; i < f.sets.size(); ++i) {
    const ObstacleSet& set = f.sets[i];
    if (set.to_pregrasp && line.back().first < pregrasp - 1e-9) {
      *why = format("the arm leaves IK %.0f mm above the ", line.back().first * 1e3) + where;
      *kind = Blocker::kPregraspUnreachable;
      return static_cast<int>(i);
    }
    f.model->setRequestObstacles(set.solids, set.names);
    for (const auto& [up, q] : line) {
      if (up > (set.to_pregrasp ? std::max(approach, pregrasp) : approach) + 1e-9) break;
      if (f.model->isFree(q, set.clearance)) continue;
      vpp_motion::ClosestPair worst;
      f.model->clearance(q, 0.5, &worst);
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s %.1f mm from %s, %.0f mm above the %s", worst.first.c_str(),
                    worst.distance * 1e3, worst.second.c_str(), up * 1e3, where);
      *why = buf;
      *kind = blockerOf(set, worst);
      return static_cast<int>(i);
    }
    const auto& top = line.back().second;
    if (set.to_pregrasp && f.pregrasp_clearance > set.clearance &&
        !f.model->isFree(top, f.pregrasp_clearance)) {
      vpp_motion::ClosestPair worst;
      f.model->clearance(top, 0.5, &worst);
      *why = worst.first + format(" %.1f mm from ", worst.distance * 1e3) + worst.second +
             format(" at the pre-grasp, where the planner keeps %.0f mm", f.pregrasp_clearance * 1e3);
      *kind = blockerOf(set, worst);
      return static_cast<int>(i);
    }
  }
  return -1;
}

bool fingersClear(const vpp_motion::Kinematics& tool, const Eigen::Isometry3d& pose,
                  const vpp_motion::ArmVector& at, double approach, double pregrasp, const FingerCheck& f,
                  const char* where, std::string* why, Blocker* kind) {
  return setNotKept(tool, pose, at, approach, pregrasp, f, where, why, kind) < 0;
}

// The arm at `pick` whose approach keeps every set's clearance: `nearest` (the IK solution
// nearest the seed), else, when a set checked to the pre-grasp (the arm against the scene,
// not the fingers against what is beside them) is what it does not keep, another of up to
// kPickBranches branches, nearest `seed` first.
std::optional<vpp_motion::ArmVector> clearPickBranch(const vpp_motion::Kinematics& tool,
                                                     const Eigen::Isometry3d& pick,
                                                     const vpp_motion::ArmVector& nearest,
                                                     const vpp_motion::ArmVector& seed, const FingerCheck& f,
                                                     std::string* why, Blocker* kind) {
  constexpr int kPickBranches = 8;
  const int failed = setNotKept(tool, pick, nearest, f.approach, f.pregrasp, f, "pick", why, kind);
  if (failed < 0) return nearest;
  if (!f.sets[failed].to_pregrasp) return std::nullopt;
  std::mt19937 rng(2);
  for (const auto& q : tool.solveIkMany(pick, seed, kPickBranches, vpp_motion::IkOptions{}, &rng)) {
    std::string other;
    Blocker other_kind = Blocker::kNone;
    if (vpp_motion::linfDistance(q, nearest) > 0.1 &&
        fingersClear(tool, pick, q, f.approach, f.pregrasp, f, "pick", &other, &other_kind))
      return q;
  }
  return std::nullopt;
}

}  // namespace

GraspChoice chooseGrasp(const vpp_motion::Kinematics& tool, const ObjectFace& face, double grasp_offset,
                        const PlaceGeometry& place, const Eigen::Vector3d& preferred_x,
                        const vpp_motion::ArmVector& seed, const FingerCheck& fingers, bool wide,
                        double acceleration, const std::vector<double>& tilts) {
  constexpr double kEnoughMargin = 0.3;  // rad: farther from every limit than this is as good
  // s: transits this close count as equal, so the look from the pre-grasp, a little off the
  // first, keeps the grasp the arm went there for.
  constexpr double kSameTransit = 0.1;
  struct Option {
    GraspChoice choice;
    bool clear = false;
    double turn = 0;
  };
  std::vector<Option> options;
  int blocked = 0;  // grasps left out: too near a neighbour or fixture, or the arm in the scene
  std::string blocked_by;
  Blocker blocked_kind = Blocker::kNone;
  for (size_t i = 0; i < 4 * tilts.size(); ++i) {
    // Quarter turns of the face frame about its normal give the grasps, each tilt in turn
    // until one gives any.
    const size_t t = i / 4;
    const int k = static_cast<int>(i % 4);
    if (k == 0 && !options.empty()) break;
    if (!closesAcross(face, k, wide)) continue;
    Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
    grasp.linear() =
        face.pose.linear() * Eigen::AngleAxisd(k * M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    grasp.translation() = face.centre();
    grasp = tiltedGrasp(grasp, tilts[t], face);
    if (tilts[t] != 0 && !tiltedGraspHolds(face, backOff(grasp, grasp_offset))) continue;
    std::mt19937 rng(1);
    const auto at_pick = tool.solveIk(backOff(grasp, grasp_offset), seed, vpp_motion::IkOptions{}, &rng);
    if (!at_pick.ok) continue;
    const Eigen::Isometry3d put = backOff(
        placeToolPose(grasp.inverse() * face.pose, face.size, place.target, place.yaw), place.tool_offset);
    bool fingers_checked = false;
    vpp_motion::ArmVector pick_q = at_pick.q;
    for (const vpp_motion::ArmVector& line_seed : {seed, at_pick.q}) {
      const LineConfigs line = straightLineConfigs(tool, backOff(put, place.above), put, line_seed);
      if (!line.ok) continue;
      if (fingers.model && !fingers_checked) {
        fingers_checked = true;
        fingers.model->setFingerOpening(fingers.pick_opening);
        const auto branch = clearPickBranch(tool, backOff(grasp, grasp_offset), at_pick.q, seed, fingers,
                                            &blocked_by, &blocked_kind);
        bool clear = branch.has_value();
        if (clear) pick_q = *branch;
        fingers.model->setFingerOpening(fingers.place_opening);
        clear = clear && fingersClear(tool, put, line.to, place.above, place.above, fingers, "place",
                                      &blocked_by, &blocked_kind);
        if (!clear) {
          ++blocked;
          break;
        }
      }
      Option o;
      o.choice.ok = true;
      o.choice.grasp = grasp;
      o.choice.tilt = tilts[t];
      o.choice.place = line;
      o.choice.pick_q = pick_q;
      o.choice.other_branch = vpp_motion::linfDistance(pick_q, at_pick.q) > 0;
      o.choice.pick_margin = jointLimitMargin(tool, pick_q);
      // Both ends count (A4 near its limit at a close pick is the same for every grasp).
      o.choice.score =
          std::min(o.choice.pick_margin, kEnoughMargin) + std::min(line.limit_margin, kEnoughMargin);
      o.choice.transit_s = jointTravelTime(tool, seed, pick_q, acceleration) +
                           jointTravelTime(tool, pick_q, line.from, acceleration) +
                           jointTravelTime(tool, line.to, seed, acceleration);
      o.clear = std::min(o.choice.pick_margin, line.limit_margin) >= kClearOfLimits;
      o.turn = grasp.linear().col(0).dot(preferred_x.normalized());
      options.push_back(o);
    }
  }
  // The grasps clear of the limits, else those as far from them as the best; of those the
  // quickest, and of the ones within kSameTransit of it the wrist turning least.
  const bool any_clear = std::any_of(options.begin(), options.end(), [](const Option& o) { return o.clear; });
  double best_score = -1, quickest = 1e9;
  for (const auto& o : options) best_score = std::max(best_score, o.choice.score);
  const auto eligible = [&](const Option& o) {
    return any_clear ? o.clear : o.choice.score > best_score - 1e-9;
  };
  for (const auto& o : options)
    if (eligible(o)) quickest = std::min(quickest, o.choice.transit_s);
  const Option* best = nullptr;
  for (const auto& o : options)
    if (eligible(o) && o.choice.transit_s <= quickest + kSameTransit && (!best || o.turn > best->turn + 1e-9))
      best = &o;
  GraspChoice out = best ? best->choice : GraspChoice{};
  out.blocked = blocked;
  out.blocked_by = blocked_by;
  out.blocked_kind = blocked_kind;
  return out;
}

}  // namespace vpp_task
