// rostest (faults.test): the whole system picking and placing while faults are injected.
// For each: the task notices, the arm stops or waits, and the goal either succeeds with the
// cube where ground truth says it is, or fails naming the cause; never a false success.
#include <control_msgs/FollowJointTrajectoryActionResult.h>
#include <dirent.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <signal.h>
#include <std_srvs/SetBool.h>
#include <std_srvs/Trigger.h>
#include <vpp_msgs/SetCameraFaults.h>

#include <array>
#include <atomic>
#include <mutex>
#include <thread>

#include "task_test_util.h"
#include "vpp_eval/placement_judge.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/robot_limits.h"
#include "vpp_world/scene_spec.h"

using namespace vpp_test;

namespace {

// The goal's verdict against ground truth: a success has the cube placed at `target`;
// a failure names its cause. Returns whether the cube is there.
bool judge(const vpp_msgs::PickPlaceResultConstPtr& r, const Eigen::Vector3d& target, double yaw) {
  EXPECT_TRUE(r);
  if (!r) return false;
  const auto placed = vpp_eval::judgePlacement(truth(), cube(), target, yaw);
  const bool there = vpp_eval::placed(placed);
  std::printf("result: %s: %s; the nearest cube is %.1f mm from the target\n",
              r->success ? "success" : "failure", r->message.c_str(), placed.err_m * 1e3);
  if (r->success) {
    EXPECT_TRUE(there) << "a false success: " << r->message << "; the nearest cube is " << placed.err_m * 1e3
                       << " mm from the target";
  } else {
    EXPECT_FALSE(r->message.empty()) << "a failure names its cause";
  }
  return there;
}

void setCameraFaults(double drop_fraction, double delay) {
  vpp_msgs::SetCameraFaults f;
  f.request.drop_fraction = drop_fraction;
  f.request.delay = delay;
  f.request.rng_seed = 7;
  ASSERT_TRUE(ros::service::call("sim/set_camera_faults", f));
  ASSERT_TRUE(f.response.success) << f.response.message;
}

// The arm's joint speeds (rad/s, largest) from one joint state.
double armSpeed() {
  const auto m = ros::topic::waitForMessage<sensor_msgs::JointState>("joint_states", ros::Duration(30));
  double v = 0;
  for (size_t k = 0; m && k < 7 && k < m->velocity.size(); ++k) v = std::max(v, std::abs(m->velocity[k]));
  return m ? v : 1e9;
}

// While it lives: the arm's largest joint acceleration, from joint-state velocities at
// least 20 ms apart (rad/s^2), and the arm goals the controller refused.
class ArmWatch {
 public:
  ArmWatch() {
    ros::NodeHandle nh;
    joints_ = nh.subscribe("joint_states", 100, &ArmWatch::onJoints, this);
    results_ = nh.subscribe("arm_controller/follow_joint_trajectory/result", 20, &ArmWatch::onResult, this);
  }
  double largestAcceleration() {
    std::lock_guard<std::mutex> l(mutex_);
    return largest_;
  }
  int refused() {
    std::lock_guard<std::mutex> l(mutex_);
    return refused_;
  }
  double speed() {  // the fastest joint's, rad/s
    std::lock_guard<std::mutex> l(mutex_);
    double v = 0;
    for (double x : before_) v = std::max(v, std::abs(x));
    return v;
  }

 private:
  void onJoints(const sensor_msgs::JointState::ConstPtr& m) {
    std::array<double, 7> v{};
    int found = 0;
    for (size_t k = 0; k < m->name.size() && k < m->velocity.size(); ++k)
      for (int j = 0; j < 7; ++j)
        if (m->name[k] == vpp_world::armJointNames()[j]) v[j] = m->velocity[k], ++found;
    if (found != 7) return;
    const double t = m->header.stamp.toSec();
    std::lock_guard<std::mutex> l(mutex_);
    if (before_t_ > 0 && t - before_t_ < 0.02) return;
    if (before_t_ > 0)
      for (int j = 0; j < 7; ++j)
        largest_ = std::max(largest_, std::abs(v[j] - before_[j]) / (t - before_t_));
    before_ = v, before_t_ = t;
  }
  void onResult(const control_msgs::FollowJointTrajectoryActionResult::ConstPtr& r) {
    std::lock_guard<std::mutex> l(mutex_);
    if (r->status.status == actionlib_msgs::GoalStatus::REJECTED) {
      ++refused_;
      std::printf("arm goal refused: %s\n", r->status.text.c_str());
    }
  }
  ros::Subscriber joints_, results_;
  std::mutex mutex_;
  std::array<double, 7> before_{};
  double before_t_ = 0, largest_ = 0;
  int refused_ = 0;
};

}  // namespace

// Killed twice with SIGKILL: as the arm leaves for the pre-grasp (its look waits for the
// respawned node) and while it looks at the placed cube (a service call in flight).
// roslaunch respawns it; the task carries on. (The servo starts from the pre-grasp look's
// frame and mostly needs no other, so a kill "while servoing" no longer finds it running.)
TEST(Faults, ThePerceptionNodeKilledMidTaskIsRespawnedAndTheCubeStillPlaced) {
  spawnRandom(1, 51);
  ASSERT_TRUE(ros::service::waitForService("perception/detect", ros::Duration(60)));
  const int first = nodePid("/vpp_perception");
  ASSERT_GT(first, 0);
  std::atomic<int> kills{0};
  const auto r = sendAndWait(goalAt("table_spot", 0.3), [&](const vpp_msgs::PickPlaceFeedback& f) {
    if ((f.state == "plan_pregrasp" && kills == 0) || (f.state == "verify" && kills == 1)) {
      const int pid = nodePid("/vpp_perception");
      if (pid > 0 && kill(pid, SIGKILL) == 0) {
        std::printf("killed vpp_perception (pid %d) at %s\n", pid, f.state.c_str());
        ++kills;
      }
    }
  });
  EXPECT_EQ(kills, 2);
  EXPECT_TRUE(judge(r, scene().places.at("table_spot"), 0.3));
  EXPECT_TRUE(r && r->success) << (r ? r->message : "");
  ASSERT_TRUE(ros::service::waitForService("perception/detect", ros::Duration(30)));
  const int now = nodePid("/vpp_perception");
  EXPECT_GT(now, 0);
  EXPECT_NE(now, first) << "respawned";
}

TEST(Faults, WithHalfTheFramesDroppedTheCubeIsStillPlaced) {
  spawnRandom(1, 52);
  setCameraFaults(0.5, 0.0);
  const auto r = sendAndWait(goalAt("bowl", -0.4));
  setCameraFaults(0, 0);
  EXPECT_TRUE(judge(r, scene().places.at("bowl"), -0.4));
  EXPECT_TRUE(r && r->success) << (r ? r->message : "");
}

TEST(Faults, WithFramesDelayed200msTheCubeIsStillPlaced) {
  spawnRandom(1, 53);
  setCameraFaults(0.0, 0.2);
  const auto r = sendAndWait(goalAt("shelf", 0.8));
  setCameraFaults(0, 0);
  EXPECT_TRUE(judge(r, scene().places.at("shelf"), 0.8));
  EXPECT_TRUE(r && r->success) << (r ? r->message : "");
}

// The planner answers 6 s late from the first look on (the task gives it 4 s here, twice):
// the pre-grasp fails naming the call, the arm waits at q_ob, the cube untouched; with the
// planner prompt again the next goal places the cube. (Set at the first look, well before
// the pre-grasp's call: set on its own feedback, the call raced the parameter in CI.)
TEST(Faults, AMotionNodeAnsweringLateFailsTheGoalWithTheCauseAndTheNextGoalSucceeds) {
  spawnRandom(1, 54);
  const auto before = truth();
  ros::param::set("/delayed_motion/delay", 0.0);
  const auto r = sendAndWait(goalAt("table_spot", 0.0), [](const vpp_msgs::PickPlaceFeedback& f) {
    if (f.state == "detect" && f.message == "first look") ros::param::set("/delayed_motion/delay", 6.0);
  });
  ros::param::set("/delayed_motion/delay", 0.0);
  judge(r, scene().places.at("table_spot"), 0.0);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r->success);
  EXPECT_NE(r->message.find("pre-grasp: the call to"), std::string::npos) << r->message;
  EXPECT_NE(r->message.find("failed twice"), std::string::npos) << r->message;
  EXPECT_LT(maxDistanceFromObserve(armJoints()), 0.01) << "the arm waited at q_ob";
  EXPECT_LT(armSpeed(), 1e-3) << "and is still";
  const auto after = truth();
  ASSERT_EQ(after.size(), 1u);
  EXPECT_LT((after[0].translation() - before[0].translation()).norm(), 0.002) << "the cube was not touched";
  // The late answers to the calls given up on arrive meanwhile and are dropped.
  const auto again = sendAndWait(goalAt("table_spot", 0.0));
  EXPECT_TRUE(judge(again, scene().places.at("table_spot"), 0.0));
  EXPECT_TRUE(again && again->success) << (again ? again->message : "");
}

// The cube slips out of the fingers on the way to the place (sim/drop_held_cube, once a
// joint moves at 0.5 rad/s and the cube has room to fall): the task brings the arm to rest within the
// acceleration its motions are timed at (the simulator's limit is 10 rad/s^2), finds the cube where it fell
// and places it. (Measured from 100 Hz joint states 20 ms apart: the braking's 8 rad/s^2 and the tracking's
// ripple; cancelling to a hold where the arm was measured 72 rad/s^2.)
TEST(Faults, ACubeSlippingOutInTransitIsBroughtToRestFoundAgainAndPlaced) {
  spawnRandom(1, 55);
  ArmWatch arm;
  std::atomic<bool> dropped{false};
  std::vector<std::string> said;
  std::thread dropper;
  const auto r = sendAndWait(goalAt("table_spot", -0.6), [&](const vpp_msgs::PickPlaceFeedback& f) {
    said.push_back(f.state + ": " + f.message);
    if (f.state == "place" && !dropped.exchange(true)) {
      dropper = std::thread([&arm] {
        const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(10);
        while (arm.speed() < 0.5 && ros::WallTime::now() < give_up) ros::WallDuration(0.001).sleep();
        // Lifting, the cube has no room below it to fall clear of the pads yet: the simulator
        // refuses the slip until it has.
        std_srvs::Trigger t;
        bool slipped = false;
        while (!slipped && ros::WallTime::now() < give_up) {
          slipped = ros::service::call("sim/drop_held_cube", t) && t.response.success;
          if (!slipped) ros::WallDuration(0.002).sleep();
        }
        std::printf("dropped at %.2f rad/s\n", arm.speed());
        EXPECT_TRUE(slipped) << t.response.message;
      });
    }
  });
  if (dropper.joinable()) dropper.join();
  ASSERT_TRUE(dropped);
  bool noticed = false;
  for (const auto& s : said) noticed = noticed || s.find("slipped out of the gripper") != std::string::npos;
  EXPECT_TRUE(noticed) << "the task said the cube slipped";
  std::printf("largest joint acceleration %.1f rad/s^2, %d arm goals refused\n", arm.largestAcceleration(),
              arm.refused());
  EXPECT_LT(arm.largestAcceleration(), 11.0);
  EXPECT_EQ(arm.refused(), 0);
  EXPECT_TRUE(judge(r, scene().places.at("table_spot"), -0.6));
  EXPECT_TRUE(r && r->success) << (r ? r->message : "");
}

// The simulator stalls (sim/pause: no steps, no /clock) for 5 s of wall time in the middle
// of the move to the place. The task's waits count wall time too, so it neither hangs
// nor gives up: it says the clock stands still, the arm stays where the stall froze it, and
// when the clock moves again the move goes on and the cube is placed.
TEST(Faults, AClockStalledFor5sMidTrajectoryIsReportedAndTheMoveGoesOnWhenItResumes) {
  spawnRandom(1, 56);
  std::atomic<bool> paused{false};
  std::vector<std::string> said;
  std::thread staller;
  double frozen_for = -1;  // s of simulated time that passed during the stall
  // The arm's speed from every joint state (a subscriber per reading would lag a short move).
  std::atomic<double> speed{0};
  ros::NodeHandle nh;
  const ros::Subscriber joints = nh.subscribe<sensor_msgs::JointState>(
      "joint_states", 10, [&](const sensor_msgs::JointState::ConstPtr& m) {
        double v = 0;
        for (size_t k = 0; k < 7 && k < m->velocity.size(); ++k) v = std::max(v, std::abs(m->velocity[k]));
        speed = v;
      });
  const auto r = sendAndWait(goalAt("shelf", 0.2), [&](const vpp_msgs::PickPlaceFeedback& f) {
    said.push_back(f.state + ": " + f.message);
    if (f.state == "place" && !paused.exchange(true)) {
      staller = std::thread([&] {
        // Mid-trajectory: once the arm is under way (the simulator runs fast while it moves).
        const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(20);
        while (speed < 0.2 && ros::WallTime::now() < give_up) ros::WallDuration(0.001).sleep();
        std_srvs::SetBool p;
        p.request.data = true;
        EXPECT_TRUE(ros::service::call("sim/pause", p) && p.response.success) << p.response.message;
        ros::WallDuration(0.5).sleep();  // the /clock ticks already on their way arrive
        const ros::Time t0 = ros::Time::now();
        ros::WallDuration(4.5).sleep();
        frozen_for = (ros::Time::now() - t0).toSec();
        p.request.data = false;
        EXPECT_TRUE(ros::service::call("sim/pause", p) && p.response.success) << p.response.message;
      });
    }
  });
  if (staller.joinable()) staller.join();
  ASSERT_TRUE(paused);
  EXPECT_LT(frozen_for, 0.05) << "the clock stood still";
  bool stalled = false, resumed = false;
  for (const auto& s : said) {
    stalled = stalled || s.find("clock has stood still") != std::string::npos;
    resumed = resumed || s.find("clock moves again") != std::string::npos;
  }
  EXPECT_TRUE(stalled) << "the task said the clock stands still";
  EXPECT_TRUE(resumed) << "and that it moves again";
  EXPECT_TRUE(judge(r, scene().places.at("shelf"), 0.2));
  EXPECT_TRUE(r && r->success) << (r ? r->message : "");
}

// Threads of a process (Linux: its /proc/<pid>/task entries); -1 when it cannot be read.
int threadCount(int pid) {
  DIR* d = opendir(("/proc/" + std::to_string(pid) + "/task").c_str());
  if (!d) return -1;
  int n = 0;
  while (const dirent* e = readdir(d)) n += e->d_name[0] != '.';
  closedir(d);
  return n;
}

// A planner that never answers (last: the calls it holds are never answered in this run).
// Each goal fails naming the call; the task gives up on each call after ~service_timeout
// and leaves its thread waiting, but no more than 4 per service: goal after goal, its
// thread count stays within 4 of where it was, and the later goals fail at once.
TEST(Faults, APlannerThatNeverAnswersFailsEachGoalWithTheCauseAndCostsAtMostFourThreads) {
  spawnRandom(1, 57);
  const int pid = nodePid("/vpp_task");
  ASSERT_GT(pid, 0);
  ros::param::set("/delayed_motion/delay", 0.0);
  // A first goal with an answering planner: every thread the task keeps is started.
  EXPECT_TRUE(judge(sendAndWait(goalAt("table_spot", 0.0)), scene().places.at("table_spot"), 0.0));
  spawnRandom(1, 58);
  const int before = threadCount(pid);
  ASSERT_GT(before, 0);
  ros::param::set("/delayed_motion/delay", 1e5);
  std::vector<double> seconds;
  std::string last_message;
  for (int goal = 0; goal < 3; ++goal) {
    const ros::WallTime t0 = ros::WallTime::now();
    const auto r = sendAndWait(goalAt("bowl", 0.0));
    seconds.push_back((ros::WallTime::now() - t0).toSec());
    ASSERT_TRUE(r);
    last_message = r->message;
    EXPECT_FALSE(r->success);
    EXPECT_NE(r->message.find("the call to"), std::string::npos) << r->message;
    EXPECT_NE(r->message.find("failed twice"), std::string::npos) << r->message;
    const int now = threadCount(pid);
    std::printf("goal %d: %.1f s wall, %d threads (%d before): %s\n", goal + 1, seconds.back(), now, before,
                r->message.c_str());
    EXPECT_LE(now, before + 4) << "goal " << goal + 1;
  }
  EXPECT_LT(seconds[2], 5.0) << "with 4 calls given up on, the third goal is refused at once";
  EXPECT_NE(last_message.find("earlier calls have not been answered"), std::string::npos) << last_message;
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_faults");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
