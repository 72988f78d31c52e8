// frtree_generate: writes a seeded random scenario file.
//   frtree_generate forest --density RHO --seed N --output FILE [--length 15 --width 5] [--name NAME]
//   frtree_generate maze --seed N --output FILE [--rows 3 --cols 5 --cell 2.0] [--name NAME]
// Exit 0 on success, 2 on a bad argument (the message names the option).
#include <boost/program_options.hpp>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "ompl_frtree/world/ForestGenerator.h"
#include "ompl_frtree/world/MazeGenerator.h"

namespace po = boost::program_options;
using namespace ompl_frtree;

namespace
{
    constexpr int kBadArguments = 2;

    /** A bad argument: the message names the option. */
    struct UsageError : std::runtime_error
    {
        using std::runtime_error::runtime_error;
    };

    std::uint64_t parseSeed(const std::string &text)
    {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos || text.size() > 20)
            throw UsageError("--seed: expected a non-negative integer, got '" + text + "'");
        try
        {
            return std::stoull(text);
        }
        catch (const std::out_of_range &)
        {
            throw UsageError("--seed: too large, got '" + text + "'");
        }
    }

    // Options of the other mode, when typed, are refused rather than silently ignored.
    void refuse(const po::variables_map &vm, const std::string &mode, std::initializer_list<const char *> names)
    {
        for (const char *name : names)
            if (vm.count(name) && !vm[name].defaulted())
                throw UsageError(std::string("--") + name + ": not an option of '" + mode + "'");
    }

    // "name: problem" from a generator becomes "--name: problem".
    std::string asOption(const std::string &message)
    {
        return "--" + message;
    }

    std::string defaultName(const std::string &output)
    {
        return std::filesystem::path(output).stem().string();
    }

    // A scenario, the command line that reproduces it (recorded in the file) and, for a maze, its drawing.
    struct Generated
    {
        Scenario scenario;
        std::string command;
        std::string drawing;
    };

    // The name and seed that every generator takes.
    template <typename Params>
    Params identified(const std::string &name, std::uint64_t seed)
    {
        Params p;
        p.name = name;
        p.seed = seed;
        return p;
    }

    // " --name value", as the recorded command lists an option.
    template <typename T>
    std::string arg(const char *name, const T &value)
    {
        std::ostringstream s;
        s << " --" << name << " " << value;
        return s.str();
    }

    Generated forest(const po::variables_map &vm, const std::string &name, std::uint64_t seed)
    {
        refuse(vm, "forest", {"rows", "cols", "cell"});
        if (!vm.count("density"))
            throw UsageError("--density: required for 'forest'");
        auto p = identified<ForestParams>(name, seed);
        p.density = vm["density"].as<double>();
        p.length = vm["length"].as<double>();
        p.width = vm["width"].as<double>();
        const std::string command = "frtree_generate forest" + arg("density", p.density) + arg("seed", seed) +
                                    arg("length", p.length) + arg("width", p.width);
        return {generateForest(p), command, ""};
    }

    Generated maze(const po::variables_map &vm, const std::string &name, std::uint64_t seed)
    {
        refuse(vm, "maze", {"density", "length", "width"});
        auto p = identified<MazeParams>(name, seed);
        p.rows = vm["rows"].as<int>();
        p.cols = vm["cols"].as<int>();
        p.cell = vm["cell"].as<double>();
        const std::string command = "frtree_generate maze" + arg("seed", seed) + arg("rows", p.rows) +
                                    arg("cols", p.cols) + arg("cell", p.cell);
        const Maze generated = generateMaze(p);
        return {generated.scenario, command, generated.layout.ascii()};
    }

    Generated generate(const po::variables_map &vm, const std::string &name, std::uint64_t seed)
    {
        const std::string mode = vm["mode"].as<std::string>();
        try
        {
            if (mode == "forest")
                return forest(vm, name, seed);
            if (mode == "maze")
                return maze(vm, name, seed);
        }
        catch (const std::invalid_argument &e)
        {
            throw UsageError(asOption(e.what()));
        }
        throw UsageError("mode: expected 'forest' or 'maze', got '" + mode + "'");
    }

    int run(const po::variables_map &vm)
    {
        const std::string output = vm["output"].as<std::string>();
        const std::uint64_t seed = parseSeed(vm["seed"].as<std::string>());
        const std::string name = vm.count("name") ? vm["name"].as<std::string>() : defaultName(output);
        const Generated g = generate(vm, name, seed);
        try
        {
            saveScenario(g.scenario, output, "generated by: " + g.command);
        }
        catch (const ScenarioError &e)
        {
            throw UsageError(std::string("--output: ") + e.what());
        }
        std::cout << "wrote " << output << "\n" << g.drawing << describeScenario(g.scenario);
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    po::options_description options(
        "frtree_generate forest|maze [options]: write a seeded random scenario (docs/scenario-format.md)");
    options.add_options()("help,h", "show this help")("mode", po::value<std::string>(), "forest or maze")(
        "seed", po::value<std::string>()->required(), "random seed (non-negative integer)")(
        "output", po::value<std::string>()->required(), "scenario file to write")(
        "name", po::value<std::string>(), "scenario name (default: the output file's stem)")(
        "density", po::value<double>(), "forest: obstacles per m^2")("length", po::value<double>()->default_value(15.0),
                                                                     "forest: extent along x (m)")(
        "width", po::value<double>()->default_value(5.0), "forest: extent along y (m)")(
        "rows", po::value<int>()->default_value(3), "maze: cells along y")("cols", po::value<int>()->default_value(5),
                                                                           "maze: cells along x")(
        "cell", po::value<double>()->default_value(2.0), "maze: cell side (m)");
    po::positional_options_description positional;
    positional.add("mode", 1);
    po::variables_map vm;
    try
    {
        po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
        if (vm.count("help"))
        {
            std::cout << options << "\n";
            return 0;
        }
        po::notify(vm);
        if (!vm.count("mode"))
            throw UsageError("mode: give 'forest' or 'maze' first");
        return run(vm);
    }
    catch (const po::error &e)
    {
        std::cerr << "frtree_generate: " << e.what() << "\n";
    }
    catch (const UsageError &e)
    {
        std::cerr << "frtree_generate: " << e.what() << "\n";
    }
    return kBadArguments;
}
