#include "PlannerFactory.h"

#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "ompl_frtree/baselines/RecedingHorizonPlanner.h"
#include "ompl_frtree/planner/FRTree.h"
#include "ompl_frtree/world/LidarSensor.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_frtree
{
    namespace bench
    {
        namespace
        {
            ob::PlannerAllocator geometricAllocator(const std::string &type)
            {
                if (type == "rrtstar")
                    return [](const ob::SpaceInformationPtr &si) { return std::make_shared<og::RRTstar>(si); };
                if (type == "rrtxstatic")
                    return [](const ob::SpaceInformationPtr &si) { return std::make_shared<og::RRTXstatic>(si); };
                if (type == "rrtconnect")
                    return [](const ob::SpaceInformationPtr &si) { return std::make_shared<og::RRTConnect>(si); };
                return {};
            }

            ob::PlannerPtr makeFRTree(const ob::SpaceInformationPtr &si, const PlannerContext &c)
            {
                auto planner = std::make_shared<FRTree>(si);
                planner->setRobot(c.scenario->robot);
                planner->setSensor(std::make_shared<LidarSensor>(c.world, c.scenario->sensor, c.sensorSeed));
                planner->setSensorRange(c.scenario->sensor.range);
                planner->setGoalTolerance(c.scenario->goalTolerance);
                return planner;
            }

            ob::PlannerPtr makeRecedingHorizon(const std::string &inner, const ob::SpaceInformationPtr &si,
                                               const PlannerContext &c)
            {
                auto planner = std::make_shared<RecedingHorizonPlanner>(si, geometricAllocator(inner));
                planner->setFootprint(c.scenario->robot.footprint);
                planner->setSensor(std::make_shared<LidarSensor>(c.world, c.scenario->sensor, c.sensorSeed));
                return planner;
            }

            std::string knownParams(const ob::PlannerPtr &planner)
            {
                std::string names;
                for (const auto &p : planner->params().getParams())
                    names += (names.empty() ? "" : ", ") + p.first;
                return names;
            }
        }  // namespace

        ob::PlannerPtr makePlanner(const PlannerSpec &spec, const std::string &file, const ob::SpaceInformationPtr &si,
                                   const PlannerContext &context)
        {
            ob::PlannerPtr planner;
            if (spec.type == "frtree")
                planner = makeFRTree(si, context);
            else if (spec.type == "frtree_paper")
            {
                // Algorithm 2 as published, side by side with the default global choice.
                auto frtree = std::static_pointer_cast<FRTree>(makeFRTree(si, context));
                frtree->setGoalSelection("paper");
                frtree->setName("FRTree (paper selection)");
                planner = frtree;
            }
            else if (spec.type.rfind("rh_", 0) == 0)
                planner = makeRecedingHorizon(spec.type.substr(3), si, context);
            else
                planner = geometricAllocator(spec.type)(si);
            for (const IniEntry &p : spec.params)
            {
                const std::string key = spec.type + "." + p.key;
                if (!planner->params().hasParam(p.key))
                    throw ConfigError(
                        file, p.line, key,
                        "unknown parameter of " + planner->getName() + " (known: " + knownParams(planner) + ")");
                bool ok = false;
                try
                {
                    ok = planner->params().setParam(p.key, p.value);
                }
                catch (const std::exception &e)
                {
                    throw ConfigError(file, p.line, key, std::string("rejected value '") + p.value + "': " + e.what());
                }
                if (!ok)
                    throw ConfigError(file, p.line, key, "rejected value '" + p.value + "'");
            }
            return planner;
        }

        SensorPtr sensorOf(const ob::PlannerPtr &planner)
        {
            if (const auto *f = dynamic_cast<const FRTree *>(planner.get()))
                return f->getSensor();
            if (const auto *rh = dynamic_cast<const RecedingHorizonPlanner *>(planner.get()))
                return rh->getSensor();
            return nullptr;
        }

        std::vector<Pose2> drivenPath(const ob::PlannerPtr &planner)
        {
            if (const auto *f = dynamic_cast<const FRTree *>(planner.get()))
                return f->getExecutedPath();
            if (const auto *rh = dynamic_cast<const RecedingHorizonPlanner *>(planner.get()))
                return rh->getExecutedPath();
            return {};
        }
    }  // namespace bench
}  // namespace ompl_frtree
