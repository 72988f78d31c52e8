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
    const int code =
        run("--scenario " FRTREE_SOURCE_DIR "/scenarios/narrow_gap.yaml --json " + json + " --png " + png, output);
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
    EXPECT_GT(fs::file_size(png), 1000u);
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

TEST(Navigate, BadArgumentsExitTwo)
{
    std::string output;
    EXPECT_EQ(run("", output), 2);
    EXPECT_NE(output.find("scenario"), std::string::npos) << output;
    EXPECT_EQ(run("--scenario " FRTREE_SOURCE_DIR "/scenarios/maze.yaml --time-limit -1", output), 2);
    EXPECT_NE(output.find("--time-limit must be positive"), std::string::npos) << output;
    EXPECT_EQ(run("--scenario /nonexistent/file.yaml", output), 2);
    EXPECT_NE(output.find("/nonexistent/file.yaml"), std::string::npos) << output;
}
