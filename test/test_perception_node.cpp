// rostest of the perception node (perception.test): accuracy on simulator frames against
// ground truth through tf, no ground-truth subscription, and bad input on a probe instance.
#include <actionlib/client/simple_action_client.h>
#include <control_msgs/FollowJointTrajectoryAction.h>
#include <gtest/gtest.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_srvs/Trigger.h>
#include <tf2_eigen/tf2_eigen.h>
#include <tf2_ros/transform_listener.h>
#include <vpp_msgs/CubeDetections.h>
#include <vpp_msgs/DetectCubes.h>
#include <vpp_msgs/ObjectPoses.h>
#include <vpp_msgs/SpawnCubes.h>
#include <xmlrpcpp/XmlRpcValue.h>

#include <Eigen/Geometry>
#include <mutex>

#include "ros_fixture.h"

namespace {

const std::vector<double> kObserve = vpp_test::observeJoints();

class PerceptionNode : public vpp_test::RosSuite {};

using vpp_test::moveToObserve;

}  // namespace

TEST_F(PerceptionNode, DetectsASpawnedCubeWithin2mmOfGroundTruth) {
  ASSERT_TRUE(ros::service::waitForService("sim/reset", ros::Duration(60)));
  std_srvs::Trigger reset;
  ASSERT_TRUE(ros::service::call("sim/reset", reset));
  moveToObserve();
  // The last two near the view's corners, where a lens bends most.
  const double spots[][3] = {
      {0.55, 0.02, 0.4}, {0.47, -0.09, -1.3}, {0.62, 0.10, 2.2}, {0.67, -0.13, 0.8}, {0.44, 0.13, -0.3}};
  for (const auto& s : spots) {
    vpp_msgs::SpawnCubes spawn;
    geometry_msgs::Pose pose;
    pose.position.x = s[0];
    pose.position.y = s[1];
    pose.position.z = 0.175;
    pose.orientation.w = std::cos(s[2] / 2);
    pose.orientation.z = std::sin(s[2] / 2);
    spawn.request.poses.push_back(pose);
    ASSERT_TRUE(ros::service::call("sim/spawn_cubes", spawn) && spawn.response.success);
    ros::Duration(0.2).sleep();
    ASSERT_TRUE(ros::service::waitForService("perception/detect", ros::Duration(60)));
    vpp_msgs::DetectCubes detect;
    detect.request.timeout = 30;
    ASSERT_TRUE(ros::service::call("perception/detect", detect));
    ASSERT_TRUE(detect.response.success) << detect.response.message;
    const auto& d = detect.response.detections;
    ASSERT_GE(d.chosen, 0);
    EXPECT_EQ(d.faces[d.chosen].status, vpp_msgs::CubeFace::OK);
    const Eigen::Isometry3d world_T_camera = tf2::transformToEigen(
        tf_buffer_->lookupTransform("world", d.header.frame_id, d.header.stamp, ros::Duration(5)));
    Eigen::Isometry3d camera_T_cube;
    tf2::fromMsg(d.faces[d.chosen].cube_pose, camera_T_cube);
    const Eigen::Vector3d seen = (world_T_camera * camera_T_cube).translation();
    const auto truth =
        ros::topic::waitForMessage<vpp_msgs::ObjectPoses>("ground_truth/cubes", ros::Duration(300));
    ASSERT_TRUE(truth && truth->poses.size() == 1);
    const Eigen::Vector3d t(truth->poses[0].position.x, truth->poses[0].position.y,
                            truth->poses[0].position.z);
    EXPECT_LT((seen - t).norm(), 0.002) << "seen " << seen.transpose() << " truth " << t.transpose();
  }
}

TEST_F(PerceptionNode, SubscribesToNothingUnderGroundTruth) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  ASSERT_TRUE(ros::master::execute("getSystemState", args, result, payload, true));
  const XmlRpc::XmlRpcValue& subscribers = payload[1];
  bool checked = false;
  for (int i = 0; i < subscribers.size(); ++i) {
    const std::string topic = subscribers[i][0];
    for (int j = 0; j < subscribers[i][1].size(); ++j) {
      const std::string node = subscribers[i][1][j];
      if (node.rfind("/vpp_perception", 0) == 0) {
        checked = true;
        EXPECT_NE(topic.rfind("/ground_truth", 0), 0u) << node << " subscribes to " << topic;
      }
    }
  }
  EXPECT_TRUE(checked) << "the perception node subscribes to nothing at all";
}

TEST_F(PerceptionNode, BadFramesGetAClearStatusAndTheNodeKeepsRunning) {
  ros::Publisher img_pub = nh_->advertise<sensor_msgs::Image>("/probe/image_raw", 1);
  ros::Publisher info_pub = nh_->advertise<sensor_msgs::CameraInfo>("/probe/camera_info", 1);
  std::mutex m;
  std::vector<vpp_msgs::CubeDetections> got;
  auto sub = nh_->subscribe<vpp_msgs::CubeDetections>("/probe/detections", 10, [&](const auto& msg) {
    std::lock_guard<std::mutex> l(m);
    got.push_back(*msg);
  });
  const ros::WallTime connect = ros::WallTime::now() + ros::WallDuration(30);
  while ((img_pub.getNumSubscribers() == 0 || info_pub.getNumSubscribers() == 0 ||
          sub.getNumPublishers() == 0) &&
         ros::WallTime::now() < connect) {
    ros::WallDuration(0.05).sleep();
  }
  auto send = [&](const std::string& encoding, int w, int h, int info_w, int info_h, uint8_t fill) {
    sensor_msgs::CameraInfo info;
    info.header.stamp = ros::Time::now() + ros::Duration(1e-3 * (got.size() + 1));
    info.header.frame_id = "camera_optical";
    info.width = info_w;
    info.height = info_h;
    info.K = {886.81, 0, 511.5, 0, 886.81, 511.5, 0, 0, 1};
    sensor_msgs::Image img;
    img.header = info.header;
    img.encoding = encoding;
    img.width = w;
    img.height = h;
    const int channels = encoding == "mono8" ? 1 : 3;
    img.step = channels * w;
    img.data.assign(static_cast<size_t>(img.step) * h, fill);
    const size_t before = got.size();
    info_pub.publish(info);
    img_pub.publish(img);
    const ros::WallTime until = ros::WallTime::now() + ros::WallDuration(10);
    while (ros::WallTime::now() < until) {
      {
        std::lock_guard<std::mutex> l(m);
        if (got.size() > before) return got.back();
      }
      ros::WallDuration(0.02).sleep();
    }
    return vpp_msgs::CubeDetections();
  };
  const auto mono = send("mono8", 1024, 1024, 1024, 1024, 0);
  EXPECT_EQ(mono.status, vpp_msgs::CubeDetections::BAD_IMAGE);
  EXPECT_NE(mono.message.find("encoding"), std::string::npos) << mono.message;
  const auto size = send("rgb8", 640, 480, 1024, 1024, 0);
  EXPECT_EQ(size.status, vpp_msgs::CubeDetections::BAD_IMAGE);
  EXPECT_NE(size.message.find("camera_info"), std::string::npos) << size.message;
  const auto empty = send("rgb8", 0, 0, 0, 0, 0);
  EXPECT_EQ(empty.status, vpp_msgs::CubeDetections::BAD_IMAGE);
  const auto black = send("rgb8", 1024, 1024, 1024, 1024, 0);
  EXPECT_EQ(black.status, vpp_msgs::CubeDetections::DARK_FRAME) << black.message;
  EXPECT_EQ(black.chosen, -1);
  EXPECT_TRUE(black.faces.empty()) << "no pose published as valid";
  // Still alive: its detect service answers.
  vpp_msgs::DetectCubes detect;
  detect.request.timeout = 0.5;
  EXPECT_TRUE(ros::service::call("/probe/detect", detect));
  EXPECT_FALSE(detect.response.success);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_perception_node");
  return RUN_ALL_TESTS();
}
