<?xml version="1.0"?>
<package format="2">
  <name>vision_pick_place</name>
  <version>0.1.0</version>
  <description>The vision pick-and-place system: the robot description (urdf/), the cell's
    configuration (config/), system launch files (launch/) and system-level tests (test/).</description>
  <maintainer email="vpp@example.invalid">vision_pick_place developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>vpp_world</depend>
  <depend>vpp_sim</depend>
  <depend>vpp_perception</depend>
  <depend>vpp_ros</depend>
  <depend>vpp_motion</depend>
  <depend>vpp_task</depend>
  <depend>vpp_eval</depend>
  <depend>vpp_msgs</depend>
  <depend>control_msgs</depend>
  <depend>kdl_parser</depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>rosgraph_msgs</depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>image_proc</test_depend>
  <test_depend>camera_calibration</test_depend>
</package>
