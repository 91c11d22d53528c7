#include "vpp_motion/baseline_prm.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <queue>
#include <random>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "vpp_motion/path_check.h"

namespace vpp_motion {

namespace {

constexpr uint32_t kMagic = 0x5650524d;  // "VPRM"

std::string cacheFile(const BaselinePrmParams& p) {
  std::ostringstream key;
  key << p.scene_key << '|' << p.nodes << '|' << p.neighbours << '|' << p.rng_seed << '|' << p.margin;
  const std::string s = key.str();
  uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  std::ostringstream name;
  name << p.cache_dir << "/baseline_prm_" << p.nodes << "_" << p.neighbours << "_" << std::hex << h << ".bin";
  return name.str();
}

bool loadRoadmap(const std::string& path, BaselineRoadmap* map) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  uint32_t magic = 0;
  uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&magic), sizeof magic);
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  in.read(reinterpret_cast<char*>(&map->build_s), sizeof map->build_s);
  if (!in || magic != kMagic || n > 10000000) throw std::runtime_error(path + ": not a roadmap file");
  map->nodes.resize(n);
  map->edges.assign(n, {});
  for (auto& q : map->nodes) in.read(reinterpret_cast<char*>(q.data()), sizeof(double) * q.size());
  for (auto& e : map->edges) {
    uint32_t m = 0;
    in.read(reinterpret_cast<char*>(&m), sizeof m);
    if (!in || m > n) throw std::runtime_error(path + ": truncated roadmap file");
    e.resize(m);
    for (auto& [j, w] : e) {
      int32_t jj = 0;
      in.read(reinterpret_cast<char*>(&jj), sizeof jj);
      in.read(reinterpret_cast<char*>(&w), sizeof w);
      j = jj;
      if (jj < 0 || static_cast<uint64_t>(jj) >= n) throw std::runtime_error(path + ": corrupt roadmap file");
    }
  }
  if (!in) throw std::runtime_error(path + ": truncated roadmap file");
  map->from_cache = true;
  return true;
}

void saveRoadmap(const std::string& path, const BaselineRoadmap& map) {
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return;  // an unwritable cache only costs the next build
    const uint64_t n = map.nodes.size();
    out.write(reinterpret_cast<const char*>(&kMagic), sizeof kMagic);
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    out.write(reinterpret_cast<const char*>(&map.build_s), sizeof map.build_s);
    for (const auto& q : map.nodes)
      out.write(reinterpret_cast<const char*>(q.data()), sizeof(double) * q.size());
    for (const auto& e : map.edges) {
      const uint32_t m = e.size();
      out.write(reinterpret_cast<const char*>(&m), sizeof m);
      for (const auto& [j, w] : e) {
        const int32_t jj = j;
        out.write(reinterpret_cast<const char*>(&jj), sizeof jj);
        out.write(reinterpret_cast<const char*>(&w), sizeof w);
      }
    }
  }
  std::rename(tmp.c_str(), path.c_str());
}

// Indices of the k nearest nodes to q (L-infinity), nearest first.
std::vector<int> nearest(const std::vector<ArmVector>& nodes, const ArmVector& q, int k, int skip = -1) {
  std::vector<std::pair<double, int>> d;
  d.reserve(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i)
    if (static_cast<int>(i) != skip) d.emplace_back(linfDistance(nodes[i], q), static_cast<int>(i));
  k = std::min<int>(k, d.size());
  std::partial_sort(d.begin(), d.begin() + k, d.end());
  std::vector<int> out;
  for (int i = 0; i < k; ++i) out.push_back(d[i].second);
  return out;
}

}  // namespace

size_t BaselineRoadmap::edgeCount() const {
  size_t n = 0;
  for (const auto& e : edges) n += e.size();
  return n / 2;
}

BaselineRoadmap buildBaselineRoadmap(const CollisionModel& model, const Kinematics& kin,
                                     const BaselinePrmParams& p) {
  BaselineRoadmap map;
  const std::string file = p.cache_dir.empty() ? "" : cacheFile(p);
  if (!file.empty() && loadRoadmap(file, &map)) return map;
  const auto t0 = std::chrono::steady_clock::now();
  std::mt19937 rng(p.rng_seed);
  while (static_cast<int>(map.nodes.size()) < p.nodes) {
    const ArmVector q = kin.randomConfiguration(&rng);
    if (model.isFree(q, p.margin)) map.nodes.push_back(q);
  }
  // Candidate edges (each pair once), then their checks spread over threads.
  std::vector<std::pair<int, int>> candidates;
  for (int i = 0; i < p.nodes; ++i) {
    for (int j : nearest(map.nodes, map.nodes[i], p.neighbours, i))
      candidates.emplace_back(std::min(i, j), std::max(i, j));
  }
  std::sort(candidates.begin(), candidates.end());
  candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
  std::vector<char> free(candidates.size(), 0);
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t c = next++; c < candidates.size(); c = next++) {
      free[c] =
          checkSegment(model, map.nodes[candidates[c].first], map.nodes[candidates[c].second], 0.5 * p.margin)
              .free;
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::max(1, p.threads); ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  map.edges.assign(map.nodes.size(), {});
  for (size_t c = 0; c < candidates.size(); ++c) {
    if (!free[c]) continue;
    const auto [i, j] = candidates[c];
    const double w = linfDistance(map.nodes[i], map.nodes[j]);
    map.edges[i].emplace_back(j, w);
    map.edges[j].emplace_back(i, w);
  }
  map.build_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!file.empty()) saveRoadmap(file, map);
  return map;
}

RoadmapQuery queryBaselineRoadmap(const BaselineRoadmap& map, const CollisionModel& model,
                                  const ArmVector& start, const ArmVector& goal, const BaselinePrmParams& p,
                                  std::vector<ArmVector>* path, const std::function<bool()>& stop) {
  path->clear();
  // The nearest node the configuration reaches in a straight line.
  auto attach = [&](const ArmVector& q) {
    for (int i : nearest(map.nodes, q, p.neighbours))
      if (stop() || checkSegment(model, q, map.nodes[i], 0.5 * p.margin).free) return i;
    return -1;
  };
  const int a = attach(start);
  if (stop()) return RoadmapQuery::kStopped;
  if (a < 0) return RoadmapQuery::kStartNotJoined;
  const int b = attach(goal);
  if (stop()) return RoadmapQuery::kStopped;
  if (b < 0) return RoadmapQuery::kGoalNotJoined;
  // Dijkstra from a.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(map.nodes.size(), inf);
  std::vector<int> prev(map.nodes.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  dist[a] = 0;
  open.emplace(0, a);
  while (!open.empty()) {
    if (stop()) return RoadmapQuery::kStopped;
    const auto [d, u] = open.top();
    open.pop();
    if (d > dist[u]) continue;
    if (u == b) break;
    for (const auto& [v, w] : map.edges[u]) {
      if (d + w < dist[v]) {
        dist[v] = d + w;
        prev[v] = u;
        open.emplace(dist[v], v);
      }
    }
  }
  if (dist[b] == inf) return RoadmapQuery::kNotConnected;
  path->push_back(goal);
  for (int v = b; v >= 0; v = prev[v]) path->push_back(map.nodes[v]);
  path->push_back(start);
  std::reverse(path->begin(), path->end());
  return RoadmapQuery::kFound;
}

BaselinePrmPlanner::BaselinePrmPlanner(const ompl::base::SpaceInformationPtr& si, const CollisionModel& model,
                                       const Kinematics& kin, const BaselinePrmParams& params)
    : ompl::base::Planner(si, "BaselinePRM"), model_(model), kin_(kin), params_(params) {
  specs_.multithreaded = false;
  specs_.approximateSolutions = false;
}

void BaselinePrmPlanner::setup() {
  ompl::base::Planner::setup();
  if (!built_) {
    map_ = buildBaselineRoadmap(model_, kin_, params_);
    built_ = true;
  }
}

void BaselinePrmPlanner::clear() { ompl::base::Planner::clear(); }

void BaselinePrmPlanner::getPlannerData(ompl::base::PlannerData& data) const {
  ompl::base::Planner::getPlannerData(data);
  // PlannerData keeps state pointers: the states made here are copied into it by
  // decoupleFromPlanner, then freed.
  std::vector<ompl::base::State*> states;
  std::vector<unsigned> index;
  for (const auto& q : map_.nodes) {
    ompl::base::State* s = si_->allocState();
    auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>();
    for (size_t i = 0; i < q.size(); ++i) v->values[i] = q[i];
    states.push_back(s);
    index.push_back(data.addVertex(ompl::base::PlannerDataVertex(s)));
  }
  // Both directions, as OMPL's PRM gives its undirected roadmap.
  for (size_t i = 0; i < map_.edges.size(); ++i)
    for (const auto& [j, w] : map_.edges[i])
      data.addEdge(index[i], index[j], ompl::base::PlannerDataEdge(), ompl::base::Cost(w));
  data.decoupleFromPlanner();
  for (ompl::base::State* s : states) si_->freeState(s);
}

ompl::base::PlannerStatus BaselinePrmPlanner::solve(const ompl::base::PlannerTerminationCondition& ptc) {
  using Status = ompl::base::PlannerStatus;
  checkValidity();
  auto toArm = [](const ompl::base::State* s) {
    ArmVector q;
    const auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>();
    for (size_t i = 0; i < q.size(); ++i) q[i] = v->values[i];
    return q;
  };
  const ompl::base::State* start = pis_.nextStart();
  if (!start) return Status::INVALID_START;
  const auto* goal = dynamic_cast<const ompl::base::GoalState*>(pdef_->getGoal().get());
  if (!goal) return Status::UNRECOGNIZED_GOAL_TYPE;
  std::vector<ArmVector> path;
  switch (queryBaselineRoadmap(map_, model_, toArm(start), toArm(goal->getState()), params_, &path,
                               [&] { return ptc(); })) {
    case RoadmapQuery::kFound:
      break;
    case RoadmapQuery::kStopped:
      return Status::TIMEOUT;
    case RoadmapQuery::kStartNotJoined:
      return Status::INVALID_START;
    case RoadmapQuery::kGoalNotJoined:
      return Status::INVALID_GOAL;
    case RoadmapQuery::kNotConnected:
      return Status::ABORT;
  }
  auto geometric = std::make_shared<ompl::geometric::PathGeometric>(si_);
  ompl::base::State* s = si_->allocState();
  for (const auto& q : path) {
    auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>();
    for (size_t i = 0; i < q.size(); ++i) v->values[i] = q[i];
    geometric->append(s);
  }
  si_->freeState(s);
  pdef_->addSolutionPath(geometric, false, 0.0, getName());
  return ompl::base::PlannerStatus::EXACT_SOLUTION;
}

}  // namespace vpp_motion
