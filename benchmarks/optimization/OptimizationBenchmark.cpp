// Corridor trajectory optimization on a fixed set of forest-like corridors (3-6 regions, 15-30 knots): cold solves
// from the corridor reference, and warm re-solves one replanning step later from the shifted previous solution.
// Run: bench_Optimization --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include "ompl_frtree/optimization/CorridorOptimizer.h"

using namespace ompl_frtree;
using Eigen::Vector2d;

namespace
{
    const Footprint kRobot = Footprint::box(0.6, 0.4);
    constexpr int kProblems = 8;

    // A corridor like the forest's: a random polyline, one oriented box around each segment (overlapping the next),
    // each cut by the tangent half-planes of a few random trunks beside it, as a decomposition would cut it.
    CorridorProblem forestCorridor(int index)
    {
        std::mt19937_64 rng(1000 + index);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const int regions = 3 + index % 4;
        CorridorProblem problem;
        Vector2d p(0.0, 0.0);
        double heading = 2.0 * M_PI * unit(rng);
        problem.start = Pose2(p, heading + 0.3 * (unit(rng) - 0.5));
        for (int i = 0; i < regions; ++i)
        {
            const double length = 0.9 + 0.6 * unit(rng), width = 0.8 + 0.5 * unit(rng);
            const Vector2d direction = unitVector(heading), next = p + length * direction;
            const Vector2d center = 0.5 * (p + next);
            std::vector<HalfPlane> planes;
            const ConvexPolygon box = ConvexPolygon::fromOrientedBox(center, {length + 0.8, width}, heading);
            planes.insert(planes.end(), box.halfPlanes().begin(), box.halfPlanes().end());
            for (int t = 0; t < 2; ++t)
            {
                // A trunk beside the segment, its tangent towards the segment (away from the path's end points).
                const double along = (unit(rng) - 0.5) * length, side = unit(rng) < 0.5 ? -1.0 : 1.0;
                const Vector2d normal = Eigen::Rotation2Dd(side * M_PI / 2 + 0.4 * (unit(rng) - 0.5)) * direction;
                const Vector2d touch = center + along * direction +
                                       side * (0.38 + 0.2 * unit(rng)) * Vector2d(-direction.y(), direction.x());
                planes.push_back(HalfPlane::through(touch, normal));
            }
            problem.corridor.push_back(ConvexPolygon::fromHalfPlanes(planes, box.boundingBox()));
            p = next;
            heading += (unit(rng) - 0.5) * 1.2;
        }
        problem.target = p + 0.5 * unitVector(heading);
        return problem;
    }

    const std::vector<CorridorProblem> &problems()
    {
        static const std::vector<CorridorProblem> set = []
        {
            std::vector<CorridorProblem> s;
            for (int i = 0; i < kProblems; ++i)
                s.push_back(forestCorridor(i));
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
        CorridorOptimizer optimizer(kRobot, modelOf(state), 1.0, 1.5);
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
        CorridorOptimizer optimizer(kRobot, modelOf(state), 1.0, 1.5);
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
