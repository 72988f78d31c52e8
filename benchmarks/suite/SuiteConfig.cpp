#include "SuiteConfig.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <map>
#include <sstream>

namespace fs = std::filesystem;

namespace ompl_frtree
{
    namespace bench
    {
        namespace
        {
            using Handler = std::function<void(const IniEntry &)>;
            // More worlds than this in one configuration is surely a typo (and would be held in memory at once).
            constexpr std::size_t kMaxSeeds = 100000;

            /** \brief Typed readers of entry values that throw ConfigError naming the line and key. */
            class Reader
            {
            public:
                explicit Reader(const IniFile &ini) : ini_(ini) {}

                double real(const IniEntry &e) const
                {
                    std::size_t used = 0;
                    double v = 0.0;
                    try
                    {
                        v = std::stod(e.value, &used);
                    }
                    catch (const std::exception &)
                    {
                        used = 0;
                    }
                    if (used == 0 || used != e.value.size() || !std::isfinite(v))
                        throw ini_.error(e, "expected a number, got '" + e.value + "'");
                    return v;
                }

                double positive(const IniEntry &e) const
                {
                    const double v = real(e);
                    if (v <= 0.0)
                        throw ini_.error(e, "must be positive, got '" + e.value + "'");
                    return v;
                }

                long integer(const IniEntry &e, long lo, long hi) const
                {
                    const double v = real(e);
                    if (v != std::floor(v) || v < lo || v > hi)
                        throw ini_.error(e, "expected an integer in [" + std::to_string(lo) + ", " +
                                                std::to_string(hi) + "], got '" + e.value + "'");
                    return static_cast<long>(v);
                }

                bool boolean(const IniEntry &e) const
                {
                    static const std::map<std::string, bool> words{{"1", true},      {"0", false},  {"true", true},
                                                                   {"false", false}, {"yes", true}, {"no", false},
                                                                   {"on", true},     {"off", false}};
                    const auto it = words.find(e.value);
                    if (it == words.end())
                        throw ini_.error(e, "expected 0/1, true/false, yes/no or on/off, got '" + e.value + "'");
                    return it->second;
                }

                /** \brief "1-20", "3", "1,4,7-9" (commas or spaces). */
                std::vector<std::uint64_t> seeds(const IniEntry &e) const
                {
                    std::vector<std::uint64_t> out;
                    std::string text = e.value;
                    std::replace(text.begin(), text.end(), ',', ' ');
                    std::istringstream in(text);
                    std::string item;
                    while (in >> item)
                    {
                        const auto dash = item.find('-', 1);
                        IniEntry lo = e, hi = e;
                        lo.value = item.substr(0, dash);
                        hi.value = dash == std::string::npos ? lo.value : item.substr(dash + 1);
                        const long a = integer(lo, 0, 1L << 40), b = integer(hi, 0, 1L << 40);
                        if (b < a || b - a > 100000)
                            throw ini_.error(e, "bad seed range '" + item + "'");
                        if (out.size() + static_cast<std::size_t>(b - a + 1) > kMaxSeeds)
                            throw ini_.error(e, "at most " + std::to_string(kMaxSeeds) + " seeds");
                        for (long s = a; s <= b; ++s)
                            out.push_back(static_cast<std::uint64_t>(s));
                    }
                    if (out.empty())
                        throw ini_.error(e, "no seeds given");
                    return out;
                }

                std::vector<std::string> files(const IniEntry &e) const
                {
                    std::vector<std::string> out;
                    std::istringstream in(e.value);
                    std::string item;
                    const fs::path base = fs::absolute(ini_.file()).parent_path();
                    while (in >> item)
                        out.push_back((base / item).lexically_normal().string());
                    if (out.empty())
                        throw ini_.error(e, "no file given");
                    return out;
                }

                /** \brief Runs the handler of every entry of \e section; an unknown key is an error. */
                void dispatch(const IniSection &section, const std::map<std::string, Handler> &handlers) const
                {
                    for (const IniEntry &e : section.entries)
                    {
                        const auto it = handlers.find(e.key);
                        if (it == handlers.end())
                        {
                            std::string known;
                            for (const auto &h : handlers)
                                known += (known.empty() ? "" : ", ") + h.first;
                            throw ini_.error(e, "unknown key in [" + section.name + "] (known: " + known + ")");
                        }
                        it->second(e);
                    }
                }

                const IniFile &ini() const { return ini_; }

            private:
                const IniFile &ini_;
            };

            void readProblem(const Reader &r, const IniSection &s, ProblemConfig &p)
            {
                ForestParams &f = p.forest;
                MazeParams &m = p.maze;
                NarrowGapParams &n = p.narrowGap;
                const std::map<std::string, Handler> handlers{
                    {"name", [&](const IniEntry &e) { p.name = e.value; }},
                    {"group", [&](const IniEntry &e) { p.group = e.value; }},
                    {"scenario", [&](const IniEntry &e) { p.scenarioFiles = r.files(e); }},
                    {"generator",
                     [&](const IniEntry &e)
                     {
                         if (e.value != "forest" && e.value != "maze" && e.value != "narrow_gap")
                             throw r.ini().error(
                                 e, "unknown generator '" + e.value + "' (known: forest, maze, narrow_gap)");
                         p.generator = e.value;
                     }},
                    {"seeds", [&](const IniEntry &e) { p.seeds = r.seeds(e); }},
                    {"density", [&](const IniEntry &e) { f.density = r.positive(e); }},
                    {"length", [&](const IniEntry &e) { f.length = n.length = r.positive(e); }},
                    {"width", [&](const IniEntry &e) { f.width = n.width = r.positive(e); }},
                    {"min_gap", [&](const IniEntry &e) { f.minGap = r.real(e); }},
                    {"clearance", [&](const IniEntry &e) { f.clearance = r.real(e); }},
                    {"rows", [&](const IniEntry &e) { m.rows = static_cast<int>(r.integer(e, 1, 100)); }},
                    {"cols", [&](const IniEntry &e) { m.cols = static_cast<int>(r.integer(e, 1, 100)); }},
                    {"cell", [&](const IniEntry &e) { m.cell = r.positive(e); }},
                    {"extra_openings",
                     [&](const IniEntry &e) { m.extraOpenings = static_cast<int>(r.integer(e, 0, 1000)); }},
                    {"impassable_openings",
                     [&](const IniEntry &e) { m.impassableOpenings = static_cast<int>(r.integer(e, 0, 1000)); }},
                    {"turn_only_openings",
                     [&](const IniEntry &e) { m.turnOnlyOpenings = static_cast<int>(r.integer(e, 0, 1000)); }},
                    {"passable_min", [&](const IniEntry &e) { n.passableMin = r.positive(e); }},
                    {"passable_max", [&](const IniEntry &e) { n.passableMax = r.positive(e); }},
                    {"blocked_min", [&](const IniEntry &e) { n.blockedMin = r.positive(e); }},
                    {"blocked_max", [&](const IniEntry &e) { n.blockedMax = r.positive(e); }},
                    {"trees", [&](const IniEntry &e) { n.trees = static_cast<int>(r.integer(e, 0, 100)); }},
                    {"sensor_range", [&](const IniEntry &e) { p.sensorRange = r.positive(e); }},
                    {"fov",
                     [&](const IniEntry &e)
                     {
                         p.fovDeg = r.positive(e);
                         if (p.fovDeg > 360.0)
                             throw r.ini().error(e, "must be at most 360 (degrees), got '" + e.value + "'");
                     }},
                };
                r.dispatch(s, handlers);
                if (p.scenarioFiles.empty() == p.generator.empty())
                    throw ConfigError(r.ini().file(), s.line, "",
                                      "[problem] needs exactly one of scenario= and generator=");
                if (!p.generator.empty() && p.seeds.empty())
                    throw ConfigError(r.ini().file(), s.line, "", "[problem] generator= needs seeds=");
            }

            void readBenchmark(const Reader &r, const IniSection &s, BenchmarkSettings &b)
            {
                ReferenceSettings &ref = b.reference;
                const std::map<std::string, Handler> handlers{
                    {"time_limit", [&](const IniEntry &e) { b.timeLimit = r.positive(e); }},
                    {"mem_limit", [&](const IniEntry &e) { b.memLimit = r.positive(e); }},
                    {"run_count",
                     [&](const IniEntry &e) { b.runCount = static_cast<unsigned int>(r.integer(e, 1, 100000)); }},
                    {"output",
                     [&](const IniEntry &e)
                     {
                         if (e.value.empty() || e.value.find('/') != std::string::npos)
                             throw r.ini().error(e, "must be a file stem without '/'");
                         b.output = e.value;
                     }},
                    {"simplify", [&](const IniEntry &e) { b.simplify = r.boolean(e); }},
                    {"save_console", [&](const IniEntry &e) { b.saveConsole = r.boolean(e); }},
                    {"save_paths", [&](const IniEntry &) {}},  // OMPL.app's key; paths are checked, not saved
                    {"known_map_resolution", [&](const IniEntry &e) { b.motionResolution = r.positive(e); }},
                    {"seed",
                     [&](const IniEntry &e) { b.seed = static_cast<std::uint32_t>(r.integer(e, 1, 4294967295L)); }},
                    {"reference_time", [&](const IniEntry &e) { ref.fallbackTime = r.real(e); }},
                    {"reference_resolution", [&](const IniEntry &e) { ref.lattice.resolution = r.positive(e); }},
                    {"reference_headings", [&](const IniEntry &e)
                     { ref.lattice.headings = static_cast<unsigned int>(r.integer(e, 4, 360)); }},
                    {"reference_shortcut", [&](const IniEntry &e) { ref.shortcut = r.boolean(e); }},
                    {"reference_rotation_cost", [&](const IniEntry &e) { ref.lattice.rotationCost = r.real(e); }},
                };
                r.dispatch(s, handlers);
            }

            void readPlanners(const Reader &r, const IniSection &s, std::vector<PlannerSpec> &planners)
            {
                const auto &types = plannerTypes();
                for (const IniEntry &e : s.entries)
                {
                    const auto dot = e.key.find('.');
                    const std::string type = e.key.substr(0, dot);
                    if (std::find(types.begin(), types.end(), type) == types.end())
                    {
                        std::string known;
                        for (const auto &t : types)
                            known += (known.empty() ? "" : ", ") + t;
                        throw r.ini().error(e, "unknown planner '" + type + "' (known: " + known + ")");
                    }
                    auto spec = std::find_if(planners.begin(), planners.end(),
                                             [&](const PlannerSpec &p) { return p.type == type; });
                    if (dot == std::string::npos)
                    {
                        if (spec != planners.end())
                            throw r.ini().error(e, "planner listed twice");
                        planners.push_back({type, e, {}});
                        continue;
                    }
                    if (spec == planners.end())
                        throw r.ini().error(e, "parameter of planner '" + type + "' before its '" + type + " =' line");
                    IniEntry param = e;
                    param.key = e.key.substr(dot + 1);
                    spec->params.push_back(param);
                }
                if (planners.empty())
                    throw ConfigError(r.ini().file(), s.line, "", "[planner] names no planner");
            }

            SuiteConfig readConfig(const IniFile &ini)
            {
                const Reader r(ini);
                SuiteConfig c;
                c.file = ini.file();
                const IniSection *problem = ini.section("problem");
                const IniSection *planner = ini.section("planner");
                if (problem == nullptr || planner == nullptr)
                    throw ConfigError(ini.file(), 0, "", "needs a [problem] and a [planner] section (or a [suite])");
                for (const IniSection &s : ini.sections())
                    if (s.name != "problem" && s.name != "planner" && s.name != "benchmark")
                        throw ConfigError(ini.file(), s.line, "", "unknown section [" + s.name + "]");
                readProblem(r, *problem, c.problem);
                if (const IniSection *b = ini.section("benchmark"))
                    readBenchmark(r, *b, c.benchmark);
                readPlanners(r, *planner, c.planners);
                if (c.problem.name.empty())
                    c.problem.name = fs::path(ini.file()).stem().string();
                if (c.benchmark.output.empty())
                    c.benchmark.output = c.problem.name;
                return c;
            }

            /** \brief A file-name-safe version of \e s. */
            std::string safe(std::string s)
            {
                for (char &ch : s)
                    if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '.' && ch != '-' && ch != '_')
                        ch = '_';
                return s;
            }

            std::string twoDigits(std::uint64_t seed)
            {
                return (seed < 10 ? "0" : "") + std::to_string(seed);
            }

            /** \brief "0.4", "1.0": one decimal when that is exact, as the paper and the config names write them. */
            std::string formatDensity(double d)
            {
                std::ostringstream out;
                if (std::abs(d * 10.0 - std::round(d * 10.0)) < 1e-9)
                    out << std::fixed << std::setprecision(1);
                out << d;
                return out.str();
            }
        }  // namespace

        const std::vector<std::string> &plannerTypes()
        {
            static const std::vector<std::string> types{"frtree",     "frtree_paper", "rrtstar",       "rrtxstatic",
                                                        "rrtconnect", "rh_rrtstar",   "rh_rrtxstatic", "rh_rrtconnect"};
            return types;
        }

        Suite loadSuite(const std::string &path)
        {
            const IniFile ini = IniFile::load(path);
            Suite suite;
            const IniSection *s = ini.section("suite");
            if (s == nullptr)
            {
                suite.configs.push_back(readConfig(ini));
                suite.output = suite.configs.front().benchmark.output;
                return suite;
            }
            const Reader r(ini);
            std::vector<std::string> files;
            const std::map<std::string, Handler> handlers{
                {"configs", [&](const IniEntry &e) { files = r.files(e); }},
                {"output", [&](const IniEntry &e) { suite.output = safe(e.value); }},
            };
            r.dispatch(*s, handlers);
            if (files.empty())
                throw ConfigError(ini.file(), s->line, "", "[suite] needs configs=");
            if (ini.sections().size() != 1)
                throw ConfigError(ini.file(), s->line, "", "a [suite] file has no other sections");
            for (const std::string &f : files)
                suite.configs.push_back(readConfig(IniFile::load(f)));
            if (suite.output.empty())
                suite.output = fs::path(path).stem().string();
            return suite;
        }

        std::vector<WorldCase> makeWorlds(const SuiteConfig &config)
        {
            const ProblemConfig &p = config.problem;
            std::vector<WorldCase> worlds;
            auto add = [&](Scenario scenario, const std::string &name, const std::string &group, std::int64_t seed,
                           double density)
            {
                if (p.sensorRange > 0.0)
                    scenario.sensor.range = p.sensorRange;
                if (p.fovDeg > 0.0)
                    scenario.sensor.fovDeg = p.fovDeg;
                WorldCase w;
                w.config = &config;
                w.name = safe(p.name + "_" + name);
                w.group = p.group.empty() ? group : p.group;
                w.seed = seed;
                w.density = density;
                w.scenario = std::move(scenario);
                worlds.push_back(std::move(w));
            };
            try
            {
                for (const std::string &file : p.scenarioFiles)
                {
                    Scenario s = loadScenario(file);
                    const std::string name = s.name.empty() ? fs::path(file).stem().string() : s.name;
                    add(std::move(s), name, name, -1, std::numeric_limits<double>::quiet_NaN());
                }
                for (std::uint64_t seed : p.seeds)
                {
                    const std::string tag = "seed" + twoDigits(seed);
                    if (p.generator == "forest")
                    {
                        ForestParams f = p.forest;
                        f.seed = seed;
                        f.name = "forest_" + formatDensity(f.density) + "_" + tag;
                        add(generateForest(f), tag, "forest " + formatDensity(f.density),
                            static_cast<std::int64_t>(seed), f.density);
                    }
                    else if (p.generator == "maze")
                    {
                        MazeParams m = p.maze;
                        m.seed = seed;
                        m.name = "maze_" + tag;
                        add(generateMaze(m).scenario, tag, "maze", static_cast<std::int64_t>(seed),
                            std::numeric_limits<double>::quiet_NaN());
                    }
                    else if (p.generator == "narrow_gap")
                    {
                        NarrowGapParams n = p.narrowGap;
                        n.seed = seed;
                        add(generateNarrowGap(n), tag, "narrow gap", static_cast<std::int64_t>(seed),
                            std::numeric_limits<double>::quiet_NaN());
                    }
                }
            }
            catch (const ScenarioError &e)
            {
                throw ConfigError(config.file, 0, "scenario", e.what());
            }
            catch (const std::invalid_argument &e)
            {
                throw ConfigError(config.file, 0, "generator", e.what());
            }
            return worlds;
        }
    }  // namespace bench
}  // namespace ompl_frtree
