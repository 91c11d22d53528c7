// rostest (hardware.test): the stack started with robot:=hardware against the simulator
// alone under a real robot's names places a cube, and nothing of it used the
// simulator's own names. Ground truth is read by the test only.
#include <gtest/gtest.h>
#include <ros/master.h>
#include <ros/ros.h>

#include <set>
#include <string>

#include "task_test_util.h"

namespace {

std::set<std::string> advertisedTopics() {
  ros::master::V_TopicInfo topics;
  EXPECT_TRUE(ros::master::getTopics(topics));
  std::set<std::string> names;
  for (const auto& t : topics) names.insert(t.name);
  return names;
}

TEST(HardwareNames, TheStackOnAHardwareRobotsNamesPlacesACube) {
  vpp_test::pickAndPlace(11, "table_spot", 0.7);
  const std::set<std::string> topics = advertisedTopics();
  // The hardware's names carried the run...
  for (const char* used : {"/iiwa/joint_states", "/wrist_camera/image_raw", "/wrist_camera/camera_info",
                           "/iiwa/PositionJointInterface_trajectory_controller/follow_joint_trajectory/goal",
                           "/robotiq/gripper/goal"})
    EXPECT_TRUE(topics.count(used)) << used << " is not advertised";
  // ...and the simulator's defaults were never advertised by anyone.
  for (const char* unused :
       {"/joint_states", "/camera/image_raw", "/camera/camera_info",
        "/arm_controller/follow_joint_trajectory/goal", "/gripper_controller/gripper_cmd/goal"})
    EXPECT_FALSE(topics.count(unused)) << unused << " is advertised";
}

}  // namespace

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_hardware_names");
  ros::NodeHandle nh;
  return RUN_ALL_TESTS();
}
