// bench_mixed: one cell's share of `make bench-mixed` (evaluation code: it reads ground truth,
// the task never does). Each scene spawns 3 to 6 objects on the table: one unknown object
// (config/parts.yaml's unknown_objects, which perception and the task never read) and, for
// the rest, parts without markers, marked cubes and tagged boxes drawn at random (at least one
// part). Then one goal per object but the unknown one, in a random order, each to the next
// slot: a row of three along the table's left edge 15 cm apart (y 0.26), the shelf, then a slot on
// the right (y -0.26). After each goal
// ground truth tells what it moved: the object that moved most was carried (placed if of the kind the goal
// named and where it asked), any other that moved more than 5 mm or 3 deg was disturbed, and the unknown
// object moving at all (over those) is an unknown object picked or pushed; at the scene's end each object
// placed is judged again where it is (a later goal may have taken it again). A CSV row per goal;
// scripts/bench_mixed.py runs cells and summarises.
//   params: ~config_dir, ~out_csv, ~seed, ~first, ~stride, ~count (scenes first,
//   first + stride, ...), ~min_objects (3), ~max_objects (6)
#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/PickPlaceAction.h>
#include <vpp_msgs/SpawnCubes.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <random>

#include "vpp_eval/bench_shard.h"
#include "vpp_eval/csv.h"
#include "vpp_eval/ground_truth.h"
#include "vpp_eval/part_placement.h"
#include "vpp_eval/placement_judge.h"
#include "vpp_eval/scene_watch.h"
#include "vpp_world/tag_model.h"

namespace {

constexpr double kMovedM = 0.005, kTurnedRad = 3 * M_PI / 180;
constexpr int kMaxMarked = 2;

enum class Kind { kPart, kMarked, kBox };
const char* kindName(Kind k) { return k == Kind::kPart ? "part" : k == Kind::kMarked ? "marked" : "box"; }

struct SceneObject {
  Kind kind = Kind::kPart;
  std::string body;                           // the simulator's body
  const vpp_world::PartSpec* part = nullptr;  // a part's kind
  int tagged_object = -1;                     // a box's (vpp_world::TagSpec's numbering)
};

using Poses = std::map<std::string, Eigen::Isometry3d>;

Poses truthByBody() {
  std::vector<std::string> names;
  const auto poses = vpp_eval::groundTruthCubes(300, &names);
  Poses out;
  for (size_t i = 0; i < poses.size(); ++i) out[names[i]] = poses[i];
  return out;
}

bool moved(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm() > kMovedM ||
         Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle() > kTurnedRad;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "bench_mixed");
  ros::NodeHandle nh, pnh("~");
  vpp_eval::ShardParams shard;
  if (!vpp_eval::readShardParams(pnh, "bench_mixed", &shard)) return 1;
  int min_objects = 3, max_objects = 6;
  pnh.param("min_objects", min_objects, 3);
  pnh.param("max_objects", max_objects, 6);
  const auto scene = vpp_world::loadSceneSpec(shard.config_dir + "/scene.yaml");
  const auto cube = vpp_world::loadCubeSpec(shard.config_dir + "/cube.yaml");
  const auto tags = vpp_world::loadTagSpec(shard.config_dir + "/tags.yaml");
  const auto catalogue = vpp_world::loadPartCatalogue(shard.config_dir + "/parts.yaml");
  // Five slots: one object is the unknown one.
  if (min_objects < 2 || max_objects < min_objects || max_objects > 6) {
    ROS_FATAL("bench_mixed: need 2 <= ~min_objects <= ~max_objects <= 6");
    return 1;
  }
  if (catalogue.unknown_objects.empty() || catalogue.parts.empty() || catalogue.pool_copies < 1) {
    ROS_FATAL("bench_mixed: config/parts.yaml needs parts, unknown_objects and pool_copies >= 1");
    return 1;
  }
  struct Slot {
    Eigen::Vector3d target;
    bool shelf;
  };
  std::vector<Slot> slots;
  // x from 0.43: a part 8 cm long put down nearer the table's edge (x 0.35) would overhang it;
  // 15 cm apart: at 10 cm the gripper's body met a tee put down in the slot before (seed 11).
  // y 0.26: a drop zone clear of the spawn region (|y| <= 0.145), as a cell keeps its own: the
  // farthest reach of a part from its grasp (56 mm, the tee's) and 5 mm stay clear of an object
  // spawned at its edge (the wedge reaches 43 mm). Nearer, the task refuses goals as
  // PLACE_OCCUPIED when the scene puts an object in the way.
  for (int k = 0; k < 3; ++k) slots.push_back({Eigen::Vector3d(0.43 + 0.15 * k, 0.26, 0.175), false});
  slots.push_back({scene.places.at("shelf"), true});
  slots.push_back({Eigen::Vector3d(0.50, -0.26, 0.175), false});  // the same drop zone, mirrored

  actionlib::SimpleActionClient<vpp_msgs::PickPlaceAction> task("pick_place", true);
  if (!vpp_eval::awaitCell(task, "bench_mixed")) return 1;
  vpp_eval::SceneContacts contacts(nh);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  vpp_eval::CsvTable csv(
      shard.out_csv,
      {"goal",       "scene",         "seed",      "objects",          "step",        "kind",
       "object",     "body",          "target_x",  "target_y",         "yaw",         "task_success",
       "carried",    "right_object",  "placed",    "place_err_mm",     "yaw_err_deg", "false_success",
       "wrong_pick", "unknown_moved", "disturbed", "disturbed_bodies", "contacts",    "contact",
       "cycle_s",    "wall_s",        "message",   "error_code",       "still_placed"});
  for (int j = 0; j < shard.count && ros::ok(); ++j) {
    const int s = shard.first + j * shard.stride;
    std::seed_seq seq{static_cast<uint32_t>(shard.seed), static_cast<uint32_t>(s)};
    std::mt19937 rng(seq);
    const int n = std::uniform_int_distribution<int>(min_objects, max_objects)(rng);
    // The named objects' kinds: the first a part, the others drawn (parts twice as often).
    int marked = 0, boxes = 0;
    std::vector<const vpp_world::PartSpec*> parts;
    std::map<std::string, int> copies;
    for (int k = 0; k < n - 1; ++k) {
      const int draw = k == 0 ? 0 : std::uniform_int_distribution<int>(0, 3)(rng);
      if (draw == 2 && marked < std::min(kMaxMarked, scene.cube_pool)) {
        ++marked;
      } else if (draw == 3 && boxes < tags.box_count) {
        ++boxes;
      } else {
        const vpp_world::PartSpec* p = nullptr;
        while (!p || copies[p->name] >= catalogue.pool_copies)
          p = &catalogue.parts[std::uniform_int_distribution<size_t>(0, catalogue.parts.size() - 1)(rng)];
        ++copies[p->name];
        parts.push_back(p);
      }
    }
    const vpp_world::PartSpec& unknown = catalogue.unknown_objects[std::uniform_int_distribution<size_t>(
        0, catalogue.unknown_objects.size() - 1)(rng)];
    vpp_msgs::SpawnCubes spawn;
    spawn.request.count = n;
    spawn.request.region = "table";
    spawn.request.rng_seed = rng();
    spawn.request.random_face = true;
    spawn.request.boxes = boxes;
    for (const auto* p : parts) spawn.request.parts.push_back(p->name);
    spawn.request.parts.push_back(unknown.name);
    const auto scene_wall0 = std::chrono::steady_clock::now();
    if (!ros::service::call("sim/spawn_cubes", spawn) || !spawn.response.success ||
        static_cast<int>(spawn.response.names.size()) != n) {
      ROS_ERROR("bench_mixed: scene %d: spawn failed: %s", s, spawn.response.message.c_str());
      continue;
    }
    // The spawn's order: marked cubes, boxes, then the parts and the unknown object, each
    // kind's bodies <kind>_<copy>, taken here in turn.
    std::vector<SceneObject> named;
    std::map<std::string, int> taken;
    const auto bodyOf = [&](const std::string& kind) { return kind + "_" + std::to_string(taken[kind]++); };
    for (int k = 0; k < n - 1; ++k) {
      SceneObject o;
      if (k < marked) {
        o.kind = Kind::kMarked;
        o.body = spawn.response.names[k];
      } else if (k < marked + boxes) {
        o.kind = Kind::kBox;
        o.tagged_object = tags.cube_count + (k - marked);
        o.body = spawn.response.names[k];
      } else {
        o.part = parts[k - marked - boxes];
        o.body = bodyOf(o.part->name);
      }
      named.push_back(o);
    }
    const std::string unknown_body = bodyOf(unknown.name);
    std::shuffle(named.begin(), named.end(), rng);
    ros::Duration(0.5).sleep();  // settled
    Poses spawned = truthByBody();
    while (spawned.size() != static_cast<size_t>(n) && ros::ok()) spawned = truthByBody();
    Poses before = spawned;
    // What ground truth says of object `o` carried as `body` to `target` at `yaw`, in `poses`.
    const auto judge = [&](const SceneObject& o, const std::string& body, const Poses& poses,
                           const Eigen::Vector3d& target, double yaw) {
      const Eigen::Isometry3d& now = poses.at(body);
      return o.kind == Kind::kPart
                 ? vpp_eval::judgePartPlacement(*o.part, spawned.at(body), now, target, yaw, cube.edge)
             : o.kind == Kind::kBox
                 ? vpp_eval::judgeTaggedPlacement({now}, tags, target, yaw, o.tagged_object)
                 : vpp_eval::judgePlacement({now}, cube, target, yaw);
    };
    struct Goal {
      SceneObject object;
      std::string carried;
      Eigen::Vector3d target;
      double yaw;
      bool placed;
      vpp_eval::CsvTable::Row row;  // but still_placed
    };
    std::vector<Goal> goals;
    for (size_t step = 0; step < named.size() && ros::ok(); ++step) {
      const SceneObject& o = named[step];
      const Eigen::Vector3d target = slots[step].target;
      const double yaw = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
      vpp_msgs::PickPlaceGoal goal;
      // The shelf by its region: the task comes to it through the region's approach.
      const bool shelf = slots[step].shelf;
      goal.region = shelf ? "shelf" : "";
      goal.use_target = !shelf;
      goal.target = tf2::toMsg(target);
      goal.yaw = yaw;
      if (o.kind == Kind::kPart) goal.object = o.part->name;
      if (o.kind == Kind::kBox) {
        goal.use_tag = true;
        goal.tag_id = tags.tagId(
            o.tagged_object, static_cast<vpp_world::CubeFace>(std::uniform_int_distribution<int>(0, 5)(rng)));
      }
      uint64_t contacts_before = 0, contacts_after = 0;
      std::string contact;
      if (!contacts.read(ros::Time::now(), &contacts_before, &contact)) {
        ROS_FATAL("bench_mixed: no ground_truth/scene_contacts from the simulator");
        return 1;
      }
      const auto wall0 = std::chrono::steady_clock::now();
      int error_code = -1;  // the result's; -1: none came
      const vpp_msgs::PickPlaceResult r = vpp_eval::resultOf(task, goal, 300, &error_code);
      ros::Duration(0.3).sleep();
      const Poses after = truthByBody();
      if (!contacts.read(ros::Time::now(), &contacts_after, &contact)) {
        ROS_FATAL("bench_mixed: no ground_truth/scene_contacts from the simulator");
        return 1;
      }
      const uint64_t touched = contacts_after - contacts_before;
      if (touched == 0) contact.clear();
      // The object carried: the one that moved most, if it moved at all.
      std::string carried;
      double most = kMovedM;
      for (const auto& [body, now] : after) {
        const auto was = before.find(body);
        if (was == before.end()) continue;
        const double d = (now.translation() - was->second.translation()).norm();
        if (d > most) most = d, carried = body;
      }
      bool right = false;
      if (!carried.empty()) {
        right =
            o.kind == Kind::kMarked
                ? carried.rfind("cube_", 0) == 0 && std::stoi(carried.substr(5)) < scene.cube_pool
                : carried == o.body || (o.kind == Kind::kPart && carried.rfind(o.part->name + "_", 0) == 0);
      }
      const vpp_eval::Placement judged =
          right ? judge(o, carried, after, target, yaw) : vpp_eval::Placement{};
      const bool placed = right && vpp_eval::placed(judged) && touched == 0;
      int disturbed = 0;
      bool unknown_moved = false;
      std::string disturbed_bodies;
      for (const auto& [body, now] : after) {
        const auto was = before.find(body);
        if (body == carried || was == before.end() || !moved(was->second, now)) continue;
        ++disturbed;
        disturbed_bodies += (disturbed_bodies.empty() ? "" : ";") + body;
        unknown_moved |= body == unknown_body;
      }
      unknown_moved |= carried == unknown_body;
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      vpp_eval::CsvTable::Row row;
      row << s * 10 + static_cast<int>(step) << s << spawn.request.rng_seed << n << step << kindName(o.kind)
          << (o.kind == Kind::kPart  ? o.part->name
              : o.kind == Kind::kBox ? "tag" + std::to_string(goal.tag_id)
                                     : std::string("marked"))
          << o.body << target.x() << target.y() << yaw << int(r.success) << carried << int(right)
          << int(placed) << (judged.err_m >= 0 ? judged.err_m * 1e3 : -1.0)
          << (judged.yaw_err >= 0 ? judged.yaw_err * 180 / M_PI : -1.0) << int(r.success && !placed)
          << int(!carried.empty() && !right) << int(unknown_moved) << disturbed << disturbed_bodies << touched
          << vpp_eval::csvQuoted(contact) << r.total_time << wall << vpp_eval::csvQuoted(r.message)
          << error_code;
      goals.push_back({o, carried, target, yaw, placed, row});
      ROS_INFO("bench_mixed: scene %d step %zu: %s %s: %s (carried '%s', %d disturbed) %s", s, step,
               kindName(o.kind), o.kind == Kind::kPart ? o.part->name.c_str() : o.body.c_str(),
               placed ? "placed" : "not placed", carried.c_str(), disturbed, r.message.c_str());
      before = after;
    }
    // Each object placed is judged again where the scene's last goal left it.
    const Poses end = truthByBody();
    int kept = 0;
    for (auto& g : goals) {
      const bool still = g.placed && end.count(g.carried) &&
                         vpp_eval::placed(judge(g.object, g.carried, end, g.target, g.yaw));
      kept += still;
      g.row << int(still);
      csv.write(g.row);
    }
    ROS_INFO("bench_mixed: scene %d: %d objects, %d of %zu placed at the end, %.0f s wall", s, n, kept,
             goals.size(),
             std::chrono::duration<double>(std::chrono::steady_clock::now() - scene_wall0).count());
  }
  return 0;
}
