// bench_collision: the planner's box-and-capsule collision model (vpp_motion::CollisionModel)
// and FCL (vpp_motion::FclWorld) side by side, on the same configurations: time per query
// and the verdict at the planning margin. Three sets:
//   scene: bench-plan's seeded queries (pick, place holding a cube, home, random), states on
//          each query's straight joint-space line: the same shapes in both (FCL's time for
//          the whole model, and its agreement);
//   lying: 3 parts on the table at random resting faces and yaws, states with the tool near
//          one of them; the model has each part as the box the task sends (partBounds), FCL
//          its convex solids (the exact shape);
//   solids: the lying set's states again, the model's boxes carrying the parts' solids as the
//          planner and the task now check them (Solid::exact, with parts.yaml's pose_allowance):
//          FCL only where a box is near;
//   held:  a part in the fingers by a grasp of its definition, states on the place queries'
//          lines and near the shelf, bowl and table places; the model holds the cube the
//          task plans with (vpp_task::heldCube), FCL the part's solids;
//   held_solids: the held set's states again, the model's cube carrying the part's solids
//          (CollisionModel::setHeldShape, with parts.yaml's pose_allowance).
//   bench_collision --urdf URDF --config DIR --out DIR [--queries N] [--trials N] [--seed S]
// Writes <out>/collision.csv and summary.json.
#include <chrono>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "vpp_eval/csv.h"
#include "vpp_eval/percentile.h"
#include "vpp_motion/fcl_world.h"
#include "vpp_motion/motion_node_params.h"
#include "vpp_motion/plan_queries.h"
#include "vpp_task/grasp.h"
#include "vpp_task/part_grasp.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/json.h"
#include "vpp_world/task_config.h"
#include "vpp_world/tool_args.h"

namespace {

using Clock = std::chrono::steady_clock;
using vpp_eval::percentile;

// One set's tally: times (us) of the model's and FCL's queries, and how their verdicts at
// the margin compare (FCL's taken as the truth where it holds the exact shape).
struct Tally {
  std::vector<double> model_us, fcl_us, diff_mm;
  int states = 0, agree = 0, model_only_blocked = 0, fcl_only_blocked = 0, unseen_contacts = 0;
};

struct Bench {
  vpp_motion::Kinematics& kin;
  double margin;
  vpp_eval::CsvTable& csv;

  // Both models on `q` (`what`: the objects), each's clearance up to the margin, timed.
  void state(const std::string& set, int trial, const std::string& what, const vpp_motion::ArmVector& q,
             const vpp_motion::CollisionModel& model, const vpp_motion::FclWorld& fcl, Tally* t) {
    const auto t0 = Clock::now();
    const double dm = model.clearance(q, margin);
    const auto t1 = Clock::now();
    vpp_motion::ClosestPair worst;
    const double df = fcl.clearance(q, margin, &worst);
    const auto t2 = Clock::now();
    const double us_m = std::chrono::duration<double, std::micro>(t1 - t0).count();
    const double us_f = std::chrono::duration<double, std::micro>(t2 - t1).count();
    t->model_us.push_back(us_m);
    t->fcl_us.push_back(us_f);
    ++t->states;
    const bool free_m = dm >= margin, free_f = df >= margin;
    t->agree += free_m == free_f;
    t->model_only_blocked += !free_m && free_f;
    t->fcl_only_blocked += free_m && !free_f;
    t->unseen_contacts += dm >= 0 && df < 0;
    if (dm >= 0 && dm < margin && df >= 0 && df < margin) t->diff_mm.push_back(std::abs(dm - df) * 1e3);
    vpp_eval::CsvTable::Row r;
    r << set << trial << vpp_eval::csvQuoted(what) << dm << df << us_m << us_f << free_m << free_f
      << vpp_eval::csvQuoted(worst.first + " / " + worst.second);
    csv.write(r);
  }
};

// A random stable pose of `part` on the table at (x, y).
Eigen::Isometry3d restingPose(const vpp_world::PartSpec& part, double x, double y, double surface,
                              std::mt19937* rng) {
  const auto& face =
      part.resting_faces[std::uniform_int_distribution<size_t>(0, part.resting_faces.size() - 1)(*rng)];
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  const double yaw = std::uniform_real_distribution<double>(-M_PI, M_PI)(*rng);
  pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * face.orientation()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(x, y, surface + face.origin_height);
  return pose;
}

// Tool-down configurations (IK from `seed_q`) within `spread` of `at` in x and y, `low` to
// `high` above it.
std::vector<vpp_motion::ArmVector> toolNear(const vpp_motion::Kinematics& kin, const Eigen::Vector3d& at,
                                            double spread, double low, double high, int n,
                                            const vpp_motion::ArmVector& seed_q, std::mt19937* rng) {
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<vpp_motion::ArmVector> out;
  for (int tries = 0; tries < 20 * n && static_cast<int>(out.size()) < n; ++tries) {
    const Eigen::Vector3d p = at + Eigen::Vector3d((2 * u(*rng) - 1) * spread, (2 * u(*rng) - 1) * spread,
                                                   low + (high - low) * u(*rng));
    const auto ik = kin.solveIk(vpp_motion::toolDownPose(p, (u(*rng) - 0.5) * M_PI), seed_q, {}, rng);
    if (ik.ok) out.push_back(ik.q);
  }
  return out;
}

std::vector<vpp_motion::ArmVector> line(const vpp_motion::PlanQuery& q, int n) {
  std::vector<vpp_motion::ArmVector> out;
  for (int k = 0; k < n; ++k) {
    vpp_motion::ArmVector s;
    const double t = (k + 0.5) / n;
    for (int j = 0; j < 7; ++j) s[j] = (1 - t) * q.start[j] + t * q.goal[j];
    out.push_back(s);
  }
  return out;
}

vpp_motion::Solid boxOf(const vpp_task::ObjectFace& f) {
  Eigen::Isometry3d centre = f.pose;
  centre.translation() = f.centre();
  return vpp_motion::makeBox(centre, f.size);
}

vpp_world::Json summaryOf(const std::string& set, const Tally& t) {
  std::printf("%-6s %6d %9.1f %9.1f %9.1f %9.1f %7.2f %%  %6d %6d %6d %8.2f\n", set.c_str(), t.states,
              percentile(t.model_us, 0.5), percentile(t.model_us, 0.95), percentile(t.fcl_us, 0.5),
              percentile(t.fcl_us, 0.95), t.states ? 100.0 * t.agree / t.states : 0.0, t.model_only_blocked,
              t.fcl_only_blocked, t.unseen_contacts, percentile(t.diff_mm, 0.5));
  return vpp_world::Json::object()
      .set("states", t.states)
      .set("model_us_median", percentile(t.model_us, 0.5))
      .set("model_us_p95", percentile(t.model_us, 0.95))
      .set("fcl_us_median", percentile(t.fcl_us, 0.5))
      .set("fcl_us_p95", percentile(t.fcl_us, 0.95))
      .set("verdicts_agree", t.agree)
      .set("blocked_in_model_only", t.model_only_blocked)
      .set("blocked_in_fcl_only", t.fcl_only_blocked)
      .set("contacts_the_model_misses", t.unseen_contacts)
      .set("distance_diff_mm_median", percentile(t.diff_mm, 0.5))
      .set("distance_diff_mm_max", percentile(t.diff_mm, 1.0));
}

}  // namespace

int main(int argc, char** argv) {
  const char* usage =
      "bench_collision --urdf URDF --config DIR --out DIR [--queries N] [--trials N] [--seed S]";
  const vpp_world::ToolArgs args(argc, argv);
  if (!args.require({"--urdf", "--config", "--out"}, usage)) return 2;
  try {
    const std::string urdf = args.get("--urdf"), config = args.get("--config"), out = args.get("--out");
    const int queries = static_cast<int>(args.count("--queries", "100"));
    const int trials = static_cast<int>(args.count("--trials", "100"));
    const unsigned seed = static_cast<unsigned>(args.count("--seed", "1"));
    const double margin = vpp_ros::findSpec(vpp_motion::motionNodeParams(), "margin").number_default;
    vpp_motion::Kinematics kin(urdf);
    const vpp_world::SceneSpec scene = vpp_world::loadSceneSpec(config + "/scene.yaml");
    const vpp_world::PartCatalogue parts = vpp_world::loadPartCatalogue(config + "/parts.yaml");
    const vpp_world::TaskConfig task = vpp_world::loadTaskConfig(config + "/task.yaml");
    const double cube_edge = vpp_world::loadCubeSpec(config + "/cube.yaml").edge;
    vpp_motion::CollisionModel model(kin, urdf, scene);
    vpp_eval::CsvTable csv(out + "/collision.csv",
                           {"set", "trial", "objects", "model_clearance_m", "fcl_clearance_m", "model_us",
                            "fcl_us", "model_free", "fcl_free", "fcl_closest"});
    if (!csv.good()) throw std::runtime_error("cannot write " + out + "/collision.csv");
    Bench bench{kin, margin, csv};
    std::mt19937 rng(seed);
    std::printf("bench_collision: margin %.3f m, %d queries, %d trials a set, seed %u\n", margin, queries,
                trials, seed);

    // scene: the same shapes in both.
    Tally scene_tally;
    const auto plan_queries =
        vpp_motion::makePlanQueries(kin, model, scene, task.q_observe, queries, seed, margin, cube_edge);
    for (size_t k = 0; k < plan_queries.size(); ++k) {
      model.setHeldCube(plan_queries[k].holding ? cube_edge : 0);
      const vpp_motion::FclWorld fcl(model, kin);
      for (const auto& q : line(plan_queries[k], 25))
        bench.state("scene", static_cast<int>(k), plan_queries[k].kind, q, model, fcl, &scene_tally);
    }
    model.setHeldCube(0);

    // lying: parts as their boxes in the model, as their solids in FCL.
    Tally lying_tally, solids_tally;
    vpp_motion::CollisionModel with_solids(kin, urdf, scene);
    const auto& region = scene.spawn_regions.at("table");
    const double surface = region.z - 0.5 * cube_edge;
    std::uniform_real_distribution<double> u(0, 1);
    for (int trial = 0; trial < trials; ++trial) {
      std::vector<vpp_motion::Solid> boxes;
      std::vector<std::string> names;
      std::vector<std::pair<const vpp_world::PartSpec*, Eigen::Isometry3d>> placed;
      while (placed.size() < 3) {
        const auto& part = parts.parts[std::uniform_int_distribution<size_t>(0, parts.parts.size() - 1)(rng)];
        const double x = region.x_min + u(rng) * (region.x_max - region.x_min);
        const double y = region.y_min + u(rng) * (region.y_max - region.y_min);
        bool apart = true;
        for (const auto& p : placed)
          apart = apart && std::hypot(p.second.translation().x() - x, p.second.translation().y() - y) > 0.09;
        if (!apart) continue;
        placed.emplace_back(&part, restingPose(part, x, y, surface, &rng));
        boxes.push_back(boxOf(vpp_task::partBounds(part, placed.back().second, surface)));
        names.push_back(part.name);
      }
      model.setRequestObstacles(boxes, names);
      for (size_t k = 0; k < boxes.size(); ++k)
        boxes[k].exact = vpp_motion::partShape(*placed[k].first, placed[k].second, parts.pose_allowance);
      with_solids.setRequestObstacles(boxes, names);
      const std::string what = names[0] + " " + names[1] + " " + names[2];
      vpp_motion::FclWorld fcl(model, kin);
      fcl.dropRequestObstacles();
      for (const auto& [part, pose] : placed) fcl.addPart(*part, pose, part->name);
      const Eigen::Vector3d near = placed[trial % 3].second.translation();
      for (const auto& q : toolNear(kin, Eigen::Vector3d(near.x(), near.y(), surface), 0.06, 0.0, 0.15, 10,
                                    task.q_observe, &rng)) {
        bench.state("lying", trial, what, q, model, fcl, &lying_tally);
        bench.state("solids", trial, what, q, with_solids, fcl, &solids_tally);
      }
    }
    model.setRequestObstacles({}, {});

    // held: a part in the fingers by a grasp of its definition.
    Tally held_tally, held_solids_tally;
    vpp_motion::CollisionModel held_solids(kin, urdf, scene);
    std::vector<vpp_motion::PlanQuery> holding;
    for (const auto& pq : plan_queries)
      if (pq.holding) holding.push_back(pq);
    const std::vector<Eigen::Vector3d> places = {scene.places.at("shelf"), scene.places.at("bowl"),
                                                 scene.places.at("table_spot")};
    for (int trial = 0; trial < trials; ++trial) {
      const auto& part = parts.parts[trial % parts.parts.size()];
      const Eigen::Isometry3d pose = restingPose(part, 0.55, 0.0, surface, &rng);
      const vpp_task::PartGraspBox g = vpp_task::partGraspBox(part, pose, surface, std::nan(""));
      if (!g.ok) continue;
      const Eigen::Isometry3d tool =
          vpp_task::backOff(vpp_task::graspToolPose(g.face, Eigen::Vector3d::UnitX()),
                            g.face.grip_height - 0.5 * g.face.size.z());
      // As the task holds it: the cube about its grasp box in the tool frame (vpp_task::heldCube).
      vpp_task::ObjectFace in_tool = g.face;
      in_tool.pose = tool.inverse() * g.face.pose;
      const vpp_task::HeldCube held = vpp_task::heldCube(in_tool);
      model.setHeldCube(held.edge, held.centre);
      held_solids.setHeldCube(held.edge, held.centre);
      held_solids.setHeldShape(vpp_motion::heldPartShape(part, tool.inverse() * pose, parts.pose_allowance));
      char what[112];
      std::snprintf(what, sizeof what,
                    "%s, gripped %.0f mm up, held as a %.0f mm cube %.0f mm below the pads",
                    part.name.c_str(), g.face.grip_height * 1e3, held.edge * 1e3, held.centre.z() * 1e3);
      vpp_motion::FclWorld fcl(model, kin);
      fcl.setHeldPart(&part, tool.inverse() * pose);
      const Eigen::Vector3d place = places[trial % places.size()];
      const double bottom = place.z() - 0.5 * cube_edge;
      for (const auto& q : toolNear(kin, Eigen::Vector3d(place.x(), place.y(), bottom + g.face.grip_height),
                                    0.05, 0.0, 0.20, 8, task.q_observe, &rng)) {
        bench.state("held", trial, what, q, model, fcl, &held_tally);
        bench.state("held_solids", trial, what, q, held_solids, fcl, &held_solids_tally);
      }
      if (!holding.empty())
        for (const auto& q : line(holding[trial % holding.size()], 10)) {
          bench.state("held", trial, what, q, model, fcl, &held_tally);
          bench.state("held_solids", trial, what, q, held_solids, fcl, &held_solids_tally);
        }
    }

    std::printf("\n%-6s %6s %9s %9s %9s %9s %9s  %6s %6s %6s %8s\n", "set", "states", "model_us", "p95",
                "fcl_us", "p95", "agree", "m_only", "f_only", "unseen", "diff_mm");
    vpp_world::Json summary = vpp_world::Json::object();
    summary.set("margin_m", margin)
        .set("queries", queries)
        .set("trials", trials)
        .set("seed", static_cast<int>(seed));
    summary.set("scene", summaryOf("scene", scene_tally));
    summary.set("lying", summaryOf("lying", lying_tally));
    summary.set("solids", summaryOf("solids", solids_tally));
    summary.set("pose_allowance_m", parts.pose_allowance);
    summary.set("held", summaryOf("held", held_tally));
    summary.set("held_solids", summaryOf("hsolid", held_solids_tally));
    std::FILE* f = std::fopen((out + "/summary.json").c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + out + "/summary.json");
    std::fputs(summary.dump().c_str(), f);
    std::fclose(f);
    std::printf("\nwrote %s/collision.csv and summary.json\n", out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_collision: %s\n", e.what());
    return 1;
  }
}
