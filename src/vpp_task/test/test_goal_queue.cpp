#include <gtest/gtest.h>

#include <thread>

#include "vpp_task/goal_queue.h"

using vpp_task::GoalQueue;

TEST(GoalQueue, GoalsComeOutInArrivalOrder) {
  GoalQueue<int> q(4);
  ASSERT_TRUE(q.push("late-stamp", 1));
  ASSERT_TRUE(q.push("early-stamp", 2));
  int g = 0;
  ASSERT_TRUE(q.pop(&g));
  EXPECT_EQ(g, 1);
  ASSERT_TRUE(q.pop(&g));
  EXPECT_EQ(g, 2);
}

TEST(GoalQueue, RefusesBeyondItsCapacity) {
  GoalQueue<int> q(2);
  EXPECT_TRUE(q.push("a", 1));
  EXPECT_TRUE(q.push("b", 2));
  EXPECT_FALSE(q.push("c", 3));
  EXPECT_EQ(q.ids(), (std::vector<std::string>{"a", "b"}));
}

TEST(GoalQueue, RemovesAWaitingGoalById) {
  GoalQueue<int> q(3);
  q.push("a", 1);
  q.push("b", 2);
  q.push("c", 3);
  int g = 0;
  EXPECT_TRUE(q.remove("b", &g));
  EXPECT_EQ(g, 2);
  EXPECT_FALSE(q.remove("b", &g));
  EXPECT_EQ(q.ids(), (std::vector<std::string>{"a", "c"}));
}

TEST(GoalQueue, PopWaitsForAPushAndCloseWakesIt) {
  GoalQueue<int> q(1);
  int got = 0;
  std::thread t([&] { q.pop(&got); });
  q.push("a", 7);
  t.join();
  EXPECT_EQ(got, 7);
  bool popped = true;
  std::thread u([&] { popped = q.pop(&got); });
  q.close();
  u.join();
  EXPECT_FALSE(popped);
  EXPECT_FALSE(q.push("b", 1));
}

TEST(GoalQueue, AGoalsCallerIsReadFromItsId) {
  EXPECT_EQ(vpp_task::goalCaller("/bench_task-3-12.345000000"), "/bench_task");
  EXPECT_EQ(vpp_task::goalCaller("/ns/load_client_4-1-1797728538.180"), "/ns/load_client_4");
  EXPECT_EQ(vpp_task::goalCaller("no-dashes"), "");
  EXPECT_EQ(vpp_task::goalCaller("nodash"), "");
  EXPECT_EQ(vpp_task::goalCaller(""), "");
}
