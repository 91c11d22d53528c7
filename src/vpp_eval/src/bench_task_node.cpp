// bench_task: one cell's share of `make bench-task` (evaluation code: it reads ground
// truth, the task never does). For each of its trials it spawns one cube at a seeded
// random pose (position over the table's spawn region, yaw, resting face), asks the task
// to place it at a seeded random target (region and yaw), judges the result from ground
// truth and appends a CSV row. scripts/bench_task.py runs several cells and merges.
//   params: ~config_dir, ~out_csv, ~seed, ~first, ~stride, ~count (trials first,
//   first + stride, ...), ~regions (comma separated; default table_spot,bowl,shelf),
//   ~tagged (0: one marked cube a trial; N > 0: a marked cube and N tagged cubes, the goal
//   naming one tagged cube by a random one of its tags, judged on that cube), ~free_place
//   (with tagged cubes: redraw a scene with a cube within 8 cm of the target; default true),
//   ~parts (comma separated kinds of config/parts.yaml, or "all": a trial is one part alone, of
//   kind trial mod their number, on a random resting face, named by the goal's `object` and
//   judged by vpp_eval::judgePartPlacement; empty: cubes)
#include <actionlib/client/simple_action_client.h>
#include <control_msgs/FollowJointTrajectoryActionGoal.h>
#include <control_msgs/GripperCommandActionResult.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/ObjectPoses.h>
#include <vpp_msgs/PickPlaceAction.h>
#include <vpp_msgs/SpawnCubes.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <mutex>
#include <random>
#include <sstream>

#include "vpp_eval/bench_shard.h"
#include "vpp_eval/csv.h"
#include "vpp_eval/ground_truth.h"
#include "vpp_eval/part_placement.h"
#include "vpp_eval/placement_judge.h"
#include "vpp_eval/scene_watch.h"
#include "vpp_motion/motion_node_params.h"
#include "vpp_motion/time_parameterization.h"
#include "vpp_world/camera_model.h"
#include "vpp_world/gripper_rating.h"
#include "vpp_world/part_model.h"
#include "vpp_world/scene_spec.h"
#include "vpp_world/tag_model.h"

namespace {

// The physical bound of one trial's cycle (s): every trajectory the arm was sent traversed
// as fast as we know how from rest to rest along its own path (the motion node's
// acceleration, the URDF's velocities), every gripper move at the gripper's top speed, and one camera frame
// per look (three a pick attempt and the final look) and per servo iteration. Planning
// counts zero. The servo's own short trajectories are its frames' share.
class CycleBound {
 public:
  CycleBound(ros::NodeHandle& nh, const vpp_motion::TimingLimits& limits, double gripper_speed,
             double frame_s)
      : limits_(limits), gripper_speed_(gripper_speed), frame_s_(frame_s) {
    arm_sub_ = nh.subscribe("arm_controller/follow_joint_trajectory/goal", 50, &CycleBound::onArm, this);
    gripper_sub_ = nh.subscribe("gripper_controller/gripper_cmd/result", 50, &CycleBound::onGripper, this);
  }

  void start() {
    std::lock_guard<std::mutex> l(mutex_);
    arm_s_ = gripper_s_ = 0;
  }

  struct Parts {
    double arm = 0, gripper = 0, camera = 0;
    double total() const { return arm + gripper + camera; }
  };
  Parts finish(int pick_attempts, int servo_iterations) {
    std::lock_guard<std::mutex> l(mutex_);
    return {arm_s_, gripper_s_, frame_s_ * (3 * std::max(pick_attempts, 1) + 1 + servo_iterations)};
  }

 private:
  void onArm(const control_msgs::FollowJointTrajectoryActionGoal::ConstPtr& g) {
    const auto& pts = g->goal.trajectory.points;
    if (pts.size() < 2) return;  // a servo step
    std::vector<vpp_motion::ArmVector> path;
    std::vector<vpp_motion::TimedPoint> played;
    for (const auto& p : pts) {
      if (p.positions.size() != vpp_motion::ArmVector().size()) return;
      vpp_motion::TimedPoint tp;
      std::copy(p.positions.begin(), p.positions.end(), tp.q.begin());
      if (p.velocities.size() == tp.qd.size())
        std::copy(p.velocities.begin(), p.velocities.end(), tp.qd.begin());
      tp.t = p.time_from_start.toSec();
      path.push_back(tp.q);
      played.push_back(tp);
    }
    // The path-speed profile's time, or the trajectory as played scaled in time until a limit
    // binds, whichever is quicker: the profile slows for every turn of the path, and a
    // blended corner is passed faster than it would.
    double t = vpp_motion::timeOptimalDuration(path, limits_);
    if (pts.back().velocities.size() == played.back().qd.size()) {
      const auto c = vpp_motion::checkTiming(played, limits_);
      const double scale = std::max(c.velocity_ratio, std::sqrt(c.acceleration_ratio));
      if (scale > 0) t = std::min(t, played.back().t * scale);
    }
    std::lock_guard<std::mutex> l(mutex_);
    arm_s_ += t;
  }

  void onGripper(const control_msgs::GripperCommandActionResult::ConstPtr& r) {
    std::lock_guard<std::mutex> l(mutex_);
    const double width = r->result.position;
    if (width_ >= 0) gripper_s_ += std::abs(width - width_) / gripper_speed_;
    width_ = width;
  }

  vpp_motion::TimingLimits limits_;
  double gripper_speed_, frame_s_;
  ros::Subscriber arm_sub_, gripper_sub_;
  std::mutex mutex_;
  double arm_s_ = 0, gripper_s_ = 0, width_ = -1;
};

// The motion node's acceleration: its parameter if set, else its declared default.
double motionAcceleration() {
  for (const auto& p : vpp_motion::motionNodeParams())
    if (p.name == "acceleration") {
      double a = p.number_default;
      ros::param::get("vpp_motion/acceleration", a);
      return a;
    }
  throw std::logic_error("motionNodeParams declares no acceleration");
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "bench_task");
  ros::NodeHandle nh, pnh("~");
  int tagged = 0, boxes = 0;
  pnh.param("tagged", tagged, 0);
  pnh.param("boxes", boxes, 0);
  bool free_place = true;
  pnh.param("free_place", free_place, true);
  vpp_eval::ShardParams shard;
  if (!vpp_eval::readShardParams(pnh, "bench_task", &shard)) return 1;
  const std::string& config_dir = shard.config_dir;
  const int seed = shard.seed, first = shard.first, stride = shard.stride, count = shard.count;
  const auto scene = vpp_world::loadSceneSpec(config_dir + "/scene.yaml");
  const auto cube = vpp_world::loadCubeSpec(config_dir + "/cube.yaml");
  const auto tags = vpp_world::loadTagSpec(config_dir + "/tags.yaml");
  if (tagged < 0 || tagged > tags.cube_count) {
    ROS_FATAL("bench_task: ~tagged must be within 0..%d (config/tags.yaml's tagged cubes)", tags.cube_count);
    return 1;
  }
  if (boxes < 0 || boxes > tags.box_count) {
    ROS_FATAL("bench_task: ~boxes must be within 0..%d (config/tags.yaml's tagged boxes)", tags.box_count);
    return 1;
  }
  std::vector<std::string> regions;
  if (!vpp_eval::readRegions(pnh, scene, "bench_task", &regions)) return 1;
  const auto part_catalogue = vpp_world::loadPartCatalogue(config_dir + "/parts.yaml");
  std::string part_list;
  pnh.param<std::string>("parts", part_list, "");
  std::vector<std::string> kinds = vpp_eval::splitCommas(part_list);
  if (part_list == "all") {
    kinds.clear();
    for (const auto& p : part_catalogue.parts) kinds.push_back(p.name);
  }
  for (const auto& k : kinds)
    if (!part_catalogue.find(k)) {
      ROS_FATAL("bench_task: ~parts: no part '%s' in config/parts.yaml", k.c_str());
      return 1;
    }
  if (!kinds.empty() && tagged + boxes > 0) {
    ROS_FATAL("bench_task: ~parts is not with ~tagged or ~boxes");
    return 1;
  }
  actionlib::SimpleActionClient<vpp_msgs::PickPlaceAction> task("pick_place", true);
  if (!vpp_eval::awaitCell(task, "bench_task")) return 1;
  std::string urdf;
  if (!ros::param::get("robot_description", urdf)) {
    ROS_FATAL("bench_task: no robot_description (the cycle's bound needs the URDF's velocity limits)");
    return 1;
  }
  const vpp_motion::Kinematics kin(urdf, "tool");
  CycleBound bound(nh, vpp_motion::timingLimits(kin, motionAcceleration()), vpp_world::kGripperMaxSpeed,
                   1.0 / vpp_world::loadCameraSpec(config_dir + "/camera.yaml").rate_hz);
  vpp_eval::SceneContacts contacts(nh);
  ros::AsyncSpinner spinner(1);
  spinner.start();
  vpp_eval::CsvTable csv(shard.out_csv, {"trial",
                                         "seed",
                                         "region",
                                         "yaw",
                                         "cube_x",
                                         "cube_y",
                                         "cube_yaw",
                                         "top_face",
                                         "task_success",
                                         "success",
                                         "false_success",
                                         "place_err_mm",
                                         "yaw_err_deg",
                                         "cycle_s",
                                         "perception_s",
                                         "planning_s",
                                         "execution_s",
                                         "manipulation_s",
                                         "servoing_s",
                                         "ibvs_iterations",
                                         "ibvs_final_rms_px",
                                         "pick_attempts",
                                         "verified_err_mm",
                                         "wall_s",
                                         "tag_id",
                                         "redraws",
                                         "object",
                                         "bound_s",
                                         "bound_arm_s",
                                         "bound_gripper_s",
                                         "bound_camera_s",
                                         "contacts",
                                         "contact",
                                         "message",
                                         "error_code"});
  for (int j = 0; j < count && ros::ok(); ++j) {
    const int trial = first + j * stride;
    std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(trial)};
    std::mt19937 rng(seq);
    const std::string region = regions[std::uniform_int_distribution<size_t>(0, regions.size() - 1)(rng)];
    const double yaw = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    const vpp_world::PartSpec* part =
        kinds.empty() ? nullptr : part_catalogue.find(kinds[trial % kinds.size()]);
    vpp_msgs::SpawnCubes spawn;
    spawn.request.count = 1 + tagged + boxes;
    if (part) spawn.request.parts = {part->name};
    spawn.request.tagged = tagged;
    spawn.request.boxes = boxes;
    spawn.request.region = "table";
    spawn.request.rng_seed = rng();
    spawn.request.random_face = true;
    // The object the goal names: one of the tagged cubes and boxes (tags' numbering), by one
    // of its six tags.
    const int pick = tagged + boxes > 0 ? std::uniform_int_distribution<int>(0, tagged + boxes - 1)(rng) : -1;
    const int named = pick < tagged ? pick : tags.cube_count + pick - tagged;
    const int tag_id =
        named >= 0 ? tags.tagId(named, static_cast<vpp_world::CubeFace>(std::uniform_int_distribution<int>(
                                           0, vpp_world::kNumFaces - 1)(rng)))
                   : -1;
    const std::string body =
        part ? part->name + "_0" : "cube_" + std::to_string(named >= 0 ? scene.cube_pool + named : 0);
    const auto wall0 = std::chrono::steady_clock::now();
    // With neighbours, the place is kept free: a scene with another cube within the spawn's
    // 8 cm separation of the target (table_spot is 3.5 cm past the spawn region's edge) is
    // drawn again, up to 20 times; the redraws go into the CSV.
    int redraws = 0;
    bool spawned_ok = false;
    for (;; ++redraws) {
      spawned_ok = ros::service::call("sim/spawn_cubes", spawn) && spawn.response.success &&
                   static_cast<int>(spawn.response.poses.size()) == 1 + tagged + boxes;
      if (!spawned_ok || !free_place || redraws >= 20) break;
      bool taken = false;
      for (size_t i = 0; i < spawn.response.names.size(); ++i) {
        if (spawn.response.names[i] == body) continue;
        const auto& p = spawn.response.poses[i].position;
        taken =
            taken || std::hypot(p.x - scene.places.at(region).x(), p.y - scene.places.at(region).y()) < 0.08;
      }
      if (!taken) break;
      spawn.request.rng_seed = rng();
    }
    if (!spawned_ok) {
      ROS_ERROR("bench_task: trial %d: spawn failed: %s", trial, spawn.response.message.c_str());
      continue;
    }
    ros::Duration(0.5).sleep();  // let it settle (it rests where put: test_simulator)
    Eigen::Isometry3d spawned = Eigen::Isometry3d::Identity();
    for (size_t i = 0; i < spawn.response.names.size(); ++i)
      if (spawn.response.names[i] == body) tf2::fromMsg(spawn.response.poses[i], spawned);
    const int top =
        (part ? vpp_eval::judgePartPlacement(*part, spawned, spawned, spawned.translation(), 0, cube.edge)
         : named >= 0 ? vpp_eval::judgeTaggedPlacement({spawned}, tags, spawned.translation(), 0, named)
                      : vpp_eval::judgePlacement({spawned}, cube, spawned.translation(), 0))
            .top_face;
    const Eigen::Vector3d sx = spawned.linear().col(0);
    vpp_msgs::PickPlaceGoal goal;
    goal.region = region;
    goal.yaw = yaw;
    goal.use_tag = named >= 0;
    goal.tag_id = tag_id;
    if (part) goal.object = part->name;
    bound.start();
    uint64_t contacts_before = 0, contacts_after = 0;
    std::string contact;
    if (!contacts.read(ros::Time::now(), &contacts_before, &contact)) {
      ROS_FATAL("bench_task: no ground_truth/scene_contacts from the simulator");
      return 1;
    }
    int error_code = -1;  // the result's; -1: none came
    const vpp_msgs::PickPlaceResult r = vpp_eval::resultOf(task, goal, 300, &error_code);
    // With a named cube only it counts: another cube at the target is a failure.
    std::vector<std::string> names;
    std::vector<Eigen::Isometry3d> truth = vpp_eval::groundTruthCubes(300, &names);
    if (named >= 0 || part) {
      std::vector<Eigen::Isometry3d> only;
      for (size_t i = 0; i < truth.size(); ++i)
        if (names[i] == body) only.push_back(truth[i]);
      truth = only;
    }
    const auto judged =
        part         ? vpp_eval::judgePartPlacement(*part, spawned, truth.empty() ? spawned : truth[0],
                                                    scene.places.at(region), yaw, cube.edge)
        : named >= 0 ? vpp_eval::judgeTaggedPlacement(truth, tags, scene.places.at(region), yaw, named)
                     : vpp_eval::judgePlacement(truth, cube, scene.places.at(region), yaw);
    if (!contacts.read(ros::Time::now(), &contacts_after, &contact)) {
      ROS_FATAL("bench_task: no ground_truth/scene_contacts from the simulator");
      return 1;
    }
    const uint64_t touched = contacts_after - contacts_before;
    if (touched == 0) contact.clear();
    // A contact of the robot with the scene fails the trial, whatever else happened.
    const bool placed = vpp_eval::placed(judged) && touched == 0;
    const CycleBound::Parts b = bound.finish(r.pick_attempts, r.ibvs_iterations);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    vpp_eval::CsvTable::Row row;
    row << trial << spawn.request.rng_seed << region << yaw << spawned.translation().x()
        << spawned.translation().y() << std::atan2(sx.y(), sx.x())
        << (part ? "face" + std::to_string(top) : vpp_world::faceName(static_cast<vpp_world::CubeFace>(top)))
        << r.success << (r.success && placed) << (r.success && !placed) << judged.err_m * 1e3
        << judged.yaw_err * 180 / M_PI << r.total_time;
    for (size_t p = 0; p < 5; ++p) row << (p < r.phase_time.size() ? r.phase_time[p] : 0.0);
    row << r.ibvs_iterations << r.ibvs_final_rms_px << r.pick_attempts
        << (r.verified_err >= 0 ? r.verified_err * 1e3 : -1.0) << wall << tag_id << redraws
        << (part                ? part->name
            : named < 0         ? std::string("marked")
            : tags.isBox(named) ? std::string("box")
                                : std::string("tagged_cube"))
        << b.total() << b.arm << b.gripper << b.camera << touched << vpp_eval::csvQuoted(contact)
        << vpp_eval::csvQuoted(r.message) << error_code;
    csv.write(row);
    ROS_INFO("bench_task: trial %d (%s, yaw %.2f): %s, %.1f mm, %.2f deg, %.1f s (%s)", trial, region.c_str(),
             yaw, r.success && placed ? "placed" : "FAILED", judged.err_m * 1e3, judged.yaw_err * 180 / M_PI,
             r.total_time, r.message.c_str());
  }
  return 0;
}
