// World timings: a 720-beam lidar scan of the paper's 75-obstacle forest (15 m x 5 m at 1 obstacle per m^2), and
// single footprint queries against it; the same on the shipped occupancy-grid office.
// Run: build/bin/bench_World --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <random>

#include "ompl_frtree/world/CollisionChecker.h"
#include "ompl_frtree/world/ForestGenerator.h"
#include "ompl_frtree/world/Lidar.h"

using namespace ompl_frtree;

namespace
{
    Scenario denseForest()
    {
        ForestParams p;
        p.density = 1.0;
        p.seed = 4;
        return generateForest(p);
    }

    // Free poses spread over the world, cycled through by the benchmarks.
    std::vector<Pose2> freePoses(const CollisionChecker &checker, int count)
    {
        const Box2 &b = checker.world().bounds();
        std::mt19937_64 rng(1);
        std::uniform_real_distribution<double> ux(b.min().x(), b.max().x()), uy(b.min().y(), b.max().y()),
            uyaw(-M_PI, M_PI);
        std::vector<Pose2> poses;
        while (static_cast<int>(poses.size()) < count)
        {
            const Pose2 p(ux(rng), uy(rng), uyaw(rng));
            if (!checker.inCollision(p))
                poses.push_back(p);
        }
        return poses;
    }

    std::vector<Pose2> randomPoses(const Box2 &b, int count)
    {
        std::mt19937_64 rng(2);
        std::uniform_real_distribution<double> ux(b.min().x(), b.max().x()), uy(b.min().y(), b.max().y()),
            uyaw(-M_PI, M_PI);
        std::vector<Pose2> poses;
        for (int i = 0; i < count; ++i)
            poses.emplace_back(ux(rng), uy(rng), uyaw(rng));
        return poses;
    }

    void scanBenchmark(benchmark::State &state, const Scenario &s)
    {
        const Lidar lidar(s.world, s.sensor);
        const CollisionChecker checker(s.world, s.robot.footprint);
        const auto poses = freePoses(checker, 64);
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(lidar.scan(poses[i++ % poses.size()]));
        state.counters["beams"] = s.sensor.beams;
        state.counters["obstacles"] = static_cast<double>(s.world.obstacles().size());
    }

    template <typename Query>
    void poseQueryBenchmark(benchmark::State &state, const Scenario &s, Query query)
    {
        const CollisionChecker checker(s.world, s.robot.footprint);
        const auto poses = randomPoses(s.world.bounds(), 1024);
        std::size_t i = 0;
        for (auto _ : state)
            benchmark::DoNotOptimize(query(checker, poses[i++ % poses.size()]));
    }

    const Scenario &forest()
    {
        static const Scenario s = denseForest();
        return s;
    }

    const Scenario &office()
    {
        static const Scenario s = loadScenario(FRTREE_SOURCE_DIR "/scenarios/office.yaml");
        return s;
    }

    bool collide(const CollisionChecker &c, const Pose2 &p)
    {
        return c.inCollision(p);
    }

    double distance(const CollisionChecker &c, const Pose2 &p)
    {
        return c.signedDistance(p);
    }

    // A 0.5 m motion with a quarter turn from the pose (valid or not, it is checked until the first collision).
    bool motion(const CollisionChecker &c, const Pose2 &p)
    {
        return c.motionValid(p, Pose2(p.x + 0.5 * std::cos(p.yaw), p.y + 0.5 * std::sin(p.yaw), p.yaw + M_PI / 4));
    }
}  // namespace

static void BM_LidarScanForest720(benchmark::State &state)
{
    scanBenchmark(state, forest());
}
BENCHMARK(BM_LidarScanForest720)->Unit(benchmark::kMicrosecond);

static void BM_LidarScanOfficeGrid720(benchmark::State &state)
{
    scanBenchmark(state, office());
}
BENCHMARK(BM_LidarScanOfficeGrid720)->Unit(benchmark::kMicrosecond);

static void BM_FootprintCollisionForest(benchmark::State &state)
{
    poseQueryBenchmark(state, forest(), collide);
}
BENCHMARK(BM_FootprintCollisionForest)->Unit(benchmark::kMicrosecond);

static void BM_FootprintCollisionOfficeGrid(benchmark::State &state)
{
    poseQueryBenchmark(state, office(), collide);
}
BENCHMARK(BM_FootprintCollisionOfficeGrid)->Unit(benchmark::kMicrosecond);

static void BM_SignedDistanceForest(benchmark::State &state)
{
    poseQueryBenchmark(state, forest(), distance);
}
BENCHMARK(BM_SignedDistanceForest)->Unit(benchmark::kMicrosecond);

static void BM_MotionValidForest(benchmark::State &state)
{
    poseQueryBenchmark(state, forest(), motion);
}
BENCHMARK(BM_MotionValidForest)->Unit(benchmark::kMicrosecond);
