#ifndef OMPL_FRTREE_BENCHMARKS_SUITE_WORLD_BENCHMARK_
#define OMPL_FRTREE_BENCHMARKS_SUITE_WORLD_BENCHMARK_

#include <string>

#include "ReferencePath.h"
#include "SuiteConfig.h"

namespace ompl_frtree
{
    namespace bench
    {
        /** \brief Runs one ompl::tools::Benchmark experiment on \e world with every planner of its configuration and
            writes the log to \e logFile. The pre-run event resets each planner's per-run knowledge (its sensor; the
            planners' clear() forgets what they saw); the post-run event checks the returned path (for a sensor-based
            planner that returned none, the trajectory it drove) densely against the true world with the exact footprint
           and adds the run properties (reached goal, collision free, length scale, path length, optimal length, length
           over optimal, scan time, planning time, ground truth time). OMPL's console output goes to \e consoleDir when
           saving it is on. Throws ConfigError for planner parameters, std::runtime_error if the log cannot be written.
         */
        void runWorldBenchmark(const WorldCase &world, const Reference &reference, const std::string &logFile,
                               const std::string &consoleDir);

        /** \brief Builds every planner of \e config on \e world's problem once, so that parameter errors are reported
            (ConfigError) before any run. */
        void checkPlanners(const SuiteConfig &config, const WorldCase &world);
    }  // namespace bench
}  // namespace ompl_frtree

#endif
