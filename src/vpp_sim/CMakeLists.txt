cmake_minimum_required(VERSION 3.10)
project(vpp_sim)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS vpp_world vpp_ros vpp_msgs control_msgs camera_calibration_parsers roscpp actionlib image_transport sensor_msgs
  std_srvs rosgraph_msgs tf2_ros tf2_eigen)
find_package(Eigen3 REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED urdfdom)
# EGL and OSMesa are opened at run time (gl_context.cpp); only their headers are needed.
pkg_check_modules(OSMESA REQUIRED osmesa)
pkg_check_modules(EGL REQUIRED egl)
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
# The tag bitmaps come from the apriltag library's family codes (tag_textures.cpp).
find_library(APRILTAG_LIBRARY apriltag REQUIRED)
find_library(APRILTAG_UTILS_LIBRARY apriltag-utils REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES vpp_sim_core
  CATKIN_DEPENDS vpp_world vpp_ros vpp_msgs control_msgs camera_calibration_parsers roscpp actionlib image_transport sensor_msgs std_srvs
    rosgraph_msgs tf2_ros tf2_eigen
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${MUJOCO_INCLUDE_DIR}
  ${URDFDOM_INCLUDE_DIRS})

# ROS-free core: scene building, model loading, offscreen rendering.
add_library(vpp_sim_core
  src/sim_options.cpp
  src/camera_schedule.cpp
  src/mjcf_builder.cpp
  src/mujoco_model.cpp
  src/trajectory.cpp
  src/simulator.cpp
  src/simulator_objects.cpp
  src/simulator_conveyor.cpp
  src/conveyor_drive.cpp
  src/contact_monitor.cpp
  src/harness_ik.cpp
  src/gl_context.cpp
  src/offscreen_renderer.cpp
  src/depth_sensor.cpp
  src/tag_textures.cpp)
target_link_libraries(vpp_sim_core ${vpp_world_LIBRARIES} ${URDFDOM_LIBRARIES} ${CMAKE_DL_LIBS}
  ${MUJOCO_LIBRARY} ${APRILTAG_LIBRARY} ${APRILTAG_UTILS_LIBRARY})

# A calibration's lens distortion put into rendered frames (apart: the core needs no OpenCV).
add_library(vpp_sim_lens src/lens_distortion.cpp)
target_include_directories(vpp_sim_lens SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(vpp_sim_lens ${OpenCV_LIBS})

# The node: a thin ROS adapter over the core.
add_executable(sim_node src/sim_node.cpp src/camera_info_file.cpp src/depth_stream.cpp src/conveyor_adapter.cpp src/simulator_from_params.cpp)
add_dependencies(sim_node ${catkin_EXPORTED_TARGETS})
target_link_libraries(sim_node vpp_sim_core vpp_sim_lens ${catkin_LIBRARIES})

# Install space: the library, its headers and the nodes (catkin_make install).
install(TARGETS vpp_sim_core vpp_sim_lens sim_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The repository's own config/, two levels up from this package (through the workspace link).
  get_filename_component(VPP_PKG_REAL "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  get_filename_component(VPP_ROOT "${VPP_PKG_REAL}/../.." ABSOLUTE)
  catkin_add_gtest(test_sim_options test/test_sim_options.cpp)
  target_link_libraries(test_sim_options vpp_sim_core gtest_main)
  target_compile_definitions(test_sim_options PRIVATE VPP_CONFIG_DIR="${VPP_ROOT}/config")
  catkin_add_gtest(test_camera_schedule test/test_camera_schedule.cpp)
  target_link_libraries(test_camera_schedule vpp_sim_core gtest_main)
  catkin_add_gtest(test_trajectory test/test_trajectory.cpp)
  target_link_libraries(test_trajectory vpp_sim_core gtest_main)
  catkin_add_gtest(test_lens_distortion test/test_lens_distortion.cpp)
  target_link_libraries(test_lens_distortion vpp_sim_lens ${OpenCV_LIBS} gtest_main)
  catkin_add_gtest(test_depth_sensor test/test_depth_sensor.cpp)
  target_link_libraries(test_depth_sensor vpp_sim_core gtest_main)
  catkin_add_gtest(test_simulator test/test_simulator.cpp)
  target_link_libraries(test_simulator vpp_sim_core gtest_main)
  target_compile_definitions(test_simulator PRIVATE VPP_CONFIG_DIR="${VPP_ROOT}/config"
    VPP_URDF="${VPP_ROOT}/urdf/iiwa14_2f85.urdf")
  catkin_add_gtest(test_conveyor test/test_conveyor.cpp)
  target_link_libraries(test_conveyor vpp_sim_core gtest_main)
  target_compile_definitions(test_conveyor PRIVATE VPP_CONFIG_DIR="${VPP_ROOT}/config"
    VPP_URDF="${VPP_ROOT}/urdf/iiwa14_2f85.urdf")
endif()
