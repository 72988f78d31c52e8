// frtree_navigate: one navigation with FRTree on a scenario file, checked against the true world (and, with a
// limited field of view, against what its scans saw free).
// Exit 0: reached, collision-free and only where its scans saw free; 1: not reached (or a collision, or a motion
// where no scan had looked); 2: bad input.
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>

#include "ompl_frtree/planner/FRTree.h"
#include "ompl_frtree/planner/ScenarioNavigation.h"
#include "ompl_frtree/tree/FreeRegionTree.h"
#include "ompl_frtree/adapter/StatePose.h"
#ifdef FRTREE_WITH_RENDER
#include "ompl_frtree/render/NavigationPictures.h"
#include "ompl_frtree/render/SpeedPlot.h"
#endif
#include "ompl_frtree/world/GroundTruth.h"
#include "ompl_frtree/world/Scenario.h"

namespace ob = ompl::base;
namespace po = boost::program_options;
using namespace ompl_frtree;

namespace
{
    struct Options
    {
        std::string scenario, json, png, svg, frames, speedPlot;
        std::vector<std::string> params;  // NAME=VALUE, planner parameters
        std::uint64_t seed{1};
        double timeLimit{60.0};
        double referenceLength{0.0};  // m; 0: unknown (no score)
        bool verbose{false};
    };

    // Parses the command line; returns false (after printing why) on bad input.
    bool parseOptions(int argc, char **argv, Options &o)
    {
        po::options_description desc("frtree_navigate: navigate a scenario with FRTree");
        desc.add_options()("help,h", "show this help")("scenario", po::value(&o.scenario)->required(),
                                                       "scenario file (YAML, see docs/scenario-format.md)")(
            "json", po::value(&o.json), "write the run as JSON to this file")(
            "seed", po::value(&o.seed)->default_value(1), "seed of the sensor noise")(
            "time-limit", po::value(&o.timeLimit)->default_value(60.0), "planner time limit (s)")(
            "png", po::value(&o.png), "write a picture of the run (PNG)")("svg", po::value(&o.svg),
                                                                          "write a picture of the run (SVG)")(
            "frames", po::value(&o.frames), "write one PNG per replanning into this folder")(
            "speed-plot", po::value(&o.speedPlot), "write speed and acceleration over time (PNG)")(
            "reference-length", po::value(&o.referenceLength),
            "length of a reference path (m, e.g. frtree_scenario_info --reference): adds the BARN score")(
            "param", po::value(&o.params)->composing(),
            "set a planner parameter, NAME=VALUE (repeatable; e.g. goal_selection=paper, see docs/parameters.md)")(
            "verbose", po::bool_switch(&o.verbose), "OMPL's informational messages");
        try
        {
            po::variables_map vm;
            po::store(po::parse_command_line(argc, argv, desc), vm);
            if (vm.count("help"))
            {
                std::cout << desc << "\n";
                std::exit(0);
            }
            po::notify(vm);
        }
        catch (const po::error &e)
        {
            std::cerr << "frtree_navigate: " << e.what() << "\n" << desc << "\n";
            return false;
        }
        if (!(o.timeLimit > 0.0))
        {
            std::cerr << "frtree_navigate: --time-limit must be positive\n";
            return false;
        }
        if (!(o.referenceLength >= 0.0) || !std::isfinite(o.referenceLength))
        {
            std::cerr << "frtree_navigate: --reference-length must be a non-negative length (m)\n";
            return false;
        }
#ifndef FRTREE_WITH_RENDER
        if (!o.png.empty() || !o.svg.empty() || !o.frames.empty() || !o.speedPlot.empty())
        {
            std::cerr << "frtree_navigate: --png, --svg, --frames and --speed-plot need the render component, and this "
                         "build has "
                         "none (configured with OMPL_FRTREE_WITH_RENDER=OFF or without Cairo)\n";
            return false;
        }
#endif
        return true;
    }

    // Applies each NAME=VALUE to the planner; returns false (after printing why) on a bad one.
    bool applyParams(const std::vector<std::string> &params, ompl::base::Planner &planner)
    {
        for (const std::string &p : params)
        {
            const std::size_t eq = p.find('=');
            const std::string name = p.substr(0, eq);
            if (eq == std::string::npos || name.empty())
            {
                std::cerr << "frtree_navigate: --param '" << p << "': expected NAME=VALUE\n";
                return false;
            }
            if (!planner.params().hasParam(name))
            {
                std::cerr << "frtree_navigate: --param '" << p << "': FRTree has no parameter '" << name << "'\n";
                return false;
            }
            bool ok = false;
            try
            {
                ok = planner.params().setParam(name, p.substr(eq + 1));
            }
            catch (const std::exception &e)
            {
                std::cerr << "frtree_navigate: --param '" << p << "': " << e.what() << "\n";
                return false;
            }
            if (!ok)
            {
                std::cerr << "frtree_navigate: --param '" << p << "': not a valid value for " << name << "\n";
                return false;
            }
        }
        return true;
    }

    nlohmann::json runJson(const Scenario &scenario, const FRTree &planner, const ob::PlannerStatus &status,
                           const PathCheck &check, std::size_t unseen, double planningTime, double referenceLength)
    {
        const NavigationStats &stats = planner.getStats();
        const double straight = (scenario.goal - scenario.start.position()).norm();
        nlohmann::json j;
        j["scenario"] = scenario.name;
        j["reached"] = stats.reached;
        j["collision_free"] = check.collisionFree;
        // With a limited field of view: the first driven pose that left what the scans saw free (-1: none).
        j["first_unseen_pose"] = unseen < planner.getExecutedPath().size() ? static_cast<long>(unseen) : -1L;
        j["path_length"] = check.length;
        j["straight_line_distance"] = straight;
        j["length_scale"] = straight > 0.0 ? check.length / straight : 0.0;
        j["replans"] = stats.replans;
        j["tree_nodes"] = stats.treeNodes;
        j["dead_nodes"] = stats.deadNodes;
        j["planning_time_s"] = planningTime;
        j["tree_construction_ms"] = median(stats.treeConstructionMs);
        j["goal_selection_ms"] = median(stats.goalSelectionMs);
        j["trajectory_optimization_ms"] = median(stats.trajectoryOptimizationMs);
        j["replanning_cycle_ms"] = median(stats.cycleMs);
        j["scan_ms"] = median(stats.scanMs);
        // Say what happened in FRTree's terms (OMPL's text cannot tell an exhausted tree from a time limit).
        j["status"] = stats.reached ? "reached" : stats.exhausted ? "unreachable" : "stopped";
        j["ompl_status"] = status.asString();
        const auto &driven = planner.getExecutedPath();
        j["distance_left"] = driven.empty() ? straight : (driven.back().position() - scenario.goal).norm();
        j["goal_selection"] = planner.getGoalSelection();
        j["max_step_m"] = check.maxStep;
        j["max_yaw_step_rad"] = check.maxYawStep;
        // Every node of the tree: replan point, status and why it was pruned (to study what closes openings).
        nlohmann::json nodes = nlohmann::json::array();
        for (const TreeNode &n : planner.getTree().nodes())
            nodes.push_back({n.replanPoint.x(), n.replanPoint.y(), toString(n.status), toString(n.pruneReason)});
        j["tree"] = std::move(nodes);
        // The driven path in time: travel and stopped time, and speed and acceleration by finite differences.
        const MotionFigures motion = measureMotion(planner.getTimedPath());
        j["travel_time_s"] = stats.travelTime;
        j["stopped_time_s"] = stats.stoppedTime;
        j["emergency_stops"] = stats.emergencyStops;
        j["unseen_refusals"] = stats.unseenRefusals;
        j["obstacle_refusals"] = stats.obstacleRefusals;
        j["retreats"] = stats.retreats;
        j["expansions_again"] = stats.expansionsAgain;
        j["max_speed_reached"] = motion.maxSpeed;
        j["max_acceleration_reached"] = motion.maxAcceleration;
        j["max_yaw_rate_reached"] = motion.maxYawRate;
        j["max_yaw_acceleration_reached"] = motion.maxYawAcceleration;
        if (referenceLength > 0.0)
        {
            j["reference_length_m"] = referenceLength;
            j["optimal_time_s"] = referenceLength / planner.getMaxSpeed();
            j["score"] = barnScore(stats.reached && check.collisionFree, stats.travelTime, referenceLength,
                                   planner.getMaxSpeed());
        }
        nlohmann::json path = nlohmann::json::array();
        for (const TimedState &p : planner.getTimedPath())
            path.push_back({p.pose.x, p.pose.y, p.pose.yaw, p.time});
        j["path"] = std::move(path);
        return j;
    }
}  // namespace

int main(int argc, char **argv)
{
    Options options;
    if (!parseOptions(argc, argv, options))
        return 2;
    Scenario scenario;
    try
    {
        scenario = loadScenario(options.scenario);
    }
    catch (const ScenarioError &e)
    {
        std::cerr << "frtree_navigate: " << e.what() << "\n";
        return 2;
    }
    ompl::msg::setLogLevel(options.verbose ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_WARN);

    auto world = std::make_shared<const World>(scenario.world);
    const CollisionChecker truth(*world, scenario.robot.footprint);
    const ob::StateSpacePtr space = makeSE2StateSpace(world->bounds());
    auto si = std::make_shared<ob::SpaceInformation>(space);
    // FRTree does not see the world; this checker only confirms the start pose, as any OMPL pipeline would.
    si->setStateValidityChecker([&truth](const ob::State *s) { return !truth.inCollision(stateToPose(s)); });
    si->setup();
    const ob::ProblemDefinitionPtr pdef = scenarioProblem(si, scenario);
    auto planner = scenarioPlanner(si, scenario, world, pdef, options.seed);
    if (!applyParams(options.params, *planner))
        return 2;
    const auto scans = recordScans(*planner);
    planner->setup();

    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus status = planner->ob::Planner::solve(options.timeLimit);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const PathCheck check = checkPath(truth, planner->getExecutedPath());
    const std::size_t unseen = firstUnseenPose(*planner, *scans, world->bounds());
    const bool seenFree = unseen == planner->getExecutedPath().size();
    const NavigationStats &stats = planner->getStats();
    double scanSeconds = 0.0;
    for (double ms : stats.scanMs)
        scanSeconds += ms / 1000.0;
    const nlohmann::json j =
        runJson(scenario, *planner, status, check, unseen, wall - scanSeconds, options.referenceLength);

    std::cout << std::fixed << std::setprecision(2) << "scenario " << scenario.name << ": "
              << (stats.reached ? "reached the goal" : "did NOT reach the goal") << ", "
              << (check.collisionFree ? "collision-free" : "COLLISION") << " (checked against the true world)"
              << (seenFree ? "" : ", LEFT WHAT ITS SCANS SAW FREE at pose " + std::to_string(unseen)) << "\n"
              << "  path " << check.length << " m, length scale " << j["length_scale"].get<double>() << ", "
              << stats.replans << " replans, " << stats.treeNodes << " tree nodes (" << stats.deadNodes
              << " dead), status " << j["status"].get<std::string>();
    if (!stats.reached)
        std::cout << ", " << j["distance_left"].get<double>() << " m left";
    std::cout << "\n"
              << std::setprecision(3) << "  median per cycle: tree construction "
              << j["tree_construction_ms"].get<double>() << " ms, goal selection "
              << j["goal_selection_ms"].get<double>() << " ms, trajectory optimization "
              << j["trajectory_optimization_ms"].get<double>() << " ms, whole cycle "
              << j["replanning_cycle_ms"].get<double>() << " ms\n"
              << "  travel time " << stats.travelTime << " s, stopped " << stats.stoppedTime << " s, max speed "
              << j["max_speed_reached"].get<double>() << " m/s, max acceleration "
              << j["max_acceleration_reached"].get<double>() << " m/s^2\n";

    try
    {
        if (!options.json.empty())
        {
            std::ofstream out(options.json);
            if (!out)
                throw std::runtime_error("cannot write " + options.json);
            out << j.dump(1) << "\n";
        }
#ifdef FRTREE_WITH_RENDER
        writeNavigationPictures(scenario, *planner, options.png, options.svg, options.frames);
        if (!options.speedPlot.empty())
            renderSpeedPlot(planner->getTimedPath(), planner->getMaxSpeed(), planner->getMaxAcceleration(),
                            options.speedPlot);
#endif
    }
    catch (const std::exception &e)
    {
        std::cerr << "frtree_navigate: " << e.what() << "\n";
        return 2;
    }
    return stats.reached && check.collisionFree && seenFree ? 0 : 1;
}
