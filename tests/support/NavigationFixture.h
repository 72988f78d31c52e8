// A navigation problem from a scenario, set up as frtree_navigate sets it up: the OMPL problem definition (start
// pose, goal position within the goal tolerance) and an FRTree sensing the true world with the scenario's lidar.
// Shared by the planner and render tests.
#ifndef OMPL_FRTREE_TESTS_SUPPORT_NAVIGATION_FIXTURE_
#define OMPL_FRTREE_TESTS_SUPPORT_NAVIGATION_FIXTURE_

#include <cstdint>
#include <memory>

#include "ompl_frtree/planner/ScenarioNavigation.h"

namespace ompl_frtree
{
    namespace testing
    {
        /** \brief The lidar's noise seed in every navigation test (results are reproducible). */
        constexpr std::uint64_t kSensorSeed = 1;

        using ompl_frtree::scenarioProblem;

        /** \brief ompl_frtree::scenarioPlanner with the tests' sensor seed, set up. */
        inline std::shared_ptr<FRTree> setUpScenarioPlanner(const ompl::base::SpaceInformationPtr &si,
                                                            const Scenario &scenario,
                                                            const std::shared_ptr<const World> &world,
                                                            const ompl::base::ProblemDefinitionPtr &pdef)
        {
            auto planner = ompl_frtree::scenarioPlanner(si, scenario, world, pdef, kSensorSeed);
            planner->setup();
            return planner;
        }
    }  // namespace testing
}  // namespace ompl_frtree

#endif
