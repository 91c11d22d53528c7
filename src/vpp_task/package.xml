<?xml version="1.0"?>
<package format="2">
  <name>vpp_task</name>
  <version>0.1.0</version>
  <description>The pick-and-place task: the ROS-free sequence (observe, pick, servo, place, verify)
    over ports, the second-look servo law (ViSP IBVS on the face's four corners, mapped to joint
    velocities through vpp_motion's Jacobian), and task_node, its PickPlace action server.</description>
  <maintainer email="vpp@example.invalid">vision_pick_place developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>vpp_world</depend>
  <depend>vpp_ros</depend>
  <depend>vpp_motion</depend>
  <depend>vpp_perception</depend>
  <depend>image_transport</depend>
  <depend>vpp_msgs</depend>
  <depend>control_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>sensor_msgs</depend>
  <build_depend>libvisp-dev</build_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
</package>
