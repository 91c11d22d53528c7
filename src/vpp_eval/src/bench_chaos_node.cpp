// bench_chaos: one cell's share of `make bench-chaos` (evaluation code: it reads ground
// truth and injects faults; the task never does). Each run spawns one cube at a seeded
// random pose, sends a pick-and-place goal to a seeded random place and, at a seeded random
// moment of it, injects one seeded random fault (faultKinds()). A goal reported failed, or
// lost with a killed task, is sent once more when the task is back. Judged from ground
// truth: placed, false successes, the cube lost (neither placed nor within 2 cm of where
// the task's latest result with a last_seen says it is), the cube off the table (neither
// placed nor resting within the table's reach), contacts with the scene, joints beyond
// their limits, and the wall time from the fault to the last report. A CSV row per run;
// scripts/bench_chaos.py runs several cells and summarises.
//   params: ~config_dir, ~out_csv, ~seed, ~first, ~stride, ~count (runs first, first +
//   stride, ...), ~regions (default table_spot,bowl,shelf), ~faults (comma separated kinds;
//   default every kind)
#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>
#include <signal.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <vpp_msgs/PickPlaceAction.h>
#include <vpp_msgs/SetCameraFaults.h>
#include <vpp_msgs/SpawnCubes.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>

#include "vpp_eval/bench_shard.h"
#include "vpp_eval/csv.h"
#include "vpp_eval/ground_truth.h"
#include "vpp_eval/node_pid.h"
#include "vpp_eval/placement_judge.h"
#include "vpp_eval/scene_watch.h"
#include "vpp_world/robot_limits.h"
#include "vpp_world/scene_spec.h"

namespace {

using TaskClient = actionlib::SimpleActionClient<vpp_msgs::PickPlaceAction>;

const std::vector<std::string>& faultKinds() {
  static const std::vector<std::string> kinds = {
      "kill_perception", "kill_motion", "kill_task",    "stop_perception", "stop_motion", "stop_task",
      "pause_clock",     "drop_frames", "delay_frames", "black_frames",    "knock_cube"};
  return kinds;
}

std::string nodeOf(const std::string& kind) {
  const std::string part = kind.substr(kind.find('_') + 1);
  return "/vpp_" + part;
}

bool callBool(const std::string& service, bool on, std::string* why) {
  std_srvs::SetBool s;
  s.request.data = on;
  const bool ok = ros::service::call(service, s) && s.response.success;
  if (!ok) *why = service + ": " + s.response.message;
  return ok;
}

bool setCameraFaults(double drop, double delay, uint32_t seed, std::string* why) {
  vpp_msgs::SetCameraFaults f;
  f.request.drop_fraction = drop, f.request.delay = delay, f.request.rng_seed = seed;
  const bool ok = ros::service::call("sim/set_camera_faults", f) && f.response.success;
  if (!ok) *why = "sim/set_camera_faults: " + f.response.message;
  return ok;
}

// One fault: started at a moment of the goal, ended `duration` s of wall time later
// (kills and the knock end at once).
class Fault {
 public:
  Fault(std::string kind, double duration, uint32_t seed)
      : kind_(std::move(kind)), duration_(duration), seed_(seed) {}
  const std::string& kind() const { return kind_; }

  // Injects it; false (why in `error`) when it could not be.
  bool start() {
    error_.clear(), note_.clear();
    const std::string prefix = kind_.substr(0, kind_.find('_'));
    end_ = ros::WallTime::now() + ros::WallDuration(duration_);
    if (prefix == "kill" || prefix == "stop") {
      pid_ = vpp_eval::nodePid(nodeOf(kind_));
      if (pid_ <= 0) return fail("no pid for " + nodeOf(kind_));
      if (kill(pid_, prefix == "kill" ? SIGKILL : SIGSTOP) != 0) return fail("kill failed");
      running_ = prefix == "stop";
    } else if (kind_ == "pause_clock") {
      running_ = callBool("sim/pause", true, &error_);
    } else if (kind_ == "drop_frames") {
      running_ = setCameraFaults(1.0, 0, seed_, &error_);
    } else if (kind_ == "delay_frames") {
      running_ = setCameraFaults(0.2, 0.3, seed_, &error_);
    } else if (kind_ == "black_frames") {
      running_ = callBool("sim/cover_camera", true, &error_);
    } else if (kind_ == "knock_cube") {
      std_srvs::Trigger t;
      if (!ros::service::call("sim/drop_held_cube", t) || !t.response.success)
        return fail("sim/drop_held_cube: " + t.response.message);
      note_ = t.response.message;
    }
    return error_.empty();
  }
  // Ends it once its time is up (or now with `force`).
  void poll(bool force = false) {
    if (!running_ || (!force && ros::WallTime::now() < end_)) return;
    running_ = false;
    std::string why;
    if (kind_.rfind("stop_", 0) == 0) kill(pid_, SIGCONT);
    if (kind_ == "pause_clock") callBool("sim/pause", false, &why);
    if (kind_ == "drop_frames" || kind_ == "delay_frames") setCameraFaults(0, 0, 0, &why);
    if (kind_ == "black_frames") callBool("sim/cover_camera", false, &why);
    if (!why.empty()) ROS_ERROR("bench_chaos: ending %s: %s", kind_.c_str(), why.c_str());
  }
  bool running() const { return running_; }
  const std::string& error() const { return error_; }
  const std::string& note() const { return note_; }  // the simulator's account of a knock

 private:
  bool fail(const std::string& why) {
    error_ = why;
    return false;
  }
  std::string kind_;
  double duration_;
  uint32_t seed_;
  ros::WallTime end_;
  int pid_ = -1;
  bool running_ = false;
  std::string error_, note_;
};

// A goal's outcome as its client saw it.
struct Attempt {
  bool done = false, success = false;
  std::string state, message;
  int error_code = -1;                  // the result's (PickPlaceResult's constants); -1: none came
  std::optional<Eigen::Vector3d> seen;  // the result's last_seen
};

constexpr double kSaidWithin = 0.02;  // m: a cube this near where the task says it is is not lost

// Waits (wall time) for the task's action server and for it to have settled after a restart
// (no <node>_state/goal_active left by a process that died in a goal).
bool awaitTask(TaskClient& task, double wall_s) {
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(wall_s);
  while (ros::ok() && ros::WallTime::now() < give_up) {
    if (task.isServerConnected() && !ros::param::has("/vpp_task_state/goal_active")) return true;
    ros::WallDuration(0.1).sleep();
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "bench_chaos");
  ros::NodeHandle nh, pnh("~");
  std::string faults_param;
  pnh.param<std::string>("faults", faults_param, "");
  vpp_eval::ShardParams shard;
  if (!vpp_eval::readShardParams(pnh, "bench_chaos", &shard)) return 1;
  const std::string& config_dir = shard.config_dir;
  const int seed = shard.seed, first = shard.first, stride = shard.stride, count = shard.count;
  const auto scene = vpp_world::loadSceneSpec(config_dir + "/scene.yaml");
  const auto cube = vpp_world::loadCubeSpec(config_dir + "/cube.yaml");
  std::vector<std::string> regions;
  if (!vpp_eval::readRegions(pnh, scene, "bench_chaos", &regions)) return 1;
  const std::vector<std::string> kinds =
      faults_param.empty() ? faultKinds() : vpp_eval::splitCommas(faults_param);
  for (const auto& k : kinds)
    if (std::find(faultKinds().begin(), faultKinds().end(), k) == faultKinds().end()) {
      ROS_FATAL(
          "bench_chaos: no fault '%s' (~faults is a comma-separated list of the kinds in the node's header)",
          k.c_str());
      return 1;
    }
  std::string urdf;
  if (!ros::param::get("robot_description", urdf)) {
    ROS_FATAL("bench_chaos: no robot_description (the joint limits come from the URDF)");
    return 1;
  }
  TaskClient task("pick_place", true);
  if (!vpp_eval::awaitCell(task, "bench_chaos")) return 1;
  vpp_eval::SceneContacts contacts(nh);
  vpp_eval::JointLimitWatch limits(nh, vpp_world::loadJointLimits(urdf, vpp_world::armJointNames()));
  std::mutex feedback_mutex;
  std::string last_state;  // the goal's last feedback state
  ros::AsyncSpinner spinner(2);
  spinner.start();
  // Heights a resting cube's centre can have: the table's and each place's.
  std::vector<double> rest_heights = {scene.spawn_regions.at("table").z};
  for (const auto& [name, p] : scene.places) rest_heights.push_back(p.z());
  vpp_eval::CsvTable csv(shard.out_csv, {"run",
                                         "seed",
                                         "region",
                                         "yaw",
                                         "fault",
                                         "fault_at_s",
                                         "fault_s",
                                         "injected",
                                         "state_at_fault",
                                         "fault_note",
                                         "first_state",
                                         "first_success",
                                         "first_message",
                                         "resent",
                                         "second_state",
                                         "second_success",
                                         "second_message",
                                         "placed",
                                         "false_success",
                                         "lost",
                                         "lost_why",
                                         "off_table",
                                         "off_table_why",
                                         "contacts",
                                         "contact",
                                         "limit_violations",
                                         "limit_worst",
                                         "max_speed_ratio",
                                         "recover_s",
                                         "place_err_mm",
                                         "yaw_err_deg",
                                         "first_error_code",
                                         "second_error_code"});
  for (int j = 0; j < count && ros::ok(); ++j) {
    const int run = first + j * stride;
    std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(run), 0xc4a05u};
    std::mt19937 rng(seq);
    const std::string region = regions[std::uniform_int_distribution<size_t>(0, regions.size() - 1)(rng)];
    const double yaw = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    const std::string kind = kinds[std::uniform_int_distribution<size_t>(0, kinds.size() - 1)(rng)];
    // The moment: simulated seconds into the goal (the knock: after the place motion, lift,
    // transit and put-down, starts; it lasts 1.2 s or more), within the 3.4 s even the quickest
    // goals last (bench-task's median is 4.6 s); the length: wall seconds.
    const double at = kind == "knock_cube" ? std::uniform_real_distribution<double>(0.05, 1.2)(rng)
                                           : std::uniform_real_distribution<double>(0.2, 3.4)(rng);
    const double length = std::uniform_real_distribution<double>(2.0, 10.0)(rng);
    Fault fault(kind, length, rng());
    vpp_msgs::SpawnCubes spawn;
    spawn.request.count = 1;
    spawn.request.region = "table";
    spawn.request.rng_seed = rng();
    spawn.request.random_face = true;
    if (!awaitTask(task, 180)) {
      ROS_FATAL("bench_chaos: run %d: the task is not back after 180 s", run);
      return 1;
    }
    if (!ros::service::call("sim/spawn_cubes", spawn) || !spawn.response.success) {
      ROS_ERROR("bench_chaos: run %d: spawn failed: %s", run, spawn.response.message.c_str());
      continue;
    }
    ros::Duration(0.5).sleep();
    uint64_t contacts_before = 0, contacts_after = 0;
    std::string contact;
    if (!contacts.read(ros::Time::now(), &contacts_before, &contact)) {
      ROS_FATAL("bench_chaos: no ground_truth/scene_contacts from the simulator");
      return 1;
    }
    limits.reset();
    vpp_msgs::PickPlaceGoal goal;
    goal.region = region;
    goal.yaw = yaw;
    // Sends the goal and waits for its end (wall-bounded), injecting the fault on the way.
    // The knock is tried from its moment on, every 20 ms, until the simulator grants it (it
    // refuses while the cube has no room below it to fall clear of the fingers) or the place
    // motion ends: a knock never granted is not counted as injected.
    bool injected = false, tried = false;
    double injected_at = at, place_s = -1;
    ros::WallTime next_try;
    std::string state_at_fault;
    ros::WallTime fault_wall;
    const auto attempt = [&](bool with_fault) {
      Attempt a;
      {
        std::lock_guard<std::mutex> l(feedback_mutex);
        last_state.clear();
      }
      const ros::Time t0 = ros::Time::now();
      ros::Time place_seen;
      task.sendGoal(goal, TaskClient::SimpleDoneCallback(), TaskClient::SimpleActiveCallback(),
                    [&](const vpp_msgs::PickPlaceFeedbackConstPtr& f) {
                      std::lock_guard<std::mutex> l(feedback_mutex);
                      last_state = f->state;
                    });
      const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(240);
      while (ros::ok() && ros::WallTime::now() < give_up) {
        if (task.getState().isDone()) break;
        std::string state;
        {
          std::lock_guard<std::mutex> l(feedback_mutex);
          state = last_state;
        }
        if (state == "place" && place_seen.isZero()) place_seen = ros::Time::now();
        const bool knock = kind == "knock_cube";
        const double since = (ros::Time::now() - (knock ? place_seen : t0)).toSec();
        const bool due = knock ? !place_seen.isZero() && since >= at && state == "place" : since >= at;
        const bool retry = knock && tried && ros::WallTime::now() >= next_try;
        if (with_fault && !injected && due && (!tried || retry)) {
          tried = true;
          next_try = ros::WallTime::now() + ros::WallDuration(0.02);
          if (fault.start()) {
            injected = true;
            injected_at = since;
            state_at_fault = state;
            fault_wall = ros::WallTime::now();
            ROS_INFO("bench_chaos: run %d: %s at %s, %.2f s, for %.1f s %s", run, kind.c_str(), state.c_str(),
                     since, length, fault.note().c_str());
          } else if (!knock) {
            ROS_WARN("bench_chaos: run %d: %s not injected: %s", run, kind.c_str(), fault.error().c_str());
          }
        }
        if (knock && !place_seen.isZero() && state != "place" && place_s < 0)
          place_s = (ros::Time::now() - place_seen).toSec();
        if (with_fault && knock && tried && !injected && state != "place" && state_at_fault.empty()) {
          state_at_fault = state;  // the place motion ended with the knock refused throughout
          ROS_WARN("bench_chaos: run %d: knock_cube not injected before the place motion ended: %s", run,
                   fault.error().c_str());
        }
        fault.poll();
        ros::WallDuration(0.005).sleep();
      }
      const auto s = task.getState();
      a.state = s.toString();
      a.done = s.isDone();
      if (s == actionlib::SimpleClientGoalState::SUCCEEDED ||
          s == actionlib::SimpleClientGoalState::ABORTED) {
        const auto r = task.getResult();
        a.success = r && r->success;
        a.message = r ? r->message : "";
        a.error_code = r ? r->error_code : -1;
        if (r && !r->last_seen.empty()) {
          Eigen::Vector3d p;
          tf2::fromMsg(r->last_seen[0], p);
          a.seen = p;
        }
      } else {
        a.message = a.done ? s.getText() : "no result in 240 s of wall time";
        if (!a.done) task.cancelGoal();
      }
      while (fault.running()) {  // a stall outlasting the goal ends before the next step
        fault.poll();
        ros::WallDuration(0.01).sleep();
      }
      return a;
    };
    const Attempt first_try = attempt(true);
    fault.poll(true);
    Attempt second;
    bool resent = false;
    if (!first_try.success) {
      if (!awaitTask(task, 180)) {
        second.message = "the task did not come back within 180 s";
      } else {
        resent = true;
        second = attempt(false);
      }
    }
    const bool reported_success = first_try.success || second.success;
    std::vector<Eigen::Isometry3d> truth = vpp_eval::groundTruthCubes(300);
    const auto judged = vpp_eval::judgePlacement(truth, cube, scene.places.at(region), yaw);
    const bool placed = vpp_eval::placed(judged);
    // Off the table: not placed and not resting at a surface's height over the table (in the
    // fingers, on the floor, or gone). Lost: not placed and not where the last result says.
    std::string off_why, lost_why;
    // The latest statement: a goal sent again that saw no cube says nothing of where it is.
    const std::optional<Eigen::Vector3d>& said = second.seen ? second.seen : first_try.seen;
    if (!placed) {
      if (truth.empty()) {
        off_why = lost_why = "no cube in ground truth";
      } else {
        const Eigen::Vector3d c = truth[0].translation();
        double off = 1e9;
        for (double z : rest_heights) off = std::min(off, std::abs(c.z() - z));
        const auto& table = scene.spawn_regions.at("table");
        char buf[160];
        std::snprintf(buf, sizeof buf, "the cube is at (%.3f, %.3f, %.3f), %.0f mm from any resting height",
                      c.x(), c.y(), c.z(), off * 1e3);
        if (off > 0.01) off_why = buf;
        if (off <= 0.01 && (c.x() < table.x_min - 0.1 || c.x() > table.x_max + 0.1 ||
                            c.y() < table.y_min - 0.15 || c.y() > table.y_max + 0.15))
          off_why = std::string(buf) + ", outside the table's reach";
        if (!said) {
          lost_why = std::string(buf) + "; the task's result says nothing of where it is";
        } else if ((c - *said).norm() > kSaidWithin) {
          char far[160];
          std::snprintf(far, sizeof far, "; %.0f mm from where the task says it is (%.3f, %.3f, %.3f)",
                        (c - *said).norm() * 1e3, said->x(), said->y(), said->z());
          lost_why = buf + std::string(far);
        }
      }
    }
    if (!contacts.read(ros::Time::now(), &contacts_after, &contact)) {
      ROS_FATAL("bench_chaos: no ground_truth/scene_contacts from the simulator");
      return 1;
    }
    const uint64_t touched = contacts_after - contacts_before;
    if (touched == 0) contact.clear();
    std::string limit_worst;
    const int beyond = limits.count(&limit_worst);
    // Why a fault was not injected, or the simulator's account of a knock that was.
    const std::string fault_note = injected ? fault.note()
                                   : tried || kind != "knock_cube"
                                       ? fault.error()
                                       : "the place motion ended before the moment";
    const double recover = injected ? (ros::WallTime::now() - fault_wall).toSec() : 0.0;
    vpp_eval::CsvTable::Row row;
    row << run << spawn.request.rng_seed << region << yaw << kind << injected_at << length << int(injected)
        << state_at_fault << vpp_eval::csvQuoted(fault_note) << first_try.state << int(first_try.success)
        << vpp_eval::csvQuoted(first_try.message) << int(resent) << second.state << int(second.success)
        << vpp_eval::csvQuoted(second.message) << int(placed) << int(reported_success && !placed)
        << int(!lost_why.empty()) << vpp_eval::csvQuoted(lost_why) << int(!off_why.empty())
        << vpp_eval::csvQuoted(off_why) << touched << vpp_eval::csvQuoted(contact) << beyond
        << vpp_eval::csvQuoted(limit_worst) << limits.maxSpeedRatio() << recover << judged.err_m * 1e3
        << judged.yaw_err * 180 / M_PI << first_try.error_code << second.error_code;
    csv.write(row);
    if (place_s >= 0) ROS_INFO("bench_chaos: run %d: the place motion lasted %.2f s", run, place_s);
    ROS_INFO("bench_chaos: run %d (%s, %s at %s): %s%s; %s", run, region.c_str(), kind.c_str(),
             injected ? state_at_fault.c_str() : "(not injected)", placed ? "placed" : "NOT placed",
             resent ? " after a second goal" : "", (resent ? second.message : first_try.message).c_str());
  }
  return 0;
}
