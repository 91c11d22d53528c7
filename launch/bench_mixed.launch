<!-- make bench-mixed, one cell: the whole system headless and bench_mixed, which runs scenes
     first, first + stride, ... (count of them) of parts, marked cubes, tagged boxes and one
     unknown object, a goal per named object, and writes out_csv. Ends when bench_mixed does.
     scripts/bench_mixed.py starts several on their own masters. -->
<launch>
  <!-- Loopback unless ROS_IP (or ROS_HOSTNAME) says otherwise: README, "Network". -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="out_csv" doc="CSV this cell writes (a row per goal)"/>
  <arg name="seed" default="1"/>
  <arg name="first" default="0"/>
  <arg name="stride" default="1"/>
  <arg name="count" default="10" doc="scenes"/>
  <arg name="min_objects" default="3" doc="objects of a scene, the unknown one among them"/>
  <arg name="max_objects" default="6" doc="at most 6: three row slots, the shelf and a slot on the right"/>
  <include file="$(find vision_pick_place)/launch/pick_place.launch"/>
  <node pkg="vpp_eval" type="bench_mixed" name="bench_mixed" output="screen" required="true">
    <param name="config_dir" value="$(find vision_pick_place)/config"/>
    <param name="out_csv" value="$(arg out_csv)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="first" value="$(arg first)"/>
    <param name="stride" value="$(arg stride)"/>
    <param name="count" value="$(arg count)"/>
    <param name="min_objects" value="$(arg min_objects)"/>
    <param name="max_objects" value="$(arg max_objects)"/>
  </node>
</launch>
