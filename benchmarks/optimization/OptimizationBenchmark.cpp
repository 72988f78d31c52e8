// Corridor trajectory optimization on a fixed set of forest corridors (3-6 regions, 15-30 knots): cold solves from
// the corridor reference, and warm re-solves one replanning step later from the shifted previous solution.
// Each corridor comes from the line-segment decomposition of a seeded circle forest around a random polyline.
// Run: bench_Optimization --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "ompl_frtree/decomposition/LineSegmentDecomposition.h"
#include "ompl_frtree/optimization/CorridorOptimizer.h"
#include "ompl_frtree/optimization/ObstacleSampling.h"

using namespace ompl_frtree;
using Eigen::Vector2d;

namespace
{
    const Footprint kRobot = Footprint::box(0.6, 0.4);
    constexpr int kProblems = 8;
    constexpr double kMaxSpeed = 1.0;
    constexpr double kMaxYawRate = 1.5;

    /** \brief Distance from \e p to the polyline. */
    double distanceTo(const std::vector<Vector2d> &polyline, const Vector2d &p)
    {
        double best = INFINITY;
        for (std::size_t i = 0; i + 1 < polyline.size(); ++i)
        {
            const Vector2d a = polyline[i], d = polyline[i + 1] - a;
            const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
            best = std::min(best, (a + t * d - p).norm());
        }
        return best;
    }

    // A random polyline of 3-6 segments through a forest at about 1 trunk per m^2 (the paper's densest is 1.0)
    // whose trunks keep 0.45 m from it, so the robot fits; one decomposition region per segment.
    CorridorProblem forestCorridor(int regions, std::uint64_t seed)
    {
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<Vector2d> polyline{Vector2d(0.0, 0.0)};
        double heading = 2.0 * M_PI * unit(rng);
        const double startYaw = heading + 0.3 * (unit(rng) - 0.5);
        for (int i = 0; i < regions; ++i)
        {
            polyline.push_back(polyline.back() + (0.8 + 0.6 * unit(rng)) * unitVector(heading));
            heading += (unit(rng) - 0.5) * 1.4;
        }
        Box2 area;
        for (const Vector2d &p : polyline)
            area.extend(p);
        area = Box2(area.min() - Vector2d(2, 2), area.max() + Vector2d(2, 2));
        World world(area);
        const int trunks = static_cast<int>(area.volume());
        for (int placed = 0; placed < trunks;)
        {
            const CircleObstacle c{area.min() + area.sizes().cwiseProduct(Vector2d(unit(rng), unit(rng))),
                                   0.08 + 0.15 * unit(rng)};
            if (distanceTo(polyline, c.center) < c.radius + 0.45)
                continue;
            world.addObstacle(c);
            ++placed;
        }
        const std::vector<Vector2d> points = sampleObstacleBoundaries(world, 0.02);
        DecompositionParams decomposition;
        decomposition.extension = 0.6;
        const LineSegmentDecomposition decompose(decomposition);
        CorridorProblem problem;
        problem.start = Pose2(polyline.front(), startYaw);
        for (std::size_t i = 0; i + 1 < polyline.size(); ++i)
            problem.corridor.push_back(decompose.decompose(polyline[i], polyline[i + 1], points));
        problem.target = polyline.back() + 0.5 * unitVector(heading);
        return problem;
    }

    // The fixed set: 3, 4, 5, 6, 3, ... regions; a draw whose start pose does not fit its first region (a trunk
    // cut it off) is replaced by the next seed's.
    const std::vector<CorridorProblem> &problems()
    {
        static const std::vector<CorridorProblem> set = []
        {
            const CorridorOptimizer validator(kRobot, RobotModel::Omnidirectional, kMaxSpeed, kMaxYawRate);
            std::vector<CorridorProblem> s;
            std::uint64_t seed = 1000;
            for (int i = 0; i < kProblems; ++i)
            {
                CorridorProblem problem;
                do
                    problem = forestCorridor(3 + i % 4, seed++);
                while (!validator.validate(problem).empty());
                s.push_back(problem);
            }
            return s;
        }();
        return set;
    }

    RobotModel modelOf(const benchmark::State &state)
    {
        return state.range(1) == 0 ? RobotModel::Omnidirectional : RobotModel::Unicycle;
    }

    void report(benchmark::State &state, const OptimizationResult &result)
    {
        state.counters["success"] = result.success ? 1.0 : 0.0;
        state.counters["iterations"] = result.iterations;
        state.counters["solves"] = result.solves;
        state.counters["constraints"] = result.constraints;
        state.counters["knots"] = static_cast<double>(result.trajectory.knots.size());
    }

    void BM_SolveCold(benchmark::State &state)
    {
        CorridorOptimizer optimizer(kRobot, modelOf(state), kMaxSpeed, kMaxYawRate);
        const CorridorProblem &problem = problems()[state.range(0)];
        OptimizationResult result;
        for (auto _ : state)
        {
            result = optimizer.solve(problem);
            benchmark::DoNotOptimize(result.success);
        }
        report(state, result);
    }

    // One replanning step later: the robot has driven two knots along the previous solution.
    void BM_SolveWarm(benchmark::State &state)
    {
        CorridorOptimizer optimizer(kRobot, modelOf(state), kMaxSpeed, kMaxYawRate);
        const CorridorProblem &problem = problems()[state.range(0)];
        const OptimizationResult previous = optimizer.solve(problem);
        if (!previous.success)
        {
            state.SkipWithError(("cold solve failed: " + previous.message).c_str());
            return;
        }
        CorridorProblem next = problem;
        next.start = previous.trajectory.knots[2];
        next.startVelocity = previous.trajectory.controls[2];
        OptimizationResult result;
        for (auto _ : state)
        {
            result = optimizer.solve(next, &previous.trajectory);
            benchmark::DoNotOptimize(result.success);
        }
        report(state, result);
    }

    void problemArgs(benchmark::internal::Benchmark *b)
    {
        for (int model = 0; model < 2; ++model)
            for (int i = 0; i < kProblems; ++i)
                b->Args({i, model});
        b->ArgNames({"problem", "unicycle"})->Unit(benchmark::kMillisecond);
    }
}  // namespace

BENCHMARK(BM_SolveCold)->Apply(problemArgs);
BENCHMARK(BM_SolveWarm)->Apply(problemArgs);
