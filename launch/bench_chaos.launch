<!-- make bench-chaos, one cell: the whole system headless (perception, motion and the task
     respawned when killed, as pick_place.launch has them) and bench_chaos, which runs runs
     first, first + stride, ... (count of them), a fault injected in each, and writes out_csv.
     Ends when bench_chaos does. scripts/bench_chaos.py starts several on their own masters. -->
<launch>
  <!-- Loopback unless ROS_IP (or ROS_HOSTNAME) says otherwise: README, "Network". -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="out_csv" doc="CSV this cell writes (a row per run)"/>
  <arg name="seed" default="1"/>
  <arg name="first" default="0"/>
  <arg name="stride" default="1"/>
  <arg name="count" default="20"/>
  <arg name="regions" default="table_spot,bowl,shelf"/>
  <arg name="faults" default="" doc="comma-separated fault kinds (empty: every kind)"/>
  <include file="$(find vision_pick_place)/launch/pick_place.launch"/>
  <node pkg="vpp_eval" type="bench_chaos" name="bench_chaos" output="screen" required="true">
    <param name="config_dir" value="$(find vision_pick_place)/config"/>
    <param name="out_csv" value="$(arg out_csv)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="first" value="$(arg first)"/>
    <param name="stride" value="$(arg stride)"/>
    <param name="count" value="$(arg count)"/>
    <param name="regions" value="$(arg regions)"/>
    <param name="faults" value="$(arg faults)"/>
  </node>
</launch>
