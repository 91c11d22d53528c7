cmake_minimum_required(VERSION 3.10)
project(vision_pick_place)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
add_compile_options(-Wall -Wextra)

# The system's package: launch files, config, the URDF and the system-level tests.
find_package(catkin REQUIRED COMPONENTS vpp_world vpp_ros vpp_sim vpp_perception vpp_motion vpp_task vpp_eval vpp_msgs control_msgs kdl_parser roscpp
  actionlib tf2_ros tf2_eigen sensor_msgs std_srvs rosgraph_msgs)
catkin_package(CATKIN_DEPENDS vpp_world vpp_ros vpp_sim vpp_perception vpp_motion vpp_task vpp_eval vpp_msgs control_msgs kdl_parser roscpp actionlib
  tf2_ros tf2_eigen sensor_msgs std_srvs rosgraph_msgs)

# Install space: everything `roslaunch vision_pick_place pick_place.launch` needs.
# The workspace links to the repository's folders: install the files there (the relative
# links would dangle in an install space), through the repository's root.
set(VPP_REPO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/../../..")
#catkin_lint: ignore_once external_directory
install(DIRECTORY ${VPP_REPO_ROOT}/config ${VPP_REPO_ROOT}/launch ${VPP_REPO_ROOT}/urdf
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(CODE "file(REMOVE ${CMAKE_INSTALL_PREFIX}/${CATKIN_PACKAGE_SHARE_DESTINATION}/package.xml)")
#catkin_lint: ignore_once external_file
install(FILES ${VPP_REPO_ROOT}/package.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/viz_markers.py scripts/viz_bag.py scripts/plot_bag.py
  DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  find_package(Eigen3 REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(URDFDOM REQUIRED urdfdom)
  find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
  include_directories(${catkin_INCLUDE_DIRS} ${EIGEN3_INCLUDE_DIR} ${MUJOCO_INCLUDE_DIR})
  set(VPP_DEFS VPP_URDF="${PROJECT_SOURCE_DIR}/urdf/iiwa14_2f85.urdf"
               VPP_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")

  # The robot description and the scene: URDF facts, FK agreement (KDL, MuJoCo, the
  # seed's DH table), the compiled scene, the camera at q_ob, the renderer.
  catkin_add_gtest(test_robot_model test/test_urdf.cpp test/test_fk_agreement.cpp test/seed_dh.cpp)
  target_link_libraries(test_robot_model ${catkin_LIBRARIES} ${URDFDOM_LIBRARIES} gtest_main)
  target_compile_definitions(test_robot_model PRIVATE ${VPP_DEFS})

  # control_msgs as a real ROS system has them (md5sums).
  catkin_add_gtest(test_control_msgs test/test_control_msgs_md5.cpp)
  add_dependencies(test_control_msgs ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_control_msgs ${catkin_LIBRARIES} gtest_main)

  catkin_add_gtest(test_scene test/test_scene.cpp)
  target_link_libraries(test_scene ${catkin_LIBRARIES} gtest_main)
  target_compile_definitions(test_scene PRIVATE ${VPP_DEFS})

  find_package(OpenCV REQUIRED COMPONENTS core imgproc)
  # Each node's README parameter table against its declarations (make param-docs rewrites them).
  get_filename_component(VPP_PACKAGE_XML "${PROJECT_SOURCE_DIR}/package.xml" REALPATH)
  get_filename_component(VPP_REPO_ROOT "${VPP_PACKAGE_XML}" DIRECTORY)
  catkin_add_gtest(test_param_docs test/test_param_docs.cpp)
  target_link_libraries(test_param_docs ${catkin_LIBRARIES} ${OpenCV_LIBS} gtest_main)
  target_include_directories(test_param_docs SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_compile_definitions(test_param_docs PRIVATE VPP_REPO_ROOT="${VPP_REPO_ROOT}")

  # The renderer once per GL backend (a process can use only one).
  foreach(backend egl osmesa)
    catkin_add_gtest(test_render_${backend} test/test_render.cpp)
    target_link_libraries(test_render_${backend} ${catkin_LIBRARIES} ${OpenCV_LIBS} gtest_main)
    target_compile_definitions(test_render_${backend} PRIVATE ${VPP_DEFS} VPP_TEST_GL_BACKEND="${backend}")
  endforeach()
endif()

if(CATKIN_ENABLE_TESTING)
  # rostest integrations: the nodes through their ROS interfaces on a real master.
  add_rostest_gtest(test_sim_interface test/sim.test test/test_sim_interface.cpp)
  add_dependencies(test_sim_interface ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_sim_interface ${catkin_LIBRARIES} ${OpenCV_LIBS})
  target_compile_definitions(test_sim_interface PRIVATE ${VPP_DEFS})
  add_rostest_gtest(test_perception_node test/perception.test test/test_perception_node.cpp)
  add_dependencies(test_perception_node ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_perception_node ${catkin_LIBRARIES})
  target_compile_definitions(test_perception_node PRIVATE ${VPP_DEFS})
  # The same detection case on a camera with lens distortion (its CameraInfo from a file).
  add_rostest(test/perception_distorted.test DEPENDENCIES test_perception_node)
  add_rostest_gtest(test_motion_node test/motion.test test/test_motion_node.cpp)
  add_dependencies(test_motion_node ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_motion_node ${catkin_LIBRARIES})
  target_compile_definitions(test_motion_node PRIVATE ${VPP_DEFS})
  add_rostest_gtest(test_task_node test/task.test test/test_task_node.cpp)
  add_dependencies(test_task_node ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_task_node ${catkin_LIBRARIES})
  target_compile_definitions(test_task_node PRIVATE ${VPP_DEFS})
  add_rostest(test/release.test DEPENDENCIES test_task_node)
  # The task node's robot-facing adapters (vpp_task's vpp_task_node_adapters), each driven alone.
  add_rostest_gtest(test_robot_adapters test/robot_adapters.test test/test_robot_adapters.cpp)
  add_dependencies(test_robot_adapters ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_robot_adapters ${catkin_LIBRARIES})
  target_compile_definitions(test_robot_adapters PRIVATE ${VPP_DEFS})
  # The stack with robot:=hardware on the simulator alone under a real robot's names.
  add_rostest_gtest(test_hardware_names test/hardware.test test/test_hardware_names.cpp)
  add_dependencies(test_hardware_names ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_hardware_names ${catkin_LIBRARIES})
  target_compile_definitions(test_hardware_names PRIVATE ${VPP_DEFS})
  add_rostest_gtest(test_clutter test/clutter.test test/test_clutter.cpp)
  add_dependencies(test_clutter ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_clutter ${catkin_LIBRARIES})
  target_compile_definitions(test_clutter PRIVATE ${VPP_DEFS})
  # Parts without markers picked by depth and their CAD models, among objects no part matches.
  add_rostest_gtest(test_parts test/parts.test test/test_parts.cpp)
  add_dependencies(test_parts ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_parts ${catkin_LIBRARIES})
  target_compile_definitions(test_parts PRIVATE ${VPP_DEFS})
  # Cubes taken off the moving belt (issue 42).
  add_rostest_gtest(test_conveyor_task test/conveyor.test test/test_conveyor_task.cpp)
  add_dependencies(test_conveyor_task ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_conveyor_task ${catkin_LIBRARIES})
  target_compile_definitions(test_conveyor_task PRIVATE ${VPP_DEFS})
  add_rostest_gtest(test_faults test/faults.test test/test_faults.cpp)
  add_dependencies(test_faults ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_faults ${catkin_LIBRARIES})
  target_compile_definitions(test_faults PRIVATE ${VPP_DEFS})
  add_rostest_gtest(test_respawn test/respawn.test test/test_respawn.cpp)
  add_dependencies(test_respawn ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_respawn ${catkin_LIBRARIES})
  target_compile_definitions(test_respawn PRIVATE ${VPP_DEFS})
  # The perception node's AprilTags on the simulated hand-eye board, against where it lies.
  add_rostest_gtest(test_perception_tags test/tags.test test/test_perception_tags.cpp)
  add_dependencies(test_perception_tags ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_perception_tags ${catkin_LIBRARIES})
  target_compile_definitions(test_perception_tags PRIVATE ${VPP_DEFS})
  # make handeye's node with the simulated camera off its mount, against the truth.
  add_rostest_gtest(test_handeye_node test/handeye.test test/test_handeye_node.cpp)
  add_dependencies(test_handeye_node ${catkin_EXPORTED_TARGETS})
  target_link_libraries(test_handeye_node ${catkin_LIBRARIES})
  target_compile_definitions(test_handeye_node PRIVATE ${VPP_DEFS})
  # Every node started with bad and unknown parameters (python test node).
  add_rostest(test/params.test)
  # make viz: a bag recorded by the test itself, rendered offscreen (python test node).
  add_rostest(test/viz.test)
  # image_proc and camera_calibration's check on the distorted stream (python test node).
  add_rostest(test/camera_tools.test)
  # make bench-task BACKEND=slurm through a private single-node Slurm (python test node).
  add_rostest(test/slurm.test)
endif()
