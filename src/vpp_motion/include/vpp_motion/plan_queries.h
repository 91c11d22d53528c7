// The planning benchmark's queries (bench_plan, tests): seeded pick, place and home
// motions in the default scene. Pick: q_ob to a pre-grasp 20 cm above a cube's top face
// anywhere on the table's spawn region; place: a pre-grasp to 10 cm above the shelf or
// bowl place, holding a cube; home: from a place back to q_ob; random: between two
// collision-free configurations drawn uniformly within the joint limits (the standard
// planning benchmark; here the straight joint-space line is often blocked).
#pragma once

#include <random>
#include <string>
#include <vector>

#include "vpp_motion/collision_model.h"

namespace vpp_motion {

struct PlanQuery {
  std::string kind;  // pick, place_shelf, place_bowl, home, random
  ArmVector start{}, goal{};
  bool holding = false;
};

inline Eigen::Isometry3d toolDownPose(const Eigen::Vector3d& p, double yaw) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = p;
  t.linear() =
      (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  return t;
}

// A free IK solution of a tool-down pose, nearest `initial_guess`; false if none.
inline bool freeToolDown(const Kinematics& kin, CollisionModel& model, const Eigen::Vector3d& p, double yaw,
                         const ArmVector& initial_guess, double margin, std::mt19937* rng, ArmVector* q) {
  for (const auto& s : kin.solveIkMany(toolDownPose(p, yaw), initial_guess, 4, IkOptions{}, rng)) {
    if (model.isFree(s, margin)) {
      *q = s;
      return true;
    }
  }
  return false;
}

inline std::vector<PlanQuery> makePlanQueries(const Kinematics& kin, CollisionModel& model,
                                              const vpp_world::SceneSpec& scene, const ArmVector& q_ob,
                                              int count, unsigned rng_seed, double margin, double cube_edge) {
  std::mt19937 rng(rng_seed);
  std::uniform_real_distribution<double> u(0, 1);
  const auto& region = scene.spawn_regions.at("table");
  auto pregrasp = [&](ArmVector* q) {
    for (int tries = 0; tries < 100; ++tries) {
      const Eigen::Vector3d p(region.x_min + u(rng) * (region.x_max - region.x_min),
                              region.y_min + u(rng) * (region.y_max - region.y_min),
                              region.z + 0.5 * cube_edge + 0.20);
      if (freeToolDown(kin, model, p, (u(rng) - 0.5) * M_PI, q_ob, margin, &rng, q)) return true;
    }
    return false;
  };
  auto preplace = [&](const std::string& where, const ArmVector& from, ArmVector* q) {
    const Eigen::Vector3d base = scene.places.at(where);
    const double above = where == "bowl" ? 0.15 : 0.10;
    for (int tries = 0; tries < 100; ++tries) {
      const Eigen::Vector3d p = base + Eigen::Vector3d(0.02 * (u(rng) - 0.5), 0.02 * (u(rng) - 0.5), above);
      if (freeToolDown(kin, model, p, (u(rng) - 0.5) * M_PI, from, margin, &rng, q)) return true;
    }
    return false;
  };
  std::vector<PlanQuery> out;
  while (static_cast<int>(out.size()) < count) {
    const int k = static_cast<int>(out.size()) % 5;
    PlanQuery query;
    bool ok = false;
    if (k == 0) {
      query.kind = "pick";
      query.start = q_ob;
      model.setHeldCube(0);
      ok = pregrasp(&query.goal);
    } else if (k == 1 || k == 2) {
      query.kind = k == 1 ? "place_shelf" : "place_bowl";
      query.holding = true;
      model.setHeldCube(0);
      ok = pregrasp(&query.start);
      model.setHeldCube(cube_edge);
      ok = ok && model.isFree(query.start, margin) &&
           preplace(k == 1 ? "shelf" : "bowl", query.start, &query.goal);
    } else if (k == 4) {
      query.kind = "random";
      model.setHeldCube(0);
      auto draw = [&](ArmVector* q) {
        for (int tries = 0; tries < 1000; ++tries) {
          for (int i = 0; i < vpp_world::kArmJoints; ++i)
            (*q)[i] = kin.limits()[i].lower + u(rng) * (kin.limits()[i].upper - kin.limits()[i].lower);
          if (model.isFree(*q, margin)) return true;
        }
        return false;
      };
      ok = draw(&query.start) && draw(&query.goal);
    } else {
      query.kind = "home";
      query.goal = q_ob;
      model.setHeldCube(0);
      ok = preplace(u(rng) < 0.5 ? "shelf" : "bowl", q_ob, &query.start);
    }
    if (ok) out.push_back(query);
  }
  model.setHeldCube(0);
  return out;
}

}  // namespace vpp_motion
