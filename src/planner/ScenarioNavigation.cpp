#include "ompl_frtree/planner/ScenarioNavigation.h"

#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/world/LidarSensor.h"

namespace ompl_frtree
{
    ompl::base::ProblemDefinitionPtr scenarioProblem(const ompl::base::SpaceInformationPtr &si,
                                                     const Scenario &scenario)
    {
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        pdef->setStartAndGoalStates(poseScopedState(si->getStateSpace(), scenario.start),
                                    poseScopedState(si->getStateSpace(), Pose2(scenario.goal, 0.0)),
                                    scenario.goalTolerance);
        return pdef;
    }

    std::shared_ptr<FRTree> scenarioPlanner(const ompl::base::SpaceInformationPtr &si, const Scenario &scenario,
                                            const std::shared_ptr<const World> &world,
                                            const ompl::base::ProblemDefinitionPtr &pdef, std::uint64_t seed)
    {
        auto planner = std::make_shared<FRTree>(si);
        planner->setRobot(scenario.robot);
        planner->setSensor(std::make_shared<LidarSensor>(world, scenario.sensor, seed));
        planner->setSensorRange(scenario.sensor.range);
        planner->setGoalTolerance(scenario.goalTolerance);
        planner->setProblemDefinition(pdef);
        return planner;
    }
}  // namespace ompl_frtree
