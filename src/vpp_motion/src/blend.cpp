#include "vpp_motion/blend.h"

#include <algorithm>
#include <cmath>

namespace vpp_motion {

namespace {

constexpr int kJoints = vpp_world::kArmJoints;
// s: knots closer than this are one. A controller takes times to the nanosecond: a shorter
// segment's accelerations would be off by up to 6 v 1e-9 / T^2 (60 rad/s^2 at 10 us).
constexpr double kSameKnot = 1e-3;
constexpr double kOverlapStep = 0.01;  // s between the overlaps tried
constexpr double kWithinLimit = 1 + 1e-6;
const double kSlowdowns[] = {1.0, 0.8, 0.6, kSlowestBlendAcceleration};

// The sum a(t) + b(t - shift) - b(0) on the union of both knot sets within [from, to].
std::vector<TimedPoint> sumOnKnots(const std::vector<TimedPoint>& a, const std::vector<TimedPoint>& b,
                                   double shift, double from, double to) {
  std::vector<double> times;
  for (const auto& p : a)
    if (p.t >= from - kSameKnot && p.t <= to + kSameKnot) times.push_back(p.t);
  for (const auto& p : b)
    if (p.t + shift >= from - kSameKnot && p.t + shift <= to + kSameKnot) times.push_back(p.t + shift);
  std::sort(times.begin(), times.end());
  std::vector<TimedPoint> out;
  for (double t : times) {
    if (!out.empty() && t - out.back().t < kSameKnot) continue;
    TimedPoint p;
    p.t = t;
    ArmVector qa, va, qb, vb;
    evaluateTrajectory(a, t, &qa, &va);
    evaluateTrajectory(b, t - shift, &qb, &vb);
    for (int i = 0; i < kJoints; ++i) {
      p.q[i] = qa[i] + qb[i] - b.front().q[i];
      p.qd[i] = va[i] + vb[i];
    }
    out.push_back(p);
  }
  return out;
}

TimingLimits stricter(const TimingLimits& x, const TimingLimits& y) {
  TimingLimits s;
  for (int i = 0; i < kJoints; ++i) {
    s.velocity[i] = std::min(x.velocity[i], y.velocity[i]);
    s.acceleration[i] = std::min(x.acceleration[i], y.acceleration[i]);
  }
  return s;
}

std::vector<TimedPoint> timed(const ChainMove& m, double slowdown) {
  TimingLimits l = m.limits;
  for (double& a : l.acceleration) a *= slowdown;
  return timeParameterize(m.path, l);
}

// Every `sample` s of [from, to] of the spline free for `region`.
bool windowFree(const std::vector<TimedPoint>& traj, double from, double to, int region,
                const RegionCheck& free, double sample) {
  for (double t = from;; t += sample) {
    const double at = std::min(t, to);
    if (!free(region, sampleTrajectory(traj, at))) return false;
    if (at >= to) return true;
  }
}

}  // namespace

std::vector<TimedPoint> superpose(const std::vector<TimedPoint>& a, const std::vector<TimedPoint>& b,
                                  double overlap) {
  const double shift = a.back().t - overlap;
  return sumOnKnots(a, b, shift, 0, shift + b.back().t);
}

int Chain::regionAt(double t) const {
  const int n = static_cast<int>(move_ends.size());
  for (int k = 0; k < n; ++k) {
    const double o = k < static_cast<int>(overlaps.size()) ? overlaps[k] : 0;
    if (t <= move_ends[k] - o) return 2 * k;
    if (t <= move_ends[k] && k + 1 < n) return 2 * k + 1;
  }
  return 2 * (n - 1);
}

Chain blendChain(const std::vector<ChainMove>& moves, const RegionCheck& free, bool blend, double sample) {
  Chain c;
  if (moves.empty()) return c;
  c.traj = timed(moves[0], 1.0);
  c.move_ends = {c.traj.back().t};
  double solo_from = 0;  // where the last move's time alone begins: an overlap starts after it
  const std::vector<double> all(std::begin(kSlowdowns), std::end(kSlowdowns)), one{1.0};
  for (size_t k = 1; k < moves.size(); ++k) {
    // One timing of the pair per pair of slowdowns, and the overlaps within the limits. The
    // first pair may slow both moves; a later one only its second (the first is already
    // played with the move before it).
    std::vector<std::vector<TimedPoint>> as, bs;
    struct Candidate {
      size_t timing = 0;
      double overlap = 0, total = 0;
    };
    std::vector<Candidate> candidates;
    const TimingLimits limits = stricter(moves[k - 1].limits, moves[k].limits);
    for (const double fa : blend&& k == 1 ? all : one) {
      for (const double fb : blend ? all : one) {
        as.push_back(fa < 1 ? timed(moves[0], fa) : c.traj);
        bs.push_back(timed(moves[k], fb));
        const double ta = as.back().back().t, tb = bs.back().back().t;
        const double most = blend ? std::min(tb, ta - solo_from) : 0;
        for (double o = 0; o <= most + 1e-12; o += kOverlapStep) {
          const double shift = ta - o;
          const TimingCheck check = checkTiming(sumOnKnots(as.back(), bs.back(), shift, shift, ta), limits);
          if (check.velocity_ratio > kWithinLimit || check.acceleration_ratio > kWithinLimit) continue;
          candidates.push_back({as.size() - 1, o, ta + tb - o});
        }
      }
    }
    // Quickest first; among equals, the least slowed (tried first). No overlap always fits.
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const Candidate& x, const Candidate& y) { return x.total < y.total - 1e-9; });
    const int region = 2 * static_cast<int>(k - 1) + 1;
    for (const Candidate& cand : candidates) {
      const auto &a = as[cand.timing], &b = bs[cand.timing];
      const double ta = a.back().t;
      std::vector<TimedPoint> sum = superpose(a, b, cand.overlap);
      if (cand.overlap > 0) {
        // The whole spline as played (knots within a millisecond merged at the window's ends
        // as well), then the overlap's clearance.
        const TimingCheck check = checkTiming(sum, limits);
        if (check.velocity_ratio > kWithinLimit || check.acceleration_ratio > kWithinLimit) continue;
        if (!windowFree(sum, ta - cand.overlap, ta, region, free, sample)) continue;
      }
      c.traj = std::move(sum);
      if (k == 1) c.move_ends[0] = ta;
      c.move_ends.push_back(ta - cand.overlap + b.back().t);
      c.overlaps.push_back(cand.overlap);
      solo_from = ta;
      break;
    }
  }
  return c;
}

double firstBlockedTime(const Chain& chain, const RegionCheck& free, double sample) {
  const double end = chain.traj.back().t;
  for (double t = 0;; t += sample) {
    const double at = std::min(t, end);
    if (!free(chain.regionAt(at), sampleTrajectory(chain.traj, at))) return at;
    if (at >= end) return -1;
  }
}

}  // namespace vpp_motion
