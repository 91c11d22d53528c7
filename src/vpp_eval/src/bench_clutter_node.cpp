// bench_clutter: the scenes of `make bench-clutter` (evaluation code: it reads ground truth,
// the task never does). Each scene spawns 3 to 6 cubes at seeded random poses at least
// ~min_separation apart and sends one all_cubes goal: a row on the shelf (up to 3 cubes) or
// on the table's left edge. Between the task's rounds (its "observe" feedback) and at the
// end, ground truth tells which cube moved: the one carried moves most, any other that moved
// more than 5 mm or 3 deg was disturbed. Then ~touching scenes of the same kind in which one
// or two pairs of cubes touch face to face (0.5 mm apart) and the rest stand 7.5 cm clear,
// then ~towers scenes of ~tower_cubes cubes, one
// stack goal each at the table's left edge, judged by the tower ground truth shows (each
// level resting on the one below; its x-y offset from it). One CSV row per scene;
// scripts/bench_clutter.py summarises.
//   params: ~config_dir, ~out_csv, ~seed, ~scenes, ~min_cubes (3), ~max_cubes (6),
//   ~min_separation (0.065 m), ~touching (0), ~towers (0), ~tower_cubes (5)
#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/ObjectPoses.h>
#include <vpp_msgs/PickPlaceAction.h>
#include <vpp_msgs/SpawnCubes.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <mutex>
#include <random>

#include "vpp_eval/bench_shard.h"
#include "vpp_eval/csv.h"
#include "vpp_eval/placement_judge.h"
#include "vpp_world/scene_spec.h"

namespace {

constexpr double kMovedM = 0.005, kTurnedRad = 3 * M_PI / 180;

std::vector<Eigen::Isometry3d> posesOf(const vpp_msgs::ObjectPoses& m) {
  std::vector<Eigen::Isometry3d> out;
  for (const auto& p : m.poses) {
    Eigen::Isometry3d t;
    tf2::fromMsg(p, t);
    out.push_back(t);
  }
  return out;
}

// Cubes other than the one that moved most, moved by more than 5 mm or 3 deg.
int disturbed(const std::vector<Eigen::Isometry3d>& before, const std::vector<Eigen::Isometry3d>& after) {
  if (before.size() != after.size() || before.empty()) return 0;
  std::vector<bool> moved(before.size());
  double most = -1;
  size_t carried = 0;
  for (size_t i = 0; i < before.size(); ++i) {
    const double d = (after[i].translation() - before[i].translation()).norm();
    const double turn = Eigen::AngleAxisd(before[i].linear().transpose() * after[i].linear()).angle();
    moved[i] = d > kMovedM || turn > kTurnedRad;
    if (d > most) most = d, carried = i;
  }
  int n = 0;
  for (size_t i = 0; i < before.size(); ++i) n += i != carried && moved[i];
  return n;
}

// n cubes in the spawn region, one or two pairs of them face to face (a pair shares its yaw
// and stands one edge and 0.5 mm apart), every other two cubes at least 7.5 cm apart (more
// than the 7.1 cm across a cube's corners: no overlap at any yaw); random resting faces.
std::vector<geometry_msgs::Pose> touchingScene(std::mt19937* rng, int n, const vpp_world::SpawnRegion& region,
                                               double edge) {
  std::uniform_real_distribution<double> ux(region.x_min, region.x_max), uy(region.y_min, region.y_max),
      uyaw(-M_PI, M_PI);
  const int pairs = n >= 4 && std::bernoulli_distribution(0.5)(*rng) ? 2 : 1;
  const Eigen::Matrix3d faces[] = {Eigen::Matrix3d::Identity(),
                                   Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                                   Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                                   Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                                   Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix(),
                                   Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix()};
  auto inRegion = [&](const Eigen::Vector2d& p) {
    return p.x() >= region.x_min && p.x() <= region.x_max && p.y() >= region.y_min && p.y() <= region.y_max;
  };
  for (int attempt = 0; attempt < 10000; ++attempt) {
    std::vector<std::vector<Eigen::Vector2d>> units;
    std::vector<double> yaws;
    bool ok = true;
    for (int u = 0; u < n - pairs && ok; ++u) {
      const double yaw = uyaw(*rng);
      std::vector<Eigen::Vector2d> unit{{ux(*rng), uy(*rng)}};
      if (u < pairs) {
        const double dir = yaw + M_PI / 2 * std::uniform_int_distribution<int>(0, 3)(*rng);
        unit.push_back(unit[0] + (edge + 0.0005) * Eigen::Vector2d(std::cos(dir), std::sin(dir)));
        ok = inRegion(unit[1]);
      }
      for (const auto& other : units)
        for (const auto& a : other)
          for (const auto& b : unit) ok = ok && (a - b).norm() >= 0.075;
      units.push_back(unit);
      yaws.push_back(yaw);
    }
    if (!ok) continue;
    std::vector<geometry_msgs::Pose> out;
    for (size_t u = 0; u < units.size(); ++u) {
      for (const auto& c : units[u]) {
        geometry_msgs::Pose p;
        p.position = tf2::toMsg(Eigen::Vector3d(c.x(), c.y(), region.z));
        const Eigen::Matrix3d r = Eigen::AngleAxisd(yaws[u], Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                                  faces[std::uniform_int_distribution<int>(0, 5)(*rng)];
        p.orientation = tf2::toMsg(Eigen::Quaterniond(r));
        out.push_back(p);
      }
    }
    return out;
  }
  return {};
}

// The tower ground truth shows on `foot` (x, y; the table's height): the cube resting there,
// then each cube resting on the last (its centre one edge higher, within 5 mm, and within
// half an edge of it in x and y). `offsets`: each level's x-y distance from the one below.
int towerLevels(const std::vector<Eigen::Isometry3d>& cubes, const Eigen::Vector3d& foot, double edge,
                std::vector<double>* offsets) {
  Eigen::Vector3d below = foot - Eigen::Vector3d(0, 0, edge);
  int levels = 0;
  for (;;) {
    const Eigen::Isometry3d* next = nullptr;
    for (const auto& c : cubes) {
      const Eigen::Vector3d d = c.translation() - below;
      if (std::abs(d.z() - edge) < 0.005 && d.head<2>().norm() < 0.5 * edge) next = &c;
    }
    if (!next) return levels;
    if (levels > 0) offsets->push_back((next->translation() - below).head<2>().norm());
    below = next->translation();
    ++levels;
  }
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "bench_clutter");
  ros::NodeHandle nh, pnh("~");
  std::string config_dir, out_csv;
  int seed = 1, scenes = 0, min_cubes = 3, max_cubes = 6, towers = 0, tower_cubes = 5, touching = 0;
  double min_separation = 0.065;
  pnh.param("towers", towers, 0);
  pnh.param("touching", touching, 0);
  pnh.param("tower_cubes", tower_cubes, 5);
  pnh.param("min_cubes", min_cubes, 3);
  pnh.param("max_cubes", max_cubes, 6);
  pnh.param("min_separation", min_separation, 0.065);
  if (!pnh.getParam("config_dir", config_dir) || !pnh.getParam("out_csv", out_csv) ||
      !pnh.getParam("seed", seed) || !pnh.getParam("scenes", scenes) || scenes < 0 || min_cubes < 1 ||
      max_cubes < min_cubes || !(min_separation > 0) || towers < 0 || tower_cubes < 1 || touching < 0) {
    ROS_FATAL(
        "bench_clutter: set ~config_dir, ~out_csv, ~seed, ~scenes >= 0, 1 <= ~min_cubes <= ~max_cubes, "
        "~min_separation > 0, ~touching >= 0, ~towers >= 0, ~tower_cubes >= 1");
    return 1;
  }
  const auto scene = vpp_world::loadSceneSpec(config_dir + "/scene.yaml");
  const auto cube = vpp_world::loadCubeSpec(config_dir + "/cube.yaml");
  if (std::max(max_cubes, towers > 0 ? tower_cubes : 0) > scene.cube_pool) {
    ROS_FATAL("bench_clutter: ~max_cubes %d or ~tower_cubes %d is more than the pool's %d cubes", max_cubes,
              tower_cubes, scene.cube_pool);
    return 1;
  }
  std::mutex mutex;
  vpp_msgs::ObjectPoses::ConstPtr truth;
  std::vector<std::vector<Eigen::Isometry3d>> rounds;  // ground truth at each "observe"
  auto truth_sub = nh.subscribe<vpp_msgs::ObjectPoses>("ground_truth/cubes", 5, [&](const auto& m) {
    std::lock_guard<std::mutex> l(mutex);
    truth = m;
  });
  ros::AsyncSpinner spinner(2);
  spinner.start();
  actionlib::SimpleActionClient<vpp_msgs::PickPlaceAction> task("pick_place", false);
  if (!vpp_eval::awaitCell(task, "bench_clutter")) return 1;
  auto latestTruth = [&]() {
    std::lock_guard<std::mutex> l(mutex);
    return truth ? posesOf(*truth) : std::vector<Eigen::Isometry3d>{};
  };
  vpp_eval::CsvTable csv(out_csv, {"scene", "seed", "cubes", "region", "task_success", "claimed", "placed",
                                   "false_successes", "disturbed", "cycle_s", "wall_s", "max_level_offset_mm",
                                   "touching", "message", "error_code"});
  for (int s = 0; s < scenes + touching + towers && ros::ok(); ++s) {
    std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(s)};
    std::mt19937 rng(seq);
    const bool tower = s >= scenes + touching, touch = !tower && s >= scenes;
    const int n = tower ? tower_cubes : std::uniform_int_distribution<int>(min_cubes, max_cubes)(rng);
    const bool shelf = !tower && n <= 3 && std::bernoulli_distribution(0.5)(rng);
    vpp_msgs::PickPlaceGoal goal;
    goal.all_cubes = !tower;
    goal.stack = tower;
    goal.use_target = true;
    // The row's cubes face along it, within 10 deg, the dot any way: turned 45 deg a cube is
    // 70.7 mm long along a row 70 mm apart (the task refuses that).
    goal.yaw = M_PI / 2 * std::uniform_int_distribution<int>(0, 3)(rng) +
               std::uniform_real_distribution<double>(-10, 10)(rng) * M_PI / 180;
    // Rows 7 cm apart (as the all_cubes rostest): three from the shelf's place along -y (a
    // fourth would meet the shelf's side), six along the table's left edge, x 0.385 to 0.735
    // (the grasps from the spawn region reach a top-down put-down at y = 0.225 up to x = 0.745).
    // A tower stands at the row's second slot.
    const Eigen::Vector3d first = shelf   ? scene.places.at("shelf")
                                  : tower ? Eigen::Vector3d(0.40, 0.225, 0.175)
                                          : Eigen::Vector3d(0.385, 0.225, 0.175);
    const Eigen::Vector3d step = shelf ? Eigen::Vector3d(0, -0.07, 0) : Eigen::Vector3d(0.07, 0, 0);
    goal.target = tf2::toMsg(first);
    tf2::toMsg(step, goal.row_step);
    vpp_msgs::SpawnCubes spawn;
    spawn.request.count = n;
    spawn.request.region = "table";
    spawn.request.rng_seed = rng();
    spawn.request.random_face = true;
    spawn.request.min_separation = min_separation;
    if (touch) {
      spawn.request.poses = touchingScene(&rng, n, scene.spawn_regions.at("table"), cube.edge);
      if (spawn.request.poses.empty()) {
        ROS_ERROR("bench_clutter: scene %d: no touching layout of %d cubes found", s, n);
        continue;
      }
    }
    const auto wall0 = std::chrono::steady_clock::now();
    if (!ros::service::call("sim/spawn_cubes", spawn) || !spawn.response.success) {
      ROS_ERROR("bench_clutter: scene %d: spawn failed: %s", s, spawn.response.message.c_str());
      continue;
    }
    ros::Duration(0.5).sleep();
    {
      std::lock_guard<std::mutex> l(mutex);
      truth.reset();
      rounds.clear();
    }
    while (latestTruth().size() != static_cast<size_t>(n) && ros::ok()) ros::Duration(0.05).sleep();
    int disturbed_total = 0;
    std::vector<Eigen::Isometry3d> last = latestTruth();
    task.sendGoal(goal, {}, {}, [&](const vpp_msgs::PickPlaceFeedbackConstPtr& f) {
      if (f->state != "observe") return;
      const auto now = latestTruth();
      std::lock_guard<std::mutex> l(mutex);
      rounds.push_back(now);
    });
    vpp_msgs::PickPlaceResult r;
    int error_code = -1;  // the result's; -1: none came
    if (task.waitForResult(ros::Duration(900))) {
      r = *task.getResult();
      error_code = r.error_code;
    } else {
      task.cancelGoal();
      r.message = "no result in 900 s";
    }
    ros::Duration(0.3).sleep();
    const auto end = latestTruth();
    {
      std::lock_guard<std::mutex> l(mutex);
      rounds.push_back(end);
      for (const auto& now : rounds) {
        disturbed_total += disturbed(last, now);
        last = now;
      }
    }
    int placed = 0, false_successes = 0;
    std::vector<double> offsets;
    if (tower) {
      // Cubes are carried on purpose; a tower lower than the task says is a false success.
      disturbed_total = 0;
      placed = towerLevels(end, first, cube.edge, &offsets);
      false_successes = std::max(0, r.cubes_placed - placed);
    }
    for (int k = 0; k < n && !tower; ++k) {
      const auto judged = vpp_eval::judgePlacement(end, cube, first + k * step, goal.yaw);
      const bool there = vpp_eval::placed(judged);
      placed += there;
      false_successes += k < r.cubes_placed && !there;
    }
    const double max_offset = offsets.empty() ? 0 : *std::max_element(offsets.begin(), offsets.end());
    const char* region = tower ? "tower" : shelf ? "shelf" : "table_row";
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    vpp_eval::CsvTable::Row row;
    row << s << spawn.request.rng_seed << n << region << int(r.success) << r.cubes_placed << placed
        << false_successes << disturbed_total << r.total_time << wall << max_offset * 1e3 << int(touch)
        << vpp_eval::csvQuoted(r.message) << error_code;
    csv.write(row);
    ROS_INFO(
        "bench_clutter: scene %d: %d cubes to the %s: %d placed (the task said %d), %d disturbed, %.1f s "
        "(%s)",
        s, n, region, placed, r.cubes_placed, disturbed_total, r.total_time, r.message.c_str());
  }
  return 0;
}
