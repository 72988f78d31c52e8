#include "RosConversions.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace ompl_frtree_ros
{
    using ompl_frtree::Pose2;

    double yawOf(const geometry_msgs::Quaternion &q)
    {
        return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    }

    Pose2 poseOf(const geometry_msgs::Pose &p)
    {
        return Pose2(p.position.x, p.position.y, yawOf(p.orientation));
    }

    Pose2 poseOf(const geometry_msgs::Transform &t)
    {
        return Pose2(t.translation.x, t.translation.y, yawOf(t.rotation));
    }

    geometry_msgs::PoseStamped stamped(const Pose2 &pose, const std::string &frame, const ros::Time &stamp)
    {
        geometry_msgs::PoseStamped p;
        p.header.frame_id = frame;
        p.header.stamp = stamp;
        p.pose.position.x = pose.x;
        p.pose.position.y = pose.y;
        p.pose.orientation.z = std::sin(pose.yaw / 2.0);
        p.pose.orientation.w = std::cos(pose.yaw / 2.0);
        return p;
    }

    ompl_frtree::Scan toScan(const sensor_msgs::LaserScan &scan)
    {
        std::vector<std::pair<double, double>> beams;
        for (std::size_t i = 0; i < scan.ranges.size(); ++i)
        {
            double r = scan.ranges[i];
            if (std::isnan(r) || r > scan.range_max)
                r = INFINITY;
            else if (r < scan.range_min)
                r = scan.range_min;
            beams.emplace_back(ompl_frtree::wrapAngle(scan.angle_min + i * scan.angle_increment), r);
        }
        std::sort(beams.begin(), beams.end());
        ompl_frtree::Scan out;
        out.maxRange = scan.range_max;
        for (const auto &[angle, range] : beams)
        {
            out.angles.push_back(angle);
            out.ranges.push_back(range);
        }
        return out;
    }
}  // namespace ompl_frtree_ros
