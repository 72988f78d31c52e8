#include "ompl_frtree/geometry/Scan.h"

#include <algorithm>
#include <numeric>

namespace ompl_frtree
{
    Scan Scan::fromPoints(const Pose2 &pose, const std::vector<Eigen::Vector2d> &points, double maxRange)
    {
        std::vector<std::pair<double, double>> beams;  // (sensor-frame angle, range)
        beams.reserve(points.size());
        for (const auto &p : points)
        {
            const Eigen::Vector2d d = p - pose.position();
            const double r = d.norm();
            if (!std::isfinite(r) || r > maxRange || r <= 0.0)
                continue;
            beams.emplace_back(wrapAngle(std::atan2(d.y(), d.x()) - pose.yaw), r);
        }
        std::sort(beams.begin(), beams.end());
        Scan scan;
        scan.pose = pose;
        scan.maxRange = maxRange;
        for (const auto &b : beams)
        {
            scan.angles.push_back(b.first);
            scan.ranges.push_back(b.second);
        }
        return scan;
    }
}  // namespace ompl_frtree
