<?xml version="1.0"?>
<package format="2">
  <name>control_msgs</name>
  <version>1.5.2</version>
  <description>
    The subset of control_msgs 1.5 that a trajectory controller and a gripper action server
    speak (FollowJointTrajectory, JointTolerance, GripperCommand), written here field for
    field so that the generated types are wire-identical (same md5sums) to the ROS package,
    which Debian does not ship. On a system that has control_msgs, this one overlays it.
  </description>
  <maintainer email="vpp@example.invalid">vision_pick_place developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>actionlib_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
