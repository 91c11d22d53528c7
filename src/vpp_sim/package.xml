<?xml version="1.0"?>
<package format="2">
  <name>vpp_sim</name>
  <version>0.1.0</version>
  <description>MuJoCo 2.2 simulation of the vision pick-and-place cell: the scene built from the
    URDF and config/, offscreen rendering of its cameras (OSMesa).</description>
  <maintainer email="vpp@example.invalid">vision_pick_place developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>vpp_world</depend>
  <depend>vpp_ros</depend>
  <depend>vpp_msgs</depend>
  <depend>control_msgs</depend>
  <depend>camera_calibration_parsers</depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>image_transport</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <build_depend>liburdfdom-dev</build_depend>
  <build_depend>libapriltag-dev</build_depend>
  <test_depend>rosunit</test_depend>
</package>
