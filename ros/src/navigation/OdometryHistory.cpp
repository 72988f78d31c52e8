#include "OdometryHistory.h"

namespace ompl_frtree_ros
{
    void OdometryHistory::add(double time, const ompl_frtree::Pose2 &pose)
    {
        poses_.emplace_back(time, pose);
        while (poses_.size() > 2 && poses_.front().first < time - 1.0)
            poses_.pop_front();
    }

    std::optional<ompl_frtree::Pose2> OdometryHistory::at(double time) const
    {
        for (std::size_t i = 1; i < poses_.size(); ++i)
        {
            const auto &[t0, p0] = poses_[i - 1];
            const auto &[t1, p1] = poses_[i];
            if (time >= t0 && time <= t1)
                return p0.interpolate(p1, t1 > t0 ? (time - t0) / (t1 - t0) : 1.0);
        }
        if (!poses_.empty() && time == poses_.back().first)
            return poses_.back().second;
        return std::nullopt;
    }
}  // namespace ompl_frtree_ros
