#include <gtest/gtest.h>

#include "vpp_sim/camera_schedule.h"

using vpp_sim::CameraSchedule;

TEST(CameraSchedule, RendersNothingForNobody) {
  CameraSchedule s;
  EXPECT_FALSE(s.wants(1.0));
  s.demand("/vpp_perception", true, 0);  // a demand without a connection to the images
  EXPECT_FALSE(s.wants(1.0));
}

TEST(CameraSchedule, AStreamingSubscriberGetsEveryFrame) {
  CameraSchedule s;
  s.subscriberConnected("/rviz");
  EXPECT_TRUE(s.streaming());
  EXPECT_TRUE(s.wants(0.5));
  s.subscriberDisconnected("/rviz");
  EXPECT_FALSE(s.wants(0.5));
}

TEST(CameraSchedule, ADemandingSubscriberGetsTheFramesItAsksFor) {
  CameraSchedule s;
  s.subscriberConnected("/vpp_perception");
  s.demand("/vpp_perception", false, 0);
  EXPECT_FALSE(s.streaming());
  EXPECT_FALSE(s.wants(2.0));
  s.demand("/vpp_perception", true, 2.5);
  EXPECT_FALSE(s.wants(2.4));  // before not_before
  EXPECT_TRUE(s.wants(2.5));
  s.demand("/vpp_perception", false, 0);
  EXPECT_FALSE(s.wants(3.0));
  // Another node streaming beside it: every frame again.
  s.subscriberConnected("/record");
  EXPECT_TRUE(s.wants(3.0));
}

TEST(CameraSchedule, ConnectionsAreCountedPerNode) {
  CameraSchedule s;
  s.subscriberConnected("/viewer");
  s.subscriberConnected("/viewer");  // image and a second transport
  s.subscriberDisconnected("/viewer");
  EXPECT_TRUE(s.streaming());
  s.subscriberDisconnected("/viewer");
  EXPECT_FALSE(s.streaming());
  s.subscriberDisconnected("/never_connected");  // ignored
  EXPECT_FALSE(s.streaming());
}
