<!-- make bench-clutter: the whole system headless and bench_clutter, which runs `scenes`
     clutter scenes (several cubes, one all_cubes goal each), then `towers` tower scenes (one
     stack goal each), and writes out_csv. Ends when
     bench_clutter does. scripts/bench_clutter.py starts it and summarises. -->
<launch>
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="out_csv" doc="CSV this run writes (a row per scene)"/>
  <arg name="seed" default="1"/>
  <arg name="scenes" default="10"/>
  <arg name="min_cubes" default="3"/>
  <arg name="max_cubes" default="6"/>
  <arg name="min_separation" default="0.065" doc="m between cube centres"/>
  <arg name="touching" default="0" doc="scenes with one or two touching pairs, after the others"/>
  <arg name="towers" default="0" doc="tower scenes after the others: one stack goal each"/>
  <arg name="tower_cubes" default="5" doc="cubes of a tower scene"/>
  <include file="$(find vision_pick_place)/launch/pick_place.launch"/>
  <node pkg="vpp_eval" type="bench_clutter" name="bench_clutter" output="screen" required="true">
    <param name="config_dir" value="$(find vision_pick_place)/config"/>
    <param name="out_csv" value="$(arg out_csv)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="scenes" value="$(arg scenes)"/>
    <param name="min_cubes" value="$(arg min_cubes)"/>
    <param name="max_cubes" value="$(arg max_cubes)"/>
    <param name="min_separation" value="$(arg min_separation)"/>
    <param name="touching" value="$(arg touching)"/>
    <param name="towers" value="$(arg towers)"/>
    <param name="tower_cubes" value="$(arg tower_cubes)"/>
  </node>
</launch>
