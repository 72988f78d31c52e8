// frtree_sim_node: a scenario file's world and robot behind ROS topics (docs/ros.md). Publishes /clock (it owns
// simulated time), scan, odom, tf and collision; integrates cmd_vel. Exit 2 on a bad parameter or scenario.
#include <ros/ros.h>

#include <stdexcept>

#include "SimNode.h"

int main(int argc, char **argv)
{
    ros::init(argc, argv, "frtree_sim_node");
    ros::NodeHandle handle, privateHandle("~");
    try
    {
        ompl_frtree_ros::SimNode node(handle, ompl_frtree_ros::SimNodeParams::fromRos(privateHandle));
        node.run();
    }
    catch (const std::exception &e)  // a ScenarioError or a bad parameter
    {
        ROS_FATAL("frtree_sim_node: %s", e.what());
        return 2;
    }
    return 0;
}
