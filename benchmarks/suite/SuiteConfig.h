#ifndef OMPL_FRTREE_BENCHMARKS_SUITE_SUITE_CONFIG_
#define OMPL_FRTREE_BENCHMARKS_SUITE_SUITE_CONFIG_

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "IniFile.h"
#include "NarrowGapGenerator.h"
#include "ompl_frtree/baselines/LatticeSearch.h"
#include "ompl_frtree/world/ForestGenerator.h"
#include "ompl_frtree/world/MazeGenerator.h"

namespace ompl_frtree
{
    namespace bench
    {
        /** \brief [problem]: where the worlds come from. */
        struct ProblemConfig
        {
            std::string name;                        ///< name (default: the config file's stem)
            std::string group;                       ///< row group in the summary (default: derived from the problem)
            std::vector<std::string> scenarioFiles;  ///< scenario = FILE [FILE...] (relative to the config file)
            std::string generator;                   ///< generator = forest | maze | narrow_gap
            std::vector<std::uint64_t> seeds;        ///< seeds = 1-20 or 1,4,7-9
            ForestParams forest;
            MazeParams maze;
            NarrowGapParams narrowGap;
            double sensorRange{0.0};  ///< sensor_range: overrides every world's lidar range if > 0
            double fovDeg{0.0};       ///< fov: overrides every world's lidar field of view (degrees, (0, 360]) if > 0
        };

        /** \brief How reference (shortest known-map) paths are computed. */
        struct ReferenceSettings
        {
            /** \brief reference_resolution, reference_headings, reference_rotation_cost; edges are searched at 2 cm
                of footprint travel; LatticeSearch re-checks the path found at 5 mm and searches again without any edge
                that fails. */
            LatticeParams lattice{0.05, 32, 0.02};
            double fallbackTime{10.0};  ///< reference_time: RRTstar time when the lattice finds nothing (s)
            bool shortcut{true};        ///< reference_shortcut: shorten the lattice path (PathSimplifier)
        };

        /** \brief [benchmark]: the ompl::tools::Benchmark request and the checks around it. */
        struct BenchmarkSettings
        {
            double timeLimit{10.0};         ///< time_limit (s per run)
            double memLimit{8192.0};        ///< mem_limit (MB per run; generous, see OMPL issue 1091)
            unsigned int runCount{1};       ///< run_count (per planner and world)
            std::string output;             ///< output: file stem of the database and summary (default: problem name)
            bool simplify{false};           ///< simplify: OMPL's path simplification (off: it would use the true map)
            bool saveConsole{true};         ///< save_console: OMPL's .console files (in DIR/console)
            double motionResolution{0.01};  ///< known_map_resolution: footprint travel between motion checks (m)
            std::uint32_t seed{1};          ///< seed: OMPL's random seed
            ReferenceSettings reference;
        };

        /** \brief One [planner] entry: "type =" and its "type.param = value" lines. */
        struct PlannerSpec
        {
            std::string type;
            IniEntry entry;
            std::vector<IniEntry> params;  ///< keys without the "type." prefix
        };

        /** \brief One configuration file. */
        struct SuiteConfig
        {
            std::string file;
            ProblemConfig problem;
            BenchmarkSettings benchmark;
            std::vector<PlannerSpec> planners;
        };

        /** \brief What a --config names: one configuration, or a [suite] of them ("configs = a.cfg b.cfg"). */
        struct Suite
        {
            std::string output;  ///< database and summary stem
            std::vector<SuiteConfig> configs;
        };

        /** \brief One world to benchmark. */
        struct WorldCase
        {
            const SuiteConfig *config{nullptr};
            std::string name;   ///< unique, file-name safe
            std::string group;  ///< summary row group, e.g. "forest 0.4"
            std::int64_t seed{-1};
            double density{std::numeric_limits<double>::quiet_NaN()};
            Scenario scenario;
        };

        /** \brief Planner types a [planner] section may name. */
        const std::vector<std::string> &plannerTypes();

        /** \brief Reads \e path (a configuration or a suite). Throws ConfigError naming the file, line and key. */
        Suite loadSuite(const std::string &path);

        /** \brief The worlds of \e config, generated or loaded. Throws ConfigError (the [problem] entry at fault). */
        std::vector<WorldCase> makeWorlds(const SuiteConfig &config);
    }  // namespace bench
}  // namespace ompl_frtree

#endif
