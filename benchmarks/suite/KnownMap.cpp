#include "KnownMap.h"

#include <algorithm>
#include <cmath>

#include "ompl_frtree/baselines/FootprintMotionValidator.h"
#include "ompl_frtree/adapter/StatePose.h"

namespace ob = ompl::base;

namespace ompl_frtree
{
    namespace bench
    {
        KnownMap::KnownMap(const Scenario &scenario, double motionResolution)
            : world(std::make_shared<const World>(scenario.world)),
              setup(std::make_shared<ompl::geometric::SimpleSetup>(makeSE2StateSpace(world->bounds())))
        {
            const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
            const Footprint &footprint = scenario.robot.footprint;
            truth = std::make_shared<WorldValidityChecker>(si, world, footprint);
            // The planners' checker grows the footprint by half the motion resolution: each footprint point then
            // stays inside the grown footprint at one of two consecutive checked states, so an accepted motion is
            // free in between too and passes the ground-truth check, whatever its sampling.
            CollisionParams grown;
            grown.contactTolerance = std::max(grown.contactTolerance, 0.5 * motionResolution);
            planning = std::make_shared<WorldValidityChecker>(si, world, footprint, grown);
            setup->setStateValidityChecker(planning);
            si->setMotionValidator(std::make_shared<FootprintMotionValidator>(si, footprint, motionResolution));
            ob::ScopedState<> start(si);
            poseToState(scenario.start, start.get());
            setup->setStartState(start);
            const Eigen::Vector2d d = scenario.goal - scenario.start.position();
            goal = std::make_shared<PositionGoal>(si, scenario.goal, scenario.goalTolerance, std::atan2(d.y(), d.x()));
            setup->setGoal(goal);
            si->setup();
        }
    }  // namespace bench
}  // namespace ompl_frtree
