#include "NavigationNode.h"

#include "RosConversions.h"

#include <geometry_msgs/Twist.h>
#include <move_base_msgs/MoveBaseActionGoal.h>
#include <nav_msgs/Path.h>
#include <visualization_msgs/MarkerArray.h>

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree_ros
{
    namespace
    {
        using ompl_frtree::NavigationStatus;
        using ompl_frtree::Pose2;

        double numberParam(const ros::NodeHandle &h, const std::string &name, double fallback, bool zeroAllowed)
        {
            const double value = h.param(name, fallback);
            if (!std::isfinite(value) || value < 0.0 || (!zeroAllowed && value == 0.0))
                throw std::invalid_argument("~" + name + ": must be " + (zeroAllowed ? "non-negative" : "positive") +
                                            ", got " + std::to_string(value));
            return value;
        }

        double number(const XmlRpc::XmlRpcValue &v, const std::string &what)
        {
            if (v.getType() == XmlRpc::XmlRpcValue::TypeInt)
                return static_cast<int>(const_cast<XmlRpc::XmlRpcValue &>(v));
            if (v.getType() == XmlRpc::XmlRpcValue::TypeDouble)
                return static_cast<double>(const_cast<XmlRpc::XmlRpcValue &>(v));
            throw std::invalid_argument(what + ": expected a number");
        }

        // ~footprint: [[x, y], ...], the body-frame vertices (the costmap convention).
        ompl_frtree::Footprint footprintParam(const ros::NodeHandle &h)
        {
            XmlRpc::XmlRpcValue list;
            h.getParam("footprint", list);
            const std::string what = "~footprint";
            if (list.getType() != XmlRpc::XmlRpcValue::TypeArray || list.size() < 3)
                throw std::invalid_argument(what + ": expected a list of at least 3 [x, y] points");
            std::vector<Eigen::Vector2d> vertices;
            for (int i = 0; i < list.size(); ++i)
            {
                if (list[i].getType() != XmlRpc::XmlRpcValue::TypeArray || list[i].size() != 2)
                    throw std::invalid_argument(what + "[" + std::to_string(i) + "]: expected [x, y]");
                vertices.emplace_back(number(list[i][0], what), number(list[i][1], what));
            }
            std::string why;
            if (!ompl_frtree::Footprint::isValidShape(vertices, &why))
                throw std::invalid_argument(what + ": " + why);
            return ompl_frtree::Footprint(vertices);
        }

        // An OMPL parameter's value as the text ParamSet::setParam parses.
        std::string paramText(XmlRpc::XmlRpcValue v)
        {
            std::ostringstream out;
            switch (v.getType())
            {
                case XmlRpc::XmlRpcValue::TypeBoolean:
                    return static_cast<bool>(v) ? "1" : "0";
                case XmlRpc::XmlRpcValue::TypeInt:
                    return std::to_string(static_cast<int>(v));
                case XmlRpc::XmlRpcValue::TypeDouble:
                    out << std::setprecision(17) << static_cast<double>(v);
                    return out.str();
                case XmlRpc::XmlRpcValue::TypeString:
                    return static_cast<std::string>(v);
                default:
                    throw std::invalid_argument("expected a number, a boolean or a string");
            }
        }

        geometry_msgs::Point point(const Eigen::Vector2d &p)
        {
            geometry_msgs::Point q;
            q.x = p.x();
            q.y = p.y();
            q.z = 0.05;
            return q;
        }

        std_msgs::ColorRGBA colour(float r, float g, float b)
        {
            std_msgs::ColorRGBA c;
            c.r = r;
            c.g = g;
            c.b = b;
            c.a = 1.0f;
            return c;
        }

        visualization_msgs::Marker marker(const std::string &frame, const std::string &ns, int id, int type)
        {
            visualization_msgs::Marker m;
            m.header.frame_id = frame;
            m.header.stamp = ros::Time::now();
            m.ns = ns;
            m.id = id;
            m.type = type;
            m.action = visualization_msgs::Marker::ADD;
            m.pose.orientation.w = 1.0;
            m.scale.x = m.scale.y = m.scale.z = 0.02;
            m.color = colour(0.2f, 0.6f, 1.0f);
            return m;
        }

        visualization_msgs::Marker deleteAll()
        {
            visualization_msgs::Marker m;
            m.action = visualization_msgs::Marker::DELETEALL;
            return m;
        }
    }  // namespace

    NavigationNodeParams NavigationNodeParams::fromRos(const ros::NodeHandle &h)
    {
        NavigationNodeParams p;
        p.odomFrame = h.param("odom_frame", p.odomFrame);
        p.baseFrame = h.param("base_frame", p.baseFrame);
        if (p.odomFrame.empty() || p.baseFrame.empty())
            throw std::invalid_argument("~odom_frame, ~base_frame: must not be empty");
        p.cmdVelRate = numberParam(h, "cmd_vel_rate", p.cmdVelRate, false);
        p.visualizationRate = numberParam(h, "visualization_rate", p.visualizationRate, false);
        p.session.dataTimeout = numberParam(h, "data_timeout", p.session.dataTimeout, false);
        p.session.boundsMargin = numberParam(h, "bounds_margin", p.session.boundsMargin, true);
        p.session.positionGain = numberParam(h, "position_gain", p.session.positionGain, true);
        p.session.yawGain = numberParam(h, "yaw_gain", p.session.yawGain, true);
        p.session.commandLatency = numberParam(h, "command_latency", p.session.commandLatency, true);
        p.session.holdDistance = numberParam(h, "hold_distance", p.session.holdDistance, true);
        p.session.holdTimeout = numberParam(h, "hold_timeout", p.session.holdTimeout, true);
        std::string scenario;
        if (h.getParam("scenario", scenario))
        {
            // The robot, sensor range and goal tolerance of a scenario file (the simulator's).
            const ompl_frtree::Scenario s = ompl_frtree::loadScenario(scenario);
            p.robot = s.robot;
            p.sensorRange = s.sensor.range;
            p.goalTolerance = s.goalTolerance;
        }
        if (h.hasParam("footprint"))
            p.robot.footprint = footprintParam(h);
        const std::string model = h.param<std::string>("robot_model", "");
        if (model == "unicycle")
            p.robot.model = ompl_frtree::RobotModel::Unicycle;
        else if (model == "omnidirectional")
            p.robot.model = ompl_frtree::RobotModel::Omnidirectional;
        else if (!model.empty())
            throw std::invalid_argument("~robot_model: must be 'omnidirectional' or 'unicycle', got '" + model + "'");
        return p;
    }

    NavigationNode::NavigationNode(ros::NodeHandle &handle, ros::NodeHandle &privateHandle,
                                   const NavigationNodeParams &params)
        : params_(params),
          session_(params.robot, params.session),
          tfListener_(tfBuffer_),
          server_(handle, "move_base", false)
    {
        if (params.sensorRange > 0.0)
            session_.planner().setSensorRange(params.sensorRange);
        if (params.goalTolerance > 0.0)
            session_.planner().setGoalTolerance(params.goalTolerance);
        applyPlannerParams(privateHandle);
        cmdVel_ = handle.advertise<geometry_msgs::Twist>("cmd_vel", 1);
        plan_ = handle.advertise<nav_msgs::Path>("plan", 1, true);
        regions_ = handle.advertise<visualization_msgs::MarkerArray>("free_regions", 1, true);
        tree_ = handle.advertise<visualization_msgs::MarkerArray>("tree", 1, true);
        actionGoal_ = handle.advertise<move_base_msgs::MoveBaseActionGoal>("move_base/goal", 1);
        odom_ = handle.subscribe("odom", 10, &NavigationNode::onOdom, this);
        scan_ = handle.subscribe("scan", 2, &NavigationNode::onScan, this);
        simpleGoal_ = handle.subscribe("move_base_simple/goal", 1, &NavigationNode::onSimpleGoal, this);
        server_.registerGoalCallback([this] { onGoal(); });
        server_.registerPreemptCallback([this] { onPreempt(); });
        server_.start();
        control_ = handle.createTimer(ros::Duration(1.0 / params.cmdVelRate), &NavigationNode::onControl, this);
        visualize_ =
            handle.createTimer(ros::Duration(1.0 / params.visualizationRate), &NavigationNode::onVisualize, this);
    }

    void NavigationNode::applyPlannerParams(const ros::NodeHandle &h)
    {
        // Every FRTree parameter by its own name: the planner's setters check the ranges.
        ompl::base::ParamSet &set = session_.planner().params();
        for (const auto &[name, param] : set.getParams())
        {
            XmlRpc::XmlRpcValue value;
            if (!h.getParam(name, value))
                continue;
            std::string text;
            try
            {
                text = paramText(value);
                if (!set.setParam(name, text))
                    throw std::invalid_argument("not accepted: '" + text + "'");
            }
            catch (const std::exception &e)  // also ompl::Exception from a setter's range check
            {
                throw std::invalid_argument("~" + name + ": " + e.what());
            }
            ROS_INFO("frtree_navigation_node: %s = %s", name.c_str(), param->getValue().c_str());
        }
    }

    void NavigationNode::onOdom(const nav_msgs::Odometry &odom)
    {
        if (odom.header.frame_id != params_.odomFrame)
        {
            ROS_ERROR_THROTTLE(5.0, "frtree_navigation_node: odom is in frame '%s', ~odom_frame is '%s': ignored",
                               odom.header.frame_id.c_str(), params_.odomFrame.c_str());
            return;
        }
        const double time = odom.header.stamp.toSec();
        const Pose2 pose = poseOf(odom.pose.pose);
        odomHistory_.add(time, pose);
        const auto &twist = odom.twist.twist;
        session_.feedOdometry(time, pose, Eigen::Vector3d(twist.linear.x, twist.linear.y, twist.angular.z));
        if (pendingScan_ && feedScan(*pendingScan_))
            pendingScan_.reset();
    }

    void NavigationNode::onScan(const sensor_msgs::LaserScan::ConstPtr &scan)
    {
        pendingScan_ = feedScan(*scan) ? nullptr : scan;
    }

    bool NavigationNode::feedScan(const sensor_msgs::LaserScan &msg)
    {
        // The scan's pose: the odometry pose at its stamp composed with the scan frame's mounting on the base (tf);
        // a scan newer than the odometry waits for it (false).
        const double time = msg.header.stamp.toSec();
        const std::optional<Pose2> base = odomHistory_.at(time);
        if (!base)
        {
            if (odomHistory_.ahead(time))
                return false;
            ROS_WARN_THROTTLE(5.0, "frtree_navigation_node: a scan at %.3f s has no odometry around it: dropped", time);
            return true;
        }
        Pose2 mounting;
        try
        {
            mounting =
                poseOf(tfBuffer_.lookupTransform(params_.baseFrame, msg.header.frame_id, ros::Time(0)).transform);
        }
        catch (const tf2::TransformException &e)
        {
            ROS_WARN_THROTTLE(5.0, "frtree_navigation_node: no tf from '%s' to the scan frame '%s': %s",
                              params_.baseFrame.c_str(), msg.header.frame_id.c_str(), e.what());
            return true;
        }
        ompl_frtree::Scan scan = toScan(msg);
        scan.pose = base->compose(mounting);
        session_.feedScan(time, scan, mounting);
        return true;
    }

    void NavigationNode::onGoal()
    {
        const auto goal = server_.acceptNewGoal();
        const auto &target = goal->target_pose;
        Eigen::Vector2d position;
        try  // waiting briefly: the single-threaded callbacks (cmd_vel among them) wait meanwhile
        {
            const Pose2 frame = poseOf(
                tfBuffer_.lookupTransform(params_.odomFrame, target.header.frame_id, ros::Time(0), ros::Duration(0.2))
                    .transform);
            position = frame.transform(Eigen::Vector2d(target.pose.position.x, target.pose.position.y));
        }
        catch (const tf2::TransformException &e)
        {
            const std::string why = "cannot transform the goal from frame '" + target.header.frame_id + "' to '" +
                                    params_.odomFrame + "': " + e.what();
            ROS_WARN("frtree_navigation_node: %s", why.c_str());
            server_.setAborted(move_base_msgs::MoveBaseResult(), why);
            return;
        }
        ROS_INFO("frtree_navigation_node: goal (%.2f, %.2f) in %s", position.x(), position.y(),
                 params_.odomFrame.c_str());
        session_.setGoal(position);  // an aborted start is reported by the next control step
    }

    void NavigationNode::onPreempt()
    {
        session_.cancel();
        server_.setPreempted(move_base_msgs::MoveBaseResult(), "canceled");
    }

    void NavigationNode::onSimpleGoal(const geometry_msgs::PoseStamped &goal)
    {
        // As move_base does: through the action server, so that it preempts a goal under way.
        move_base_msgs::MoveBaseActionGoal action;
        action.header.stamp = ros::Time::now();
        action.goal.target_pose = goal;
        actionGoal_.publish(action);
    }

    void NavigationNode::onControl(const ros::TimerEvent &)
    {
        session_.advanceClock(ros::Time::now().toSec());
        const Eigen::Vector3d command = session_.command();
        geometry_msgs::Twist twist;
        twist.linear.x = command.x();
        twist.linear.y = command.y();
        twist.angular.z = command.z();
        cmdVel_.publish(twist);
        if (!server_.isActive())
            return;
        switch (session_.status())
        {
            case NavigationStatus::Succeeded:
                ROS_INFO("frtree_navigation_node: goal reached");
                server_.setSucceeded(move_base_msgs::MoveBaseResult(), "goal reached");
                break;
            case NavigationStatus::Aborted:
                ROS_WARN("frtree_navigation_node: goal aborted, robot stopped: %s", session_.reason().c_str());
                server_.setAborted(move_base_msgs::MoveBaseResult(), session_.reason());
                break;
            case NavigationStatus::Navigating:
                if (!odomHistory_.empty())
                {
                    move_base_msgs::MoveBaseFeedback feedback;
                    const auto &[time, pose] = odomHistory_.latest();
                    feedback.base_position = stamped(pose, params_.odomFrame, ros::Time(time));
                    server_.publishFeedback(feedback);
                }
                break;
            default:
                break;
        }
    }

    void NavigationNode::onVisualize(const ros::TimerEvent &)
    {
        const ros::Time now = ros::Time::now();
        if (plan_.getNumSubscribers() > 0)
        {
            nav_msgs::Path path;
            path.header.frame_id = params_.odomFrame;
            path.header.stamp = now;
            for (const Pose2 &p : session_.plan())
                path.poses.push_back(stamped(p, params_.odomFrame, now));
            plan_.publish(path);
        }
        if (regions_.getNumSubscribers() > 0)
        {
            visualization_msgs::MarkerArray regions;
            regions.markers.push_back(deleteAll());
            int id = 0;
            for (const ompl_frtree::ConvexPolygon &region : session_.freeRegions())
            {
                if (region.isEmpty())
                    continue;
                auto m = marker(params_.odomFrame, "free_regions", id++, visualization_msgs::Marker::LINE_STRIP);
                for (const Eigen::Vector2d &v : region.vertices())
                    m.points.push_back(point(v));
                m.points.push_back(m.points.front());
                regions.markers.push_back(m);
            }
            regions_.publish(regions);
        }
        if (tree_.getNumSubscribers() > 0)
        {
            // Edges between kept nodes; nodes coloured by status: open green, visited blue, dead red.
            auto edges = marker(params_.odomFrame, "tree_edges", 0, visualization_msgs::Marker::LINE_LIST);
            auto nodes = marker(params_.odomFrame, "tree_nodes", 1, visualization_msgs::Marker::SPHERE_LIST);
            nodes.scale.x = nodes.scale.y = nodes.scale.z = 0.12;
            edges.color = colour(0.9f, 0.9f, 0.9f);
            const std::vector<ompl_frtree::TreeNode> tree = session_.tree();
            for (const ompl_frtree::TreeNode &n : tree)
            {
                if (n.status == ompl_frtree::NodeStatus::Pruned)
                    continue;
                nodes.points.push_back(point(n.replanPoint));
                nodes.colors.push_back(n.status == ompl_frtree::NodeStatus::Open      ? colour(0.1f, 0.8f, 0.1f)
                                       : n.status == ompl_frtree::NodeStatus::Visited ? colour(0.1f, 0.3f, 1.0f)
                                                                                      : colour(0.9f, 0.1f, 0.1f));
                if (!n.isRoot())
                {
                    edges.points.push_back(point(tree[n.parent].replanPoint));
                    edges.points.push_back(point(n.replanPoint));
                }
            }
            visualization_msgs::MarkerArray array;
            array.markers = {edges, nodes};
            tree_.publish(array);
        }
    }
}  // namespace ompl_frtree_ros
