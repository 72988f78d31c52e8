#include "SimNode.h"

#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Bool.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_frtree_ros
{
    namespace
    {
        using ompl_frtree::Pose2;

        double positiveParam(const ros::NodeHandle &h, const std::string &name, double fallback)
        {
            const double value = h.param(name, fallback);
            if (!(value > 0.0) || !std::isfinite(value))
                throw std::invalid_argument("~" + name + ": must be positive, got " + std::to_string(value));
            return value;
        }

        // An acceleration limit: 0 (the default) gives \e fallback.
        double limitParam(const ros::NodeHandle &h, const std::string &name, double fallback)
        {
            const double value = h.param(name, 0.0);
            return value == 0.0 ? fallback : positiveParam(h, name, value);
        }

        geometry_msgs::Quaternion yawQuaternion(double yaw)
        {
            geometry_msgs::Quaternion q;
            q.z = std::sin(yaw / 2.0);
            q.w = std::cos(yaw / 2.0);
            return q;
        }

        geometry_msgs::TransformStamped transform(const ros::Time &stamp, const std::string &parent,
                                                  const std::string &child, const Pose2 &pose)
        {
            geometry_msgs::TransformStamped t;
            t.header.stamp = stamp;
            t.header.frame_id = parent;
            t.child_frame_id = child;
            t.transform.translation.x = pose.x;
            t.transform.translation.y = pose.y;
            t.transform.rotation = yawQuaternion(pose.yaw);
            return t;
        }
    }  // namespace

    SimNodeParams SimNodeParams::fromRos(const ros::NodeHandle &h)
    {
        SimNodeParams p;
        if (!h.getParam("scenario", p.scenario) || p.scenario.empty())
            throw std::invalid_argument("~scenario: required (the scenario file to simulate)");
        p.simRate = positiveParam(h, "sim_rate", p.simRate);
        p.scanRate = positiveParam(h, "scan_rate", p.scanRate);
        p.realTimeFactor = positiveParam(h, "real_time_factor", p.realTimeFactor);
        p.cmdVelTimeout = positiveParam(h, "cmd_vel_timeout", p.cmdVelTimeout);
        p.maxAcceleration = limitParam(h, "max_acceleration", p.maxAcceleration);
        p.maxYawAcceleration = limitParam(h, "max_yaw_acceleration", p.maxYawAcceleration);
        p.worldFrame = h.param("world_frame", p.worldFrame);
        p.odomFrame = h.param("odom_frame", p.odomFrame);
        p.baseFrame = h.param("base_frame", p.baseFrame);
        p.scanFrame = h.param("scan_frame", p.scanFrame);
        return p;
    }

    SimNode::SimNode(ros::NodeHandle &handle, const SimNodeParams &params)
        : params_(params), scenario_(ompl_frtree::loadScenario(params.scenario))
    {
        lidar_ = std::make_unique<ompl_frtree::Lidar>(scenario_.world, scenario_.sensor);
        checker_ = std::make_unique<ompl_frtree::CollisionChecker>(scenario_.world, scenario_.robot.footprint);
        ompl_frtree::SimulatedRobotParams robot;  // no acceleration limit unless the ROS parameters give one
        robot.maxAcceleration = params.maxAcceleration;
        robot.maxYawAcceleration = params.maxYawAcceleration;
        robot.commandTimeout = params.cmdVelTimeout;
        robot_ = std::make_unique<ompl_frtree::SimulatedRobot>(scenario_.robot, scenario_.start, robot);
        scanEvery_ = std::max(1L, std::lround(params.simRate / params.scanRate));
        clock_ = handle.advertise<rosgraph_msgs::Clock>("/clock", 10);
        odom_ = handle.advertise<nav_msgs::Odometry>("odom", 10);
        scan_ = handle.advertise<sensor_msgs::LaserScan>("scan", 10);
        collision_ = handle.advertise<std_msgs::Bool>("collision", 10);
        cmdVel_ = handle.subscribe("cmd_vel", 10, &SimNode::onCmdVel, this);
        ROS_INFO("frtree_sim_node: %s", ompl_frtree::describeScenario(scenario_).c_str());
    }

    void SimNode::onCmdVel(const geometry_msgs::Twist &twist)
    {
        robot_->command({twist.linear.x, twist.linear.y, twist.angular.z});
    }

    void SimNode::run()
    {
        ros::WallRate rate(params_.simRate * params_.realTimeFactor);
        while (ros::ok())
        {
            ros::spinOnce();  // the commands that came in count from this step on
            step();
            rate.sleep();
        }
    }

    void SimNode::step()
    {
        robot_->step(1.0 / params_.simRate);
        ++steps_;
        const ros::Time stamp(robot_->time());
        rosgraph_msgs::Clock clock;
        clock.clock = stamp;
        clock_.publish(clock);
        if (steps_ == 1)
            publishStaticFrames(stamp);
        publishState(stamp);
        if ((steps_ - 1) % scanEvery_ == 0)
            publishScan(stamp);
    }

    void SimNode::publishStaticFrames(const ros::Time &stamp)
    {
        std::vector<geometry_msgs::TransformStamped> frames{
            transform(stamp, params_.baseFrame, params_.scanFrame, scenario_.sensor.offset)};
        if (!params_.worldFrame.empty())
            frames.push_back(transform(stamp, params_.worldFrame, params_.odomFrame, Pose2()));
        staticTf_.sendTransform(frames);
    }

    void SimNode::publishState(const ros::Time &stamp)
    {
        const Pose2 &pose = robot_->pose();
        tf_.sendTransform(transform(stamp, params_.odomFrame, params_.baseFrame, pose));
        nav_msgs::Odometry odom;
        odom.header.stamp = stamp;
        odom.header.frame_id = params_.odomFrame;
        odom.child_frame_id = params_.baseFrame;
        odom.pose.pose.position.x = pose.x;
        odom.pose.pose.position.y = pose.y;
        odom.pose.pose.orientation = yawQuaternion(pose.yaw);
        odom.twist.twist.linear.x = robot_->velocity().vx;
        odom.twist.twist.linear.y = robot_->velocity().vy;
        odom.twist.twist.angular.z = robot_->velocity().wz;
        odom_.publish(odom);

        std_msgs::Bool collision;
        collision.data = checker_->inCollision(pose);
        if (collision.data && !inCollision_)
            ROS_WARN("frtree_sim_node: collision at (%.3f, %.3f, %.3f)", pose.x, pose.y, pose.yaw);
        inCollision_ = collision.data;
        collision_.publish(collision);
    }

    void SimNode::publishScan(const ros::Time &stamp)
    {
        const ompl_frtree::Scan scan = lidar_->scan(robot_->pose().compose(scenario_.sensor.offset));
        sensor_msgs::LaserScan msg;
        msg.header.stamp = stamp;
        msg.header.frame_id = params_.scanFrame;
        msg.angle_min = static_cast<float>(scan.angles.front());
        msg.angle_max = static_cast<float>(scan.angles.back());
        msg.angle_increment =
            scan.size() > 1 ? static_cast<float>((scan.angles.back() - scan.angles.front()) / (scan.size() - 1)) : 0.f;
        msg.scan_time = static_cast<float>(scanEvery_ / params_.simRate);
        msg.range_min = 0.f;
        msg.range_max = static_cast<float>(scenario_.sensor.range);
        msg.ranges.assign(scan.ranges.begin(), scan.ranges.end());  // +inf: no return (REP 117)
        scan_.publish(msg);
    }
}  // namespace ompl_frtree_ros
