<?xml version="1.0"?>
<!-- Makes the installed share/ompl_frtree a ROS package, so that roslaunch and rosrun find its launch files and
     nodes (docs/ros.md). Built with plain CMake (the top CMakeLists.txt), not catkin. -->
<package format="2">
  <name>ompl_frtree</name>
  <version>0.1.0</version>
  <description>FRTree: navigation in unknown cluttered environments with a tree of free regions; the scenario
    simulator node and (later) the navigation node.</description>
  <maintainer email="ompl_frtree@localhost">ompl_frtree</maintainer>
  <license>BSD</license>
  <buildtool_depend>cmake</buildtool_depend>
  <depend>roscpp</depend>
  <depend>rosgraph_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>actionlib</depend>
  <depend>move_base_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_msgs</depend>
  <depend>rosbag</depend>
  <export>
    <build_type>cmake</build_type>
  </export>
</package>
