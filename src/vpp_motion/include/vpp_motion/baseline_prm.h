// The report's PRM (report 2.4), kept as a reproducible baseline and usable as an OMPL
// planner: N collision-free configurations drawn uniformly within the joint limits, each
// joined to its K nearest neighbours under the L-infinity metric when the straight segment
// is free, Dijkstra over L-infinity edge weights, the path joined linearly to the start and
// goal. Unlike the seed, the links to the start and goal are checked, and edges are
// checked without gaps (path_check.h). The roadmap is multi-query: it survives clear(), is
// saved to `cache_dir` and reloaded when the robot, scene and parameters are unchanged.
#pragma once

#include <ompl/base/Planner.h>

#include <functional>
#include <string>
#include <vector>

#include "vpp_motion/collision_model.h"

namespace vpp_motion {

struct BaselinePrmParams {
  int nodes = 2000;       // N
  int neighbours = 50;    // K
  unsigned rng_seed = 1;  // sampling
  double margin = 0.02;   // node clearance (m); edges keep margin / 2
  int threads = 2;        // edge checks in parallel
  std::string cache_dir;  // empty: never saved
  std::string scene_key;  // identifies robot + scene (file contents); part of the cache key
};

struct BaselineRoadmap {
  std::vector<ArmVector> nodes;
  std::vector<std::vector<std::pair<int, double>>> edges;  // per node: (neighbour, L-inf length)
  double build_s = 0;  // wall time of the build that made it (not of a reload)
  bool from_cache = false;
  size_t edgeCount() const;
};

// Builds (or loads) the roadmap; throws std::runtime_error if a cache file is unreadable.
BaselineRoadmap buildBaselineRoadmap(const CollisionModel& model, const Kinematics& kin,
                                     const BaselinePrmParams& p);

enum class RoadmapQuery { kFound, kStartNotJoined, kGoalNotJoined, kNotConnected, kStopped };

// Path start -> nearest reachable node ... -> goal over the roadmap into `path` (empty
// unless kFound). `stop` is polled during the search (OMPL's termination condition).
RoadmapQuery queryBaselineRoadmap(
    const BaselineRoadmap& map, const CollisionModel& model, const ArmVector& start, const ArmVector& goal,
    const BaselinePrmParams& p, std::vector<ArmVector>* path,
    const std::function<bool()>& stop = [] { return false; });

class BaselinePrmPlanner : public ompl::base::Planner {
 public:
  BaselinePrmPlanner(const ompl::base::SpaceInformationPtr& si, const CollisionModel& model,
                     const Kinematics& kin, const BaselinePrmParams& params);
  void setup() override;
  // EXACT_SOLUTION; TIMEOUT when `ptc` fired first; INVALID_START / INVALID_GOAL when the
  // start / goal joins no roadmap node in a straight line; ABORT when both join but the
  // roadmap does not connect them; UNRECOGNIZED_GOAL_TYPE for a goal other than a state.
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;  // the roadmap is kept (multi-query, as in the seed)
  // The roadmap's nodes and edges (weights: L-infinity lengths), for OMPL's tools.
  void getPlannerData(ompl::base::PlannerData& data) const override;
  const BaselineRoadmap& roadmap() const { return map_; }

 private:
  const CollisionModel& model_;
  const Kinematics& kin_;
  BaselinePrmParams params_;
  BaselineRoadmap map_;
  bool built_ = false;
};

}  // namespace vpp_motion
