#ifndef OMPL_FRTREE_ROS_ODOMETRY_HISTORY_
#define OMPL_FRTREE_ROS_ODOMETRY_HISTORY_

#include <deque>
#include <optional>
#include <utility>

#include "ompl_frtree/geometry/Pose2.h"

namespace ompl_frtree_ros
{
    /** \brief The odometry poses of the last second, to place a scan at its own stamp. */
    class OdometryHistory
    {
    public:
        /** \brief The pose at \e time (seconds), in increasing time. */
        void add(double time, const ompl_frtree::Pose2 &pose);
        /** \brief The pose at \e time interpolated between the poses around it; none outside them. */
        std::optional<ompl_frtree::Pose2> at(double time) const;
        /** \brief True iff \e time is after every pose (the odometry for it is still to come). */
        bool ahead(double time) const { return !poses_.empty() && time > poses_.back().first; }
        /** \brief The latest (time, pose); the history must not be empty. */
        const std::pair<double, ompl_frtree::Pose2> &latest() const { return poses_.back(); }
        /** \brief True iff no pose came yet. */
        bool empty() const { return poses_.empty(); }

    private:
        std::deque<std::pair<double, ompl_frtree::Pose2>> poses_;
    };
}  // namespace ompl_frtree_ros

#endif
