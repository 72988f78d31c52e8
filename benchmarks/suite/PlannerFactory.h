#ifndef OMPL_FRTREE_BENCHMARKS_SUITE_PLANNER_FACTORY_
#define OMPL_FRTREE_BENCHMARKS_SUITE_PLANNER_FACTORY_

#include <memory>

#include <ompl/base/Planner.h>

#include "SuiteConfig.h"
#include "ompl_frtree/world/Sensor.h"

namespace ompl_frtree
{
    namespace bench
    {
        /** \brief What planners may know of a world: only what their sensor tells them (FRTree, rh_*), or the map
            through the SpaceInformation's validity checker (the known-map baselines). */
        struct PlannerContext
        {
            std::shared_ptr<const World> world;  ///< for the sensors
            const Scenario *scenario{nullptr};   ///< robot, sensor parameters, goal tolerance
            std::uint64_t sensorSeed{1};
        };

        /** \brief The planner of \e spec on \e si, configured for the scenario, then with the spec's parameters set
            through its ParamSet. Throws ConfigError (the spec's file, line and key) for a parameter the planner does
            not have or a value it rejects. */
        ompl::base::PlannerPtr makePlanner(const PlannerSpec &spec, const std::string &file,
                                           const ompl::base::SpaceInformationPtr &si, const PlannerContext &context);

        /** \brief The sensor of a sensor-based planner (FRTree, RecedingHorizonPlanner), or null. */
        SensorPtr sensorOf(const ompl::base::PlannerPtr &planner);

        /** \brief The trajectory a sensor-based planner drove in its last solve (empty for the others). */
        std::vector<Pose2> drivenPath(const ompl::base::PlannerPtr &planner);
    }  // namespace bench
}  // namespace ompl_frtree

#endif
