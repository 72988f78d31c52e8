#include "ompl_frtree/planner/SeenObstacleValidityChecker.h"

#include <cmath>
#include <stdexcept>

#include "ompl_frtree/planner/StatePose.h"

namespace ompl_frtree
{
    SeenObstacleValidityChecker::SeenObstacleValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                             std::shared_ptr<const SeenObstacleMap> map,
                                                             const Footprint &footprint, const Box2 &bounds,
                                                             double margin)
        : ompl::base::StateValidityChecker(si), map_(std::move(map)), footprint_(footprint), bounds_(bounds)
    {
        if (!map_)
            throw std::invalid_argument("SeenObstacleValidityChecker: map is null");
        if (bounds.isEmpty())
            throw std::invalid_argument("SeenObstacleValidityChecker: bounds are empty");
        setMargin(margin);
    }

    void SeenObstacleValidityChecker::setMargin(double margin)
    {
        if (!(margin >= 0.0 && std::isfinite(margin)))
            throw std::invalid_argument("SeenObstacleValidityChecker: margin must be non-negative and finite");
        margin_ = margin;
        const Eigen::Vector2d m(margin, margin);
        innerBounds_ = Box2(bounds_.min() + m, bounds_.max() - m);
    }

    bool SeenObstacleValidityChecker::isValidPose(const Pose2 &pose) const
    {
        if (!pose.isFinite())
            return false;
        // The footprint and the bounds are convex: the vertices inside means the whole footprint inside.
        for (const Eigen::Vector2d &v : footprint_.vertices())
            if (!innerBounds_.contains(pose.transform(v)))
                return false;
        return !map_->footprintHits(footprint_, pose, margin_);
    }

    bool SeenObstacleValidityChecker::isValid(const ompl::base::State *state) const
    {
        return isValidPose(stateToPose(state));
    }
}  // namespace ompl_frtree
