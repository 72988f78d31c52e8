// Benchmark: frtree_benchmark end to end on tiny configurations. The logs must load into the SQLite database
// (ompl_benchmark_statistics) with the planners and the ground-truth run columns, infeasible worlds must be detected
// and left out of the rates, and configuration errors must name the file, line and key.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace
{
    const std::string kBinary = std::string(FRTREE_BINARY_DIR) + "/bin/frtree_benchmark";

    /** \brief Runs \e command with /bin/sh; returns its exit status and fills \e output (stdout and stderr). */
    int run(const std::string &command, std::string *output = nullptr)
    {
        FILE *pipe = popen((command + " 2>&1").c_str(), "r");
        if (pipe == nullptr)
            return -1;
        std::string text;
        char buffer[4096];
        while (std::fgets(buffer, sizeof buffer, pipe) != nullptr)
            text += buffer;
        const int status = pclose(pipe);
        if (output != nullptr)
            *output = text;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }

    /** \brief The rows of \e query on \e db, one string per row ("a|b|c"), through the sqlite3 command line. */
    std::vector<std::string> sql(const fs::path &db, const std::string &query)
    {
        std::string out;
        EXPECT_EQ(run("sqlite3 -batch -noheader '" + db.string() + "' \"" + query + "\"", &out), 0) << out;
        std::vector<std::string> rows;
        std::istringstream in(out);
        for (std::string line; std::getline(in, line);)
            rows.push_back(line);
        return rows;
    }

    /** \brief A fresh directory for one test. */
    fs::path workDir(const std::string &name)
    {
        const fs::path dir = fs::path(FRTREE_BINARY_DIR) / "benchmark_test" / name;
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir;
    }

    fs::path write(const fs::path &file, const std::string &text)
    {
        std::ofstream(file) << text;
        return file;
    }

    const char *kPlanners = R"([planner]
frtree =
rrtstar =
rrtstar.range = 1.0
rh_rrtstar =
rh_rrtstar.inner_time = 0.1
rh_rrtstar.inner.range = 1.0
)";

    std::string benchmarkSection(const std::string &output)
    {
        return "[benchmark]\ntime_limit = 1\nrun_count = 1\noutput = " + output + "\n";
    }
}  // namespace

TEST(Benchmark, LogLoadsIntoTheDatabaseWithPlannersAndRunColumns)
{
    const fs::path dir = workDir("tiny");
    const fs::path config = write(dir / "tiny.cfg",
                                  "[problem]\nname = tiny\ngenerator = forest\ndensity = 0.4\n"
                                  "seeds = 1\nlength = 6\nwidth = 3\n\n" +
                                      benchmarkSection("tiny") + kPlanners);
    std::string out;
    ASSERT_EQ(run(kBinary + " --config " + config.string() + " --output-dir " + (dir / "out").string(), &out), 0)
        << out;
    const fs::path db = dir / "out" / "tiny.db";
    for (const fs::path &f :
         {dir / "out" / "logs" / "tiny_seed01.log", db, dir / "out" / "tiny.pdf", dir / "out" / "tiny_summary.md",
          dir / "out" / "tiny_summary.csv", dir / "out" / "plots" / "tiny_complete_rate.png"})
        EXPECT_TRUE(fs::exists(f)) << f;

    EXPECT_EQ(sql(db, "SELECT name FROM plannerConfigs ORDER BY name"),
              (std::vector<std::string>{"geometric_FRTree", "geometric_RRTstar", "geometric_RecedingHorizonRRTstar"}));
    EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM runs"), std::vector<std::string>{"3"});
    const std::vector<std::string> columns = sql(db, "SELECT name || ' ' || type FROM pragma_table_info('runs')");
    for (const char *c : {"reached_goal BOOLEAN", "collision_free BOOLEAN", "length_scale REAL", "path_length REAL",
                          "optimal_length REAL", "length_over_optimal REAL", "scan_time REAL", "planning_time REAL",
                          "ground_truth_time REAL", "tree_construction_time REAL", "trajectory_optimization_time REAL"})
        EXPECT_NE(std::find(columns.begin(), columns.end(), c), columns.end()) << c;

    // The world has a reference path; every run carries its length, and the derived columns agree with it.
    EXPECT_EQ(sql(db, "SELECT feasible, optimallength > 0, referencemethod FROM experiments"),
              std::vector<std::string>{"1|1|lattice+shortcut"});
    EXPECT_EQ(sql(db,
                  "SELECT COUNT(*) FROM runs r JOIN experiments e ON e.id = r.experimentid "
                  "WHERE abs(r.optimal_length - e.optimallength) < 1e-6"),
              std::vector<std::string>{"3"});
    EXPECT_EQ(sql(db,
                  "SELECT COUNT(*) FROM runs WHERE reached_goal = 1 AND (abs(length_scale - path_length / "
                  "straight_line) > 1e-6 OR abs(length_over_optimal - path_length / optimal_length) > 1e-6)"),
              std::vector<std::string>{"0"});
    // Known-map planners scan nothing; sensor planners do, and that time is not planning time.
    EXPECT_EQ(sql(db,
                  "SELECT p.name, r.scan_time > 0, abs(r.time - r.scan_time - r.planning_time) < 1e-6 FROM runs r "
                  "JOIN plannerConfigs p ON p.id = r.plannerid ORDER BY p.name"),
              (std::vector<std::string>{"geometric_FRTree|1|1", "geometric_RRTstar|0|1",
                                        "geometric_RecedingHorizonRRTstar|1|1"}));

    std::ifstream summary(dir / "out" / "tiny_summary.md");
    const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("## forest 0.4 (1 worlds, 1 feasible)"), std::string::npos) << text;
    EXPECT_NE(text.find("| Complete rate |"), std::string::npos);
    EXPECT_NE(text.find("| Collision free |"), std::string::npos);
    EXPECT_NE(text.find("| Length scale |"), std::string::npos);
}

TEST(Benchmark, InfeasibleWorldsAreDetectedAndLeftOutOfTheRates)
{
    // The goal sits in a closed box of walls: no path exists, which the lattice's relaxation proves at once.
    const fs::path dir = workDir("walled");
    write(dir / "walled.yaml", R"(name: walled
bounds: {min: [0, 0], max: [6, 3]}
start: [0.8, 1.5, 0.0]
goal: [4.5, 1.5]
obstacles:
  - {box: {center: [4.5, 0.7], size: [1.4, 0.1]}}
  - {box: {center: [4.5, 2.3], size: [1.4, 0.1]}}
  - {box: {center: [3.85, 1.5], size: [0.1, 1.7]}}
  - {box: {center: [5.15, 1.5], size: [0.1, 1.7]}}
)");
    const fs::path config =
        write(dir / "walled.cfg", "[problem]\nscenario = walled.yaml\n\n" + benchmarkSection("walled") +
                                      "reference_time = 0.5\n" + "[planner]\nrrtstar =\n");
    std::string out;
    ASSERT_EQ(run(kBinary + " --config " + config.string() + " --output-dir " + (dir / "out").string(), &out), 0)
        << out;
    EXPECT_NE(out.find("reference walled_walled: INFEASIBLE"), std::string::npos) << out;
    const fs::path db = dir / "out" / "walled.db";
    EXPECT_EQ(sql(db, "SELECT feasible, referencemethod FROM experiments"), std::vector<std::string>{"0|none"});
    EXPECT_EQ(sql(db, "SELECT reached_goal, feasible, optimal_length IS NULL FROM runs"),
              std::vector<std::string>{"0|0|1"});
    std::ifstream csv(dir / "out" / "walled_summary.csv");
    std::string header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    EXPECT_EQ(header.substr(0, header.find(",runs")), "group,planner,worlds,feasible_worlds");
    EXPECT_EQ(row.substr(0, row.find(",0,")), "walled,RRTstar,1");  // 1 world, 0 feasible, 0 runs counted
    std::ifstream summary(dir / "out" / "walled_summary.md");
    const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("- walled: walled_walled"), std::string::npos) << text;
}

TEST(Benchmark, ConfigurationErrorsNameTheFileLineAndKey)
{
    const fs::path dir = workDir("errors");
    const std::string problem = "[problem]\ngenerator = forest\nseeds = 1\n";  // lines 1-3
    struct Case
    {
        std::string text;
        std::string message;
    };
    const std::vector<Case> cases{
        {problem + "[benchmark]\ntime_limit = fast\n" + kPlanners, ":5: time_limit: expected a number, got 'fast'"},
        {problem + "[planner]\nrrtstar =\nrrtstar.rang = 1.0\n", ":6: rrtstar.rang: unknown parameter of RRTstar"},
        {problem + "[planner]\nrrtstar =\nrrtstar.range = far\n", ":6: rrtstar.range: rejected value 'far'"},
        {problem + "[planner]\nfoo =\n", ":5: foo: unknown planner 'foo'"},
        {problem + "colour = red\n" + kPlanners, ":4: colour: unknown key in [problem]"},
        {problem + "[planner]\nrh_rrtstar =\nrh_rrtstar.inner_time = 0\n",
         ":6: rh_rrtstar.inner_time: rejected value '0'"}};
    for (std::size_t i = 0; i < cases.size(); ++i)
    {
        const fs::path config = write(dir / ("case" + std::to_string(i) + ".cfg"), cases[i].text);
        std::string out;
        EXPECT_EQ(run(kBinary + " --config " + config.string() + " --output-dir " + (dir / "out").string(), &out), 2);
        EXPECT_NE(out.find(config.string() + cases[i].message), std::string::npos) << out;
    }
}

TEST(Benchmark, ConfigurationLimitsAreErrors)
{
    const fs::path dir = workDir("limits");
    auto message = [&](const std::string &config)
    {
        std::string out;
        EXPECT_EQ(run(kBinary + " --config '" + config + "' --output-dir " + (dir / "out").string(), &out), 2) << out;
        return out.substr(0, out.find('\n'));
    };
    const fs::path nul = write(dir / "nul.cfg", std::string("[problem]\ngenerator = forest\nname = a") + '\0' + "b\n");
    EXPECT_EQ(message(nul.string()), "frtree_benchmark: " + nul.string() + ":3: contains a NUL byte (not a text file)");
    const fs::path seeds = write(dir / "seeds.cfg", "[problem]\ngenerator = forest\nseeds = 1-60000 70000-110000\n");
    EXPECT_EQ(message(seeds.string()), "frtree_benchmark: " + seeds.string() + ":3: seeds: at most 100000 seeds");
    const fs::path big = write(dir / "big.cfg", "# " + std::string(1u << 20, 'x') + "\n");
    EXPECT_EQ(message(big.string()),
              "frtree_benchmark: " + big.string() + ": file too large (1048579 bytes, at most 1048576)");
    EXPECT_EQ(message(dir.string()), "frtree_benchmark: " + dir.string() + ": not a regular file");
}
