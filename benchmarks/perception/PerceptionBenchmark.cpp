// The whole perception step on the dense-forest scan (720 beams, 5 m, 75 trees in 15 x 5 m, fixed seed): feature
// points, interesting directions, the visible boundary and three regions per direction (target: median <= 1 ms);
// and each part alone.
#include <benchmark/benchmark.h>

#include "../../tests/support/AnalyticScan.h"
#include "ompl_frtree/decomposition/RegionSequenceBuilder.h"
#include "ompl_frtree/decomposition/VisibleBoundary.h"
#include "ompl_frtree/perception/FeaturePointExtractor.h"
#include "ompl_frtree/perception/InterestingDirectionExtractor.h"

using namespace ompl_frtree;

namespace
{
    const Eigen::Vector2d kGoal(14.0, 2.5);

    const Scan &forestScan()
    {
        static const Scan scan = testing::denseForestScan();
        return scan;
    }

    struct StepResult
    {
        std::size_t features{0}, directions{0}, boundary{0}, validSequences{0};
    };

    StepResult perceptionStep(const Scan &scan, const FeaturePointExtractor &features,
                              const InterestingDirectionExtractor &directions, const RegionSequenceBuilder &builder)
    {
        StepResult r;
        const auto f = features.extract(scan);
        const auto d = directions.extract(scan, f, kGoal);
        const auto boundary = visibleBoundaryPoints(scan);
        for (const auto &dir : d)
        {
            const RegionSequence seq = builder.build(scan.pose.position(), dir.angle, dir.freeLength, boundary);
            r.validSequences += seq.isValid() ? 1 : 0;
        }
        r.features = f.size();
        r.directions = d.size();
        r.boundary = boundary.size();
        return r;
    }
}  // namespace

static void BM_PerceptionStep(benchmark::State &state)
{
    const FeaturePointExtractor features;
    const InterestingDirectionExtractor directions;
    const RegionSequenceBuilder builder;
    StepResult r;
    for (auto _ : state)
    {
        r = perceptionStep(forestScan(), features, directions, builder);
        benchmark::DoNotOptimize(r);
    }
    state.counters["features"] = static_cast<double>(r.features);
    state.counters["directions"] = static_cast<double>(r.directions);
    state.counters["boundary"] = static_cast<double>(r.boundary);
    state.counters["valid"] = static_cast<double>(r.validSequences);
}
BENCHMARK(BM_PerceptionStep)->Unit(benchmark::kMicrosecond);

static void BM_FeaturePoints(benchmark::State &state)
{
    const FeaturePointExtractor features;
    for (auto _ : state)
        benchmark::DoNotOptimize(features.extract(forestScan()));
}
BENCHMARK(BM_FeaturePoints)->Unit(benchmark::kMicrosecond);

static void BM_InterestingDirections(benchmark::State &state)
{
    const auto f = FeaturePointExtractor().extract(forestScan());
    const InterestingDirectionExtractor directions;
    for (auto _ : state)
        benchmark::DoNotOptimize(directions.extract(forestScan(), f, kGoal));
}
BENCHMARK(BM_InterestingDirections)->Unit(benchmark::kMicrosecond);
