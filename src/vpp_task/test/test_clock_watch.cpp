// The clock watch on a simulated clock set by hand: a clock standing still past kStall of
// wall time is reported once, and its moving again is reported once.
#include <gtest/gtest.h>
#include <ros/time.h>

#include "vpp_task/node/clock_watch.h"

namespace {

TEST(ClockWatch, AStalledClockIsReportedOnceAndItsMovingAgainOnce) {
  ros::Time::init();
  ros::Time::setNow(ros::Time(10.0));
  vpp_task_node::ClockWatch watch;
  EXPECT_FALSE(watch.poll()) << "first sight of the clock";
  for (int k = 1; k <= 12; ++k) {  // a clock that ticks is never reported
    ros::WallDuration(0.1).sleep();
    ros::Time::setNow(ros::Time(10.0 + 0.01 * k));
    EXPECT_FALSE(watch.poll()) << "tick " << k;
  }
  ros::WallDuration(0.5).sleep();
  EXPECT_FALSE(watch.poll()) << "0.5 s is not a stall";
  ros::WallDuration(vpp_task_node::ClockWatch::kStall).sleep();
  const auto stalled = watch.poll();
  ASSERT_TRUE(stalled);
  EXPECT_NE(stalled->find("has stood still for 1.0 s"), std::string::npos) << *stalled;
  EXPECT_FALSE(watch.poll()) << "reported once";
  ros::Time::setNow(ros::Time(10.2));
  const auto moved = watch.poll();
  ASSERT_TRUE(moved);
  EXPECT_NE(moved->find("moves again after 1.5 s"), std::string::npos) << *moved;
  EXPECT_FALSE(watch.poll());
}

}  // namespace
