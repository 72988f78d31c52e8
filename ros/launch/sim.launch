<!-- frtree_sim_node on a scenario (docs/ros.md): scan, odom, tf and collision of the scenario's world and robot,
     driven by cmd_vel. The simulator owns the clock: every node of the graph runs on its simulated time.
     roslaunch ompl_frtree sim.launch scenario:=/path/to/scenario.yaml -->
<launch>
  <arg name="scenario" default="$(find ompl_frtree)/scenarios/forest_sparse.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="max_acceleration" default="0.0"/>
  <arg name="max_yaw_acceleration" default="0.0"/>
  <param name="/use_sim_time" value="true"/>
  <node pkg="ompl_frtree" type="frtree_sim_node" name="frtree_sim" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param name="real_time_factor" value="$(arg real_time_factor)"/>
    <param name="max_acceleration" value="$(arg max_acceleration)"/>
    <param name="max_yaw_acceleration" value="$(arg max_yaw_acceleration)"/>
  </node>
</launch>
