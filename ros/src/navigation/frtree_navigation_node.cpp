// frtree_navigation_node: FRTree behind the move_base interface (docs/ros.md): scan and odom in, the move_base
// action and move_base_simple/goal, cmd_vel, plan, free_regions and tree out. Exit 2 on a bad parameter.
#include <ros/ros.h>

#include <stdexcept>

#include "NavigationNode.h"

int main(int argc, char **argv)
{
    ros::init(argc, argv, "frtree_navigation_node");
    ros::NodeHandle handle, privateHandle("~");
    try
    {
        ompl_frtree_ros::NavigationNode node(handle, privateHandle,
                                             ompl_frtree_ros::NavigationNodeParams::fromRos(privateHandle));
        ros::spin();
    }
    catch (const std::exception &e)  // a bad parameter or scenario
    {
        ROS_FATAL("frtree_navigation_node: %s", e.what());
        return 2;
    }
    return 0;
}
