#ifndef OMPL_FRTREE_PLANNER_SCENARIO_NAVIGATION_
#define OMPL_FRTREE_PLANNER_SCENARIO_NAVIGATION_

#include <cstdint>
#include <memory>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include "ompl_frtree/planner/FRTree.h"
#include "ompl_frtree/world/RecordingSensor.h"
#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    /** \brief A problem on \e si (an SE(2) space) from the scenario's start pose to its goal position, reached
        within the scenario's goal tolerance whatever the heading. */
    ompl::base::ProblemDefinitionPtr scenarioProblem(const ompl::base::SpaceInformationPtr &si,
                                                     const Scenario &scenario);

    /** \brief FRTree on \e si with the scenario's robot and goal tolerance, sensing \e world with the scenario's
        lidar (noise seeded by \e seed), for \e pdef; not yet set up, so that parameters can still be set. */
    std::shared_ptr<FRTree> scenarioPlanner(const ompl::base::SpaceInformationPtr &si, const Scenario &scenario,
                                            const std::shared_ptr<const World> &world,
                                            const ompl::base::ProblemDefinitionPtr &pdef, std::uint64_t seed = 1);

    /** \brief Wraps the planner's sensor (set before) in a RecordingSensor, which it returns: what the planner
        sees from now on is recorded, for firstUnseenPose. */
    std::shared_ptr<RecordingSensor> recordScans(FRTree &planner);

    /** \brief With a limited field of view, the index of the first pose of the planner's executed path at which
        the robot's footprint leaves what it may know free: what the recorded \e scans saw free, the footprints
        it scanned from, and the start's footprint grown by start_clearance (SeenFreeArea, as the planner keeps
        it, inside \e bounds). The path's size if there is none, and always when every scan covers the full
        circle (the planner then trusts its regions, built from the one latest scan). */
    std::size_t firstUnseenPose(const FRTree &planner, const RecordingSensor &scans, const Box2 &bounds);
}  // namespace ompl_frtree

#endif
