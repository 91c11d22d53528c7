<!-- vpp_motion's motion_node: planning services over KDL, the capsule collision model and
     OMPL. Reads the arm's state from /joint_states (the simulator's, or a real driver's). -->
<launch>
  <!-- Loopback unless ROS_IP (or ROS_HOSTNAME) says otherwise: README, "Network". -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="planner" default="" doc="baseline_prm, prm, prmstar, lazyprmstar, rrtconnect or bitstar (empty: the node's default)"/>
  <arg name="timeout" default="" doc="s: planning time limit (budget of the optimising planners) (empty: the node's default)"/>
  <arg name="margin" default="" doc="m: clearance of every planned configuration (empty: the node's default)"/>
  <arg name="acceleration" default="" doc="rad/s^2: joint acceleration limit of the timed trajectories (empty: the node's default)"/>
  <arg name="roadmap_dir" default="$(env HOME)/.ros/vpp_roadmaps" doc="where the 2018 PRM replica's roadmap is cached"/>
  <arg name="urdf" default="$(find vision_pick_place)/urdf/iiwa14_2f85.urdf"/>
  <arg name="config_dir" default="$(find vision_pick_place)/config"/>
  <arg name="joint_states" default="joint_states" doc="the arm's joint states"/>
  <arg name="conveyor" default="false" doc="scene.yaml's conveyor is in the scene"/>

  <node pkg="vpp_motion" type="motion_node" name="vpp_motion" output="screen" respawn="true" respawn_delay="1">
    <remap from="joint_states" to="$(arg joint_states)"/>
    <param name="urdf" value="$(arg urdf)"/>
    <param name="config_dir" value="$(arg config_dir)"/>
    <param if="$(eval arg('planner') != '')" name="planner" value="$(arg planner)"/>
    <param if="$(eval arg('timeout') != '')" name="timeout" value="$(arg timeout)"/>
    <param if="$(eval arg('margin') != '')" name="margin" value="$(arg margin)"/>
    <param if="$(eval arg('acceleration') != '')" name="acceleration" value="$(arg acceleration)"/>
    <param name="roadmap_dir" value="$(arg roadmap_dir)"/>
    <param name="conveyor" value="$(arg conveyor)"/>
  </node>
</launch>
