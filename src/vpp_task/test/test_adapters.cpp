// rostest (adapters.test): the task node's adapters that need no robot, over a real master:
// bounded service calls against a server that never answers in time, the waits' bounds,
// joint states arriving in parts, and the goal record read back by a new process's record.
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/JointState.h>
#include <vpp_msgs/DetectCubes.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "vpp_ros/bounded_calls.h"
#include "vpp_ros/waits.h"
#include "vpp_task/node/goal_record.h"
#include "vpp_task/node/joint_monitor.h"
#include "vpp_world/robot_limits.h"

namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// A detect service that answers after `delay` s of wall time.
struct SlowServer {
  SlowServer(const std::string& name, double delay) : delay_(delay) {
    ros::NodeHandle nh;
    server_ = nh.advertiseService(name, &SlowServer::answer, this);
  }
  bool answer(vpp_msgs::DetectCubes::Request& req, vpp_msgs::DetectCubes::Response& res) {
    ++calls;
    ros::WallDuration(delay_).sleep();
    res.success = true;
    res.message = "answered " + std::to_string(req.timeout);
    return true;
  }
  std::atomic<int> calls{0};
  double delay_;
  ros::ServiceServer server_;
};

TEST(BoundedCalls, AnAnswerInTimeIsReturned) {
  SlowServer quick("adapters/quick", 0.0);
  vpp_ros::BoundedCalls calls(2.0, 4, "test");
  vpp_msgs::DetectCubes s;
  s.request.timeout = 1.5;
  std::string why;
  ASSERT_TRUE(calls.callOnce("adapters/quick", s, &why)) << why;
  EXPECT_EQ(s.response.message, "answered 1.500000");
  EXPECT_TRUE(calls.callOnce("adapters/quick", s, &why)) << "again on the same connection: " << why;
  EXPECT_EQ(quick.calls, 2);
}

TEST(BoundedCalls, ACallNeverAnsweredInTimeIsGivenUpAndAtMostMaxAbandonedAreLeftWaiting) {
  SlowServer slow("adapters/slow", 1.5);
  vpp_ros::BoundedCalls calls(0.2, 2, "test");
  vpp_msgs::DetectCubes s;
  std::string why;
  for (int k = 0; k < 2; ++k) {
    const auto t0 = Clock::now();
    EXPECT_FALSE(calls.callOnce("adapters/slow", s, &why));
    EXPECT_EQ(why, "no answer within 0.2 s");
    EXPECT_LT(since(t0), 1.0) << "the caller is not held by the server";
  }
  EXPECT_EQ(calls.abandoned("adapters/slow"), 2);
  const auto t0 = Clock::now();
  EXPECT_FALSE(calls.callOnce("adapters/slow", s, &why));
  EXPECT_LT(since(t0), 0.1) << "refused at once";
  EXPECT_EQ(why, "not called: 2 earlier calls have not been answered");
  // Once the server has answered them, nothing is left waiting.
  EXPECT_TRUE(vpp_ros::waitUntil([&] { return calls.abandoned("adapters/slow") == 0; }, 0, 10));
}

TEST(BoundedCalls, AServiceThatIsNotThereFailsTwiceWithTheReason) {
  vpp_ros::BoundedCalls calls(0.5, 4, "test");
  vpp_msgs::DetectCubes s;
  std::string why;
  const auto t0 = Clock::now();
  EXPECT_FALSE(calls.callTwice("adapters/nobody", s, &why));
  EXPECT_EQ(why, "not advertised again within 5 s");
  EXPECT_LT(since(t0), 8.0);
}

TEST(Waits, AWaitEndsAtItsWallBoundAndAPollThatThrowsEndsIt) {
  const auto t0 = Clock::now();
  EXPECT_FALSE(vpp_ros::waitUntil([] { return false; }, 0, 0.3));
  EXPECT_GE(since(t0), 0.3);
  EXPECT_LT(since(t0), 1.0);
  int polls = 0;
  EXPECT_THROW(vpp_ros::waitUntil([] { return false; }, 0, 10,
                                  [&] {
                                    if (++polls == 3) throw std::runtime_error("canceled");
                                  }),
               std::runtime_error);
  EXPECT_EQ(polls, 3);
  EXPECT_TRUE(vpp_ros::waitUntil([] { return true; }, 0, 0.0)) << "done at once, whatever the bound";
}

struct JointMonitorTest : ::testing::Test {
  ros::NodeHandle nh;
  ros::Publisher pub = nh.advertise<sensor_msgs::JointState>("joint_states", 10);
  void publish(const std::vector<std::string>& names, const std::vector<double>& q,
               const std::vector<double>& qd = {}) {
    sensor_msgs::JointState m;
    m.header.stamp = ros::Time::now();
    m.name = names;
    m.position = q;
    m.velocity = qd;
    pub.publish(m);
  }
  void waitForSubscriber() {
    ASSERT_TRUE(vpp_ros::waitUntil([&] { return pub.getNumSubscribers() > 0; }, 0, 5));
  }
};

TEST_F(JointMonitorTest, JointsAndFingersArriveInPartsAndAStaleFingerReadingIsNone) {
  vpp_task_node::JointMonitor joints(nh, "gripper_finger_left_joint", 0.5);
  waitForSubscriber();
  EXPECT_THROW(joints.joints(), vpp_task::TaskFailure);
  EXPECT_FALSE(joints.freshGap());
  EXPECT_FALSE(joints.ready());
  const std::vector<std::string>& arm = vpp_world::armJointNames();
  publish(arm, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7}, std::vector<double>(7, 0.0));
  publish(arm, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7}, std::vector<double>(7, 0.0));  // two at rest in a row
  ASSERT_TRUE(vpp_ros::waitUntil([&] { return joints.atRest(); }, 0, 5));
  EXPECT_DOUBLE_EQ(joints.joints()[6], 0.7);
  EXPECT_FALSE(joints.ready()) << "no finger reading yet";
  publish({"gripper_finger_left_joint"}, {0.02});  // a gripper driver's own joint state: half the gap
  ASSERT_TRUE(vpp_ros::waitUntil([&] { return joints.ready(); }, 0, 5));
  EXPECT_DOUBLE_EQ(joints.fingerGap(), 0.04);
  EXPECT_DOUBLE_EQ(joints.joints()[0], 0.1) << "the arm's joints kept";
  // An arm joint moving: not at rest.
  publish(arm, {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7}, {0, 0, 0, 0.3, 0, 0, 0});
  EXPECT_TRUE(vpp_ros::waitUntil([&] { return !joints.atRest(); }, 0, 5));
  // One still state after it is not yet rest (a stopping arm's swing turning back); two are.
  publish(arm, {0.1, 0.2, 0.3, 0.41, 0.5, 0.6, 0.7}, std::vector<double>(7, 0.0));
  ASSERT_TRUE(vpp_ros::waitUntil([&] { return joints.joints()[3] == 0.41; }, 0, 5));
  EXPECT_FALSE(joints.atRest());
  publish(arm, {0.1, 0.2, 0.3, 0.41, 0.5, 0.6, 0.7}, std::vector<double>(7, 0.0));
  EXPECT_TRUE(vpp_ros::waitUntil([&] { return joints.atRest(); }, 0, 5));
  // A message whose names and positions differ in count is ignored.
  publish({"gripper_finger_left_joint"}, {0.01, 0.02});
  ros::WallDuration(0.7).sleep();
  EXPECT_FALSE(joints.freshGap()) << "older than 0.5 s in wall and in ROS time";
  EXPECT_THROW(joints.fingerGap(), vpp_task::TaskFailure);
}

TEST(GoalRecord, WhatOneProcessRecordsTheNextReads) {
  {
    vpp_task_node::GoalRecord first;
    EXPECT_FALSE(first.interrupted());
    vpp_task::HeldObject held;
    held.in_tool.size = held.picked.size = Eigen::Vector3d::Constant(0.05);
    held.grasp_width = 0.05;
    held.gap = 0.049;
    first.setHeld(held);
    first.setGoalActive(true);
    first.setGoals("task_client-1-2.0", {"task_client-2-3.0"});
  }
  vpp_task_node::GoalRecord second;
  EXPECT_TRUE(second.interrupted());
  ASSERT_TRUE(second.held());
  EXPECT_DOUBLE_EQ(second.held()->gap, 0.049);
  EXPECT_EQ(second.orphanRunning(), "task_client-1-2.0");
  ASSERT_EQ(second.orphanWaiting().size(), 1u);
  second.setHeld(std::nullopt);
  second.setGoalActive(false);
  second.setGoals("", {});
  vpp_task_node::GoalRecord third;
  EXPECT_FALSE(third.interrupted());
  EXPECT_FALSE(third.held());
  EXPECT_TRUE(third.orphanRunning().empty());
  EXPECT_TRUE(third.orphanWaiting().empty());
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_adapters");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
