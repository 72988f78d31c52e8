#ifndef OMPL_FRTREE_ROS_NAVIGATION_NODE_
#define OMPL_FRTREE_ROS_NAVIGATION_NODE_

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "OdometryHistory.h"
#include "ompl_frtree/planner/NavigationSession.h"

namespace ompl_frtree_ros
{
    /** \brief The private parameters of frtree_navigation_node that are not FRTree's (docs/ros.md). */
    struct NavigationNodeParams
    {
        std::string odomFrame{"odom"};       ///< the planning frame: odometry poses, scans and goals in it
        std::string baseFrame{"base_link"};  ///< the robot's reference point (odom's child frame)
        double cmdVelRate{20.0};             ///< cmd_vel messages per second
        double visualizationRate{2.0};       ///< plan, free_regions and tree messages per second
        ompl_frtree::NavigationSessionParams session;
        ompl_frtree::RobotDescription robot;
        double sensorRange{0.0};  ///< from the scenario (0: FRTree's sensor_range)
        double goalTolerance{0.0};

        /** \brief The parameters from \e privateHandle: the robot from ~scenario (if set), then ~footprint and
            ~robot_model. Throws std::invalid_argument naming the parameter if one is bad. */
        static NavigationNodeParams fromRos(const ros::NodeHandle &privateHandle);
    };

    /** \brief FRTree as a move_base: a thin adapter of ompl_frtree::NavigationSession to ROS topics, tf and the
        move_base action. */
    class NavigationNode
    {
    public:
        /** \brief Subscribes, advertises and starts the action server; every FRTree parameter is read from
            \e privateHandle by its name (throws std::invalid_argument naming a bad one). */
        NavigationNode(ros::NodeHandle &handle, ros::NodeHandle &privateHandle, const NavigationNodeParams &params);

    private:
        void applyPlannerParams(const ros::NodeHandle &privateHandle);
        void onOdom(const nav_msgs::Odometry &odom);
        void onScan(const sensor_msgs::LaserScan::ConstPtr &scan);
        bool feedScan(const sensor_msgs::LaserScan &scan);
        void onGoal();
        void onPreempt();
        void onSimpleGoal(const geometry_msgs::PoseStamped &goal);
        void onControl(const ros::TimerEvent &);
        void onVisualize(const ros::TimerEvent &);

        NavigationNodeParams params_;
        ompl_frtree::NavigationSession session_;
        tf2_ros::Buffer tfBuffer_;
        tf2_ros::TransformListener tfListener_;
        actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction> server_;
        ros::Subscriber odom_, scan_, simpleGoal_;
        ros::Publisher cmdVel_, plan_, regions_, tree_, actionGoal_;
        ros::Timer control_, visualize_;
        OdometryHistory odomHistory_;
        sensor_msgs::LaserScan::ConstPtr pendingScan_;  // newer than the latest odometry: fed once it arrives
        bool warnedStale_{false};
    };
}  // namespace ompl_frtree_ros

#endif
