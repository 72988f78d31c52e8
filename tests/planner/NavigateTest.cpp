// Navigate: the frtree_navigate program end to end: exit codes, JSON contents, re-checkable path, bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include "ompl_frtree/world/CollisionChecker.h"
#include "ompl_frtree/world/GroundTruth.h"
#include "ompl_frtree/world/Scenario.h"

#include "../support/YawCases.h"

using namespace ompl_frtree;
namespace fs = std::filesystem;

namespace
{
    const std::string kProgram = FRTREE_BINARY_DIR "/bin/frtree_navigate";

    // Runs the program with \e args; returns its exit code and fills \e output with stdout and stderr.
    int run(const std::string &args, std::string &output)
    {
        const std::string command = kProgram + " " + args + " 2>&1";
        FILE *pipe = popen(command.c_str(), "r");
        char buffer[4096];
        output.clear();
        while (pipe && fgets(buffer, sizeof buffer, pipe))
            output += buffer;
        const int status = pipe ? pclose(pipe) : -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    fs::path tempDir()
    {
        const fs::path dir = fs::temp_directory_path() / ("frtree_navigate_test_" + std::to_string(::getpid()));
        fs::create_directories(dir);
        return dir;
    }
}  // namespace

TEST(Navigate, NarrowGapRunWritesARecheckableJson)
{
    const fs::path dir = tempDir();
    const std::string json = (dir / "run.json").string(), png = (dir / "run.png").string();
    std::string output;
#ifdef FRTREE_WITH_RENDER
    const std::string picture = " --png " + png;
#else
    const std::string picture;  // a build without the render component refuses --png (PictureOptions...)
#endif
    const int code = run("--scenario " FRTREE_SOURCE_DIR "/scenarios/narrow_gap.yaml --json " + json + picture, output);
    ASSERT_EQ(code, 0) << output;
    EXPECT_NE(output.find("reached the goal, collision-free"), std::string::npos) << output;
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const char *key : {"reached", "collision_free", "path_length", "straight_line_distance", "length_scale",
                            "replans", "planning_time_s", "tree_construction_ms", "goal_selection_ms",
                            "trajectory_optimization_ms", "status", "path"})
        EXPECT_TRUE(j.contains(key)) << key;
    EXPECT_TRUE(j["reached"].get<bool>());
    EXPECT_TRUE(j["collision_free"].get<bool>());
    EXPECT_EQ(j["status"], "reached");
    // Re-check the path independently against the scenario, with the exact footprint.
    const Scenario scenario = loadScenario(FRTREE_SOURCE_DIR "/scenarios/narrow_gap.yaml");
    std::vector<Pose2> path;
    for (const auto &p : j["path"])
        path.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
    const CollisionChecker checker(scenario.world, scenario.robot.footprint);
    const PathCheck check = checkPath(checker, path);
    EXPECT_TRUE(check.collisionFree);
    EXPECT_LE(check.maxStep, 0.02 + 1e-9);
    EXPECT_LE(check.maxYawStep, 2.0 * M_PI / 180.0 + 1e-9);
    EXPECT_NEAR(check.length, j["path_length"].get<double>(), 1e-6);
    EXPECT_LE((path.back().position() - scenario.goal).norm(), scenario.goalTolerance + 1e-9);
    // The wall's opening on the straight line is too narrow: the path crosses the wall through the other one.
    bool crossedHigh = false;
    for (const auto &p : path)
        if (std::abs(p.x - 7.5) < 0.05)
            crossedHigh = crossedHigh || p.y > 3.9;
    EXPECT_TRUE(crossedHigh);
#ifdef FRTREE_WITH_RENDER
    EXPECT_GT(fs::file_size(png), 1000u);
#endif
    fs::remove_all(dir);
}

TEST(Navigate, ALimitedViewRunIsCheckedAgainstWhatItsScansSawFree)
{
    // A 180 degree view in a maze: the run is also checked against every scan it took (first_unseen_pose -1: no
    // driven pose outside what they saw free, the footprints it scanned from and the start's clearance).
    const fs::path dir = tempDir();
    const std::string json = (dir / "run.json").string();
    std::string output;
    ASSERT_EQ(run("--scenario " FRTREE_SOURCE_DIR "/tests/data/limited_view_maze.yaml --param goal_selection=global "
                  "--time-limit 120 --json " +
                      json,
                  output),
              0)
        << output;
    EXPECT_EQ(output.find("LEFT WHAT ITS SCANS SAW FREE"), std::string::npos) << output;
    std::ifstream in(json);
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_TRUE(j.contains("first_unseen_pose"));
    EXPECT_EQ(j["first_unseen_pose"].get<long>(), -1);
    EXPECT_GE(j["unseen_refusals"].get<int>(), 1);  // the check was needed on the way (measured: 2)
    fs::remove_all(dir);
}

TEST(Navigate, ImportedGazeboWorldIsReachedCollisionFree)
{
    // frtree_import_world on the shipped Gazebo world (cylinders, boxes, an included model), then a navigation in
    // the scenario it wrote.
    const fs::path dir = tempDir();
    const std::string scenario = (dir / "pillars.yaml").string(), worlds = FRTREE_SOURCE_DIR "/scenarios/worlds";
    std::string output;
    const std::string import = FRTREE_BINARY_DIR "/bin/frtree_import_world " + worlds + "/pillars.world -o " +
                               scenario + " --model-path " + worlds + "/models --start 0.5,2.5,0 --goal 9.5,2.5";
    ASSERT_EQ(std::system((import + " > " + (dir / "import.log").string() + " 2>&1").c_str()), 0);
    EXPECT_EQ(loadScenario(scenario).world.obstacles().size(), 8u);
    ASSERT_EQ(run("--scenario " + scenario, output), 0) << output;
    EXPECT_NE(output.find("reached the goal, collision-free"), std::string::npos) << output;
}

TEST(Navigate, PictureOptionsNeedTheRenderComponent)
{
    // With the render component --svg writes the picture; without it every picture option is refused, before
    // navigating, with exit code 2 and a message that names the component.
    const fs::path dir = tempDir();
    const std::string svg = (dir / "run.svg").string();
    std::string output;
    const int code = run("--scenario " FRTREE_SOURCE_DIR "/scenarios/narrow_gap.yaml --svg " + svg, output);
#ifdef FRTREE_WITH_RENDER
    EXPECT_EQ(code, 0) << output;
    EXPECT_GT(fs::file_size(svg), 1000u);
#else
    EXPECT_EQ(code, 2);
    EXPECT_EQ(output,
              "frtree_navigate: --png, --svg and --frames need the render component, and this build has "
              "none (configured with OMPL_FRTREE_WITH_RENDER=OFF or without Cairo)\n");
    EXPECT_FALSE(fs::exists(svg));
#endif
    fs::remove_all(dir);
}

TEST(Navigate, BadScenarioExitsTwoNamingFileLineAndField)
{
    const fs::path dir = tempDir();
    const fs::path file = dir / "bad.yaml";
    std::ofstream(file) << "bounds: {min: [0, 0], max: [5, 5]}\nstart: [1, 1, 0]\ngoal: [4, 4]\nobstacles:\n"
                           "  - {circle: {center: [3, 3], radius: -1}}\n";
    std::string output;
    EXPECT_EQ(run("--scenario " + file.string(), output), 2);
    EXPECT_NE(output.find(file.string() + ":5: obstacles[0].circle.radius"), std::string::npos) << output;
    fs::remove_all(dir);
}

TEST(Navigate, AnyStartHeadingIsDrivenWithYawsInOmplsRange)
{
    // Headings of +-pi and beyond used to be refused ("no valid start state") or to abort the process in OMPL's
    // SO2StateSpace::distance assertion (exit 134). Each one is now driven to the goal, and every yaw of the
    // written path lies in [-pi, pi). About 0.15 s of CPU per run, 14 runs.
    const fs::path dir = tempDir();
    const Scenario world = loadScenario(ompl_frtree::testing::yawScenarioFile());
    const CollisionChecker checker(world.world, world.robot.footprint);
    for (const std::string model : {"omnidirectional", "unicycle"})
        for (double yaw : ompl_frtree::testing::awkwardYaws())
        {
            std::ostringstream what;
            what << model << " start yaw " << std::setprecision(17) << yaw;
            const std::string file = (dir / "yaw.yaml").string(), json = (dir / "yaw.json").string();
            std::ofstream(file) << ompl_frtree::testing::yawScenarioText("yaw", yaw, model);
            std::string output;
            ASSERT_EQ(run("--scenario " + file + " --json " + json, output), 0) << what.str() << "\n" << output;
            std::ifstream in(json);
            const nlohmann::json j = nlohmann::json::parse(in);
            std::vector<Pose2> path;
            for (const auto &p : j["path"])
                path.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
            ASSERT_GE(path.size(), 2u) << what.str();
            EXPECT_EQ(path.front().yaw, wrapAngle(yaw)) << what.str();
            EXPECT_TRUE(std::all_of(path.begin(), path.end(),
                                    [](const Pose2 &p) { return ompl_frtree::testing::inSo2Range(p.yaw); }))
                << what.str();
            EXPECT_TRUE(checkPath(checker, path).collisionFree) << what.str();
            EXPECT_LE((path.back().position() - ompl_frtree::testing::yawCaseGoal()).norm(), world.goalTolerance + 1e-9)
                << what.str();
        }
    fs::remove_all(dir);
}

TEST(Navigate, TinyFootprintExitsTwoNamingTheField)
{
    const fs::path dir = tempDir();
    const fs::path file = dir / "tiny.yaml";
    std::ofstream(file) << "bounds: {min: [0, 0], max: [5, 5]}\nstart: [1, 1, 0]\ngoal: [4, 4]\nrobot:\n"
                           "  box: {length: 1e-9, width: 1e-9}\n";
    std::string output;
    EXPECT_EQ(run("--scenario " + file.string(), output), 2) << output;
    EXPECT_EQ(output,
              "frtree_navigate: " + file.string() + ":5: robot.box: footprint is too small: area below 1e-06 m^2\n");
    fs::remove_all(dir);
}

TEST(Navigate, BadArgumentsExitTwoWithTheWholeMessage)
{
    // The messages are the interface a user or script reads: each is asserted whole. A usage error is followed by
    // the --help text itself.
    std::string help, output;
    ASSERT_EQ(run("--help", help), 0);
    ASSERT_EQ(help.rfind("frtree_navigate: navigate a scenario with FRTree:\n", 0), 0u) << help;
    EXPECT_EQ(run("", output), 2);
    EXPECT_EQ(output, "frtree_navigate: the option '--scenario' is required but missing\n" + help);
    EXPECT_EQ(run("--scenario " FRTREE_SOURCE_DIR "/scenarios/maze.yaml --bogus", output), 2);
    EXPECT_EQ(output, "frtree_navigate: unrecognised option '--bogus'\n" + help);
    EXPECT_EQ(run("--scenario " FRTREE_SOURCE_DIR "/scenarios/maze.yaml --time-limit abc", output), 2);
    EXPECT_EQ(output, "frtree_navigate: the argument ('abc') for option '--time-limit' is invalid\n" + help);
    EXPECT_EQ(run("--scenario " FRTREE_SOURCE_DIR "/scenarios/maze.yaml --time-limit -1", output), 2);
    EXPECT_EQ(output, "frtree_navigate: --time-limit must be positive\n");
    EXPECT_EQ(run("--scenario /nonexistent/file.yaml", output), 2);
    EXPECT_EQ(output, "frtree_navigate: /nonexistent/file.yaml: cannot open file: No such file or directory\n");
    const std::string maze = "--scenario " FRTREE_SOURCE_DIR "/scenarios/maze.yaml ";
    EXPECT_EQ(run(maze + "--param foo", output), 2);
    EXPECT_EQ(output, "frtree_navigate: --param 'foo': expected NAME=VALUE\n");
    EXPECT_EQ(run(maze + "--param foo=1", output), 2);
    EXPECT_EQ(output, "frtree_navigate: --param 'foo=1': FRTree has no parameter 'foo'\n");
    EXPECT_EQ(run(maze + "--param goal_selection=greedy", output), 2);
    EXPECT_EQ(output,
              "frtree_navigate: --param 'goal_selection=greedy': FRTree: parameter goal_selection must be "
              "'global', 'hybrid' or 'paper', got 'greedy'\n");
    // OMPL warns first (with its own source location); the program's message is the last line.
    EXPECT_EQ(run(maze + "--param knots=abc", output), 2);
    const std::string last = "frtree_navigate: --param 'knots=abc': not a valid value for knots\n";
    ASSERT_GE(output.size(), last.size()) << output;
    EXPECT_EQ(output.substr(output.size() - last.size()), last) << output;
}

TEST(Navigate, StatusStringsNameEachOutcome)
{
    // The outcome in the JSON ("status", and OMPL's status as it prints it) and the first line of the summary,
    // for each of the three outcomes: reached, unreachable (the tree ran out), stopped (out of replans: a count,
    // not a clock, so the outcome is the same under any load). Small worlds, under a second of CPU in all.
    const fs::path dir = tempDir();
    const std::string open = "bounds: {min: [0, 0], max: [5, 3]}\nstart: [1, 1.5, 0]\ngoal: [4, 1.5]\n";
    // A closed box of walls around the start: the tree runs out after a few replans.
    const std::string walls =
        "obstacles:\n  - {box: {center: [0.3, 1.5], size: [0.1, 1.3]}}\n"
        "  - {box: {center: [1.7, 1.5], size: [0.1, 1.3]}}\n"
        "  - {box: {center: [1, 0.9], size: [1.5, 0.1]}}\n"
        "  - {box: {center: [1, 2.1], size: [1.5, 0.1]}}\n";
    struct Case
    {
        std::string name, text, args;
        int code;
        std::string status, omplStatus, firstLine;
    };
    const std::vector<Case> cases{
        {"open", "name: open\n" + open, "", 0, "reached", "Exact solution",
         "scenario open: reached the goal, collision-free (checked against the true world)"},
        {"walled", "name: walled\n" + open + walls, "", 1, "unreachable", "Approximate solution",
         "scenario walled: did NOT reach the goal, collision-free (checked against the true world)"},
        {"short", "name: short\n" + open, " --param max_replans=1", 1, "stopped", "Approximate solution",
         "scenario short: did NOT reach the goal, collision-free (checked against the true world)"}};
    for (const Case &c : cases)
    {
        const std::string file = (dir / (c.name + ".yaml")).string(), json = (dir / (c.name + ".json")).string();
        std::ofstream(file) << c.text;
        std::string output;
        EXPECT_EQ(run("--scenario " + file + " --json " + json + " --time-limit 600" + c.args, output), c.code)
            << c.name << "\n"
            << output;
        EXPECT_EQ(output.substr(0, output.find('\n')), c.firstLine) << c.name;
        std::ifstream in(json);
        const nlohmann::json j = nlohmann::json::parse(in);
        EXPECT_EQ(j["status"], c.status) << c.name;
        EXPECT_EQ(j["ompl_status"], c.omplStatus) << c.name;
        EXPECT_NE(output.find(", status " + c.status), std::string::npos) << c.name << "\n" << output;
    }
    fs::remove_all(dir);
}
