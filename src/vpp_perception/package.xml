<?xml version="1.0"?>
<package format="2">
  <name>vpp_perception</name>
  <version>0.1.0</version>
  <description>Cube perception: blue faces, sub-pixel corners ordered by the red dot, and the
    face's 6-DoF pose by ViSP, by coplanar POSIT (in full and as the report's variant) and by
    OpenCV's IPPE; a ROS-free core and perception_node over it.</description>
  <maintainer email="vpp@example.invalid">vision_pick_place developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>vpp_world</depend>
  <depend>vpp_ros</depend>
  <depend>vpp_msgs</depend>
  <depend>roscpp</depend>
  <depend>image_transport</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>camera_calibration_parsers</depend>
  <build_depend>libvisp-dev</build_depend>
  <test_depend>rosunit</test_depend>
</package>
