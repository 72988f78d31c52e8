#ifndef OMPL_FRTREE_BENCHMARKS_SUITE_KNOWN_MAP_
#define OMPL_FRTREE_BENCHMARKS_SUITE_KNOWN_MAP_

#include <memory>

#include <ompl/geometric/SimpleSetup.h>

#include "ompl_frtree/baselines/PositionGoal.h"
#include "ompl_frtree/baselines/WorldValidityChecker.h"
#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    namespace bench
    {
        /** \brief A scenario as an OMPL problem with full knowledge of the map: SE(2) bounds from the world, a
            WorldValidityChecker for the footprint grown by half of \e motionResolution with a FootprintMotionValidator
            at \e motionResolution (so accepted motions are collision free continuously), the start pose and a
            PositionGoal (any heading within the goal tolerance); plus the exact checker for ground truth. */
        struct KnownMap
        {
            KnownMap(const Scenario &scenario, double motionResolution);

            std::shared_ptr<const World> world;
            std::shared_ptr<ompl::geometric::SimpleSetup> setup;
            std::shared_ptr<WorldValidityChecker> truth;     ///< exact footprint: the ground truth
            std::shared_ptr<WorldValidityChecker> planning;  ///< grown footprint: the SpaceInformation's checker
            std::shared_ptr<PositionGoal> goal;
        };
    }  // namespace bench
}  // namespace ompl_frtree

#endif
