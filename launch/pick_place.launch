<!-- The whole system: perception, motion and the task (its pick_place action) on the
     robot's standard interfaces. robot:=sim (default) starts the MuJoCo cell with
     robot_state_publisher; robot:=hardware starts no simulator and talks to the drivers
     named by the arguments below (README, "On the real robot"). Headless by default. -->
<launch>
  <!-- Loopback unless ROS_IP (or ROS_HOSTNAME) says otherwise: README, "Network". -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="robot" default="sim" doc="sim: the MuJoCo cell; hardware: the drivers named below"/>
  <arg name="use_sim_time" default="$(eval arg('robot') == 'sim')" doc="nodes on /clock (the simulator's)"/>
  <arg name="arm_action" default="arm_controller/follow_joint_trajectory"
       doc="control_msgs/FollowJointTrajectory of the arm (iiwa_stack: /iiwa/PositionJointInterface_trajectory_controller/follow_joint_trajectory)"/>
  <arg name="gripper_action" default="gripper_controller/gripper_cmd"
       doc="control_msgs/GripperCommand of the gripper (the Robotiq action server's action_server_name)"/>
  <arg name="joint_states" default="joint_states" doc="sensor_msgs/JointState of the arm and the finger (iiwa_stack: /iiwa/joint_states)"/>
  <arg name="camera" default="camera" doc="namespace of the wrist camera's image_raw and camera_info"/>
  <arg name="depth" default="$(arg camera)/depth/image_rect_raw" doc="the wrist camera's depth registered to its colour (16UC1 mm or 32FC1 m), camera_info beside it (a RealSense D405: $(arg camera)/aligned_depth_to_color/image_raw)"/>
  <arg name="rviz" default="false" doc="open rviz on the cell"/>
  <arg name="camera_mount" default="" doc="hand-eye calibration file (make handeye writes one): its camera mount replaces the URDF's in the task and in robot_description (empty: the URDF's)"/>
  <arg name="camera_mount_error" default="" doc="robot:=sim: 'tx ty tz roll pitch yaw' (mm, deg), the simulated camera off its URDF mount (empty: sim.yaml's)"/>
  <arg name="tag_board" default="" doc="robot:=sim: the AprilTag calibration board on the table (empty: none)"/>
  <arg name="realtime_factor" default="" doc="robot:=sim: 0 as fast as possible (the simulator's default; with conveyor:=true, 1: the belt does not wait for the nodes), 1 lockstep with wall time"/>
  <arg name="planner" default="" doc="(empty: motion's default, rrtconnect)"/>
  <arg name="conveyor" default="false" doc="scene.yaml's conveyor in the cell (robot:=sim: running, fed; the table starts empty): from_conveyor goals take cubes off it"/>
  <arg name="conveyor_speed" default="" doc="robot:=sim: the belt's speed, m/s (empty: scene.yaml's)"/>
  <arg name="feed_gap" default="" doc="robot:=sim: m of belt travel between the feeder's drops (empty: scene.yaml's)"/>
  <arg name="feeder" default="" doc="robot:=sim: false, no drops (empty: on)"/>
  <arg name="feed_seed" default="" doc="robot:=sim: the feeder's draws (empty: the node's default)"/>
  <arg name="feed_count" default="" doc="robot:=sim: the feeder's drops after each reset, at most (empty: no limit)"/>
  <arg name="conveyor_wait" default="" doc="s a from_conveyor goal waits for a cube to come into view (empty: the task's default)"/>
  <arg name="belt_encoder" default="conveyor/joint_states" doc="the belt's encoder, sensor_msgs/JointState (empty: the motion from the frames alone)"/>
  <arg name="pose_method" default="" doc="visp, posit, posit_baseline or ippe (empty: perception's default)"/>
  <arg name="record" default="false" doc="record a bag of the run"/>
  <arg name="bag" default="$(env HOME)/.ros/pick_place.bag" doc="where record:=true writes"/>
  <arg name="record_images" default="false" doc="also record the perception debug image, throttled"/>
  <arg name="image_rate" default="2" doc="with record_images: overlay frames per simulated second"/>
  <arg name="image_scale" default="0.5" doc="with record_images: overlay size, of the camera's"/>
  <!-- Any other value stops the launch with "name 'robot_must_be_sim_or_hardware' is not defined". -->
  <arg name="robot_checked" value="$(eval 'ok' if arg('robot') in ('sim', 'hardware') else robot_must_be_sim_or_hardware)"/>
  <arg name="sim" value="$(eval arg('robot') == 'sim')"/>
  <arg name="urdf" value="$(find vision_pick_place)/urdf/iiwa14_2f85.urdf"/>

  <param name="/use_sim_time" value="$(arg use_sim_time)"/>
  <include if="$(arg sim)" file="$(find vision_pick_place)/launch/sim.launch">
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="realtime_factor" value="$(eval arg('realtime_factor') if arg('realtime_factor') != '' else ('1' if arg('conveyor') else ''))"/>
    <arg name="camera_mount" value="$(arg camera_mount)"/>
    <arg name="camera_mount_error" value="$(arg camera_mount_error)"/>
    <arg name="tag_board" value="$(arg tag_board)"/>
    <arg name="conveyor" value="$(arg conveyor)"/>
    <arg name="conveyor_speed" value="$(arg conveyor_speed)"/>
    <arg name="feed_gap" value="$(arg feed_gap)"/>
    <arg name="feeder" value="$(arg feeder)"/>
    <arg name="feed_seed" value="$(arg feed_seed)"/>
    <arg name="feed_count" value="$(arg feed_count)"/>
  </include>
  <group unless="$(arg sim)">
    <param name="robot_description" command="rosrun vpp_world camera_mount_urdf $(arg urdf) $(arg camera_mount)"/>
    <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
      <param name="publish_frequency" value="100"/>
      <remap from="joint_states" to="$(arg joint_states)"/>
    </node>
  </group>

  <include file="$(find vision_pick_place)/launch/perception.launch">
    <arg name="sim" value="false"/>
    <arg name="camera" value="$(arg camera)"/>
    <arg name="depth" value="$(arg depth)"/>
    <arg name="pose_method" value="$(arg pose_method)"/>
    <arg name="debug_image_rate" value="$(eval arg('image_rate') if arg('record_images') else '')"/>
    <arg name="debug_image_scale" value="$(eval arg('image_scale') if arg('record_images') else '')"/>
  </include>
  <include file="$(find vision_pick_place)/launch/motion.launch">
    <arg name="planner" value="$(arg planner)"/>
    <arg name="joint_states" value="$(arg joint_states)"/>
    <arg name="conveyor" value="$(arg conveyor)"/>
  </include>
  <node pkg="vpp_task" type="task_node" name="vpp_task" output="screen" respawn="true" respawn_delay="1">
    <param name="urdf" value="$(arg urdf)"/>
    <param name="config_dir" value="$(find vision_pick_place)/config"/>
    <param name="arm_action" value="$(arg arm_action)"/>
    <param name="gripper_action" value="$(arg gripper_action)"/>
    <param name="camera_mount" value="$(arg camera_mount)"/>
    <param name="conveyor" value="$(arg conveyor)"/>
    <param name="belt_encoder" value="$(arg belt_encoder)"/>
    <param if="$(eval arg('conveyor_wait') != '')" name="conveyor_wait" value="$(arg conveyor_wait)"/>
    <remap from="joint_states" to="$(arg joint_states)"/>
    <remap from="camera/camera_info" to="$(arg camera)/camera_info"/>
  </node>
  <arg name="topics" value="/clock /tf /tf_static $(arg joint_states) /gripper/state /perception/detections
        /ground_truth/cubes /vpp_motion/planned_path /vpp_task/servo_status /vpp_task/moving_grasp /conveyor/joint_states /ground_truth/conveyor /pick_place/feedback /pick_place/result /pick_place/goal"/>
  <node if="$(eval arg('record') and not arg('record_images'))" pkg="rosbag" type="record" name="record"
        args="-O $(arg bag) $(arg topics)"/>
  <node if="$(eval arg('record') and arg('record_images'))" pkg="rosbag" type="record" name="record"
        args="-O $(arg bag) $(arg topics) /perception/debug_image"/>
</launch>
