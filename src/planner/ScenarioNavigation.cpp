#include "ompl_frtree/planner/ScenarioNavigation.h"

#include <algorithm>

#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/decomposition/SeenFreeArea.h"
#include "ompl_frtree/decomposition/VisibleBoundary.h"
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

    std::shared_ptr<RecordingSensor> recordScans(FRTree &planner)
    {
        auto recorder = std::make_shared<RecordingSensor>(planner.getSensor());
        planner.setSensor(recorder);
        return recorder;
    }

    std::size_t firstUnseenPose(const FRTree &planner, const RecordingSensor &scans, const Box2 &bounds)
    {
        const std::vector<Pose2> &path = planner.getExecutedPath();
        const std::vector<RecordingSensor::Record> &records = scans.records();
        if (path.empty() || std::all_of(records.begin(), records.end(),
                                        [](const RecordingSensor::Record &r) { return coversFullCircle(r.scan); }))
            return path.size();
        const Footprint &footprint = planner.getRobot().footprint;
        SeenFreeArea seen(bounds);
        seen.addPlace(footprint.polygonAt(path.front()).inflated(planner.getStartClearance()));
        for (const RecordingSensor::Record &r : records)
            seen.add(r.scan, footprint.polygonAt(r.pose));
        return seen.firstPoseOutside(footprint, path);
    }
}  // namespace ompl_frtree
