// bench_plan: IK accuracy and speed, the report's PRM table (its Table 3) and every planner
// on seeded pick / place / home queries, each result re-checked densely by MuJoCo's own
// collision detection on the exact URDF primitives (independent of the capsule model).
//   bench_plan --urdf URDF --config DIR --out DIR [--queries N] [--seed S] [--budget S]
//              [--timeout S] [--acceleration A] [--ik-poses N]
// Writes <out>/plan.csv, ik.csv, seed_table.csv, summary.json and OMPL benchmark logs
// (<out>/ompl/*.log, readable by ompl_benchmark_statistics.py / plannerarena).
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "vpp_eval/mujoco_path_check.h"
#include "vpp_eval/percentile.h"
#include "vpp_motion/motion_node_params.h"
#include "vpp_motion/path_check.h"
#include "vpp_motion/plan_queries.h"
#include "vpp_motion/planner.h"
#include "vpp_motion/time_parameterization.h"
#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/mujoco_model.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/json.h"
#include "vpp_world/task_config.h"
#include "vpp_world/tool_args.h"

namespace {

using vpp_eval::percentile;

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string fileText(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

struct Row {
  std::string planner, kind;
  int query = 0;
  bool solved = false, valid = false;
  double time_ms = 0, smooth_ms = 0, raw_rad = 0, path_rad = 0, linf_rad = 0, duration_s = 0,
         min_clear_mm = 0;
  int contacts = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const char* usage =
      "bench_plan --urdf URDF --config DIR --out DIR [--queries N] [--seed S] [--budget S] [--timeout S] "
      "[--acceleration A] [--ik-poses N]";
  const vpp_world::ToolArgs args(argc, argv);
  if (!args.require({"--urdf", "--config", "--out"}, usage)) return 2;
  try {
    const std::string urdf = args.get("--urdf"), config = args.get("--config"), out = args.get("--out");
    const int queries = static_cast<int>(args.count("--queries", "100"));
    const unsigned seed = static_cast<unsigned>(args.count("--seed", "1"));
    const double budget = args.number("--budget", "0.5");
    const double timeout = args.number("--timeout", "5.0");
    // By default the motion node's own limit, so the trajectories timed are the node's.
    const double accel =
        args.number("--acceleration",
                    vpp_ros::formatNumber(
                        vpp_ros::findSpec(vpp_motion::motionNodeParams(), "acceleration").number_default));
    const int ik_poses = static_cast<int>(args.count("--ik-poses", "10000"));
    const double margin = vpp_ros::findSpec(vpp_motion::motionNodeParams(), "margin").number_default;
    if (queries < 1 || !(budget > 0) || !(timeout > 0) || !(accel > 0) || ik_poses < 1)
      throw std::invalid_argument("counts and times must be positive");
    std::filesystem::create_directories(out + "/ompl");
    std::filesystem::create_directories(out + "/roadmaps");
    const vpp_motion::Kinematics kin(urdf);
    const vpp_world::SceneSpec scene = vpp_world::loadSceneSpec(config + "/scene.yaml");
    const vpp_motion::ArmVector kObserve = vpp_world::loadTaskConfig(config + "/task.yaml").q_observe;
    const double cube_edge = vpp_world::loadCubeSpec(config + "/cube.yaml").edge;
    vpp_motion::CollisionModel model(kin, urdf, scene);
    vpp_eval::MujocoPathCheck mujoco(urdf, config, model.excludedPairs());
    vpp_world::Json ik_summary, seed_table = vpp_world::Json::array(), seed_query = vpp_world::Json::object();

    // --- IK on random reachable poses, seeded from q_ob.
    {
      std::mt19937 rng(seed), ik_rng(seed + 1);
      std::ofstream csv(out + "/ik.csv");
      csv << "pose,ok,attempts,iterations,us,position_err_m,orientation_err_rad\n";
      std::vector<double> us;
      int ok = 0;
      double max_p = 0, max_r = 0;
      for (int n = 0; n < ik_poses; ++n) {
        const vpp_motion::ArmVector q = kin.randomConfiguration(&rng);
        const Eigen::Isometry3d target = kin.tipPose(q);
        const auto t0 = Clock::now();
        const auto r = kin.solveIk(target, kObserve, {}, &ik_rng);
        const double t = seconds(t0) * 1e6;
        us.push_back(t);
        const auto e = vpp_motion::poseError(target, kin.tipPose(r.q));
        if (r.ok) {
          ++ok;
          max_p = std::max(max_p, e.head<3>().norm());
          max_r = std::max(max_r, e.tail<3>().norm());
        }
        csv << n << ',' << r.ok << ',' << r.attempts << ',' << r.iterations << ',' << t << ','
            << e.head<3>().norm() << ',' << e.tail<3>().norm() << '\n';
      }
      std::printf(
          "IK, %d random reachable poses from q_ob: success %.2f %%, max error %.2e m / %.2e deg, "
          "median %.1f us, p95 %.1f us\n",
          ik_poses, 100.0 * ok / ik_poses, max_p, max_r * 180 / M_PI, percentile(us, 0.5),
          percentile(us, 0.95));
      ik_summary = vpp_world::Json::object()
                       .set("poses", ik_poses)
                       .set("success_rate", static_cast<double>(ok) / ik_poses)
                       .set("max_position_err_m", max_p)
                       .set("max_orientation_err_deg", max_r * 180 / M_PI)
                       .set("median_us", percentile(us, 0.5))
                       .set("p95_us", percentile(us, 0.95));
    }

    // --- The report's Table 3: build time and joint motion on q_ob -> IK(shelf place).
    std::mt19937 query_rng(seed);
    vpp_motion::ArmVector seed_goal;
    if (!vpp_motion::freeToolDown(kin, model, scene.places.at("shelf") + Eigen::Vector3d(0, 0, 0.10), 0.0,
                                  kObserve, margin, &query_rng, &seed_goal))
      throw std::runtime_error("no free IK for the seed query's target");
    {
      std::ofstream csv(out + "/seed_table.csv");
      csv << "N,K,build_s,edges,path_rad,solved,contacts,seed_build_s,seed_path_rad\n";
      const double seed_build[] = {2475.74, 652.85, 161.00, 30.36},
                   seed_path[] = {15.22, 25.37, 27.40, 15.73};
      const std::pair<int, int> nk[] = {{2000, 50}, {500, 50}, {500, 10}, {100, 10}};
      std::printf(
          "\nThe report's Table 3 replica (q_ob -> IK of the shelf place)\n%6s %4s %9s %8s %9s %10s %11s\n",
          "N", "K", "build_s", "edges", "path_rad", "seed_build", "seed_path");
      for (int t = 0; t < 4; ++t) {
        vpp_motion::BaselinePrmParams p;
        p.nodes = nk[t].first;
        p.neighbours = nk[t].second;
        p.rng_seed = seed;
        p.margin = margin;
        const auto map = vpp_motion::buildBaselineRoadmap(model, kin, p);
        std::vector<vpp_motion::ArmVector> path;
        vpp_motion::queryBaselineRoadmap(map, model, kObserve, seed_goal, p, &path);
        int contacts = 0;
        for (size_t k = 0; k + 1 < path.size(); ++k)
          for (int s = 0; s < 200; ++s) {
            vpp_motion::ArmVector q;
            for (int i = 0; i < 7; ++i) q[i] = path[k][i] + (path[k + 1][i] - path[k][i]) * s / 200.0;
            contacts += mujoco.contacts(q, nullptr);
          }
        const double rad = vpp_motion::pathJointMotion(path);
        std::printf("%6d %4d %9.2f %8zu %9.2f %10.2f %11.2f%s\n", p.nodes, p.neighbours, map.build_s,
                    map.edgeCount(), rad, seed_build[t], seed_path[t], path.empty() ? "  (no path)" : "");
        csv << p.nodes << ',' << p.neighbours << ',' << map.build_s << ',' << map.edgeCount() << ',' << rad
            << ',' << !path.empty() << ',' << contacts << ',' << seed_build[t] << ',' << seed_path[t] << '\n';
        seed_table.push(vpp_world::Json::object()
                            .set("N", p.nodes)
                            .set("K", p.neighbours)
                            .set("build_s", map.build_s)
                            .set("edges", map.edgeCount())
                            .set("path_rad", rad)
                            .set("solved", !path.empty())
                            .set("contacts", contacts)
                            .set("seed_build_s", seed_build[t])
                            .set("seed_path_rad", seed_path[t]));
      }
    }

    // --- Every planner on the seeded queries, through OMPL's Benchmark.
    vpp_motion::BaselinePrmParams sp;
    sp.rng_seed = seed;
    sp.margin = margin;
    sp.cache_dir = out + "/roadmaps";
    sp.scene_key = fileText(urdf) + fileText(config + "/scene.yaml");
    vpp_motion::MotionPlanner planner(kin, model, sp, seed);
    // Benchmark reads every planner parameter, and BIT* warns about its retired ones.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    // Every planner on the report's query: is the best path shorter than the replica's?
    {
      std::printf("\nEvery planner on the report's query (smoothed, except the replica's raw path)\n");
      for (const auto& name : vpp_motion::plannerNames()) {
        vpp_motion::PlanOptions o;
        o.planner = name;
        o.timeout_s = vpp_motion::isOptimizingPlanner(name) ? budget : timeout;
        o.smooth = name != "baseline_prm";
        o.direct_first = false;
        const auto r = planner.planToJoints(kObserve, seed_goal, o);
        const double rad = r.code == vpp_motion::MotionError::kOk ? vpp_motion::pathJointMotion(r.path) : -1;
        std::printf("  %-12s %s path %.2f rad, %.1f ms\n", name.c_str(), vpp_motion::motionErrorName(r.code),
                    rad, r.plan_s * 1e3);
        seed_query.set(name, rad);
      }
    }
    const auto qs =
        vpp_motion::makePlanQueries(kin, model, scene, kObserve, queries, seed + 7, margin, cube_edge);
    const auto limits = vpp_motion::timingLimits(kin, accel);
    std::map<std::string, std::string> ompl_names;  // OMPL's planner name -> ours
    for (const auto& n : vpp_motion::plannerNames()) ompl_names[planner.makePlanner(n)->getName()] = n;
    std::vector<Row> rows;
    const auto t_all = Clock::now();
    for (size_t qi = 0; qi < qs.size(); ++qi) {
      const auto& query = qs[qi];
      model.setHeldCube(query.holding ? cube_edge : 0);
      for (const bool optimizing : {false, true}) {
        auto setup = planner.simpleSetup(margin);
        const auto si = setup->getSpaceInformation();
        setup->clear();
        ompl::base::ScopedState<> a(si), b(si);
        vpp_motion::fromArm(query.start, a.get());
        vpp_motion::fromArm(query.goal, b.get());
        setup->setStartAndGoalStates(a, b);
        auto objective = std::make_shared<ompl::base::PathLengthOptimizationObjective>(si);
        objective->setCostThreshold(optimizing ? ompl::base::Cost(0.0)
                                               : ompl::base::Cost(std::numeric_limits<double>::infinity()));
        setup->setOptimizationObjective(objective);
        char name[64];
        std::snprintf(name, sizeof name, "query_%03zu_%s_%s", qi, query.kind.c_str(),
                      optimizing ? "optimizing" : "feasible");
        ompl::tools::Benchmark bench(*setup, name);
        for (const auto& pname : vpp_motion::plannerNames())
          if (vpp_motion::isOptimizingPlanner(pname) == optimizing)
            bench.addPlanner(planner.makePlanner(pname));
        bench.setPostRunEvent(
            [&](const ompl::base::PlannerPtr& p, ompl::tools::Benchmark::RunProperties& run) {
              Row row;
              row.query = static_cast<int>(qi);
              row.kind = query.kind;
              row.planner = ompl_names.at(p->getName());
              const auto pdef = p->getProblemDefinition();
              row.solved = pdef->hasExactSolution();
              row.time_ms = std::stod(run["time REAL"]) * 1e3;
              if (row.solved) {
                const auto raw =
                    vpp_motion::toPath(*pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>());
                const auto t0 = Clock::now();
                const auto path = planner.smooth(raw, margin);
                row.smooth_ms = seconds(t0) * 1e3;
                row.raw_rad = vpp_motion::pathJointMotion(raw);
                row.path_rad = vpp_motion::pathJointMotion(path);
                row.linf_rad = vpp_motion::pathLinfLength(path);
                const auto traj = vpp_motion::timeParameterize(path, limits);
                row.duration_s = traj.back().t;
                double clear = 1e9;
                for (double t = 0; t <= traj.back().t + 1e-9; t += 0.002) {
                  const auto q = vpp_motion::sampleTrajectory(traj, t);
                  const Eigen::Isometry3d tool = kin.tipPose(q);
                  row.contacts += mujoco.contacts(q, query.holding ? &tool : nullptr);
                  clear = std::min(clear, model.clearance(q));
                }
                row.min_clear_mm = clear * 1e3;
                row.valid = row.contacts == 0 && clear > 0;
              }
              run["smoothing time REAL"] = std::to_string(row.smooth_ms / 1e3);
              run["smoothed joint motion REAL"] = std::to_string(row.path_rad);
              run["trajectory duration REAL"] = std::to_string(row.duration_s);
              run["dense check valid BOOLEAN"] = row.valid ? "1" : "0";
              rows.push_back(row);
            });
        ompl::tools::Benchmark::Request req(optimizing ? budget : timeout, 4096.0, 1, 0.05, false, false,
                                            false);
        bench.benchmark(req);
        bench.saveResultsToFile((out + "/ompl/" + name + ".log").c_str());
      }
    }
    model.setHeldCube(0);
    const double wall = seconds(t_all);

    // --- Results.
    {
      std::ofstream csv(out + "/plan.csv");
      csv << "planner,query,kind,solved,valid,time_ms,smooth_ms,raw_path_rad,path_rad,linf_rad,duration_s,"
             "min_clearance_mm,mujoco_contacts\n";
      for (const auto& r : rows)
        csv << r.planner << ',' << r.query << ',' << r.kind << ',' << r.solved << ',' << r.valid << ','
            << r.time_ms << ',' << r.smooth_ms << ',' << r.raw_rad << ',' << r.path_rad << ',' << r.linf_rad
            << ',' << r.duration_s << ',' << r.min_clear_mm << ',' << r.contacts << '\n';
    }
    std::printf(
        "\n%zu queries (pick / place shelf / place bowl / home / random), margin %.0f mm, budget of "
        "optimising "
        "planners %.2f s, others %.1f s\n",
        qs.size(), margin * 1e3, budget, timeout);
    std::printf("%-12s %8s %8s %9s %9s %10s %8s %9s %10s %10s\n", "planner", "success", "valid", "median_ms",
                "p95_ms", "smooth_ms", "raw_rad", "path_rad", "linf_rad", "duration_s");
    vpp_world::Json summary = vpp_world::Json::object();
    for (const auto& name : vpp_motion::plannerNames()) {
      std::vector<double> t, sm, len, linf, dur, raw;
      int solved = 0, valid = 0, n = 0;
      for (const auto& r : rows) {
        if (r.planner != name) continue;
        ++n;
        t.push_back(r.time_ms);
        if (!r.solved) continue;
        ++solved;
        valid += r.valid;
        sm.push_back(r.smooth_ms);
        len.push_back(r.path_rad);
        raw.push_back(r.raw_rad);
        linf.push_back(r.linf_rad);
        dur.push_back(r.duration_s);
      }
      const double sr = n ? static_cast<double>(solved) / n : 0, vr = n ? static_cast<double>(valid) / n : 0;
      std::printf("%-12s %7.1f%% %7.1f%% %9.2f %9.2f %10.2f %8.2f %9.2f %10.2f %10.2f\n", name.c_str(),
                  100 * sr, 100 * vr, percentile(t, 0.5), percentile(t, 0.95), percentile(sm, 0.5),
                  percentile(raw, 0.5), percentile(len, 0.5), percentile(linf, 0.5), percentile(dur, 0.5));
      summary.set(name, vpp_world::Json::object()
                            .set("runs", n)
                            .set("success_rate", sr)
                            .set("valid_rate", vr)
                            .set("median_ms", percentile(t, 0.5))
                            .set("p95_ms", percentile(t, 0.95))
                            .set("median_smooth_ms", percentile(sm, 0.5))
                            .set("median_raw_path_rad", percentile(raw, 0.5))
                            .set("median_path_rad", percentile(len, 0.5))
                            .set("median_linf_rad", percentile(linf, 0.5))
                            .set("median_duration_s", percentile(dur, 0.5)));
    }
    summary.set("seed_table", seed_table)
        .set("seed_query_path_rad", seed_query)
        .set("ik", ik_summary)
        .set("queries", qs.size())
        .set("seed", seed)
        .set("margin_m", margin)
        .set("budget_s", budget)
        .set("timeout_s", timeout)
        .set("acceleration", accel)
        .set("wall_s", wall);
    std::ofstream(out + "/summary.json") << summary.dump();
    std::printf("\nwrote %s/{plan.csv, ik.csv, seed_table.csv, summary.json, ompl/*.log} (%.0f s)\n",
                out.c_str(), wall);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_plan: %s\n", e.what());
    return 1;
  }
  return 0;
}
