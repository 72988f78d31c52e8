#include "ompl_frtree/baselines/SeenObstacleValidityChecker.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_frtree/adapter/StatePose.h"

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

    double SeenObstacleValidityChecker::freeRadius(const Pose2 &pose) const
    {
        if (!pose.isFinite() || !bounds_.contains(pose.position()))
            return 0.0;
        const Eigen::Vector2d p = pose.position();
        const double walls = std::min({p.x() - bounds_.min().x(), bounds_.max().x() - p.x(), p.y() - bounds_.min().y(),
                                       bounds_.max().y() - p.y()}) -
                             margin_;
        const double points = map_->distanceLowerBound(p) - std::sqrt(2.0) * margin_;
        return std::max(0.0, std::min(walls, points) - footprint_.circumscribedRadius() - kSlack);
    }

    bool SeenObstacleValidityChecker::isValid(const ompl::base::State *state) const
    {
        return isValidPose(stateToPose(state));
    }
}  // namespace ompl_frtree
