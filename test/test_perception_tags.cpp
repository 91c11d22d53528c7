// The perception node's AprilTags through ROS: every tag of the hand-eye board, seen from
// q_observe, with its id and a pose that puts it, through tf, within 1 mm
// of where the simulator lays it (the board's place is evaluation knowledge, read here only).
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <vpp_msgs/TagDetections.h>

#include <mutex>

#include "ros_fixture.h"
#include "vpp_sim/mjcf_builder.h"
#include "vpp_sim/tag_textures.h"
#include "vpp_world/tag_model.h"

TEST(PerceptionTags, EveryBoardTagIsFoundWhereTheBoardLies) {
  ros::NodeHandle nh;
  vpp_test::moveToObserve();
  if (HasFatalFailure()) return;
  // A frame of the arm at rest, a second after it arrived.
  const ros::Time settled = ros::Time::now() + ros::Duration(1.0);
  tf2_ros::Buffer buffer;
  tf2_ros::TransformListener listener(buffer);
  std::mutex m;
  vpp_msgs::TagDetectionsConstPtr last;
  ros::Subscriber sub = nh.subscribe<vpp_msgs::TagDetections>(
      "perception/tags", 5, [&](const vpp_msgs::TagDetectionsConstPtr& d) {
        std::lock_guard<std::mutex> l(m);
        if (d->status == vpp_msgs::TagDetections::OK && d->header.stamp >= settled) last = d;
      });
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(120);
  while (ros::ok() && ros::WallTime::now() < end) {
    {
      std::lock_guard<std::mutex> l(m);
      if (last) break;
    }
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(last) << "no perception/tags message with a tag";
  const vpp_sim::SceneInputs scene = vpp_sim::loadSceneInputs(VPP_URDF, VPP_CONFIG_DIR);
  const vpp_world::TagSpec tags = vpp_world::loadTagSpec(VPP_CONFIG_DIR "/tags.yaml");
  const Eigen::Isometry3d world_T_board = Eigen::Translation3d(vpp_sim::tagBoardCentre(scene)) *
                                          Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX());
  const Eigen::Isometry3d world_T_camera = tf2::transformToEigen(
      buffer.lookupTransform("world", last->header.frame_id, last->header.stamp, ros::Duration(5)));
  int seen = 0;
  for (const auto& t : last->tags) {
    ASSERT_EQ(t.status, vpp_msgs::TagDetection::OK) << "tag " << t.id;
    const int index = t.id - tags.board.first_id;
    ASSERT_TRUE(index >= 0 && index < tags.board.count()) << "tag " << t.id << " is not the board's";
    EXPECT_DOUBLE_EQ(t.size, tags.board.tag_size);
    Eigen::Isometry3d camera_T_tag;
    tf2::fromMsg(t.pose, camera_T_tag);
    const Eigen::Isometry3d got = world_T_camera * camera_T_tag;
    const Eigen::Isometry3d truth = world_T_board * vpp_world::boardTagFrame(tags.board, index);
    EXPECT_LT(1e3 * (got.translation() - truth.translation()).norm(), 1.0) << "tag " << t.id;
    // The turn about the tag's normal is well conditioned; a lone square seen square-on
    // tilts by up to a degree (the board's 48 corners together do not: handeye.test).
    const Eigen::AngleAxisd err(truth.linear().transpose() * got.linear());
    EXPECT_LT(std::abs(err.angle() * err.axis().z()) * 180 / M_PI, 0.2) << "tag " << t.id;
    EXPECT_LT(err.angle() * 180 / M_PI, 1.5) << "tag " << t.id;
    ++seen;
  }
  EXPECT_EQ(seen, tags.board.count());
  // And tf carries each tag.
  EXPECT_TRUE(buffer.canTransform(last->header.frame_id, "tag_100", last->header.stamp, ros::Duration(2)));
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_perception_tags");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  return RUN_ALL_TESTS();
}
