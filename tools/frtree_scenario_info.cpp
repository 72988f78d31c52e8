// frtree_scenario_info --scenario FILE: loads and validates a scenario file (and its map) and prints a summary.
// Exit 0 on success, 2 on a bad argument or a bad scenario (the message names the file, line and field).
#include <boost/program_options.hpp>

#include <iostream>

#include "ompl_frtree/world/Scenario.h"

namespace po = boost::program_options;

int main(int argc, char **argv)
{
    po::options_description options("frtree_scenario_info: load a scenario file and print its summary");
    options.add_options()("help,h", "show this help")("scenario", po::value<std::string>()->required(),
                                                      "scenario YAML file (see docs/scenario-format.md)");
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
        std::cout << ompl_frtree::describeScenario(ompl_frtree::loadScenario(vm["scenario"].as<std::string>()));
    }
    catch (const ompl_frtree::ScenarioError &e)
    {
        std::cerr << e.what() << "\n";
        return 2;
    }
    return 0;
}
