<!-- The whole system: simulator + robot_state_publisher, perception, motion and the task
     (its pick_place action). Headless by default. -->
<launch>
  <!-- Loopback unless ROS_IP (or ROS_HOSTNAME) says otherwise: README, "Network". -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="rviz" default="false" doc="open rviz on the cell"/>
  <arg name="headless" default="true" doc="no windows (rviz:=true opens one anyway)"/>
  <arg name="realtime_factor" default="0" doc="0: as fast as possible; 1: lockstep with wall time"/>
  <arg name="planner" default="rrtconnect"/>
  <arg name="pose_method" default="visp"/>
  <arg name="record" default="false" doc="record a bag of the run"/>
  <arg name="bag" default="$(env HOME)/.ros/pick_place.bag" doc="where record:=true writes"/>
  <arg name="record_images" default="false" doc="also record the perception debug image, throttled"/>
  <arg name="image_rate" default="2" doc="with record_images: overlay frames per simulated second"/>
  <arg name="image_scale" default="0.5" doc="with record_images: overlay size, of the camera's"/>

  <include file="$(find vision_pick_place)/launch/perception.launch">
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="realtime_factor" value="$(arg realtime_factor)"/>
    <arg name="pose_method" value="$(arg pose_method)"/>
    <arg name="debug_image_rate" value="$(eval arg('image_rate') if arg('record_images') else 0)"/>
    <arg name="debug_image_scale" value="$(eval arg('image_scale') if arg('record_images') else 1)"/>
  </include>
  <include file="$(find vision_pick_place)/launch/motion.launch">
    <arg name="planner" value="$(arg planner)"/>
  </include>
  <node pkg="vpp_task" type="task_node" name="vpp_task" output="screen" respawn="true" respawn_delay="1">
    <param name="urdf" value="$(find vision_pick_place)/urdf/iiwa14_2f85.urdf"/>
    <param name="config_dir" value="$(find vision_pick_place)/config"/>
  </node>
  <arg name="topics" value="/clock /tf /tf_static /joint_states /gripper/state /perception/detections
        /ground_truth/cubes /vpp_motion/planned_path /vpp_task/servo_status /pick_place/feedback /pick_place/result /pick_place/goal"/>
  <node if="$(eval arg('record') and not arg('record_images'))" pkg="rosbag" type="record" name="record"
        args="-O $(arg bag) $(arg topics)"/>
  <node if="$(eval arg('record') and arg('record_images'))" pkg="rosbag" type="record" name="record"
        args="-O $(arg bag) $(arg topics) /perception/debug_image"/>
</launch>
