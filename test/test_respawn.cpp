// rostest (respawn.test): the task node killed with SIGKILL mid-goal and respawned by
// roslaunch. The new process reads what the old one left on the parameter server (a goal
// under way, an object in the fingers), settles the arm before it takes a goal, and the
// goal sent again succeeds; the killed goal gets the new process's account. Judged from
// ground truth.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <signal.h>

#include <atomic>

#include "task_test_util.h"
#include "vpp_eval/placement_judge.h"
#include "vpp_world/cube_model.h"
#include "vpp_world/scene_spec.h"

using namespace vpp_test;

namespace {

// Spawns one cube (seed), returns where it rests.
Eigen::Vector3d spawnOne(unsigned seed) {
  spawnRandom(1, seed);
  const auto cubes = truth();
  EXPECT_EQ(cubes.size(), 1u);
  return cubes.empty() ? Eigen::Vector3d(Eigen::Vector3d::Constant(NAN))
                       : Eigen::Vector3d(cubes[0].translation());
}

// Sends `goal`, kills the task node when its feedback first reaches `state`, and waits (up
// to 180 s wall) for a new task process to have settled: its ~goal_active gone. Returns the
// new process's pid, or -1; `account` gets the new process's answer to the killed goal.
int killAtAndAwaitRespawn(const vpp_msgs::PickPlaceGoal& goal, const std::string& state,
                          std::string* account) {
  const int first = nodePid("/vpp_task");
  EXPECT_GT(first, 0);
  PickPlaceClient client("pick_place", true);
  EXPECT_TRUE(client.waitForServer(ros::Duration(60)));
  std::atomic<bool> killed{false};
  client.sendGoal(goal, PickPlaceClient::SimpleDoneCallback(), PickPlaceClient::SimpleActiveCallback(),
                  [&](const vpp_msgs::PickPlaceFeedbackConstPtr& f) {
                    if (f->state == state && !killed.exchange(true)) {
                      EXPECT_EQ(kill(first, SIGKILL), 0);
                      std::printf("killed vpp_task (pid %d) at %s: %s\n", first, state.c_str(),
                                  f->message.c_str());
                    }
                  });
  const ros::WallTime give_up = ros::WallTime::now() + ros::WallDuration(180);
  while (!killed && ros::WallTime::now() < give_up) ros::WallDuration(0.05).sleep();
  EXPECT_TRUE(killed) << "the goal never reached " << state;
  int pid = -1;
  while (ros::WallTime::now() < give_up) {
    pid = nodePid("/vpp_task");
    if (pid > 0 && pid != first && !ros::param::has("/vpp_task_state/goal_active")) break;
    ros::WallDuration(0.2).sleep();
  }
  EXPECT_NE(pid, first);
  EXPECT_FALSE(ros::param::has("/vpp_task_state/goal_active")) << "the respawned task did not settle the arm";
  // The killed goal is answered by the new process, not left for actionlib to call LOST.
  while (!client.getState().isDone() && ros::WallTime::now() < give_up) ros::WallDuration(0.05).sleep();
  EXPECT_EQ(client.getState(), actionlib::SimpleClientGoalState::ABORTED) << client.getState().toString();
  *account = client.getResult() ? client.getResult()->message : "";
  std::printf("the killed goal's answer: %s\n", account->c_str());
  EXPECT_NE(account->find("restarted during this goal"), std::string::npos) << *account;
  EXPECT_FALSE(ros::param::has("/vpp_task_state/running_goal"));
  return pid != first ? pid : -1;
}

void expectPlaced(const vpp_msgs::PickPlaceGoal& goal) {
  const auto r = sendAndWait(goal);
  ASSERT_TRUE(r);
  EXPECT_TRUE(r->success) << r->message;
  const auto judged = vpp_eval::judgePlacement(truth(), cube(), scene().places.at(goal.region), goal.yaw);
  EXPECT_TRUE(vpp_eval::placed(judged))
      << judged.err_m * 1e3 << " mm, " << judged.yaw_err * 180 / M_PI << " deg";
}

}  // namespace

// Killed on the way to the place with the cube in the fingers: the respawned task closes
// on it again, puts it back where it was picked (~put_down: origin) and goes to q_ob; the
// goal sent again places it.
TEST(Respawn, TheTaskKilledCarryingACubePutsItBackWhereItWasPickedAndTheNextGoalPlacesIt) {
  const Eigen::Vector3d was = spawnOne(61);
  const auto goal = goalAt("bowl", 0.4);
  std::string account;
  ASSERT_GT(killAtAndAwaitRespawn(goal, "place", &account), 0);
  EXPECT_NE(account.find("put down where it was picked"), std::string::npos) << account;
  EXPECT_FALSE(ros::param::has("/vpp_task_state/held")) << "the record of the object held is cleared";
  const auto cubes = truth();
  ASSERT_EQ(cubes.size(), 1u);
  const double moved = (cubes[0].translation() - was).norm();
  std::printf("the cube is %.1f mm from where it was picked\n", moved * 1e3);
  EXPECT_LT(moved, 0.01) << "put back where it was picked, not dropped";
  EXPECT_LT(maxDistanceFromObserve(armJoints()), 0.01) << "the arm is back at q_ob";
  expectPlaced(goal);
}

// Killed during the approach, the fingers open around the cube: nothing is held, so the
// respawned task goes up and home without closing, and the goal sent again places it.
TEST(Respawn, TheTaskKilledMidApproachLeavesTheCubeAndGoesHome) {
  const Eigen::Vector3d was = spawnOne(62);
  const auto goal = goalAt("table_spot", -0.3);
  std::string account;
  ASSERT_GT(killAtAndAwaitRespawn(goal, "grasp", &account), 0);
  const auto cubes = truth();
  ASSERT_EQ(cubes.size(), 1u);
  EXPECT_LT((cubes[0].translation() - was).norm(), 0.005) << "the cube was not moved";
  EXPECT_LT(maxDistanceFromObserve(armJoints()), 0.01) << "the arm is back at q_ob";
  expectPlaced(goal);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_respawn");
  ros::NodeHandle nh;
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
