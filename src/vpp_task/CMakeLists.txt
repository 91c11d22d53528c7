cmake_minimum_required(VERSION 3.10)
project(vpp_task)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS vpp_world vpp_ros vpp_motion vpp_perception vpp_msgs control_msgs trajectory_msgs roscpp actionlib tf2_ros tf2_eigen sensor_msgs image_transport)
find_package(Eigen3 REQUIRED)
find_package(VISP REQUIRED COMPONENTS visp_core visp_vs visp_visual_features)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES vpp_task_core vpp_task_node_adapters
  CATKIN_DEPENDS vpp_world vpp_ros vpp_motion vpp_perception vpp_msgs control_msgs trajectory_msgs roscpp actionlib
    tf2_ros tf2_eigen sensor_msgs image_transport
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR})

# ROS-free core: the servo law (ViSP stays out of the headers).
add_library(vpp_task_core src/ibvs.cpp src/grasp.cpp src/grasp_choice.cpp src/face_tracking.cpp src/outcome.cpp
  src/sequence.cpp
  src/sequence_search.cpp
  src/sequence_choice.cpp
  src/sequence_conveyor.cpp
  src/servo_loop.cpp
  src/moving_grasp.cpp
  src/part_grasp.cpp)
target_include_directories(vpp_task_core PRIVATE ${VISP_INCLUDE_DIRS})
target_link_libraries(vpp_task_core ${catkin_LIBRARIES} ${VISP_LIBRARIES})

# The node: one adapter per interface (include/vpp_task/node/), composed in src/task_node.cpp.
add_library(vpp_task_node_adapters src/task_node/joint_monitor.cpp src/task_node/goal_record.cpp
  src/task_node/goal_server.cpp src/task_node/arm_client.cpp src/task_node/gripper_client.cpp
  src/task_node/perception_client.cpp src/task_node/motion_client.cpp src/task_node/servo_runner.cpp
  src/task_node/belt_monitor.cpp)
add_dependencies(vpp_task_node_adapters ${catkin_EXPORTED_TARGETS})
target_link_libraries(vpp_task_node_adapters vpp_task_core ${catkin_LIBRARIES})
add_executable(task_node src/task_node.cpp)
add_dependencies(task_node ${catkin_EXPORTED_TARGETS})
target_link_libraries(task_node vpp_task_node_adapters vpp_task_core ${catkin_LIBRARIES})

# Eye-in-hand calibration of the wrist camera on the running robot (make handeye).
find_package(OpenCV REQUIRED COMPONENTS core imgproc)
add_executable(handeye_node src/handeye_node.cpp)
add_dependencies(handeye_node ${catkin_EXPORTED_TARGETS})
target_include_directories(handeye_node SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(handeye_node ${catkin_LIBRARIES} ${OpenCV_LIBS})

# Install space: the library, its headers and the nodes (catkin_make install).
install(TARGETS vpp_task_core vpp_task_node_adapters task_node handeye_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  get_filename_component(VPP_PKG_REAL "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  get_filename_component(VPP_ROOT "${VPP_PKG_REAL}/../.." ABSOLUTE)
  catkin_add_gtest(test_vpp_task test/test_ibvs.cpp test/test_grasp.cpp test/test_grasp_choice.cpp test/test_sequence.cpp
    test/test_face_tracking.cpp test/test_goal_queue.cpp test/test_outcome.cpp test/test_part_grasp.cpp
    test/test_target_motion.cpp test/test_moving_grasp.cpp)
  target_link_libraries(test_vpp_task vpp_task_core gtest_main)
  target_compile_definitions(test_vpp_task PRIVATE VPP_URDF="${VPP_ROOT}/urdf/iiwa14_2f85.urdf"
    VPP_CONFIG_DIR="${VPP_ROOT}/config")
  # The node's adapters that need no robot, over a real master (rostest).
  find_package(rostest REQUIRED)
  add_rostest_gtest(test_task_adapters test/adapters.test test/test_adapters.cpp)
  target_link_libraries(test_task_adapters vpp_task_node_adapters ${catkin_LIBRARIES})
  add_rostest_gtest(test_goal_server test/goal_server.test test/test_goal_server.cpp)
  target_link_libraries(test_goal_server vpp_task_node_adapters ${catkin_LIBRARIES})
  catkin_add_gtest(test_clock_watch test/test_clock_watch.cpp)
  target_link_libraries(test_clock_watch ${catkin_LIBRARIES} gtest_main)
endif()
