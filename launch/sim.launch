<!-- The simulated cell: vpp_sim (MuJoCo 2.2) and robot_state_publisher on the URDF.
     Arguments left empty pass nothing: the node's defaults (src/vpp_sim/README.md) hold.
     Headless by default; rviz:=true opens rviz. All nodes run on the simulator's /clock. -->
<launch>
  <!-- Loopback unless ROS_IP (or ROS_HOSTNAME) says otherwise: README, "Network". -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="rviz" default="false" doc="open rviz on the cell"/>
  <arg name="realtime_factor" default="" doc="0: as fast as possible; 1: lockstep with wall time (empty: the node's default)"/>
  <arg name="gl_backend" default="" doc="headless GL for the wrist camera: auto, egl or osmesa (empty: the node's default)"/>
  <arg name="camera_rate" default="" doc="wrist camera frames per second of simulated time (empty: the node's default)"/>
  <arg name="camera_info_url" default="" doc="CameraInfo from a ROS calibration file (make calibrate writes one) instead of the model's (empty: the node's default)"/>
  <arg name="checkerboard" default="" doc="a calibration board (8 x 6 inner corners) on the table, for camera_calibration's tools (empty: the node's default)"/>
  <arg name="checkerboard_square" default="" doc="the board's squares, m (empty: the node's default)"/>
  <arg name="tag_board" default="" doc="config/tags.yaml's AprilTag board on the table, the hand-eye calibration's target (empty: the node's default)"/>
  <arg name="empty_table" default="" doc="start with no cube on the table (empty: the node's default, scene.yaml's cubes)"/>
  <arg name="camera_mount_error" default="" doc="'tx ty tz roll pitch yaw' (mm, deg): the simulated camera off its URDF mount, the truth make handeye must find (empty: sim.yaml's)"/>
  <arg name="conveyor" default="false" doc="scene.yaml's conveyor in the cell, running, its feeder dropping cubes (the table starts empty)"/>
  <arg name="conveyor_speed" default="" doc="the belt's set speed, m/s (empty: scene.yaml's)"/>
  <arg name="conveyor_running" default="" doc="false: the belt waits for conveyor/run (empty: the node's default, running)"/>
  <arg name="feeder" default="" doc="false: no drops, objects put on the belt by sim/spawn_cubes only (empty: the node's default, on)"/>
  <arg name="feed_gap" default="" doc="m of belt travel between drops (empty: scene.yaml's)"/>
  <arg name="feed_gap_jitter" default="" doc="m: each gap uniform within +- this (empty: scene.yaml's)"/>
  <arg name="feed_seed" default="" doc="the feeder's draws (empty: the node's default)"/>
  <arg name="feed_count" default="" doc="drops after each reset, at most (empty: no limit)"/>
  <arg name="camera_mount" default="" doc="hand-eye calibration file: robot_description (and so tf) carries its camera mount (empty: the URDF's)"/>
  <arg name="urdf" default="$(find vision_pick_place)/urdf/iiwa14_2f85.urdf"/>
  <arg name="config_dir" default="$(find vision_pick_place)/config"/>

  <param name="/use_sim_time" value="true"/>
  <!-- What the robot believes: the URDF with the calibrated camera mount, if any. -->
  <param name="robot_description" command="rosrun vpp_world camera_mount_urdf $(arg urdf) $(arg camera_mount)"/>

  <node pkg="vpp_sim" type="sim_node" name="vpp_sim" output="screen" required="true">
    <param name="urdf" value="$(arg urdf)"/>
    <param name="config_dir" value="$(arg config_dir)"/>
    <param if="$(eval arg('realtime_factor') != '')" name="realtime_factor" value="$(arg realtime_factor)"/>
    <param if="$(eval arg('gl_backend') != '')" name="gl_backend" value="$(arg gl_backend)"/>
    <param if="$(eval arg('camera_rate') != '')" name="camera_rate" value="$(arg camera_rate)"/>
    <param if="$(eval arg('camera_info_url') != '')" name="camera_info_url" value="$(arg camera_info_url)"/>
    <param if="$(eval arg('checkerboard') != '')" name="checkerboard" value="$(arg checkerboard)"/>
    <param if="$(eval arg('checkerboard_square') != '')" name="checkerboard_square" value="$(arg checkerboard_square)"/>
    <param if="$(eval arg('tag_board') != '')" name="tag_board" value="$(arg tag_board)"/>
    <param if="$(eval arg('empty_table') != '')" name="empty_table" value="$(arg empty_table)"/>
    <param if="$(eval arg('camera_mount_error') != '')" name="camera_mount_error" value="$(arg camera_mount_error)"/>
    <param name="conveyor" value="$(arg conveyor)"/>
    <param if="$(eval arg('conveyor_speed') != '')" name="conveyor_speed" value="$(arg conveyor_speed)"/>
    <param if="$(eval arg('conveyor_running') != '')" name="conveyor_running" value="$(arg conveyor_running)"/>
    <param if="$(eval arg('feeder') != '')" name="feeder" value="$(arg feeder)"/>
    <param if="$(eval arg('feed_gap') != '')" name="feed_gap" value="$(arg feed_gap)"/>
    <param if="$(eval arg('feed_gap_jitter') != '')" name="feed_gap_jitter" value="$(arg feed_gap_jitter)"/>
    <param if="$(eval arg('feed_seed') != '')" name="feed_seed" value="$(arg feed_seed)"/>
    <param if="$(eval arg('feed_count') != '')" name="feed_count" value="$(arg feed_count)"/>
  </node>

  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher">
    <param name="publish_frequency" value="100"/>
  </node>

  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find vision_pick_place)/config/vpp.rviz"/>
  <node if="$(arg rviz)" pkg="vision_pick_place" type="viz_markers.py" name="vpp_viz">
    <param name="config_dir" value="$(arg config_dir)"/>
  </node>
</launch>
