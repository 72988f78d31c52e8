// frtree_import_world WORLD.world -o SCENARIO.yaml --start x,y,yaw --goal x,y [options]: a Gazebo SDF world's static
// cylinders, boxes and spheres (models included by model:// URI from --model-path) into a scenario file
// (docs/scenario-format.md, docs/ros.md), with the start, goal, bounds and robot from the options. The written file
// is loaded back, so what is written is a valid scenario. Exit 0 on success, 2 on a bad argument or a bad world (the
// message names the file, line and element).
#include <boost/program_options.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_frtree/world/Scenario.h"
#include "ompl_frtree/world/SdfWorldReader.h"

namespace po = boost::program_options;
using namespace ompl_frtree;

namespace
{
    struct UsageError : std::runtime_error
    {
        using std::runtime_error::runtime_error;
    };

    // "a,b,c" as between \e least and \e most finite numbers, for option --\e name.
    std::vector<double> numberList(const std::string &text, const std::string &name, std::size_t least,
                                   std::size_t most)
    {
        std::vector<double> values;
        std::istringstream in(text);
        for (std::string token; std::getline(in, token, ',');)
        {
            char *end = nullptr;
            const double v = std::strtod(token.c_str(), &end);
            if (token.empty() || *end != '\0' || !std::isfinite(v))
                throw UsageError("--" + name + ": expected numbers separated by commas, got '" + text + "'");
            values.push_back(v);
        }
        if (values.size() < least || values.size() > most)
            throw UsageError("--" + name + ": expected " + std::to_string(least) +
                             (least == most ? "" : " or " + std::to_string(most)) + " numbers, got '" + text + "'");
        return values;
    }

    // The box around the obstacles, the start and the goal, grown by \e margin on every side.
    Box2 boundsAround(const World &world, const Scenario &s, double margin)
    {
        Eigen::Vector2d lo = s.start.position().cwiseMin(s.goal), hi = s.start.position().cwiseMax(s.goal);
        for (const Obstacle &o : world.obstacles())
        {
            const BoundingCircle c = boundingCircle(o);
            const Eigen::Vector2d reach = Eigen::Vector2d::Constant(c.radius);
            lo = lo.cwiseMin(c.center - reach);
            hi = hi.cwiseMax(c.center + reach);
        }
        const Eigen::Vector2d grow = Eigen::Vector2d::Constant(margin);
        return {lo - grow, hi + grow};
    }

    std::vector<std::string> modelPath(const po::variables_map &vm)
    {
        std::vector<std::string> dirs;
        if (vm.count("model-path"))
            for (const std::string &list : vm["model-path"].as<std::vector<std::string>>())
                for (const std::string &dir : splitModelPath(list))
                    dirs.push_back(dir);
        if (const char *env = std::getenv("GAZEBO_MODEL_PATH"))
            for (const std::string &dir : splitModelPath(env))
                dirs.push_back(dir);
        return dirs;
    }

    Scenario scenarioOf(const po::variables_map &vm, const SdfWorld &sdf)
    {
        Scenario s;
        if (vm.count("robot"))
            s = loadScenario(vm["robot"].as<std::string>());  // its robot, sensor and goal tolerance
        s.world = World();
        s.mapFile.clear();
        for (const Obstacle &o : sdf.obstacles)
            s.world.addObstacle(o);
        const std::vector<double> start = numberList(vm["start"].as<std::string>(), "start", 3, 3);
        const std::vector<double> goal = numberList(vm["goal"].as<std::string>(), "goal", 2, 3);
        s.start = Pose2(start[0], start[1], wrapAngle(start[2]));
        s.goal = {goal[0], goal[1]};  // a goal is a position: a yaw given with it is not used
        const std::string output = vm["output"].as<std::string>();
        s.name = vm.count("name") ? vm["name"].as<std::string>()
                                  : (sdf.name.empty() ? std::filesystem::path(output).stem().string() : sdf.name);
        if (vm.count("bounds"))
        {
            const std::vector<double> b = numberList(vm["bounds"].as<std::string>(), "bounds", 4, 4);
            s.world.setBounds({Eigen::Vector2d(b[0], b[1]), Eigen::Vector2d(b[2], b[3])});
        }
        else
        {
            const double margin = vm["margin"].as<double>();
            if (!(margin > 0.0) || !std::isfinite(margin))
                throw UsageError("--margin: must be positive");
            s.world.setBounds(boundsAround(s.world, s, margin));
        }
        return s;
    }

    std::string commandLine(int argc, char **argv)
    {
        std::string line = "frtree_import_world";
        for (int i = 1; i < argc; ++i)
            line += std::string(" ") + argv[i];
        return line;
    }

    int run(const po::variables_map &vm, const std::string &command)
    {
        SdfReadOptions options;
        options.modelPath = modelPath(vm);
        const SdfWorld sdf = readSdfWorld(vm["world"].as<std::string>(), options);
        for (const std::string &warning : sdf.warnings)
            std::cerr << "frtree_import_world: warning: " << warning << "\n";
        const Scenario scenario = scenarioOf(vm, sdf);
        const std::string output = vm["output"].as<std::string>();
        saveScenario(scenario, output, "imported by: " + command);
        try
        {
            std::cout << "wrote " << output << "\n" << describeScenario(loadScenario(output));
        }
        catch (const ScenarioError &e)
        {
            // The world is fine but the start, goal or bounds the options gave are not: no file is left behind.
            std::filesystem::remove(output);
            throw UsageError(std::string("the imported scenario is not valid (nothing written): ") + e.what());
        }
        return 0;
    }
}  // namespace

int main(int argc, char **argv)
{
    po::options_description options(
        "frtree_import_world WORLD.world -o SCENARIO.yaml --start x,y,yaw --goal x,y [options]: a Gazebo SDF world "
        "into a scenario file (docs/ros.md)");
    options.add_options()("help,h", "show this help")("world", po::value<std::string>()->required(),
                                                      "the Gazebo SDF world file")(
        "output,o", po::value<std::string>()->required(), "the scenario file to write")(
        "start", po::value<std::string>()->required(), "start pose x,y,yaw (m, m, rad)")(
        "goal", po::value<std::string>()->required(), "goal position x,y (a third number, a yaw, is not used)")(
        "model-path", po::value<std::vector<std::string>>(),
        "directories of models for model://NAME (repeatable, or a:b:c), searched before $GAZEBO_MODEL_PATH")(
        "robot", po::value<std::string>(),
        "take the robot, the sensor and the goal tolerance from this scenario file (default: the scenario defaults)")(
        "bounds", po::value<std::string>(), "xmin,ymin,xmax,ymax (default: around the obstacles, start and goal)")(
        "margin", po::value<double>()->default_value(1.0), "without --bounds: the bounds' margin (m)")(
        "name", po::value<std::string>(), "scenario name (default: the world's name)");
    po::positional_options_description positional;
    positional.add("world", 1);
    try
    {
        po::variables_map vm;
        po::store(po::command_line_parser(argc, argv).options(options).positional(positional).run(), vm);
        if (vm.count("help"))
            std::cout << options << "\n";
        else
            po::notify(vm);
        return vm.count("help") ? 0 : run(vm, commandLine(argc, argv));
    }
    catch (const std::exception &e)  // a bad option (po::error, UsageError) or a bad world (ScenarioError)
    {
        std::cerr << "frtree_import_world: " << e.what() << "\n";
    }
    return 2;
}
