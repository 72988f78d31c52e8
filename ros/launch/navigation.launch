<!-- frtree_sim_node and frtree_navigation_node on a scenario (docs/ros.md): the simulated world and robot, FRTree
     driving it through the move_base action (or move_base_simple/goal, rviz's "2D Nav Goal"); rviz:=true shows
     the scan, the plan, the free regions and the tree.
     roslaunch ompl_frtree navigation.launch scenario:=/path/to/scenario.yaml [rviz:=true] -->
<launch>
  <arg name="scenario" default="$(find ompl_frtree)/scenarios/forest_sparse.yaml"/>
  <arg name="real_time_factor" default="1.0"/>
  <arg name="max_acceleration" default="0.0"/>
  <arg name="max_yaw_acceleration" default="0.0"/>
  <arg name="rviz" default="false"/>
  <!-- FRTree's safety_margin (m) when given: raise it to cover the robot's tracking error. -->
  <arg name="safety_margin" default=""/>
  <include file="$(find ompl_frtree)/launch/sim.launch">
    <arg name="scenario" value="$(arg scenario)"/>
    <arg name="real_time_factor" value="$(arg real_time_factor)"/>
    <arg name="max_acceleration" value="$(arg max_acceleration)"/>
    <arg name="max_yaw_acceleration" value="$(arg max_yaw_acceleration)"/>
  </include>
  <!-- The robot (footprint, model, limits), sensor range and goal tolerance from the scenario; any FRTree
       parameter (docs/parameters.md) can be set here by its name, e.g. <param name="drive_on" value="true"/>. -->
  <node pkg="ompl_frtree" type="frtree_navigation_node" name="frtree_navigation" output="screen" required="true">
    <param name="scenario" value="$(arg scenario)"/>
    <param if="$(eval arg('safety_margin') != '')" name="safety_margin" value="$(arg safety_margin)"/>
  </node>
  <node if="$(arg rviz)" pkg="rviz" type="rviz" name="rviz" args="-d $(find ompl_frtree)/rviz/navigation.rviz"/>
</launch>
