#include "ompl_frtree/planner/WorldValidityChecker.h"

#include <stdexcept>

#include "ompl_frtree/planner/StatePose.h"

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
          checker_(std::make_unique<CollisionChecker>(requireWorld(world_), footprint, params))
    {
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    bool WorldValidityChecker::isValid(const ompl::base::State *state) const
    {
        return !checker_->inCollision(stateToPose(state));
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
