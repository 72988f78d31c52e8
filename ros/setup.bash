# Source this (bash) to use the ROS nodes of ompl_frtree installed under a prefix other than /usr with roslaunch and
# rosrun: it puts the prefix's share/ on ROS_PACKAGE_PATH (where rospack finds the package) and the prefix on
# CMAKE_PREFIX_PATH (where roslaunch finds its nodes, by the prefix's .catkin marker). docs/ros.md.
frtree_prefix=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
export ROS_PACKAGE_PATH="$frtree_prefix/share${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}"
export CMAKE_PREFIX_PATH="$frtree_prefix${CMAKE_PREFIX_PATH:+:$CMAKE_PREFIX_PATH}"
unset frtree_prefix
