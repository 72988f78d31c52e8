#include "WorldBenchmark.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <ompl/tools/benchmark/Benchmark.h>

#include "KnownMap.h"
#include "PlannerFactory.h"
#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/world/GroundTruth.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace fs = std::filesystem;

namespace ompl_frtree
{
    namespace bench
    {
        namespace
        {
            std::string real(double v)
            {
                if (!std::isfinite(v))
                    return "";  // stored as NULL by ompl_benchmark_statistics
                std::ostringstream out;
                out.precision(10);
                out << v;
                return out.str();
            }

            std::string boolean(bool b)
            {
                return b ? "1" : "0";
            }

            /** \brief The poses of the solution the planner left in the problem definition (empty if none). */
            std::vector<Pose2> solutionPoses(const og::SimpleSetup &setup)
            {
                const ob::ProblemDefinitionPtr &pdef = setup.getProblemDefinition();
                if (!pdef->hasSolution())
                    return {};
                return pathPoses(*pdef->getSolutionPath()->as<og::PathGeometric>());
            }

            /** \brief The run properties that judge the returned path against the true world. */
            void judgeRun(const KnownMap &map, const WorldCase &world, const Reference &reference,
                          const ob::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
            {
                const auto t0 = std::chrono::steady_clock::now();
                // A sensor-based planner that returns no solution may still have driven: judge what it drove.
                const std::vector<Pose2> returned = solutionPoses(*map.setup);
                const std::vector<Pose2> poses = returned.empty() ? drivenPath(planner) : returned;
                run["returned path BOOLEAN"] = boolean(!returned.empty());
                const Scenario &s = world.scenario;
                const bool reached =
                    !poses.empty() && (poses.back().position() - s.goal).norm() <= s.goalTolerance + 1e-9;
                const PathCheck check = checkPath(map.truth->checker(), poses);
                const double straight = (s.goal - s.start.position()).norm();
                run["reached goal BOOLEAN"] = boolean(reached);
                if (!poses.empty())
                {
                    run["collision free BOOLEAN"] = boolean(check.collisionFree);
                    run["path length REAL"] = real(check.length);
                    run["path max step REAL"] = real(check.maxStep);
                    run["reached safely BOOLEAN"] = boolean(reached && check.collisionFree);
                    if (!check.collisionFree)
                    {
                        const Pose2 &hit = poses[check.firstCollision];
                        run["first collision x REAL"] = real(hit.x);
                        run["first collision y REAL"] = real(hit.y);
                        run["first collision yaw REAL"] = real(hit.yaw);
                    }
                }
                run["straight line REAL"] = real(straight);
                run["feasible BOOLEAN"] = boolean(reference.feasible);
                run["optimal length REAL"] = reference.feasible ? real(reference.length) : "";
                if (reached)
                {
                    run["length scale REAL"] = real(check.length / straight);
                    if (reference.feasible)
                        run["length over optimal REAL"] = real(check.length / reference.length);
                }
                // FRTree reports its travel time (planner data): with a reference, the BARN score of the run.
                const auto travel = run.find("travel time REAL");
                if (travel != run.end() && reference.feasible)
                    run["score REAL"] = real(barnScore(reached && check.collisionFree, std::stod(travel->second),
                                                       reference.length, s.robot.maxSpeed));
                // The sensor-based planners report their scan time as a planner data property (already in run).
                const auto scanTime = run.find("scan time REAL");
                const double scan = scanTime != run.end() ? std::stod(scanTime->second) : 0.0;
                run["scan time REAL"] = real(scan);
                const auto time = run.find("time REAL");
                if (time != run.end())
                    run["planning time REAL"] = real(std::stod(time->second) - scan);
                run["ground truth time REAL"] =
                    real(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            }

            void addExperimentParameters(ompl::tools::Benchmark &b, const WorldCase &w, const Reference &ref)
            {
                // ompl_benchmark_statistics cannot read an empty experiment property: undefined ones are left out
                // (their column is NULL for this experiment).
                auto add = [&](const std::string &name, const std::string &type, const std::string &value)
                {
                    if (!value.empty())
                        b.addExperimentParameter(name, type, value);
                };
                add("suite", "STRING", w.config->problem.name);
                add("category", "STRING", w.group);
                add("world", "STRING", w.name);
                add("world seed", "INTEGER", w.seed >= 0 ? std::to_string(w.seed) : "");
                add("density", "REAL", real(w.density));
                add("feasible", "BOOLEAN", boolean(ref.feasible));
                add("optimal length", "REAL", ref.feasible ? real(ref.length) : "");
                add("straight line", "REAL", real((w.scenario.goal - w.scenario.start.position()).norm()));
                add("reference method", "STRING", ref.method);
                add("reference time", "REAL", real(ref.seconds));
            }

            std::vector<ob::PlannerPtr> makePlanners(const SuiteConfig &config, const KnownMap &map,
                                                     const WorldCase &world)
            {
                PlannerContext context{map.world, &world.scenario,
                                       world.seed >= 0 ? static_cast<std::uint64_t>(world.seed) : 1};
                std::vector<ob::PlannerPtr> planners;
                for (const PlannerSpec &spec : config.planners)
                    planners.push_back(makePlanner(spec, config.file, map.setup->getSpaceInformation(), context));
                return planners;
            }
        }  // namespace

        void checkPlanners(const SuiteConfig &config, const WorldCase &world)
        {
            const KnownMap map(world.scenario, config.benchmark.motionResolution);
            makePlanners(config, map, world);
        }

        void runWorldBenchmark(const WorldCase &world, const Reference &reference, const std::string &logFile,
                               const std::string &consoleDir)
        {
            const SuiteConfig &config = *world.config;
            const BenchmarkSettings &settings = config.benchmark;
            KnownMap map(world.scenario, settings.motionResolution);
            ompl::tools::Benchmark benchmark(*map.setup, world.name);
            addExperimentParameters(benchmark, world, reference);
            for (const ob::PlannerPtr &planner : makePlanners(config, map, world))
                benchmark.addPlanner(planner);
            benchmark.setPreRunEvent(
                [](const ob::PlannerPtr &planner)
                {
                    if (const SensorPtr sensor = sensorOf(planner))
                        sensor->reset();
                });
            benchmark.setPostRunEvent([&](const ob::PlannerPtr &planner, ompl::tools::Benchmark::RunProperties &run)
                                      { judgeRun(map, world, reference, planner, run); });

            ompl::tools::Benchmark::Request request(settings.timeLimit, settings.memLimit, settings.runCount);
            request.displayProgress = true;
            request.saveConsoleOutput = settings.saveConsole;
            request.simplify = settings.simplify;
            // Benchmark writes its .console file into the working directory.
            const fs::path previous = fs::current_path();
            if (settings.saveConsole)
            {
                fs::create_directories(consoleDir);
                fs::current_path(consoleDir);
            }
            benchmark.benchmark(request);
            fs::current_path(previous);
            if (!benchmark.saveResultsToFile(logFile.c_str()))
                throw std::runtime_error("cannot write " + logFile);
        }
    }  // namespace bench
}  // namespace ompl_frtree
