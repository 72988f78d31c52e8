// frtree_benchmark: FRTree against RRTstar and RRTXstatic (with the full map, and with FRTree's sensor through the
// receding-horizon wrapper) on generated and shipped worlds, with OMPL's Benchmark class. Every returned path is
// checked against the true world; the logs become one SQLite database (ompl_benchmark_statistics), a summary in the
// form of the paper's Table II, and plots. --shard K/N runs one share of the worlds (one task of a Slurm job array);
// --merge builds the one database from the shards' logs. See docs/benchmarks.md.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <boost/program_options.hpp>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "suite/ReferencePath.h"
#include "suite/ShardMerge.h"
#include "suite/SuiteConfig.h"
#include "suite/WorldBenchmark.h"

namespace fs = std::filesystem;
namespace po = boost::program_options;
using namespace ompl_frtree;
using namespace ompl_frtree::bench;

namespace
{
    struct Options
    {
        std::vector<std::string> configs;
        std::vector<std::string> merge;  ///< --merge: shard output directories
        std::optional<ShardSpec> shard;  ///< --shard K/N
        std::string outputDir;
        unsigned int jobs{1};
        bool report{true};
        std::string statistics{"/usr/bin/ompl_benchmark_statistics"};
        std::string python{"/usr/bin/python3"};
        std::string reportScript{FRTREE_REPORT_SCRIPT};
        std::string logLevel{"warn"};
    };

    bool parseOptions(int argc, char **argv, Options &o)
    {
        po::options_description desc(
            "frtree_benchmark --config FILE [--config FILE...] [--output-dir DIR] [--shard K/N]\n"
            "frtree_benchmark --merge DIR [DIR...] --output-dir OUT");
        std::string shard;
        desc.add_options()("help,h", "this help")(
            "config,c", po::value(&o.configs),
            "benchmark configuration (.cfg): [problem], [benchmark], [planner]; or a [suite] of them; repeatable")(
            "output-dir,o", po::value(&o.outputDir),
            "directory for logs, database, summary and plots (default: ./benchmark-results/<output>)")(
            "jobs,j", po::value(&o.jobs)->default_value(1),
            "worlds benchmarked at the same time, one process each (planning times are only comparable when the "
            "machine has a free core per job)")(
            "shard", po::value(&shard),
            "run only share K (0 <= K < N) of N of the worlds (every N-th from K): logs, references and "
            "manifest.json in the output directory, no database")(
            "merge", po::value(&o.merge)->multitoken(),
            "build the database, summary and plots in --output-dir from the output directories of --shard runs")(
            "no-report", "stop after the logs and the database")(
            "statistics", po::value(&o.statistics)->default_value(o.statistics), "ompl_benchmark_statistics to run")(
            "python", po::value(&o.python)->default_value(o.python), "python with matplotlib for the report")(
            "report-script", po::value(&o.reportScript)->default_value(o.reportScript), "the report script")(
            "log-level", po::value(&o.logLevel)->default_value(o.logLevel),
            "OMPL log level in the console files: debug, info, warn or error");
        po::variables_map vm;
        try
        {
            po::store(po::parse_command_line(argc, argv, desc), vm);
            if (vm.count("help"))
            {
                std::cout << desc << "\n";
                return false;
            }
            po::notify(vm);
            if (o.merge.empty() == o.configs.empty())
                throw po::error("give either --config (a benchmark, or a shard of it) or --merge (shards to combine)");
            if (!o.merge.empty() && (o.outputDir.empty() || !shard.empty()))
                throw po::error("--merge needs --output-dir and takes no --shard");
            if (!shard.empty())
                o.shard = parseShard(shard);
        }
        catch (const std::exception &e)  // po::error, and parseShard's std::invalid_argument
        {
            std::cerr << "frtree_benchmark: " << e.what() << "\n" << desc << "\n";
            return false;
        }
        o.report = vm.count("no-report") == 0;
        o.jobs = std::max(1u, o.jobs);
        return true;
    }

    /** \brief Quotes \e s for /bin/sh. */
    std::string shellQuote(const std::string &s)
    {
        std::string q = "'";
        for (char c : s)
            q += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return q + "'";
    }

    /** \brief The command line that reproduces this run (for the summary). */
    std::string commandLine(int argc, char **argv)
    {
        std::string line;
        for (int i = 0; i < argc; ++i)
            line += (i > 0 ? " " : "") + std::string(argv[i]);
        return line;
    }

    int run(const std::string &command)
    {
        std::cout << "frtree_benchmark: " << command << std::endl;
        const int status = std::system(command.c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
    }

    /** \brief The reference cache key of \e world (it identifies the world in the manifest too). */
    std::string referenceKey(const WorldCase &world)
    {
        const BenchmarkSettings &b = world.config->benchmark;
        return ReferenceCache::key(world.scenario, b.reference, b.motionResolution);
    }

    /** \brief References of every world, from the cache or computed (\e jobs threads). */
    std::vector<Reference> references(const std::vector<WorldCase> &worlds, const fs::path &cacheDir, unsigned int jobs)
    {
        std::vector<Reference> refs(worlds.size());
        const ReferenceCache cache(cacheDir.string());
        std::atomic<std::size_t> next{0};
        std::mutex print;
        auto work = [&]
        {
            for (std::size_t i; (i = next++) < worlds.size();)
            {
                const BenchmarkSettings &b = worlds[i].config->benchmark;
                const std::string key = referenceKey(worlds[i]);
                const auto cached = cache.load(key);
                refs[i] = cached ? *cached : computeReference(worlds[i].scenario, b.reference, b.motionResolution);
                if (!cached)
                    cache.store(key, refs[i]);
                std::lock_guard<std::mutex> lock(print);
                std::cout << "reference " << worlds[i].name << ": "
                          << (refs[i].feasible ? std::to_string(refs[i].length) + " m (" + refs[i].method + ")"
                                               : std::string("INFEASIBLE (left out of the rates)"))
                          << (cached ? " [cached]" : " in " + std::to_string(refs[i].seconds) + " s") << std::endl;
            }
        };
        std::vector<std::thread> threads;
        for (unsigned int t = 0; t < jobs; ++t)
            threads.emplace_back(work);
        for (auto &t : threads)
            t.join();
        return refs;
    }

    /** \brief Benchmarks every world in its own process (at most \e jobs at once); returns the logs written. */
    std::vector<std::string> benchmarkWorlds(const std::vector<WorldCase> &worlds, const std::vector<Reference> &refs,
                                             const fs::path &dir, unsigned int jobs)
    {
        fs::create_directories(dir / "logs");
        std::vector<std::string> logs;
        std::vector<pid_t> running;
        auto reap = [&](bool all)
        {
            while (!running.empty() && (all || running.size() >= jobs))
            {
                int status = 0;
                const pid_t pid = wait(&status);
                running.erase(std::remove(running.begin(), running.end(), pid), running.end());
                if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
                    std::cerr << "frtree_benchmark: a world's benchmark process failed (status " << status << ")\n";
            }
        };
        for (std::size_t i = 0; i < worlds.size(); ++i)
        {
            const std::string log = (dir / "logs" / (worlds[i].name + ".log")).string();
            logs.push_back(log);
            reap(false);
            std::cout << "[" << i + 1 << "/" << worlds.size() << "] " << worlds[i].name << std::endl;
            std::fflush(nullptr);
            const pid_t pid = fork();
            if (pid == 0)
            {
                int code = 0;
                try
                {
                    runWorldBenchmark(worlds[i], refs[i], log, (dir / "console").string());
                }
                catch (const std::exception &e)
                {
                    std::cerr << "frtree_benchmark: " << worlds[i].name << ": " << e.what() << "\n";
                    code = 1;
                }
                std::fflush(nullptr);
                _exit(code);
            }
            if (pid < 0)
                throw std::runtime_error("fork failed");
            running.push_back(pid);
        }
        reap(true);
        logs.erase(std::remove_if(logs.begin(), logs.end(), [](const std::string &l) { return !fs::exists(l); }),
                   logs.end());
        return logs;
    }

    /** \brief The database from the logs: the first creates it, the others are appended (-a); then the PDF (-p). */
    int makeDatabase(const Options &o, const std::vector<std::string> &logs, const fs::path &db)
    {
        if (logs.empty())
            return 1;
        fs::remove(db);
        std::string rest;
        for (std::size_t i = 1; i < logs.size(); ++i)
            rest += " " + shellQuote(logs[i]);
        const std::string tool = shellQuote(o.statistics) + " -d " + shellQuote(db.string());
        if (run(tool + " " + shellQuote(logs.front()) + " > /dev/null") != 0 ||
            (!rest.empty() && run(tool + " -a" + rest + " > /dev/null") != 0))
            return 1;
        return run(tool + " -p > /dev/null 2>&1");
    }

    /** \brief The database, then (unless --no-report) the summary and plots, in \e dir. 0 on success. */
    int buildResults(const Options &o, const std::vector<std::string> &logs, const fs::path &dir,
                     const std::string &output, const std::string &command)
    {
        const fs::path db = dir / (output + ".db");
        if (makeDatabase(o, logs, db) != 0)
        {
            std::cerr << "frtree_benchmark: building the database " << db << " failed\n";
            return 1;
        }
        if (o.report && run(shellQuote(o.python) + " " + shellQuote(o.reportScript) + " --db " +
                            shellQuote(db.string()) + " --out-dir " + shellQuote(dir.string()) + " --stem " +
                            shellQuote(output) + " --command " + shellQuote(command)) != 0)
        {
            std::cerr << "frtree_benchmark: the report failed\n";
            return 1;
        }
        std::cout << "frtree_benchmark: database " << db << std::endl;
        return 0;
    }

    /** \brief The manifest of a run of \e worlds in which the worlds at \e mine are this directory's. */
    ShardManifest makeManifest(const Options &o, const ShardSpec &shard, const std::string &output,
                               const std::vector<WorldCase> &worlds, const std::vector<std::size_t> &mine)
    {
        ShardManifest m;
        m.shard = shard;
        m.output = output;
        for (const std::string &c : o.configs)
            m.configs.push_back(fs::absolute(c).string());
        for (const WorldCase &w : worlds)
            m.worlds.push_back({w.name, referenceKey(w), false});
        for (std::size_t i : mine)
            m.worlds[i].here = true;
        return m;
    }

    /** \brief --merge: the shards' logs (checked: every world exactly once) into one database, summary and plots. */
    int mergeShards(const Options &o, const std::string &command)
    {
        MergePlan plan;
        try
        {
            plan = planMerge(o.merge);
        }
        catch (const MergeError &e)
        {
            for (const std::string &problem : e.problems())
                std::cerr << "frtree_benchmark: --merge: " << problem << "\n";
            std::cerr << "frtree_benchmark: --merge: nothing merged\n";
            return 2;
        }
        const fs::path dir = fs::absolute(o.outputDir);
        fs::create_directories(dir);
        const std::vector<std::string> logs = gatherShards(plan, dir.string());
        std::cout << "frtree_benchmark: merged the logs of " << logs.size() << " worlds from " << o.merge.size()
                  << " shards into " << dir << std::endl;
        return buildResults(o, logs, dir, plan.manifest.output, command);
    }

    /** \brief Every world of the --config files, in order (they point into \e suites, filled here). Throws
        ConfigError. */
    std::vector<WorldCase> loadWorlds(const Options &o, std::vector<Suite> &suites)
    {
        for (const std::string &c : o.configs)
            suites.push_back(loadSuite(c));
        ompl::RNG::setSeed(suites.front().configs.front().benchmark.seed);
        std::vector<WorldCase> worlds;
        for (const Suite &s : suites)
            for (const SuiteConfig &config : s.configs)
            {
                std::vector<WorldCase> w = makeWorlds(config);
                if (w.empty())
                    throw ConfigError(config.file, 0, "", "no worlds");
                checkPlanners(config, w.front());
                worlds.insert(worlds.end(), w.begin(), w.end());
            }
        return worlds;
    }

    /** \brief --config: benchmarks the worlds (of the shard, with --shard); without --shard, then the results. */
    int runBenchmark(const Options &o, const std::string &command)
    {
        std::vector<Suite> suites;
        std::vector<WorldCase> worlds;
        try
        {
            worlds = loadWorlds(o, suites);
        }
        catch (const ConfigError &e)
        {
            std::cerr << "frtree_benchmark: " << e.what() << "\n";
            return 2;
        }
        const std::string output = suites.front().output;
        const fs::path dir =
            fs::absolute(o.outputDir.empty() ? fs::path("benchmark-results") / output : fs::path(o.outputDir));
        fs::create_directories(dir);
        const ShardSpec shard = o.shard.value_or(ShardSpec{});
        const std::vector<std::size_t> indices = shardIndices(worlds.size(), shard);
        makeManifest(o, shard, output, worlds, indices).save(ShardManifest::file(dir.string()));
        std::vector<WorldCase> mine;
        for (std::size_t i : indices)
            mine.push_back(worlds[i]);
        std::cout << "frtree_benchmark: " << mine.size() << " worlds"
                  << (o.shard ? " (shard " + shard.str() + " of " + std::to_string(worlds.size()) + ")" : "")
                  << ", output in " << dir << std::endl;

        const std::vector<Reference> refs = references(mine, dir / "references", o.jobs);
        const std::vector<std::string> logs = benchmarkWorlds(mine, refs, dir, o.jobs);
        std::cout << "frtree_benchmark: " << logs.size() << "/" << mine.size() << " worlds logged" << std::endl;
        const int status = logs.size() == mine.size() ? 0 : 1;
        if (o.shard)  // the shards' logs are combined by --merge
            return status;
        return buildResults(o, logs, dir, output, command) != 0 ? 1 : status;
    }
}  // namespace

int main(int argc, char **argv)
{
    Options options;
    if (!parseOptions(argc, argv, options))
        return 2;
    const std::map<std::string, ompl::msg::LogLevel> levels{{"debug", ompl::msg::LOG_DEBUG},
                                                            {"info", ompl::msg::LOG_INFO},
                                                            {"warn", ompl::msg::LOG_WARN},
                                                            {"error", ompl::msg::LOG_ERROR}};
    if (!levels.count(options.logLevel))
    {
        std::cerr << "frtree_benchmark: --log-level must be debug, info, warn or error\n";
        return 2;
    }
    ompl::msg::setLogLevel(levels.at(options.logLevel));
    const std::string command = commandLine(argc, argv);
    try
    {
        return options.merge.empty() ? runBenchmark(options, command) : mergeShards(options, command);
    }
    catch (const std::exception &e)  // files that cannot be written or copied
    {
        std::cerr << "frtree_benchmark: " << e.what() << "\n";
        return 1;
    }
}
