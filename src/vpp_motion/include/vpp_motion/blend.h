// Moves played one after another without a stop between them: the next move starts while
// the one before it is still braking, and the arm follows the sum of the two (an industrial
// controller's approximate positioning). Both moves keep their own paths outside the
// overlap; inside it the corner is cut, and the caller says which configurations are free.
#pragma once

#include <functional>
#include <vector>

#include "vpp_motion/time_parameterization.h"

namespace vpp_motion {

// a(t) + b(t - (T_a - overlap)) - b(0): b starts `overlap` s before a ends (0 <= overlap
// <= both durations). On the union of both knot sets the sum of the two splines is one cubic
// per interval, so the Hermite spline through the result is the sum exactly.
std::vector<TimedPoint> superpose(const std::vector<TimedPoint>& a, const std::vector<TimedPoint>& b,
                                  double overlap);

// One move of a chain: its path and the limits it is timed at. A move may be timed at a
// lower acceleration (down to kSlowestBlendAcceleration of its own) where a longer overlap
// with its neighbour pays for that: joints braking in one move and speeding up the same way
// in the next add their accelerations.
struct ChainMove {
  std::vector<ArmVector> path;
  TimingLimits limits;
};
constexpr double kSlowestBlendAcceleration = 0.4;

// The timed chain. Region 2k is move k's time alone, region 2k+1 the overlap of moves k and
// k+1 (empty when they did not overlap).
struct Chain {
  std::vector<TimedPoint> traj;
  std::vector<double> move_ends;  // s: when each move's own motion is done
  std::vector<double> overlaps;   // s, one per pair of neighbours
  int regionAt(double t) const;
};

// Is configuration q free for the region it is in? (moves may carry different objects and
// margins; an overlap is judged by the caller's stricter choice.)
using RegionCheck = std::function<bool(int region, const ArmVector& q)>;

// Times each move within its limits and overlaps each neighbour pair as far as the sum stays
// within the stricter pair's velocity and acceleration limits and every configuration of the
// overlap, sampled every `sample` s, is free. Pairs are blended in order; with
// `blend` false the moves are played rest to rest.
Chain blendChain(const std::vector<ChainMove>& moves, const RegionCheck& free, bool blend = true,
                 double sample = 0.005);

// Every `sample` s of the chain, free for its region; the first time that is not, or a
// negative number.
double firstBlockedTime(const Chain& chain, const RegionCheck& free, double sample = 0.005);

}  // namespace vpp_motion
