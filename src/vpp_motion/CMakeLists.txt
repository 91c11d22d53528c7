cmake_minimum_required(VERSION 3.10)
project(vpp_motion)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED COMPONENTS vpp_world vpp_ros vpp_msgs kdl_parser roscpp trajectory_msgs geometry_msgs
  visualization_msgs sensor_msgs)
find_package(Eigen3 REQUIRED)
find_package(ompl REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(fcl REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED urdfdom)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES vpp_motion_core
  CATKIN_DEPENDS vpp_world vpp_ros vpp_msgs kdl_parser roscpp trajectory_msgs geometry_msgs visualization_msgs
    sensor_msgs
)

include_directories(include ${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${OMPL_INCLUDE_DIRS}
  ${orocos_kdl_INCLUDE_DIRS} ${URDFDOM_INCLUDE_DIRS})

# ROS-free core (kdl_parser is a plain library over urdfdom).
add_library(vpp_motion_core
  src/geometry.cpp
  src/kinematics.cpp
  src/collision_model.cpp
  src/path_check.cpp
  src/baseline_prm.cpp
  src/planner.cpp
  src/time_parameterization.cpp
  src/blend.cpp
  src/cartesian.cpp
  src/plan_policy.cpp
  src/fcl_world.cpp)
find_package(Threads REQUIRED)
target_link_libraries(vpp_motion_core Threads::Threads ${vpp_world_LIBRARIES} ${kdl_parser_LIBRARIES} ${orocos_kdl_LIBRARIES}
  ${OMPL_LIBRARIES} ${URDFDOM_LIBRARIES} fcl)

# The node: services over the core.
add_executable(motion_node src/motion_node.cpp)
add_dependencies(motion_node ${catkin_EXPORTED_TARGETS})
target_link_libraries(motion_node vpp_motion_core ${catkin_LIBRARIES})

# Install space: the library, its headers and the nodes (catkin_make install).
install(TARGETS vpp_motion_core motion_node
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  get_filename_component(VPP_PKG_REAL "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  get_filename_component(VPP_ROOT "${VPP_PKG_REAL}/../.." ABSOLUTE)
  set(VPP_DEFS VPP_URDF="${VPP_ROOT}/urdf/iiwa14_2f85.urdf" VPP_CONFIG_DIR="${VPP_ROOT}/config")
  catkin_add_gtest(test_vpp_motion test/test_geometry.cpp test/test_kinematics.cpp test/test_collision_model.cpp
    test/test_planner.cpp test/test_blend.cpp test/test_plan_policy.cpp test/test_fcl_world.cpp)
  target_link_libraries(test_vpp_motion vpp_motion_core gtest_main)
  target_compile_definitions(test_vpp_motion PRIVATE ${VPP_DEFS})
endif()
