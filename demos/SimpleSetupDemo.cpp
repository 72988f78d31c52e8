// Embedding FRTree in an ordinary OMPL SimpleSetup pipeline: state space, validity checker, start, goal,
// planner, solve, print the path. Copy this into your own project and replace the simulated lidar with your sensor.
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <iostream>

#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/planner/FRTree.h"
#include "ompl_frtree/world/LidarSensor.h"
#include "ompl_frtree/world/CollisionChecker.h"
#include "ompl_frtree/world/Scenario.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main(int argc, char **argv)
{
    const std::string file = argc > 1 ? argv[1] : FRTREE_SOURCE_DIR "/scenarios/forest_sparse.yaml";
    ompl_frtree::Scenario scenario;
    try
    {
        scenario = ompl_frtree::loadScenario(file);
    }
    catch (const ompl_frtree::ScenarioError &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
    auto world = std::make_shared<const ompl_frtree::World>(scenario.world);

    // 1. The state space: SE(2) within the world's bounds.
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0, world->bounds().min().x());
    bounds.setLow(1, world->bounds().min().y());
    bounds.setHigh(0, world->bounds().max().x());
    bounds.setHigh(1, world->bounds().max().y());
    space->setBounds(bounds);
    og::SimpleSetup ss(space);

    // 2. A validity checker, as in any pipeline (FRTree uses it for the start only: the world is unknown to it).
    auto checker = std::make_shared<ompl_frtree::CollisionChecker>(*world, scenario.robot.footprint);
    ss.setStateValidityChecker([checker](const ob::State *s)
                               { return !checker->inCollision(ompl_frtree::stateToPose(s)); });

    // 3. Start and goal.
    ss.setStartAndGoalStates(ompl_frtree::poseScopedState(space, scenario.start),
                             ompl_frtree::poseScopedState(space, ompl_frtree::Pose2(scenario.goal, 0.0)),
                             scenario.goalTolerance);

    // 4. The planner, with its sensor and robot.
    auto planner = std::make_shared<ompl_frtree::FRTree>(ss.getSpaceInformation());
    planner->setSensor(std::make_shared<ompl_frtree::LidarSensor>(world, scenario.sensor));
    planner->setRobot(scenario.robot);
    ss.setPlanner(planner);

    // 5. Solve and print the driven path.
    const ob::PlannerStatus solved = ss.solve(30.0);
    std::cout << "status: " << solved.asString() << "\n";
    if (solved == ob::PlannerStatus::EXACT_SOLUTION)
    {
        const og::PathGeometric &path = ss.getSolutionPath();
        std::cout << "driven path: " << path.getStateCount() << " states, " << path.length() << " m\n";
        for (std::size_t i = 0; i < path.getStateCount(); i += 50)
        {
            const ompl_frtree::Pose2 pose = ompl_frtree::stateToPose(path.getState(i));
            std::cout << "  " << pose.x << " " << pose.y << " " << pose.yaw << "\n";
        }
    }
    return solved == ob::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}
