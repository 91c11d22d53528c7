# libFuzzer targets, built with Debian's clang apart from the catkin workspace (libFuzzer
# instruments the code it links, so the cores' sources are compiled here again):
#   fuzz_perception  vpp_perception's detector on random images
#   fuzz_trajectory  vpp_sim's trajectory validator on random trajectories
# scripts/run_fuzz.py configures, builds and runs them (make fuzz; make test runs it).
cmake_minimum_required(VERSION 3.10)
project(vpp_fuzz CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

get_filename_component(ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
set(SRC ${ROOT}/src)

find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc calib3d)
find_package(VISP REQUIRED COMPONENTS visp_core visp_vision)
find_package(PkgConfig REQUIRED)
pkg_check_modules(URDFDOM REQUIRED urdfdom)

set(SANITIZE -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
add_compile_options(-O1 -g -fno-omit-frame-pointer -Wall -Wextra ${SANITIZE})
include_directories(${SRC}/vpp_world/include ${SRC}/vpp_perception/include ${SRC}/vpp_sim/include
  ${EIGEN3_INCLUDE_DIR} ${YAML_CPP_INCLUDE_DIR} ${URDFDOM_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS} ${VISP_INCLUDE_DIRS})

add_library(fuzz_world STATIC ${SRC}/vpp_world/src/yaml_reader.cpp ${SRC}/vpp_world/src/cube_model.cpp
  ${SRC}/vpp_world/src/robot_limits.cpp)
target_link_libraries(fuzz_world ${YAML_CPP_LIBRARIES} ${URDFDOM_LIBRARIES})

add_library(fuzz_perception_core STATIC ${SRC}/vpp_perception/src/segmentation.cpp
  ${SRC}/vpp_perception/src/corners.cpp ${SRC}/vpp_perception/src/ordering.cpp
  ${SRC}/vpp_perception/src/posit.cpp ${SRC}/vpp_perception/src/pose.cpp ${SRC}/vpp_perception/src/detector.cpp)
target_link_libraries(fuzz_perception_core fuzz_world ${OpenCV_LIBS} ${VISP_LIBRARIES})

add_executable(fuzz_perception fuzz_perception.cpp)
target_compile_definitions(fuzz_perception PRIVATE VPP_CONFIG_DIR="${ROOT}/config")
target_link_libraries(fuzz_perception fuzz_perception_core -fsanitize=fuzzer,address,undefined)

add_executable(fuzz_trajectory fuzz_trajectory.cpp ${SRC}/vpp_sim/src/trajectory.cpp)
target_compile_definitions(fuzz_trajectory PRIVATE VPP_URDF="${ROOT}/urdf/iiwa14_2f85.urdf")
target_link_libraries(fuzz_trajectory fuzz_world -fsanitize=fuzzer,address,undefined)
