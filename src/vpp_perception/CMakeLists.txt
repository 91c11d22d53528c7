cmake_minimum_required(VERSION 3.10)
project(vpp_perception)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS vpp_world vpp_ros vpp_msgs roscpp image_transport sensor_msgs tf2_ros
  tf2_eigen camera_calibration_parsers)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(VISP REQUIRED COMPONENTS visp_core visp_vision visp_detection visp_mbt visp_me visp_klt)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES vpp_perception_core
  CATKIN_DEPENDS vpp_world vpp_ros vpp_msgs roscpp image_transport sensor_msgs tf2_ros tf2_eigen
    camera_calibration_parsers
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})

# ROS-free core: ViSP only inside pose.cpp, tags.cpp, handeye.cpp and part_tracker.cpp.
add_library(vpp_perception_core src/segmentation.cpp src/corners.cpp src/ordering.cpp src/posit.cpp src/pose.cpp
  src/detector.cpp src/calibration.cpp src/debug_overlay.cpp src/tags.cpp src/handeye.cpp
  src/depth_objects.cpp src/part_tracker.cpp src/part_pose.cpp src/part_detector.cpp)
target_include_directories(vpp_perception_core PRIVATE ${VISP_INCLUDE_DIRS})
target_link_libraries(vpp_perception_core ${vpp_world_LIBRARIES} ${OpenCV_LIBS} ${VISP_LIBRARIES})

# The node: a thin ROS adapter over the core.
add_executable(perception_node src/perception_node.cpp src/part_service.cpp)
add_dependencies(perception_node ${catkin_EXPORTED_TARGETS})
target_link_libraries(perception_node vpp_perception_core ${catkin_LIBRARIES})

# Install space: the library, its headers and the nodes (catkin_make install).
install(TARGETS vpp_perception_core perception_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  get_filename_component(VPP_PKG_REAL "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  get_filename_component(VPP_ROOT "${VPP_PKG_REAL}/../.." ABSOLUTE)
  catkin_add_gtest(test_perception_core test/test_pose.cpp test/test_ordering.cpp test/test_detector.cpp
    test/test_debug_overlay.cpp test/test_handeye.cpp test/test_image_message.cpp test/test_part_detector.cpp)
  target_link_libraries(test_perception_core vpp_perception_core ${catkin_LIBRARIES} gtest_main)
  target_compile_definitions(test_perception_core PRIVATE VPP_CONFIG_DIR="${VPP_ROOT}/config")
endif()
