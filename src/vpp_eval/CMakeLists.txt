cmake_minimum_required(VERSION 3.10)
project(vpp_eval)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# Evaluation code: it may read the simulator's ground truth; the product never links it.
find_package(catkin REQUIRED COMPONENTS vpp_world vpp_ros vpp_sim vpp_perception vpp_motion vpp_task vpp_msgs control_msgs roscpp
  actionlib sensor_msgs std_srvs tf2_ros tf2_eigen camera_calibration_parsers)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(ompl REQUIRED)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES vpp_eval_path_check
  CATKIN_DEPENDS vpp_world vpp_ros vpp_sim vpp_perception vpp_motion vpp_task vpp_msgs control_msgs roscpp actionlib sensor_msgs
    std_srvs tf2_ros tf2_eigen camera_calibration_parsers
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${MUJOCO_INCLUDE_DIR} ${OMPL_INCLUDE_DIRS})
include_directories(SYSTEM ${OpenCV_INCLUDE_DIRS})

# ROS-free benchmarks and tools over the libraries.
add_executable(bench_sim src/bench_sim_main.cpp)
target_link_libraries(bench_sim ${vpp_sim_LIBRARIES})
add_executable(render_scene src/render_scene_main.cpp)
target_link_libraries(render_scene ${vpp_sim_LIBRARIES} ${OpenCV_LIBS})
add_executable(bench_pose src/bench_pose_main.cpp)
target_link_libraries(bench_pose ${vpp_perception_LIBRARIES} ${vpp_sim_LIBRARIES} ${OpenCV_LIBS})
add_executable(bench_part_pose src/bench_part_pose_main.cpp)
target_link_libraries(bench_part_pose vpp_eval_part_error ${vpp_perception_LIBRARIES} ${vpp_sim_LIBRARIES} ${OpenCV_LIBS})
add_executable(bench_handeye src/bench_handeye_main.cpp)
target_link_libraries(bench_handeye ${vpp_perception_LIBRARIES} ${vpp_sim_LIBRARIES} ${OpenCV_LIBS})
add_executable(handeye_error src/handeye_error_main.cpp)
target_link_libraries(handeye_error ${vpp_perception_LIBRARIES} ${vpp_sim_LIBRARIES})
add_executable(calibrate_camera src/calibrate_camera_main.cpp)
target_link_libraries(calibrate_camera ${catkin_LIBRARIES} ${OpenCV_LIBS})
# bench_plan's independent check of planned paths (MuJoCo's contacts).
add_library(vpp_eval_part_error src/part_pose_error.cpp)
target_link_libraries(vpp_eval_part_error ${vpp_world_LIBRARIES})
add_library(vpp_eval_path_check src/mujoco_path_check.cpp)
target_link_libraries(vpp_eval_path_check ${vpp_motion_LIBRARIES} ${vpp_sim_LIBRARIES})
add_executable(bench_plan src/bench_plan_main.cpp)
target_link_libraries(bench_plan vpp_eval_path_check ${vpp_motion_LIBRARIES} ${vpp_sim_LIBRARIES} ${vpp_ros_LIBRARIES}
  ${OMPL_LIBRARIES})
# The box-and-capsule collision model against FCL on the same configurations.
add_executable(bench_collision src/bench_collision_main.cpp)
target_link_libraries(bench_collision ${vpp_motion_LIBRARIES} ${vpp_task_LIBRARIES} ${vpp_world_LIBRARIES}
  ${vpp_ros_LIBRARIES})

# Nodes: the demo's drivers and one stack's share of the task benchmark.
add_executable(observe_demo src/observe_demo_node.cpp)
add_dependencies(observe_demo ${catkin_EXPORTED_TARGETS})
target_link_libraries(observe_demo ${catkin_LIBRARIES} ${OpenCV_LIBS})
add_executable(pick_place_demo src/pick_place_demo_node.cpp)
add_dependencies(pick_place_demo ${catkin_EXPORTED_TARGETS})
target_link_libraries(pick_place_demo ${catkin_LIBRARIES})
add_executable(bench_task src/bench_task_node.cpp)
add_dependencies(bench_task ${catkin_EXPORTED_TARGETS})
target_link_libraries(bench_task ${catkin_LIBRARIES} ${OMPL_LIBRARIES})
add_executable(bench_clutter src/bench_clutter_node.cpp)
add_dependencies(bench_clutter ${catkin_EXPORTED_TARGETS})
target_link_libraries(bench_clutter ${catkin_LIBRARIES})
add_executable(bench_mixed src/bench_mixed_node.cpp)
add_dependencies(bench_mixed ${catkin_EXPORTED_TARGETS})
target_link_libraries(bench_mixed ${catkin_LIBRARIES})
add_executable(bench_chaos src/bench_chaos_node.cpp)
add_dependencies(bench_chaos ${catkin_EXPORTED_TARGETS})
target_link_libraries(bench_chaos ${catkin_LIBRARIES})

install(TARGETS vpp_eval_path_check bench_sim render_scene bench_pose calibrate_camera bench_plan observe_demo pick_place_demo bench_task bench_clutter bench_mixed bench_chaos
  bench_handeye handeye_error bench_part_pose vpp_eval_part_error bench_collision
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  get_filename_component(VPP_PKG_REAL "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  get_filename_component(VPP_ROOT "${VPP_PKG_REAL}/../.." ABSOLUTE)
  # The perception core on frames from the product's renderer, against ground truth.
  catkin_add_gtest(test_perception_rendered test/test_perception_rendered.cpp)
  target_link_libraries(test_perception_rendered ${catkin_LIBRARIES} ${OpenCV_LIBS} gtest_main)
  target_include_directories(test_perception_rendered PRIVATE src)
  target_compile_definitions(test_perception_rendered PRIVATE VPP_CONFIG_DIR="${VPP_ROOT}/config"
    VPP_URDF="${VPP_ROOT}/urdf/iiwa14_2f85.urdf")
  # bench_plan's MuJoCo check: free configurations have no contact, held or not; one in the table has.
  catkin_add_gtest(test_mujoco_path_check test/test_mujoco_path_check.cpp)
  target_link_libraries(test_mujoco_path_check vpp_eval_path_check ${catkin_LIBRARIES} gtest_main)
  target_compile_definitions(test_mujoco_path_check PRIVATE VPP_CONFIG_DIR="${VPP_ROOT}/config"
    VPP_URDF="${VPP_ROOT}/urdf/iiwa14_2f85.urdf")
  # AprilTags painted in the renderer: detection, statuses and pose against ground truth.
  catkin_add_gtest(test_parts_rendered test/test_parts_rendered.cpp)
  target_link_libraries(test_parts_rendered vpp_eval_part_error ${catkin_LIBRARIES} ${OpenCV_LIBS} gtest_main)
  target_compile_definitions(test_parts_rendered PRIVATE VPP_CONFIG_DIR="${VPP_ROOT}/config"
    VPP_URDF="${VPP_ROOT}/urdf/iiwa14_2f85.urdf")
  catkin_add_gtest(test_tags_rendered test/test_tags_rendered.cpp)
  target_link_libraries(test_tags_rendered ${catkin_LIBRARIES} ${OpenCV_LIBS} gtest_main)
  target_compile_definitions(test_tags_rendered PRIVATE VPP_CONFIG_DIR="${VPP_ROOT}/config"
    VPP_URDF="${VPP_ROOT}/urdf/iiwa14_2f85.urdf")
endif()
