// A navigation problem from a scenario, set up as frtree_navigate sets it up: the OMPL problem definition (start
// pose, goal position within the goal tolerance) and an FRTree sensing the true world with the scenario's lidar.
// Shared by the planner and render tests.
#ifndef OMPL_FRTREE_TESTS_SUPPORT_NAVIGATION_FIXTURE_
#define OMPL_FRTREE_TESTS_SUPPORT_NAVIGATION_FIXTURE_

#include <cstdint>
#include <memory>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/planner/FRTree.h"
#include "ompl_frtree/planner/LidarSensor.h"
#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    namespace testing
    {
        /** \brief The lidar's noise seed in every navigation test (results are reproducible). */
        constexpr std::uint64_t kSensorSeed = 1;

        /** \brief A problem on \e si (an SE(2) space) from the scenario's start pose to its goal position, reached
            within the scenario's goal tolerance whatever the heading. */
        inline ompl::base::ProblemDefinitionPtr scenarioProblem(const ompl::base::SpaceInformationPtr &si,
                                                                const Scenario &scenario)
        {
            auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
            pdef->setStartAndGoalStates(poseScopedState(si->getStateSpace(), scenario.start),
                                        poseScopedState(si->getStateSpace(), Pose2(scenario.goal, 0.0)),
                                        scenario.goalTolerance);
            return pdef;
        }

        /** \brief FRTree on \e si with the scenario's robot and goal tolerance, sensing \e world with the
            scenario's lidar, set up for \e pdef. */
        inline std::shared_ptr<FRTree> scenarioPlanner(const ompl::base::SpaceInformationPtr &si,
                                                       const Scenario &scenario,
                                                       const std::shared_ptr<const World> &world,
                                                       const ompl::base::ProblemDefinitionPtr &pdef)
        {
            auto planner = std::make_shared<FRTree>(si);
            planner->setRobot(scenario.robot);
            planner->setSensor(std::make_shared<LidarSensor>(world, scenario.sensor, kSensorSeed));
            planner->setSensorRange(scenario.sensor.range);
            planner->setGoalTolerance(scenario.goalTolerance);
            planner->setProblemDefinition(pdef);
            planner->setup();
            return planner;
        }
    }  // namespace testing
}  // namespace ompl_frtree

#endif
