// frtree_scenario_info --scenario FILE [--reference] [--optimistic]: loads and validates a scenario file (and its map)
// and prints a summary; with --reference also the shortest known-map path for the exact footprint (an SE(2) lattice
// search), or that none exists; with --optimistic the length an idealised navigator that does not know the map
// drives, over its own known-map optimum (the price of the unknown world). Exit 0 on success, 2 on a bad argument or a
// bad scenario (the message names the file, line and field).
#include <boost/program_options.hpp>

#include <fstream>
#include <iostream>
#include <string>

#include "ompl_frtree/baselines/LatticeSearch.h"
#include "ompl_frtree/baselines/OptimisticGridNavigator.h"
#include "ompl_frtree/world/Scenario.h"

namespace po = boost::program_options;

namespace
{
    // The shortest path for the footprint grown by clearance (0: the exact footprint).
    void printReference(const ompl_frtree::Scenario &scenario, double clearance, const std::string &pathFile)
    {
        const ompl_frtree::CollisionChecker checker(scenario.world, scenario.robot.footprint.grown(clearance));
        const ompl_frtree::LatticePath path =
            ompl_frtree::LatticeSearch(checker).search(scenario.start, scenario.goal, scenario.goalTolerance);
        const double straight = (scenario.goal - scenario.start.position()).norm();
        const std::string what =
            clearance > 0.0 ? "the footprint grown by " + std::to_string(clearance) + " m" : "the exact footprint";
        if (!pathFile.empty())
        {
            std::ofstream out(pathFile);
            for (const ompl_frtree::Pose2 &p : path.poses)
                out << p.x << " " << p.y << " " << p.yaw << "\n";
            if (!out)
                throw std::runtime_error("cannot write " + pathFile);
        }
        if (path.found)
            std::cout << "  reference: " << path.length << " m (length scale " << path.length / straight
                      << "), SE(2) lattice search for " << what << "\n";
        else
            std::cout << "  reference: no path for " << what << " (SE(2) lattice search)\n";
    }

    // The optimistic grid navigator's drive and its known-map optimum, for the disc of half the width + clearance.
    void printOptimistic(const ompl_frtree::Scenario &scenario, double clearance)
    {
        ompl_frtree::OptimisticGridParams params;
        params.clearance = clearance;
        const ompl_frtree::OptimisticGridNavigator navigator(scenario.world, scenario.robot.footprint, scenario.sensor,
                                                             params);
        const ompl_frtree::OptimisticGridRun run =
            navigator.navigate(scenario.start.position(), scenario.goal, scenario.goalTolerance);
        std::cout << "  optimistic navigator (disc of radius " << navigator.radius() << " m, unknown space free): ";
        if (!run.passable)
            std::cout << "no way on the known map\n";
        else if (!run.reached)
            std::cout << "not reached after " << run.driven << " m (known-map optimum " << run.optimum << " m)\n";
        else
            std::cout << "driven " << run.driven << " m over a known-map optimum of " << run.optimum << " m (ratio "
                      << run.driven / run.optimum << "), " << run.scans << " scans"
                      << (run.violations > 0
                              ? ", " + std::to_string(run.violations) + " cells nearer an obstacle than the radius"
                              : "")
                      << "\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    po::options_description options("frtree_scenario_info: load a scenario file and print its summary");
    options.add_options()("help,h", "show this help")("scenario", po::value<std::string>()->required(),
                                                      "scenario YAML file (see docs/scenario-format.md)")(
        "reference", "also search the known map for the shortest path of the exact footprint (SE(2) lattice)")(
        "clearance", po::value<double>()->default_value(0.0),
        "with --reference or --optimistic: grow the footprint by this much per side (m), e.g. 0.01 for paths keeping "
        "1 cm")("reference-path", po::value<std::string>()->default_value(""),
                "with --reference: write the reference's poses to this file, one 'x y yaw' a line")(
        "optimistic",
        "also navigate with the optimistic grid navigator: a disc of half the footprint's minimum width "
        "plus --clearance, unknown space free, replanning after every scan (the price of not knowing "
        "the map, docs/benchmarks.md)");
    po::variables_map vm;
    try
    {
        po::store(po::parse_command_line(argc, argv, options), vm);
        if (vm.count("help"))
        {
            std::cout << options << "\n";
            return 0;
        }
        po::notify(vm);
    }
    catch (const po::error &e)
    {
        std::cerr << "frtree_scenario_info: " << e.what() << "\n" << options << "\n";
        return 2;
    }
    try
    {
        const ompl_frtree::Scenario scenario = ompl_frtree::loadScenario(vm["scenario"].as<std::string>());
        std::cout << ompl_frtree::describeScenario(scenario);
        const double clearance = vm["clearance"].as<double>();
        if (!(clearance >= 0.0) || clearance > 1.0)
        {
            std::cerr << "frtree_scenario_info: --clearance must be in [0, 1] m\n";
            return 2;
        }
        if (vm.count("reference"))
            printReference(scenario, clearance, vm["reference-path"].as<std::string>());
        if (vm.count("optimistic"))
            printOptimistic(scenario, clearance);
    }
    catch (const ompl_frtree::ScenarioError &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
    catch (const std::exception &e)
    {
        std::cerr << "frtree_scenario_info: " << e.what() << "\n";
        return 2;
    }
    return 0;
}
