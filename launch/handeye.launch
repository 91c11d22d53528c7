<!-- make handeye: eye-in-hand calibration of the wrist camera. robot:=sim starts the MuJoCo
     cell with the tag board on the table (and the camera camera_mount_error off its URDF
     mount); robot:=hardware uses the drivers (as pick_place.launch) and a real board laid
     where q_observe sees it. Ends when handeye_node does, having written out_file. -->
<launch>
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="robot" default="sim" doc="sim: the MuJoCo cell; hardware: the drivers named below"/>
  <arg name="arm_action" default="arm_controller/follow_joint_trajectory" doc="control_msgs/FollowJointTrajectory of the arm"/>
  <arg name="joint_states" default="joint_states" doc="sensor_msgs/JointState of the arm"/>
  <arg name="camera" default="camera" doc="namespace of the wrist camera's image_raw and camera_info"/>
  <arg name="poses" default="12" doc="views of the board"/>
  <arg name="out_file" doc="the calibration file to write"/>
  <arg name="summary_file" default="" doc="JSON of the residuals (empty: none)"/>
  <arg name="camera_mount_error" default="" doc="robot:=sim: 'tx ty tz roll pitch yaw' (mm, deg) of the simulated camera (empty: sim.yaml's)"/>
  <arg name="sim" value="$(eval arg('robot') == 'sim')"/>
  <arg name="urdf" value="$(find vision_pick_place)/urdf/iiwa14_2f85.urdf"/>

  <param name="/use_sim_time" value="$(arg sim)"/>
  <include if="$(arg sim)" file="$(find vision_pick_place)/launch/sim.launch">
    <arg name="tag_board" value="true"/>
    <arg name="empty_table" value="true"/>
    <arg name="camera_mount_error" value="$(arg camera_mount_error)"/>
  </include>
  <group unless="$(arg sim)">
    <param name="robot_description" command="rosrun vpp_world camera_mount_urdf $(arg urdf)"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
      <remap from="joint_states" to="$(arg joint_states)"/>
    </node>
  </group>
  <include file="$(find vision_pick_place)/launch/motion.launch">
    <arg name="joint_states" value="$(arg joint_states)"/>
  </include>
  <node pkg="vpp_task" type="handeye_node" name="vpp_handeye" output="screen" required="true">
    <param name="urdf" value="$(arg urdf)"/>
    <param name="config_dir" value="$(find vision_pick_place)/config"/>
    <param name="arm_action" value="$(arg arm_action)"/>
    <param name="poses" value="$(arg poses)"/>
    <param name="out_file" value="$(arg out_file)"/>
    <param name="summary_file" value="$(arg summary_file)"/>
    <remap from="joint_states" to="$(arg joint_states)"/>
    <remap from="camera/image_raw" to="$(arg camera)/image_raw"/>
    <remap from="camera/camera_info" to="$(arg camera)/camera_info"/>
  </node>
</launch>
