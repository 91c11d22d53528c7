<!-- The simulated cell and the perception node on the wrist camera. -->
<launch>
  <arg name="pose_method" default="visp" doc="visp, posit, posit_seed or ippe"/>
  <arg name="segmentation" default="chromaticity" doc="chromaticity, or blue_channel (the seed's)"/>
  <arg name="corners" default="subpixel" doc="subpixel, or harris (the seed's)"/>
  <arg name="rviz" default="false"/>
  <arg name="realtime_factor" default="0"/>
  <include file="$(find vision_pick_place)/launch/sim.launch">
    <arg name="rviz" value="$(arg rviz)"/>
    <arg name="realtime_factor" value="$(arg realtime_factor)"/>
  </include>
  <node pkg="vpp_perception" type="perception_node" name="vpp_perception" output="screen">
    <param name="cube_config" value="$(find vision_pick_place)/config/cube.yaml"/>
    <param name="pose_method" value="$(arg pose_method)"/>
    <param name="segmentation" value="$(arg segmentation)"/>
    <param name="corners" value="$(arg corners)"/>
  </node>
</launch>
