#include "ompl_frtree/baselines/WorldValidityChecker.h"

#include <algorithm>
#include <stdexcept>

#include "ompl_frtree/adapter/StatePose.h"

namespace ompl_frtree
{
    namespace
    {
        const World &requireWorld(const std::shared_ptr<const World> &world)
        {
            if (!world)
                throw std::invalid_argument("WorldValidityChecker: world is null");
            return *world;
        }
    }  // namespace

    WorldValidityChecker::WorldValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                               std::shared_ptr<const World> world, const Footprint &footprint,
                                               const CollisionParams &params)
        : ompl::base::StateValidityChecker(si),
          world_(std::move(world)),
          checker_(std::make_unique<CollisionChecker>(requireWorld(world_), footprint, params)),
          clearance_(*world_),
          outer_(footprint.circumscribedRadius() + params.contactTolerance + kSlack),
          inner_(ObstacleClearance::inscribedRadius(footprint) - params.contactTolerance - kSlack)
    {
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    bool WorldValidityChecker::isValidPose(const Pose2 &pose) const
    {
        if (clearance_.enabled() && pose.isFinite())
        {
            const double c = clearance_.at(pose.position());
            if (c > outer_)
                return true;
            if (c < inner_)
                return false;
        }
        return !checker_->inCollision(pose);
    }

    double WorldValidityChecker::freeRadius(const Pose2 &pose) const
    {
        if (!clearance_.enabled() || !pose.isFinite())
            return 0.0;
        return std::max(0.0, clearance_.at(pose.position()) - outer_);
    }

    bool WorldValidityChecker::isValid(const ompl::base::State *state) const
    {
        return isValidPose(stateToPose(state));
    }

    bool WorldValidityChecker::isValid(const ompl::base::State *state, double &dist) const
    {
        dist = clearance(state);
        return isValid(state);
    }

    double WorldValidityChecker::clearance(const ompl::base::State *state) const
    {
        return checker_->signedDistance(stateToPose(state));
    }
}  // namespace ompl_frtree
