// Decomposition timings on the dense-forest scan (720 beams, 5 m, 75 trees in 15 x 5 m): one line-segment
// decomposition against the scan's 720 end points (target: median <= 20 us), the seed variant, the visible
// boundary, and one region sequence (three regions) against the visible boundary, along the ray and, at worst, with
// every turn of the direction-aware regions tried; the boundary and the sequence also with beam_gap_clearance 0.5.
#include <benchmark/benchmark.h>

#include "../../tests/support/AnalyticScan.h"
#include "ompl_frtree/decomposition/LineSegmentDecomposition.h"
#include "ompl_frtree/decomposition/RegionSequenceBuilder.h"
#include "ompl_frtree/decomposition/VisibleBoundary.h"

using namespace ompl_frtree;

namespace
{
    constexpr double kBeamGapShare = 0.5;

    struct Fixture
    {
        Scan scan = testing::denseForestScan();
        std::vector<Eigen::Vector2d> endPoints;
        std::vector<Eigen::Vector2d> boundary;
        std::vector<Eigen::Vector2d> beamGapBoundary;  // with beam_gap_clearance 0.5 (shadow edges kept near)
        double angle{0.0};                             // the beam that sees farthest
        double length{0.0};                            // min(its range, 3 m)

        Fixture()
        {
            std::size_t best = 0;
            for (std::size_t i = 0; i < scan.size(); ++i)
            {
                endPoints.push_back(scan.endpoint(i));
                if ((scan.hit(i) ? scan.ranges[i] : scan.maxRange) >
                    (scan.hit(best) ? scan.ranges[best] : scan.maxRange))
                    best = i;
            }
            angle = scan.worldAngle(best);
            length = std::min(scan.hit(best) ? scan.ranges[best] : scan.maxRange, 3.0);
            boundary = visibleBoundaryPoints(scan);
            beamGapBoundary = visibleBoundaryPoints(scan, 0.03, ConvexPolygon(), kBeamGapShare);
        }
    };

    const Fixture &fixture()
    {
        static const Fixture f;
        return f;
    }
}  // namespace

static void BM_SegmentDecomposition720(benchmark::State &state)
{
    const Fixture &f = fixture();
    const LineSegmentDecomposition decomposition;
    const Eigen::Vector2d o = f.scan.pose.position(), u = unitVector(f.angle);
    const Eigen::Vector2d p1 = o + 0.05 * f.length * u, p2 = o + 0.45 * f.length * u;  // Q_A's sub-segment
    for (auto _ : state)
        benchmark::DoNotOptimize(decomposition.decompose(p1, p2, f.endPoints));
    state.counters["points"] = static_cast<double>(f.endPoints.size());
    state.counters["vertices"] = static_cast<double>(decomposition.decompose(p1, p2, f.endPoints).vertices().size());
}
BENCHMARK(BM_SegmentDecomposition720)->Unit(benchmark::kMicrosecond);

static void BM_SeedDecomposition720(benchmark::State &state)
{
    const Fixture &f = fixture();
    const LineSegmentDecomposition decomposition;
    for (auto _ : state)
        benchmark::DoNotOptimize(decomposition.seed(f.scan.pose.position(), f.endPoints, 0.6));
}
BENCHMARK(BM_SeedDecomposition720)->Unit(benchmark::kMicrosecond);

namespace
{
    // The visible boundary of the dense-forest scan with the given beam gap share, timed; the counter is its size.
    void fillBoundaries(benchmark::State &state, double beamGapShare)
    {
        const Fixture &f = fixture();
        std::size_t points = 0;
        for (auto _ : state)
        {
            const auto boundary = visibleBoundaryPoints(f.scan, 0.03, ConvexPolygon(), beamGapShare);
            points = boundary.size();
            benchmark::DoNotOptimize(boundary.data());
        }
        state.counters["points"] = static_cast<double>(points);
    }
}  // namespace

static void BM_VisibleBoundary(benchmark::State &state)
{
    fillBoundaries(state, 0.0);
}
BENCHMARK(BM_VisibleBoundary)->Unit(benchmark::kMicrosecond);

static void BM_VisibleBoundaryBeamGap(benchmark::State &state)
{
    fillBoundaries(state, kBeamGapShare);
}
BENCHMARK(BM_VisibleBoundaryBeamGap)->Unit(benchmark::kMicrosecond);

namespace
{
    // One region sequence along the farthest-seeing beam against the given boundary, timed.
    void buildSequences(benchmark::State &state, const std::vector<Eigen::Vector2d> &boundary)
    {
        const Fixture &f = fixture();
        const RegionSequenceBuilder builder;
        for (auto _ : state)
            benchmark::DoNotOptimize(builder.build(f.scan.pose.position(), f.angle, f.length, boundary));
    }
}  // namespace

static void BM_RegionSequence(benchmark::State &state)
{
    buildSequences(state, fixture().boundary);
}
BENCHMARK(BM_RegionSequence)->Unit(benchmark::kMicrosecond);

static void BM_RegionSequenceBeamGap(benchmark::State &state)
{
    buildSequences(state, fixture().beamGapBoundary);
}
BENCHMARK(BM_RegionSequenceBeamGap)->Unit(benchmark::kMicrosecond);

static void BM_RegionSequenceEveryTurnTried(benchmark::State &state)
{
    const Fixture &f = fixture();
    RegionSequenceParams params;
    params.tiltWidth = 100.0;  // no region is ever wide enough: each of the three tries all 6 turns
    const RegionSequenceBuilder builder(params);
    for (auto _ : state)
        benchmark::DoNotOptimize(builder.build(f.scan.pose.position(), f.angle, f.length, f.boundary));
}
BENCHMARK(BM_RegionSequenceEveryTurnTried)->Unit(benchmark::kMicrosecond);
