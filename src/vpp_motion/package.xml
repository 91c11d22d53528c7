<?xml version="1.0"?>
<package format="2">
  <name>vpp_motion</name>
  <version>0.1.0</version>
  <description>Motion for the vision pick-and-place arm: KDL kinematics and IK from the URDF, a
    capsule collision model of the robot against the scene, OMPL planning (with the report's PRM as
    a baseline), time parameterisation and Cartesian moves; a ROS-free core and motion_node.</description>
  <maintainer email="vpp@example.invalid">vision_pick_place developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>vpp_world</depend>
  <depend>vpp_ros</depend>
  <depend>vpp_msgs</depend>
  <depend>kdl_parser</depend>
  <depend>roscpp</depend>
  <depend>trajectory_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>sensor_msgs</depend>
  <build_depend>liburdfdom-dev</build_depend>
  <build_depend>ompl</build_depend>
  <build_depend>liborocos-kdl-dev</build_depend>
  <depend>libfcl-dev</depend>
  <test_depend>rosunit</test_depend>
</package>
