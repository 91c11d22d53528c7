cmake_minimum_required(VERSION 3.10)
project(control_msgs)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs trajectory_msgs actionlib_msgs)

add_message_files(FILES JointTolerance.msg GripperCommand.msg)
add_action_files(FILES FollowJointTrajectory.action GripperCommand.action)
generate_messages(DEPENDENCIES std_msgs trajectory_msgs actionlib_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs trajectory_msgs actionlib_msgs)
