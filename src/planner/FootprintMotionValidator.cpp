#include "ompl_frtree/planner/FootprintMotionValidator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_frtree/planner/StatePose.h"

namespace ompl_frtree
{
    FootprintMotionValidator::FootprintMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                       const Footprint &footprint, double resolution)
        : ompl::base::MotionValidator(si), radius_(footprint.circumscribedRadius()), resolution_(resolution)
    {
        if (!(resolution > 0.0 && std::isfinite(resolution)))
            throw std::invalid_argument("FootprintMotionValidator: resolution must be positive and finite");
    }

    unsigned int FootprintMotionValidator::stepCount(const Pose2 &from, const Pose2 &to, double radius,
                                                     double resolution)
    {
        const double travel =
            (to.position() - from.position()).norm() + radius * std::abs(angleDifference(to.yaw, from.yaw));
        if (!std::isfinite(travel))
            return 1;
        return static_cast<unsigned int>(std::max(1.0, std::ceil(travel / resolution)));
    }

    bool FootprintMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
    {
        std::pair<ompl::base::State *, double> unused(nullptr, 0.0);
        return checkMotion(s1, s2, unused);
    }

    bool FootprintMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                               std::pair<ompl::base::State *, double> &lastValid) const
    {
        const Pose2 from = stateToPose(s1);
        const Pose2 to = stateToPose(s2);
        const unsigned int n = stepCount(from, to, radius_, resolution_);
        ompl::base::State *probe = si_->allocState();
        bool valid = true;
        unsigned int k = 1;
        for (; k <= n && valid; ++k)
        {
            poseToState(from.interpolate(to, static_cast<double>(k) / n), probe);
            valid = si_->isValid(probe);
        }
        si_->freeState(probe);
        if (valid)
        {
            ++valid_;
            return true;
        }
        // k was incremented past the failing sample k-1; the last valid one is k-2 steps along.
        const double t = static_cast<double>(k - 2) / n;
        if (lastValid.first != nullptr)
            poseToState(from.interpolate(to, t), lastValid.first);
        lastValid.second = t;
        ++invalid_;
        return false;
    }
}  // namespace ompl_frtree
