<!-- make bench-task, one cell: the whole system headless and bench_task, which runs
     trials first, first + stride, ... (count of them) and writes out_csv. Ends when
     bench_task does. scripts/bench_task.py starts several on their own masters. -->
<launch>
  <!-- Loopback unless ROS_IP (or ROS_HOSTNAME) says otherwise: README, "Network". -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="out_csv" doc="CSV this cell writes (a row per trial)"/>
  <arg name="seed" default="1"/>
  <arg name="first" default="0"/>
  <arg name="stride" default="1"/>
  <arg name="count" default="50"/>
  <arg name="regions" default="table_spot,bowl,shelf"/>
  <arg name="tagged" default="0" doc="0: one marked cube a trial; N: a marked cube and N tagged cubes, the goal naming a tagged one by tag id"/>
  <arg name="boxes" default="0" doc="N tagged boxes a trial beside them; the goal names one of the tagged cubes and boxes"/>
  <arg name="parts" default="" doc="part kinds (comma separated, or all): one part a trial, named by the goal's object (empty: cubes)"/>
  <arg name="camera_mount" default="" doc="hand-eye calibration file (empty: the URDF's mount)"/>
  <arg name="camera_mount_error" default="" doc="the simulated camera off its mount (empty: sim.yaml's)"/>
  <include file="$(find vision_pick_place)/launch/pick_place.launch">
    <arg name="camera_mount" value="$(arg camera_mount)"/>
    <arg name="camera_mount_error" value="$(arg camera_mount_error)"/>
  </include>
  <node pkg="vpp_eval" type="bench_task" name="bench_task" output="screen" required="true">
    <param name="config_dir" value="$(find vision_pick_place)/config"/>
    <param name="out_csv" value="$(arg out_csv)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="first" value="$(arg first)"/>
    <param name="stride" value="$(arg stride)"/>
    <param name="count" value="$(arg count)"/>
    <param name="regions" value="$(arg regions)"/>
    <param name="tagged" value="$(arg tagged)"/>
    <param name="boxes" value="$(arg boxes)"/>
    <param name="parts" value="$(arg parts)"/>
  </node>
</launch>
