// The seed's PRM (seed 2.4), kept as a reproducible baseline and usable as an OMPL
// planner: N collision-free configurations drawn uniformly within the joint limits, each
// joined to its K nearest neighbours under the L-infinity metric when the straight segment
// is free, Dijkstra over L-infinity edge weights, the path joined linearly to the start and
// goal. Unlike the seed, the links to the start and goal are checked, and edges are
// checked without gaps (path_check.h). The roadmap is multi-query: it survives clear(), is
// saved to `cache_dir` and reloaded when the robot, scene and parameters are unchanged.
#pragma once

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

#include "vpp_motion/collision_model.h"

namespace vpp_motion {

struct SeedPrmParams {
  int nodes = 2000;       // N
  int neighbours = 50;    // K
  unsigned seed = 1;      // sampling
  double margin = 0.02;   // node clearance (m); edges keep margin / 2
  int threads = 2;        // edge checks in parallel
  std::string cache_dir;  // empty: never saved
  std::string scene_key;  // identifies robot + scene (file contents); part of the cache key
};

struct SeedRoadmap {
  std::vector<ArmVector> nodes;
  std::vector<std::vector<std::pair<int, double>>> edges;  // per node: (neighbour, L-inf length)
  double build_s = 0;  // wall time of the build that made it (not of a reload)
  bool from_cache = false;
  size_t edgeCount() const;
};

// Builds (or loads) the roadmap; throws std::runtime_error if a cache file is unreadable.
SeedRoadmap buildSeedRoadmap(const CollisionModel& model, const Kinematics& kin, const SeedPrmParams& p);

// Path start -> nearest reachable node ... -> goal over the roadmap; empty if none.
std::vector<ArmVector> querySeedRoadmap(const SeedRoadmap& map, const CollisionModel& model,
                                        const ArmVector& start, const ArmVector& goal,
                                        const SeedPrmParams& p);

class SeedPrmPlanner : public ompl::base::Planner {
 public:
  SeedPrmPlanner(const ompl::base::SpaceInformationPtr& si, const CollisionModel& model,
                 const Kinematics& kin, const SeedPrmParams& params);
  void setup() override;
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;  // the roadmap is kept (multi-query, as in the seed)
  const SeedRoadmap& roadmap() const { return map_; }

 private:
  const CollisionModel& model_;
  const Kinematics& kin_;
  SeedPrmParams params_;
  SeedRoadmap map_;
  bool built_ = false;
};

}  // namespace vpp_motion
