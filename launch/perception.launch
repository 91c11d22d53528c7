<!-- The perception node on the wrist camera, with the simulated cell unless sim:=false.
     camera: the namespace of the camera driver's image_raw and camera_info. -->
<launch>
  <!-- Loopback unless ROS_IP (or ROS_HOSTNAME) says otherwise: README, "Network". -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="pose_method" default="" doc="visp, posit, posit_baseline or ippe (empty: the node's default)"/>
  <arg name="segmentation" default="" doc="chromaticity, or blue_channel (the report's) (empty: the node's default)"/>
  <arg name="corners" default="" doc="subpixel, or harris (the report's) (empty: the node's default)"/>
  <arg name="rviz" default="false"/>
  <arg name="sim" default="true" doc="start the simulated cell too"/>
  <arg name="camera" default="camera" doc="namespace of the camera's image_raw and camera_info"/>
  <arg name="depth" default="$(arg camera)/depth/image_rect_raw" doc="registered depth image (16UC1 mm or 32FC1 m) with its camera_info beside it; a RealSense: $(arg camera)/aligned_depth_to_color/image_raw"/>
  <arg name="realtime_factor" default=""/>
  <arg name="debug_image_rate" default="" doc="Hz of simulated time the overlay is published at (0: every frame) (empty: the node's default)"/>
  <arg name="debug_image_scale" default="" doc="size of the overlay, of the camera's (0.05, 1] (empty: the node's default)"/>
  <include if="$(arg sim)" file="$(find vision_pick_place)/launch/sim.launch">
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="realtime_factor" value="$(arg realtime_factor)"/>
  </include>
  <!-- Respawned when it dies (the task asks a failed call again once the service is back). -->
  <node pkg="vpp_perception" type="perception_node" name="vpp_perception" output="screen"
        respawn="true" respawn_delay="1">
    <remap from="camera/image_raw" to="$(arg camera)/image_raw"/>
    <remap from="camera/depth/image_rect_raw" to="$(arg depth)"/>
    <param name="cube_config" value="$(find vision_pick_place)/config/cube.yaml"/>
    <param name="tag_config" value="$(find vision_pick_place)/config/tags.yaml"/>
    <param name="parts_config" value="$(find vision_pick_place)/config/parts.yaml"/>
    <param if="$(eval arg('pose_method') != '')" name="pose_method" value="$(arg pose_method)"/>
    <param if="$(eval arg('segmentation') != '')" name="segmentation" value="$(arg segmentation)"/>
    <param if="$(eval arg('corners') != '')" name="corners" value="$(arg corners)"/>
    <param if="$(eval arg('debug_image_rate') != '')" name="debug_image_rate" value="$(arg debug_image_rate)"/>
    <param if="$(eval arg('debug_image_scale') != '')" name="debug_image_scale" value="$(arg debug_image_scale)"/>
  </node>
</launch>
