// frtree_scenario_info --scenario FILE [--reference]: loads and validates a scenario file (and its map) and prints a
// summary; with --reference also the shortest known-map path for the exact footprint (an SE(2) lattice search), or
// that none exists. Exit 0 on success, 2 on a bad argument or a bad scenario (the message names the file, line and
// field).
#include <boost/program_options.hpp>

#include <iostream>

#include "ompl_frtree/planner/LatticeSearch.h"
#include "ompl_frtree/world/Scenario.h"

namespace po = boost::program_options;

namespace
{
    void printReference(const ompl_frtree::Scenario &scenario)
    {
        const ompl_frtree::CollisionChecker checker(scenario.world, scenario.robot.footprint);
        const ompl_frtree::LatticePath path =
            ompl_frtree::LatticeSearch(checker).search(scenario.start, scenario.goal, scenario.goalTolerance);
        const double straight = (scenario.goal - scenario.start.position()).norm();
        if (path.found)
            std::cout << "  reference: " << path.length << " m (length scale " << path.length / straight
                      << "), SE(2) lattice search for the exact footprint\n";
        else
            std::cout << "  reference: no path for the exact footprint (SE(2) lattice search)\n";
    }
}  // namespace

int main(int argc, char **argv)
{
    po::options_description options("frtree_scenario_info: load a scenario file and print its summary");
    options.add_options()("help,h", "show this help")("scenario", po::value<std::string>()->required(),
                                                      "scenario YAML file (see docs/scenario-format.md)")(
        "reference", "also search the known map for the shortest path of the exact footprint (SE(2) lattice)");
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
        if (vm.count("reference"))
            printReference(scenario);
    }
    catch (const ompl_frtree::ScenarioError &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
    return 0;
}
