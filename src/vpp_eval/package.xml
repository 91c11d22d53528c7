<?xml version="1.0"?>
<package format="2">
  <name>vpp_eval</name>
  <version>0.1.0</version>
  <description>Evaluation of the vision pick-and-place system, apart from the product: the
    benchmarks (bench_sim, bench_pose, bench_plan, bench_task), the demo drivers (render_scene,
    observe_demo, pick_place_demo), the simulated camera calibration, and the ground truth and
    placement judge they and the tests read. No product package depends on it.</description>
  <maintainer email="vpp@example.invalid">vision_pick_place developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>vpp_world</depend>
  <depend>vpp_ros</depend>
  <depend>vpp_sim</depend>
  <depend>vpp_perception</depend>
  <depend>vpp_motion</depend>
  <depend>vpp_task</depend>
  <depend>vpp_msgs</depend>
  <depend>control_msgs</depend>
  <depend>roscpp</depend>
  <depend>actionlib</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_ros</depend>
  <depend>tf2_eigen</depend>
  <depend>camera_calibration_parsers</depend>
  <build_depend>ompl</build_depend>
  <test_depend>rosunit</test_depend>
</package>
