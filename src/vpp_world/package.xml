<?xml version="1.0"?>
<package format="2">
  <name>vpp_world</name>
  <version>0.1.0</version>
  <description>The shared description of the pick-and-place world, ROS-free: the cube's geometry
    and face frames, the scene's obstacles and places, the wrist camera's pinhole model, read
    from config/*.yaml with clear errors.</description>
  <maintainer email="vpp@example.invalid">vision_pick_place developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>eigen</build_depend>
  <build_depend>yaml-cpp</build_depend>
  <test_depend>rosunit</test_depend>
</package>
