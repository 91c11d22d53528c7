<?xml version="1.0"?>
<package format="2">
  <name>vpp_ros</name>
  <version>0.1.0</version>
  <description>What the nodes of vision_pick_place share over ROS: their private parameters
    read against documented ranges, with clear errors for bad values and unknown names.</description>
  <maintainer email="vpp@example.invalid">vision_pick_place developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
</package>
