<!-- make demo, second part: the whole system headless, recorded, and the demo driver that
     asks for the default scene's three cubes in the bowl, on the shelf and on the table
     spot and judges the result from ground truth. Ends when the driver does. -->
<launch>
  <!-- Loopback unless ROS_IP (or ROS_HOSTNAME) says otherwise: README, "Network". -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="out_dir" doc="where the bag and summary.json go"/>
  <include file="$(find vision_pick_place)/launch/pick_place.launch">
    <arg name="record" value="true"/>
    <arg name="bag" value="$(arg out_dir)/pick_place.bag"/>
    <arg name="record_images" value="true"/>
  </include>
  <node pkg="vpp_eval" type="pick_place_demo" name="pick_place_demo" output="screen" required="true">
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="config_dir" value="$(find vision_pick_place)/config"/>
  </node>
</launch>
