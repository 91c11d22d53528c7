<!-- make demo: the simulated cell and perception, headless, and the observe demo (arm to
     q_observe, first wrist frame with the ground-truth cube edges drawn over it, the cubes
     perception finds against ground truth). Ends when the demo does. -->
<launch>
  <!-- Loopback unless ROS_IP (or ROS_HOSTNAME) says otherwise: README, "Network". -->
  <env name="ROS_IP" value="$(optenv ROS_IP 127.0.0.1)"/>
  <arg name="out_dir" doc="where the pictures and the summary go"/>
  <arg name="gl_backend" default="auto"/>
  <include file="$(find vision_pick_place)/launch/sim.launch">
    <arg name="gl_backend" value="$(arg gl_backend)"/>
  </include>
  <node pkg="vpp_perception" type="perception_node" name="vpp_perception" output="screen">
    <param name="cube_config" value="$(find vision_pick_place)/config/cube.yaml"/>
  </node>
  <node pkg="vpp_eval" type="observe_demo" name="observe_demo" output="screen" required="true">
    <param name="out_dir" value="$(arg out_dir)"/>
    <param name="task_config" value="$(find vision_pick_place)/config/task.yaml"/>
  </node>
</launch>
