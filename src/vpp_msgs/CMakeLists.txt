cmake_minimum_required(VERSION 3.10)
project(vpp_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs trajectory_msgs
  actionlib_msgs)

add_message_files(FILES GripperState.msg ObjectPoses.msg SceneContacts.msg CubeFace.msg CubeDetections.msg PlanOptions.msg
  MotionPlan.msg ServoStatus.msg FrameDemand.msg Box.msg TagDetection.msg TagDetections.msg PlanStep.msg
  PartDetection.msg PartDetections.msg ConveyorTruth.msg MovingGraspStatus.msg)
add_service_files(FILES SpawnCubes.srv DetectCubes.srv PlanToJoints.srv PlanToPose.srv PlanCartesian.srv
  ServoToCube.srv SetCameraFaults.srv PlanSequence.srv MotionLimits.srv DetectParts.srv)
add_action_files(FILES PickPlace.action)
generate_messages(DEPENDENCIES std_msgs geometry_msgs trajectory_msgs actionlib_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs trajectory_msgs actionlib_msgs)
