#ifndef OMPL_FRTREE_GEOMETRY_SCAN_
#define OMPL_FRTREE_GEOMETRY_SCAN_

#include <limits>
#include <vector>

#include "ompl_frtree/geometry/Pose2.h"

namespace ompl_frtree
{
    /** \brief One planar range scan, independent of where it came from (simulated lidar or a real laser).
        Beams are ordered by increasing angle (counter-clockwise) in the sensor frame. A beam with no return has
        range = +infinity: the space along it is free up to maxRange. */
    struct Scan
    {
        /** \brief Sensor pose in the world frame when the scan was taken. */
        Pose2 pose;

        /** \brief Maximum range of the sensor (m). */
        double maxRange{5.0};

        /** \brief Beam angles in the sensor frame, increasing (rad). */
        std::vector<double> angles;

        /** \brief Measured ranges (m); +infinity for no return. */
        std::vector<double> ranges;

        /** \brief Number of beams. */
        std::size_t size() const { return angles.size(); }

        /** \brief True iff beam \e i hit something within maxRange. */
        bool hit(std::size_t i) const { return std::isfinite(ranges[i]) && ranges[i] <= maxRange; }

        /** \brief World-frame angle of beam \e i. */
        double worldAngle(std::size_t i) const { return pose.yaw + angles[i]; }

        /** \brief World-frame end point of beam \e i: the hit point, or the point at maxRange for no return. */
        Eigen::Vector2d endpoint(std::size_t i) const
        {
            return pose.position() + (hit(i) ? ranges[i] : maxRange) * unitVector(worldAngle(i));
        }

        /** \brief World-frame hit points (beams with a return only), in beam order. */
        std::vector<Eigen::Vector2d> hitPoints() const
        {
            std::vector<Eigen::Vector2d> points;
            points.reserve(size());
            for (std::size_t i = 0; i < size(); ++i)
                if (hit(i))
                    points.push_back(endpoint(i));
            return points;
        }

        /** \brief A scan from arbitrary world-frame points seen from \e pose (e.g. a real sensor's point cloud
            flattened to 2D): points are sorted by angle; points beyond \e maxRange are dropped. */
        static Scan fromPoints(const Pose2 &pose, const std::vector<Eigen::Vector2d> &points, double maxRange);
    };
}  // namespace ompl_frtree

#endif
