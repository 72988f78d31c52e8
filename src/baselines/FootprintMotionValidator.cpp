#include "ompl_frtree/baselines/FootprintMotionValidator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ompl_frtree/baselines/FreeRadiusProvider.h"
#include "ompl_frtree/adapter/StatePose.h"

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
        const double travel = (to.position() - from.position()).norm() +
                              radius_ * std::abs(angleDifference(to.yaw, from.yaw));  // per unit of t
        const auto *world = dynamic_cast<const FreeRadiusProvider *>(si_->getStateValidityChecker().get());
        ompl::base::State *probe = si_->allocState();
        double t = 0.0;
        bool valid = true;
        while (valid && t < 1.0)
        {
            // Where the checker proves a free radius, stride over it (no point moves further than that);
            // otherwise step by the resolution and check the next pose.
            const double free = world != nullptr ? world->freeRadius(from.interpolate(to, t)) : 0.0;
            const double next = travel > 0.0 ? std::min(1.0, t + std::max(free, resolution_) / travel) : 1.0;
            if (free < resolution_)
            {
                poseToState(from.interpolate(to, next), probe);
                valid = si_->isValid(probe);
            }
            if (valid)
                t = next;
        }
        si_->freeState(probe);
        if (valid)
        {
            ++valid_;
            return true;
        }
        if (lastValid.first != nullptr)
            poseToState(from.interpolate(to, t), lastValid.first);
        lastValid.second = t;
        ++invalid_;
        return false;
    }
}  // namespace ompl_frtree
