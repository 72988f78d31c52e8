#ifndef OMPL_FRTREE_BENCHMARKS_SUITE_KNOWN_MAP_
#define OMPL_FRTREE_BENCHMARKS_SUITE_KNOWN_MAP_

#include <memory>

#include <ompl/geometric/SimpleSetup.h>

#include "ompl_frtree/planner/PositionGoal.h"
#include "ompl_frtree/planner/WorldValidityChecker.h"
#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    namespace bench
    {
        /** \brief A scenario as an OMPL problem with full knowledge of the map: SE(2) bounds from the world, the
            exact-footprint WorldValidityChecker, a FootprintMotionValidator (\e motionResolution of footprint travel),
            the start pose and a PositionGoal (any heading within the goal tolerance). */
        struct KnownMap
        {
            KnownMap(const Scenario &scenario, double motionResolution);

            std::shared_ptr<const World> world;
            std::shared_ptr<ompl::geometric::SimpleSetup> setup;
            std::shared_ptr<WorldValidityChecker> truth;
            std::shared_ptr<PositionGoal> goal;
        };
    }  // namespace bench
}  // namespace ompl_frtree

#endif
