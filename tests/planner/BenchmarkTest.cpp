// Benchmark: frtree_benchmark end to end on tiny configurations. The logs must load into the SQLite database
// (ompl_benchmark_statistics) with the planners and the ground-truth run columns, infeasible worlds must be detected
// and left out of the rates, and configuration errors must name the file, line and key. Shards (--shard K/N) merged
// with --merge must make the database of the whole run, and the merge must refuse duplicate or missing worlds.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/YawCases.h"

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

    std::string benchmarkSection(const std::string &output, const std::string &timeLimit = "1")
    {
        return "[benchmark]\ntime_limit = " + timeLimit + "\nrun_count = 1\noutput = " + output + "\n";
    }
}  // namespace

TEST(Benchmark, LogLoadsIntoTheDatabaseWithPlannersAndRunColumns)
{
    // The time limit is wall-clock time: FRTree's run must reach the goal for a score, and 1 s was too little once
    // under the sanitizers (a CI run). It ends when it reaches the goal, so only the RRT* runs take all of it.
    const std::string kReachingTimeLimit = "5";
    const fs::path dir = workDir("tiny");
    const fs::path config = write(dir / "tiny.cfg",
                                  "[problem]\nname = tiny\ngenerator = forest\ndensity = 0.4\n"
                                  "seeds = 1\nlength = 6\nwidth = 3\n\n" +
                                      benchmarkSection("tiny", kReachingTimeLimit) + kPlanners);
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

    // FRTree's run carries its travel time and the BARN score from it (the forest's robot drives at 1 m/s).
    EXPECT_EQ(sql(db,
                  "SELECT r.travel_time > 0, abs(r.score - CASE WHEN r.reached_goal = 1 AND r.collision_free = 1 THEN "
                  "r.optimal_length / max(min(r.travel_time, 8 * r.optimal_length), 2 * r.optimal_length) ELSE 0 "
                  "END) < 1e-6, r.score > 0 FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE p.name = "
                  "'geometric_FRTree'"),
              std::vector<std::string>{"1|1|1"});

    std::ifstream summary(dir / "out" / "tiny_summary.md");
    const std::string text((std::istreambuf_iterator<char>(summary)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("| Score (BARN), mean | "), std::string::npos) << text;
    EXPECT_NE(text.find("| Travel time, median (s) | "), std::string::npos) << text;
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

TEST(Benchmark, AnyStartHeadingRunsEveryPlannerToTheEnd)
{
    // The reversed forest_sparse with the start facing +-pi and beyond: FRTree with both robot models, every
    // baseline with the omnidirectional one (they plan in SE(2) whatever the model). A yaw outside [-pi, pi) used
    // to end as "no valid start" or to abort the world's process in SO2StateSpace::distance (OMPL's Benchmark
    // measures every returned path). Short limits keep it cheap: about 10 s of CPU.
    const fs::path dir = workDir("yaws");
    std::string frtreeFiles, baselineFiles;
    int k = 0;
    for (const std::string model : {"omnidirectional", "unicycle"})
        for (double yaw : ompl_frtree::testing::awkwardYaws())
        {
            const std::string name = "yaw" + std::to_string(k++) + "_" + model;
            write(dir / (name + ".yaml"), ompl_frtree::testing::yawScenarioText(name, yaw, model));
            frtreeFiles += " " + name + ".yaml";
            if (model == "omnidirectional")
                baselineFiles += " " + name + ".yaml";
        }
    const std::string settings = "reference_resolution = 0.2\n";
    write(dir / "frtree.cfg", "[problem]\nname = f\nscenario =" + frtreeFiles +
                                  "\n[benchmark]\ntime_limit = 20\nrun_count = 1\noutput = f\n" + settings +
                                  "[planner]\nfrtree =\n");
    write(dir / "baselines.cfg",
          "[problem]\nname = b\nscenario =" + baselineFiles +
              "\n[benchmark]\ntime_limit = 0.15\nrun_count = 1\noutput = b\n" + settings +
              "[planner]\nrrtstar =\nrrtstar.range = 1.0\nrrtxstatic =\nrrtxstatic.range = 1.0\n"
              "rrtconnect =\nrrtconnect.range = 1.0\n"
              "rh_rrtstar =\nrh_rrtstar.inner_time = 0.05\nrh_rrtstar.inner.range = 1.0\n"
              "rh_rrtxstatic =\nrh_rrtxstatic.inner_time = 0.05\nrh_rrtxstatic.inner.range = 1.0\n"
              "rh_rrtconnect =\nrh_rrtconnect.inner_time = 0.05\nrh_rrtconnect.inner.range = 1.0\n");
    const fs::path suite = write(dir / "yaws.cfg", "[suite]\nconfigs = frtree.cfg baselines.cfg\noutput = yaws\n");
    std::string out;
    ASSERT_EQ(
        run(kBinary + " --config " + suite.string() + " --output-dir " + (dir / "out").string() + " --no-report", &out),
        0)
        << out;
    EXPECT_EQ(out.find("failed"), std::string::npos) << out;
    EXPECT_NE(out.find("21/21 worlds logged"), std::string::npos) << out;
    const fs::path db = dir / "out" / "yaws.db";
    // Every world was feasible for the lattice reference from its start heading, and every run ended normally:
    // no planner refused the start (status 1, INVALID_START, what a heading of +pi gave) or the goal, or crashed.
    // Whether a baseline reaches the goal within 0.15 s depends on the machine's load, so only FRTree's arrival is
    // asserted; every path returned went through OMPL's length (SO2StateSpace::distance) in the benchmark.
    EXPECT_EQ(sql(db, "SELECT COUNT(*), SUM(feasible) FROM experiments"), std::vector<std::string>{"21|21"});
    EXPECT_EQ(
        sql(db,
            "SELECT p.name, COUNT(*), SUM(r.status IN (4, 5, 6)) FROM runs r JOIN plannerConfigs p ON "
            "p.id = r.plannerid GROUP BY p.name ORDER BY p.name"),
        (std::vector<std::string>{"geometric_FRTree|14|14", "geometric_RRTConnect|7|7", "geometric_RRTXstatic|7|7",
                                  "geometric_RRTstar|7|7", "geometric_RecedingHorizonRRTConnect|7|7",
                                  "geometric_RecedingHorizonRRTXstatic|7|7", "geometric_RecedingHorizonRRTstar|7|7"}));
    // FRTree drives every one of them to the goal, collision-free.
    EXPECT_EQ(sql(db,
                  "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid WHERE p.name = "
                  "'geometric_FRTree' AND r.reached_safely = 1"),
              std::vector<std::string>{"14"});
    EXPECT_EQ(sql(db, "SELECT COUNT(*) FROM runs WHERE collision_free = 0"), std::vector<std::string>{"0"});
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
    const fs::path seeds =
        write(dir / "seeds.cfg", "[problem]\ngenerator = forest\nseeds = 1-60000 70000-110000\n[planner]\nfrtree =\n");
    EXPECT_EQ(message(seeds.string()), "frtree_benchmark: " + seeds.string() + ":3: seeds: at most 100000 seeds");
    const fs::path big = write(dir / "big.cfg", "# " + std::string(1u << 20, 'x') + "\n");
    EXPECT_EQ(message(big.string()),
              "frtree_benchmark: " + big.string() + ": file too large (1048579 bytes, at most 1048576)");
    EXPECT_EQ(message(dir.string()), "frtree_benchmark: " + dir.string() + ": not a regular file");
}

namespace
{
    /** \brief The file names in \e dir, sorted. */
    std::vector<std::string> filesIn(const fs::path &dir)
    {
        std::vector<std::string> names;
        if (fs::is_directory(dir))
            for (const fs::directory_entry &e : fs::directory_iterator(dir))
                names.push_back(e.path().filename().string());
        std::sort(names.begin(), names.end());
        return names;
    }

    /** \brief A forest configuration of \e seeds (6 m x 3 m worlds) named \e name, with \e planners. */
    fs::path forestConfig(const fs::path &dir, const std::string &name, const std::string &seeds,
                          const std::string &planners, const std::string &benchmark)
    {
        return write(dir / (name + ".cfg"), "[problem]\nname = " + name +
                                                "\ngenerator = forest\ndensity = 0.4\nlength = 6\nwidth = 3\nseeds = " +
                                                seeds + "\n\n" + benchmark + planners);
    }

    /** \brief Runs shard \e k of \e n of \e config into \e out; fails the test if it does not succeed. */
    void runShard(const fs::path &config, unsigned int k, unsigned int n, const fs::path &out)
    {
        std::string text;
        EXPECT_EQ(run(kBinary + " --config " + config.string() + " --shard " + std::to_string(k) + "/" +
                          std::to_string(n) + " --output-dir " + out.string(),
                      &text),
                  0)
            << text;
    }
}  // namespace

TEST(Benchmark, MergedShardsHoldExactlyTheExperimentsAndRunsOfTheUnshardedRun)
{
    const fs::path dir = workDir("sharded");
    const fs::path config = forestConfig(dir, "tiny", "1-4", "[planner]\nfrtree =\nrrtstar =\nrrtstar.range = 1.0\n",
                                         "[benchmark]\ntime_limit = 0.5\nrun_count = 2\noutput = tiny\n");
    std::string out;
    ASSERT_EQ(
        run(kBinary + " --config " + config.string() + " --no-report --output-dir " + (dir / "whole").string(), &out),
        0)
        << out;
    for (unsigned int k = 0; k < 3; ++k)
        runShard(config, k, 3, dir / ("shard" + std::to_string(k)));
    // Every third world from K, so each shard has a part of every suite; a shard builds no database.
    EXPECT_EQ(filesIn(dir / "shard0" / "logs"), (std::vector<std::string>{"tiny_seed01.log", "tiny_seed04.log"}));
    EXPECT_EQ(filesIn(dir / "shard1" / "logs"), std::vector<std::string>{"tiny_seed02.log"});
    EXPECT_EQ(filesIn(dir / "shard2" / "logs"), std::vector<std::string>{"tiny_seed03.log"});
    EXPECT_FALSE(fs::exists(dir / "shard0" / "tiny.db"));

    // The shards in any order: the database follows the benchmark's world order.
    const fs::path merged = dir / "merged";
    ASSERT_EQ(run(kBinary + " --merge " + (dir / "shard2").string() + " " + (dir / "shard0").string() + " " +
                      (dir / "shard1").string() + " --output-dir " + merged.string(),
                  &out),
              0)
        << out;
    for (const fs::path &f : {merged / "tiny.db", merged / "tiny.pdf", merged / "tiny_summary.md",
                              merged / "plots" / "tiny_complete_rate.png", merged / "manifest.json"})
        EXPECT_TRUE(fs::exists(f)) << f;
    EXPECT_EQ(filesIn(merged / "logs"),
              (std::vector<std::string>{"tiny_seed01.log", "tiny_seed02.log", "tiny_seed03.log", "tiny_seed04.log"}));

    const fs::path whole = dir / "whole" / "tiny.db";
    const std::string experiments =
        "SELECT id, name, suite, category, world, worldseed, density, feasible, "
        "optimallength, straightline, referencemethod, timelimit, runcount "
        "FROM experiments ORDER BY id";
    const std::vector<std::string> expected = sql(whole, experiments);
    ASSERT_EQ(expected.size(), 4u);
    EXPECT_EQ(expected.front().substr(0, 36), "1|tiny_seed01|tiny|forest 0.4|tiny_s");
    EXPECT_EQ(sql(merged / "tiny.db", experiments), expected);
    // Per world and planner: the number of runs and the world's properties repeated in each run.
    const std::string runs =
        "SELECT e.name, p.name, COUNT(*), MIN(r.optimal_length), MAX(r.optimal_length), "
        "MIN(r.straight_line), MAX(r.straight_line), MIN(r.feasible), MAX(r.feasible) "
        "FROM runs r JOIN experiments e ON e.id = r.experimentid JOIN plannerConfigs p ON "
        "p.id = r.plannerid GROUP BY e.name, p.name ORDER BY e.name, p.name";
    const std::vector<std::string> expectedRuns = sql(whole, runs);
    ASSERT_EQ(expectedRuns.size(), 8u);  // 4 worlds x 2 planners, 2 runs each
    EXPECT_EQ(expectedRuns.front().substr(0, 35), "tiny_seed01|geometric_FRTree|2|4.75");
    EXPECT_EQ(sql(merged / "tiny.db", runs), expectedRuns);
    EXPECT_EQ(sql(merged / "tiny.db", "SELECT COUNT(*) FROM runs"), std::vector<std::string>{"16"});
}

TEST(Benchmark, MergeRefusesDuplicateAndMissingWorldsNamingThem)
{
    const fs::path dir = workDir("merge_errors");
    const fs::path config = forestConfig(dir, "dup", "1-3", "[planner]\nfrtree =\n",
                                         "[benchmark]\ntime_limit = 0.5\nrun_count = 1\noutput = dup\n");
    const std::string a = (dir / "a").string(), b = (dir / "b").string(), c = (dir / "c").string();
    runShard(config, 0, 3, a);
    runShard(config, 1, 3, b);
    runShard(config, 2, 3, c);
    const std::string out = (dir / "out").string();
    auto merge = [&](const std::string &dirs)
    {
        std::string text;
        EXPECT_EQ(run(kBinary + " --merge " + dirs + " --output-dir " + out, &text), 2) << text;
        EXPECT_NE(text.find("frtree_benchmark: --merge: nothing merged\n"), std::string::npos) << text;
        EXPECT_FALSE(fs::exists(dir / "out" / "dup.db"));
        return text;
    };
    const std::string prefix = "frtree_benchmark: --merge: ";

    std::string text = merge(a + " " + b + " " + b);
    EXPECT_NE(text.find(prefix + "world dup_seed02 is in more than one shard: " + b + " (shard 1/3), " + b +
                        " (shard 1/3)\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find(prefix + "world dup_seed03 is missing: no directory given holds it (it is in shard 2/3)\n"),
              std::string::npos)
        << text;

    // A shard that ran every world (--shard 0/1, what a run without --shard writes) overlaps the others.
    runShard(config, 0, 1, (dir / "all").string());
    text = merge(a + " " + b + " " + c + " " + (dir / "all").string());
    EXPECT_NE(text.find(prefix + "world dup_seed01 is in more than one shard: " + a + " (shard 0/3), " +
                        (dir / "all").string() + " (shard 0/1)\n"),
              std::string::npos)
        << text;

    fs::remove(dir / "c" / "logs" / "dup_seed03.log");
    text = merge(a + " " + b + " " + c);
    EXPECT_NE(text.find(prefix + "world dup_seed03 is missing: no log " + c +
                        "/logs/dup_seed03.log (its benchmark failed or has not finished)\n"),
              std::string::npos)
        << text;

    // A directory that is no shard, and a shard of another benchmark (other worlds).
    fs::create_directories(dir / "empty");
    const fs::path other =
        forestConfig(dir, "dup_other", "5-7", "[planner]\nfrtree =\n", "[benchmark]\ntime_limit = 0.5\noutput = dup\n");
    runShard(other, 3, 4, (dir / "other").string());  // no world of its own: only its manifest
    EXPECT_TRUE(fs::exists(dir / "other" / "manifest.json"));
    EXPECT_EQ(filesIn(dir / "other" / "logs"), std::vector<std::string>{});
    text = merge(a + " " + (dir / "empty").string() + " " + (dir / "other").string());
    EXPECT_NE(text.find(prefix + (dir / "empty").string() +
                        "/manifest.json: cannot read it (not an frtree_benchmark output directory?)\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find(prefix + (dir / "other").string() + " is a shard of another benchmark than " + a +
                        " (its output or its worlds differ)\n"),
              std::string::npos)
        << text;
}

TEST(Benchmark, ShardArgumentMustBeKOfN)
{
    const fs::path dir = workDir("shard_argument");
    const fs::path config = forestConfig(dir, "arg", "1", "[planner]\nfrtree =\n", benchmarkSection("arg"));
    for (const std::string shard : {"3/3", "1/0", "a/b", "-1/3", "1/3/4", "2"})
    {
        std::string out;
        EXPECT_EQ(run(kBinary + " --config " + config.string() + " --shard=" + shard + " --output-dir " +
                          (dir / "out").string(),
                      &out),
                  2);
        EXPECT_NE(out.find("frtree_benchmark: --shard: expected K/N with 0 <= K < N (e.g. 0/3 for the first of "
                           "three), got '" +
                           shard + "'"),
                  std::string::npos)
            << out;
    }
    std::string out;
    EXPECT_EQ(run(kBinary + " --merge " + (dir / "out").string(), &out), 2);
    EXPECT_NE(out.find("frtree_benchmark: --merge needs --output-dir and takes no --shard"), std::string::npos) << out;
    EXPECT_EQ(run(kBinary + " --config " + config.string() + " --merge " + (dir / "out").string(), &out), 2);
    EXPECT_NE(out.find("frtree_benchmark: give either --config"), std::string::npos) << out;
}
