// frtree_replay BAG --goal X,Y: the planner offline on a bag of recorded scans and odometry (docs/ros.md). The bag's
// messages are fed to a NavigationSession in their order, in lockstep with the planner (it plans as if it had no
// computing time beyond its planning_latency); after each scan it prints what the planner would do then. The
// recorded robot drove on its own: the planner's commands (the plan's, without feedback) are not applied, only
// reported. Exit 0 after the bag,
// 2 on bad input.
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <tf2_msgs/TFMessage.h>

#include <ompl/util/Console.h>

#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "OdometryHistory.h"
#include "RosConversions.h"
#include "ompl_frtree/planner/NavigationSession.h"
#include "ompl_frtree/world/Scenario.h"

namespace
{
    using namespace ompl_frtree;
    using namespace ompl_frtree_ros;

    const char *kUsage =
        "usage: frtree_replay BAG --goal X,Y [--scenario FILE] [--param NAME=VALUE]... [--scan-topic scan]\n"
        "                     [--odom-topic odom] [--base-frame base_link] [--mounting X,Y,YAW]\n";

    struct Options
    {
        std::string bag;
        std::optional<Eigen::Vector2d> goal;
        std::string scenario;
        std::vector<std::pair<std::string, std::string>> params;
        std::string scanTopic{"scan"}, odomTopic{"odom"}, baseFrame{"base_link"};
        std::optional<Pose2> mounting;
    };

    std::vector<double> numbers(const std::string &option, const std::string &text, std::size_t count)
    {
        std::vector<double> values;
        std::stringstream in(text);
        for (std::string item; std::getline(in, item, ',');)
        {
            std::size_t used = 0;
            try
            {
                values.push_back(std::stod(item, &used));
            }
            catch (const std::exception &)
            {
                used = 0;
            }
            if (used != item.size() || item.empty())
                throw std::invalid_argument(option + ": not a number: '" + item + "'");
        }
        if (values.size() != count)
            throw std::invalid_argument(option + ": expected " + std::to_string(count) + " numbers, got '" + text +
                                        "'");
        return values;
    }

    Options parse(int argc, char **argv)
    {
        Options o;
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            if (arg.rfind("--", 0) != 0)
            {
                if (!o.bag.empty())
                    throw std::invalid_argument("one bag only, got '" + o.bag + "' and '" + arg + "'");
                o.bag = arg;
                continue;
            }
            if (i + 1 >= argc)
                throw std::invalid_argument(arg + ": needs a value");
            const std::string value = argv[++i];
            if (arg == "--goal")
            {
                const auto v = numbers(arg, value, 2);
                o.goal = Eigen::Vector2d(v[0], v[1]);
            }
            else if (arg == "--mounting")
            {
                const auto v = numbers(arg, value, 3);
                o.mounting = Pose2(v[0], v[1], v[2]);
            }
            else if (arg == "--param")
            {
                const auto eq = value.find('=');
                if (eq == std::string::npos || eq == 0)
                    throw std::invalid_argument("--param: expected NAME=VALUE, got '" + value + "'");
                o.params.emplace_back(value.substr(0, eq), value.substr(eq + 1));
            }
            else if (arg == "--scenario")
                o.scenario = value;
            else if (arg == "--scan-topic")
                o.scanTopic = value;
            else if (arg == "--odom-topic")
                o.odomTopic = value;
            else if (arg == "--base-frame")
                o.baseFrame = value;
            else
                throw std::invalid_argument("unknown option " + arg);
        }
        if (o.bag.empty())
            throw std::invalid_argument("no bag given");
        if (!o.goal)
            throw std::invalid_argument("--goal: required");
        return o;
    }

    std::string topicName(const std::string &topic)
    {
        return topic.empty() || topic[0] == '/' ? topic : "/" + topic;
    }

    /** The bag's messages fed to the session, and one line per scan. */
    class Replay
    {
    public:
        Replay(const Options &options, NavigationSession &session)
            : options_(options), session_(session), mounting_(options.mounting)
        {
        }

        void onTf(const tf2_msgs::TFMessage &tf, const std::string &scanFrame)
        {
            for (const auto &t : tf.transforms)
                if (!mounting_ && t.header.frame_id == options_.baseFrame && t.child_frame_id == scanFrame)
                    mounting_ = poseOf(t.transform);
        }

        void onOdom(const nav_msgs::Odometry &odom)
        {
            const double time = odom.header.stamp.toSec();
            odometry_.add(time, poseOf(odom.pose.pose));
            step();
            const auto &v = odom.twist.twist;
            session_.feedOdometry(time, odometry_.latest().second,
                                  Eigen::Vector3d(v.linear.x, v.linear.y, v.angular.z));
            if (pending_ && feed(*pending_))
                pending_.reset();
        }

        void onScan(const sensor_msgs::LaserScan &scan)
        {
            if (!feed(scan))
                pending_ = scan;
        }

        void finish() const
        {
            const NavigationStatus status = session_.status();
            std::printf("end: %s%s%s\n", toString(status), session_.reason().empty() ? "" : ": ",
                        status == NavigationStatus::Navigating ? " (the bag ended)" : session_.reason().c_str());
        }

    private:
        // The planner gets to where it waits for the clock before the clock moves on (lockstep).
        void step()
        {
            if (session_.status() == NavigationStatus::Navigating)
                session_.waitForPlanner();
        }

        bool feed(const sensor_msgs::LaserScan &msg)
        {
            const double time = msg.header.stamp.toSec();
            const std::optional<Pose2> base = odometry_.at(time);
            if (!base)
                return !odometry_.ahead(time);  // before the odometry: dropped; after it: wait for it
            if (!mounting_)
                throw std::invalid_argument("no /tf_static " + options_.baseFrame + " -> " + msg.header.frame_id +
                                            " in the bag before the first scan: give --mounting X,Y,YAW");
            Scan scan = toScan(msg);
            scan.pose = base->compose(*mounting_);
            step();
            session_.feedScan(time, scan, *mounting_);
            if (!started_)
            {
                started_ = true;
                session_.setGoal(*options_.goal);
            }
            report(time);
            return true;
        }

        void report(double time)
        {
            step();
            const Eigen::Vector3d command = session_.command();
            const std::vector<Pose2> plan = session_.plan();
            std::printf("scan %.3f %s command %.3f %.3f %.3f plan %zu", time, toString(session_.status()), command.x(),
                        command.y(), command.z(), plan.size());
            if (!plan.empty())
                std::printf(" to %.2f %.2f", plan.back().x, plan.back().y);
            std::printf(" regions %zu tree %zu\n", session_.freeRegions().size(), session_.tree().size());
        }

        const Options &options_;
        NavigationSession &session_;
        OdometryHistory odometry_;
        std::optional<Pose2> mounting_;
        std::optional<sensor_msgs::LaserScan> pending_;
        bool started_{false};
    };

    void configure(const Options &options, NavigationSession &session)
    {
        if (!options.scenario.empty())
        {
            const Scenario scenario = loadScenario(options.scenario);
            session.planner().setSensorRange(scenario.sensor.range);
            session.planner().setGoalTolerance(scenario.goalTolerance);
        }
        for (const auto &[name, value] : options.params)
        {
            try
            {
                if (!session.planner().params().hasParam(name))
                    throw std::invalid_argument("no such FRTree parameter");
                if (!session.planner().params().setParam(name, value))
                    throw std::invalid_argument("not accepted: '" + value + "'");
            }
            catch (const std::exception &e)
            {
                throw std::invalid_argument("--param " + name + ": " + e.what());
            }
        }
    }

    void replay(const Options &options)
    {
        const RobotDescription robot =
            options.scenario.empty() ? RobotDescription{} : loadScenario(options.scenario).robot;
        // The recorded robot drove on its own: no feedback on its deviation, the command is the plan's.
        NavigationSessionParams params;
        params.positionGain = params.yawGain = 0.0;
        NavigationSession session(robot, params);
        configure(options, session);
        Replay replay(options, session);
        rosbag::Bag bag;
        bag.open(options.bag, rosbag::bagmode::Read);
        const std::string scanTopic = topicName(options.scanTopic), odomTopic = topicName(options.odomTopic);
        std::string scanFrame;
        // The scan frame's mounting first (tf_static is latched: it may be recorded after the first scans).
        for (const rosbag::MessageInstance &m : rosbag::View(bag, rosbag::TopicQuery(scanTopic)))
            if (auto scan = m.instantiate<sensor_msgs::LaserScan>())
            {
                scanFrame = scan->header.frame_id;
                break;
            }
        for (const rosbag::MessageInstance &m : rosbag::View(bag, rosbag::TopicQuery("/tf_static")))
            if (auto tf = m.instantiate<tf2_msgs::TFMessage>())
                replay.onTf(*tf, scanFrame);
        for (const rosbag::MessageInstance &m : rosbag::View(bag, rosbag::TopicQuery({scanTopic, odomTopic})))
        {
            if (auto scan = m.instantiate<sensor_msgs::LaserScan>())
                replay.onScan(*scan);
            else if (auto odom = m.instantiate<nav_msgs::Odometry>())
                replay.onOdom(*odom);
        }
        replay.finish();
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    try
    {
        Options options = parse(argc, argv);
        replay(options);
    }
    catch (const std::exception &e)  // bad options, a bad bag or scenario
    {
        std::cerr << "frtree_replay: " << e.what() << "\n" << kUsage;
        return 2;
    }
    return 0;
}
