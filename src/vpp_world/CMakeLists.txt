cmake_minimum_required(VERSION 3.10)
project(vpp_world)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED urdfdom)

catkin_package(
  INCLUDE_DIRS include ${EIGEN3_INCLUDE_DIR}
  LIBRARIES vpp_world
)

include_directories(include ${EIGEN3_INCLUDE_DIR} ${YAML_CPP_INCLUDE_DIR} ${URDFDOM_INCLUDE_DIRS})

add_library(vpp_world src/yaml_reader.cpp src/cube_model.cpp src/scene_spec.cpp src/conveyor_spec.cpp src/camera_model.cpp
  src/robot_limits.cpp src/workspace_box.cpp src/task_config.cpp src/tag_model.cpp src/camera_mount.cpp
  src/part_model.cpp src/part_geometry.cpp)
target_link_libraries(vpp_world ${YAML_CPP_LIBRARIES} ${URDFDOM_LIBRARIES})

# The parts' .cao models and reference meshes, written from config/parts.yaml (make part-models).
add_executable(part_models src/part_models_main.cpp)
target_link_libraries(part_models vpp_world)

# robot_description with a hand-eye calibration's camera mount (launch files' command=).
add_executable(camera_mount_urdf src/camera_mount_urdf_main.cpp)
target_link_libraries(camera_mount_urdf vpp_world)

# Install space: the library, its headers and the nodes (catkin_make install).
install(TARGETS vpp_world camera_mount_urdf part_models
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/${PROJECT_NAME}/ DESTINATION ${CATKIN_PACKAGE_INCLUDE_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  # The repository's own config/, two levels up from this package (through the workspace link).
  get_filename_component(VPP_PKG_REAL "${CMAKE_CURRENT_SOURCE_DIR}" REALPATH)
  get_filename_component(VPP_ROOT "${VPP_PKG_REAL}/../.." ABSOLUTE)
  catkin_add_gtest(test_vpp_world test/test_cube_model.cpp test/test_scene_spec.cpp test/test_camera_model.cpp test/test_task_config.cpp
    test/test_json.cpp test/test_camera_mount.cpp test/test_tag_model.cpp test/test_part_model.cpp test/test_tool_args.cpp)
  target_link_libraries(test_vpp_world vpp_world gtest_main)
  target_compile_definitions(test_vpp_world PRIVATE VPP_CONFIG_DIR="${VPP_ROOT}/config"
    VPP_URDF="${VPP_ROOT}/urdf/iiwa14_2f85.urdf")
endif()
