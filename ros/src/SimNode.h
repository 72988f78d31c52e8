#ifndef OMPL_FRTREE_ROS_SIM_NODE_
#define OMPL_FRTREE_ROS_SIM_NODE_

#include <geometry_msgs/Twist.h>
#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include <limits>
#include <memory>
#include <string>

#include "ompl_frtree/world/CollisionChecker.h"
#include "ompl_frtree/world/Lidar.h"
#include "ompl_frtree/world/Scenario.h"
#include "ompl_frtree/world/SimulatedRobot.h"

namespace ompl_frtree_ros
{
    /** \brief The private parameters of frtree_sim_node (docs/ros.md). */
    struct SimNodeParams
    {
        std::string scenario;        ///< the scenario file (required)
        double simRate{50.0};        ///< simulation steps per simulated second; odom, tf and collision each step
        double scanRate{10.0};       ///< scans per simulated second (rounded to a whole number of steps)
        double realTimeFactor{1.0};  ///< simulated seconds per wall-clock second
        double cmdVelTimeout{0.5};   ///< s of sim time without cmd_vel before the robot brakes to a stop
        /** \brief m/s^2, replacing the scenario robot's limit; +infinity (param 0, the default): the scenario's
            limit if its robot has one, else none. */
        double maxAcceleration{std::numeric_limits<double>::infinity()};
        /** \brief rad/s^2, likewise. */
        double maxYawAcceleration{std::numeric_limits<double>::infinity()};
        std::string worldFrame{"map"};       ///< static identity world_frame -> odom_frame; empty: not published
        std::string odomFrame{"odom"};       ///< the scenario's world frame
        std::string baseFrame{"base_link"};  ///< the robot's reference point
        std::string scanFrame{"base_scan"};  ///< the lidar, at the scenario's sensor.offset from base_frame

        /** \brief The parameters from \e privateHandle (the defaults above where unset). Throws
            std::invalid_argument naming the parameter if one is out of range. */
        static SimNodeParams fromRos(const ros::NodeHandle &privateHandle);
    };

    /** \brief The scenario simulator: the true world and robot of a scenario file behind ROS topics. It owns the
        simulated time: each step it advances a fixed 1/sim_rate, integrates the last cmd_vel
        (ompl_frtree::SimulatedRobot) and publishes /clock, odom, tf and collision; every few steps a scan. Nodes
        run with /use_sim_time true, so what they see depends on simulated time only, not on how loaded the machine
        is. */
    class SimNode
    {
    public:
        /** \brief Loads the scenario (throws ompl_frtree::ScenarioError) and advertises the topics. */
        SimNode(ros::NodeHandle &handle, const SimNodeParams &params);

        /** \brief Steps until ROS shuts down, paced by the wall clock at real_time_factor. */
        void run();

    private:
        void onCmdVel(const geometry_msgs::Twist &twist);
        void step();
        void publishStaticFrames(const ros::Time &stamp);
        void publishState(const ros::Time &stamp);
        void publishScan(const ros::Time &stamp);

        SimNodeParams params_;
        ompl_frtree::Scenario scenario_;
        std::unique_ptr<ompl_frtree::Lidar> lidar_;
        std::unique_ptr<ompl_frtree::CollisionChecker> checker_;
        std::unique_ptr<ompl_frtree::SimulatedRobot> robot_;
        long steps_{0};
        long scanEvery_{1};
        bool inCollision_{false};
        ros::Subscriber cmdVel_;
        ros::Publisher clock_, odom_, scan_, collision_;
        tf2_ros::TransformBroadcaster tf_;
        tf2_ros::StaticTransformBroadcaster staticTf_;
    };
}  // namespace ompl_frtree_ros

#endif
