// Perception: feature points (LOAM-style smoothness, explicit edges) and interesting directions (the paper's three
// rules), on hand-built scans cast analytically against walls and circles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../support/AnalyticScan.h"
#include "ompl_frtree/perception/FeaturePointExtractor.h"
#include "ompl_frtree/perception/InterestingDirectionExtractor.h"
#include "ompl_frtree/perception/ScanTopology.h"

using namespace ompl_frtree;
using namespace ompl_frtree::testing;
using Eigen::Vector2d;

namespace
{
    constexpr double kDeg = M_PI / 180.0;
    constexpr double kMaxRange = 5.0;
    const Pose2 kOrigin(0.0, 0.0, 0.0);

    double deg(double radians)
    {
        return radians / kDeg;
    }

    // The paper's Fig. 3(a): three walls around the sensor at different depths. Clockwise from the top left:
    // 1 -> 2 wall A (near), 2 -> 3 depth jump to wall B (far), 3 -> 4 wall B, 4 -> 5 free gap (42 deg),
    // 5 -> 6 wall C, 6 -> 1 free gap (110 deg).
    Scene figure3Scene()
    {
        Scene s;
        s.walls.push_back({{-1.0, 1.5}, {1.0, 1.5}});    // A: corners 1 (123.7 deg) and 2 (56.3 deg)
        s.walls.push_back({{2.5, 4.2}, {2.5, -0.5}});    // B: shadow edge 3 (56.3 deg, r 4.5), corner 4 (-11.3 deg)
        s.walls.push_back({{1.5, -2.0}, {-1.5, -2.0}});  // C: corners 5 (-53.1 deg) and 6 (-126.9 deg)
        return s;
    }

    // A closed ring of walls (a regular polygon of radius r around the origin), leaving out the sector
    // [gapFrom, gapTo] (degrees, counter-clockwise); no gap when gapFrom == gapTo.
    std::vector<Wall> ring(double r, double gapFrom = 0.0, double gapTo = 0.0, int sides = 144)
    {
        std::vector<Wall> walls;
        for (int k = 0; k < sides; ++k)
        {
            const double a0 = 360.0 * k / sides, a1 = 360.0 * (k + 1) / sides;
            double mid = 0.5 * (a0 + a1);
            const bool inGap = gapFrom != gapTo && std::fmod(mid - gapFrom + 720.0, 360.0) < gapTo - gapFrom;
            if (!inGap)
                walls.push_back({r * unitVector(a0 * kDeg), r * unitVector(a1 * kDeg)});
        }
        return walls;
    }

    // The paper's rules alone: DirectionParams' default also appends 36 sampled directions (FRTree's fallback).
    InterestingDirectionExtractor paperRules()
    {
        DirectionParams p;
        p.sampledDirections = 0;
        return InterestingDirectionExtractor(p);
    }

    std::vector<InterestingDirection> directionsOf(const Scan &scan, const std::optional<Vector2d> &goal = std::nullopt)
    {
        const auto features = FeaturePointExtractor().extract(scan);
        return paperRules().extract(scan, features, goal);
    }

    // The direction closest to \e angle (rad), or nullptr.
    const InterestingDirection *nearest(const std::vector<InterestingDirection> &dirs, double angle)
    {
        const InterestingDirection *best = nullptr;
        for (const auto &d : dirs)
            if (!best || std::abs(angleDifference(d.angle, angle)) < std::abs(angleDifference(best->angle, angle)))
                best = &d;
        return best;
    }

    struct Expected
    {
        double angleDeg;
        DirectionRule rule;
    };

    // Exactly the expected directions, each within \e tolDeg.
    void expectDirections(const std::vector<InterestingDirection> &dirs, const std::vector<Expected> &expected,
                          double tolDeg)
    {
        ASSERT_EQ(dirs.size(), expected.size());
        for (const auto &e : expected)
        {
            const auto *d = nearest(dirs, e.angleDeg * kDeg);
            ASSERT_NE(d, nullptr);
            EXPECT_NEAR(deg(angleDifference(d->angle, e.angleDeg * kDeg)), 0.0, tolDeg) << "near " << e.angleDeg;
            EXPECT_EQ(static_cast<int>(d->rule), static_cast<int>(e.rule)) << "near " << e.angleDeg;
        }
    }

    Scan uniformScan(double range, int beams = 720)
    {
        Scan scan;
        scan.pose = kOrigin;
        scan.maxRange = kMaxRange;
        for (int k = 0; k < beams; ++k)
        {
            scan.angles.push_back(-M_PI + k * 2.0 * M_PI / beams);
            scan.ranges.push_back(range);
        }
        return scan;
    }

    // Beam index nearest to a sensor-frame angle on the 720-beam full-circle layout.
    std::size_t beamAt(double angleDeg)
    {
        return static_cast<std::size_t>(std::lround((angleDeg + 180.0) * 2.0)) % 720;
    }

    // Expected Fig. 3(a) directions: 2 -> 3 past A's right end toward B, 4 -> 5 on the bisector, 6 -> 1 beside both
    // sides; with 0.5 deg beams, the beams just inside each wall end.
    const double kBias = 0.15 / kDeg;
    const std::vector<Expected> kFigure3Directions = {{56.5 - kBias, DirectionRule::DepthJump},
                                                      {0.5 * (-11.0 - 53.5), DirectionRule::FreeGapMiddle},
                                                      {-126.5 - kBias, DirectionRule::FreeGapSide},
                                                      {123.5 + kBias, DirectionRule::FreeGapSide}};
}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Feature points

TEST(FeaturePoints, FindsTheSixCornersOfFigure3)
{
    const Scan scan = castScan(figure3Scene(), kOrigin, kMaxRange);
    const auto features = FeaturePointExtractor().extract(scan);
    ASSERT_EQ(features.size(), 6u);
    // In beam order (increasing angle): 6, 5, 4, 3, 2, 1.
    const std::vector<Vector2d> corners = {{-1.5, -2.0}, {1.5, -2.0}, {2.5, -0.5},
                                           {2.5, 3.75},  {1.0, 1.5},  {-1.0, 1.5}};
    for (std::size_t k = 0; k < corners.size(); ++k)
    {
        EXPECT_TRUE(features[k].edge) << k;
        // Within one beam (0.5 deg) of the corner along its surface.
        const double tolerance = features[k].range * 0.6 * kDeg / 0.5;
        EXPECT_LT((features[k].point - corners[k]).norm(), tolerance) << "feature " << k;
        EXPECT_NEAR(features[k].angle, std::atan2(features[k].point.y(), features[k].point.x()), 1e-12);
        EXPECT_NEAR(features[k].range, features[k].point.norm(), 1e-12);
    }
    for (std::size_t k = 1; k < features.size(); ++k)
        EXPECT_LT(features[k - 1].beam, features[k].beam);
}

TEST(FeaturePoints, BoxCornerIsFoundAtAnyRangeButFlatWallsAreNot)
{
    for (double range : {1.0, 2.0, 4.0})
    {
        // A square box whose corner points at the sensor, in free space.
        Scene s;
        const Vector2d corner(range, 0.0);
        const double side = 0.6;
        const Vector2d up = corner + side * unitVector(45 * kDeg), down = corner + side * unitVector(-45 * kDeg);
        s.walls.push_back({down, corner});
        s.walls.push_back({corner, up});
        s.walls.push_back({up, up + (down - corner)});
        s.walls.push_back({down, down + (up - corner)});
        const Scan scan = castScan(s, kOrigin, kMaxRange);
        const auto features = FeaturePointExtractor().extract(scan);
        const auto it = std::find_if(features.begin(), features.end(),
                                     [&](const FeaturePoint &f) { return (f.point - corner).norm() < 0.03; });
        ASSERT_NE(it, features.end()) << "range " << range;
        EXPECT_FALSE(it->edge);
        EXPECT_GT(it->smoothness, 0.7) << "a right angle has c = cot(45 deg) = 1";
        // The box's flat faces carry no feature except near the corner and at its silhouette edges.
        for (const auto &f : features)
        {
            const bool nearCorner = (f.point - corner).norm() < 0.1;
            EXPECT_TRUE(nearCorner || f.edge) << "range " << range << " stray feature at " << f.point.transpose();
        }
    }
}

TEST(FeaturePoints, FlatWallHasOnlyItsEndsAsFeatures)
{
    // A long straight wall 2 m away: visible up to maxRange on both sides (incidence up to 66 deg).
    Scene s;
    s.walls.push_back({{-20.0, 2.0}, {20.0, 2.0}});
    const Scan scan = castScan(s, kOrigin, kMaxRange);
    const FeaturePointExtractor extractor;
    const auto features = extractor.extract(scan);
    ASSERT_EQ(features.size(), 2u);
    EXPECT_TRUE(features[0].edge && features[1].edge);
    // The last beams within range (0.1 m apart along the wall there).
    EXPECT_NEAR(features[0].point.norm(), kMaxRange, 0.1);
    EXPECT_NEAR(features[1].point.norm(), kMaxRange, 0.1);
    // Every smoothness on the wall is essentially zero.
    std::vector<Vector2d> points;
    for (std::size_t i = 0; i < scan.size(); ++i)
        points.push_back(scan.endpoint(i));
    const ScanTopology topology(scan, extractor.params().discontinuity);
    for (std::size_t i = 0; i < scan.size(); ++i)
    {
        const double c = extractor.smoothness(topology, points, i);
        if (std::isfinite(c))
        {
            EXPECT_LT(c, 1e-6) << "beam " << i;
        }
    }
}

TEST(FeaturePoints, CircleSilhouetteEdgesAreFound)
{
    Scene s;
    s.circles.push_back({{2.0, 0.0}, 0.4});
    const Scan scan = castScan(s, kOrigin, kMaxRange);
    const auto features = FeaturePointExtractor().extract(scan);
    ASSERT_GE(features.size(), 2u);
    std::size_t first = scan.size(), last = 0;
    for (std::size_t i = 0; i < scan.size(); ++i)
        if (scan.hit(i))
        {
            first = std::min(first, i);
            last = std::max(last, i);
        }
    EXPECT_EQ(features.front().beam, first);
    EXPECT_EQ(features.back().beam, last);
    EXPECT_TRUE(features.front().edge && features.back().edge);
    // Silhouette at +-asin(0.4 / 2) = 11.5 deg; the smooth front of the circle carries no feature.
    for (const auto &f : features)
        EXPECT_GT(std::abs(deg(f.angle)), 8.0) << "feature on the circle's front at " << deg(f.angle);
}

TEST(FeaturePoints, DepthJumpMarksBothSidesAndNoReturnIsNotAPoint)
{
    // A short near wall in front of a far wall; everything else free.
    Scene s;
    s.walls.push_back({{1.0, -0.3}, {1.0, 0.3}});
    s.walls.push_back({{3.0, -1.5}, {3.0, 1.5}});
    const Scan scan = castScan(s, kOrigin, kMaxRange);
    const auto features = FeaturePointExtractor().extract(scan);
    // Far wall ends (2), far side of each jump (2), near wall ends (2).
    ASSERT_EQ(features.size(), 6u);
    int near = 0, far = 0;
    for (const auto &f : features)
    {
        EXPECT_TRUE(f.edge);
        EXPECT_TRUE(std::isinf(f.smoothness));
        EXPECT_TRUE(scan.hit(f.beam)) << "a no-return beam is never a feature";
        (f.range < 1.5 ? near : far) += 1;
    }
    EXPECT_EQ(near, 2);
    EXPECT_EQ(far, 4);

    // Nothing hit: no feature at all.
    EXPECT_TRUE(FeaturePointExtractor().extract(uniformScan(std::numeric_limits<double>::infinity())).empty());
}

TEST(FeaturePoints, DropoutInAWallIsNotAveragedAcross)
{
    // One no-return beam in the middle of a wall: both neighbours become edges, no smoothness spans the hole.
    Scene s;
    s.walls.push_back({{2.0, -1.0}, {2.0, 1.0}});
    Scan scan = castScan(s, kOrigin, kMaxRange);
    const std::size_t hole = beamAt(0.0);
    scan.ranges[hole] = std::numeric_limits<double>::infinity();
    const auto features = FeaturePointExtractor().extract(scan);
    std::vector<std::size_t> beams;
    for (const auto &f : features)
        beams.push_back(f.beam);
    EXPECT_NE(std::find(beams.begin(), beams.end(), hole - 1), beams.end());
    EXPECT_NE(std::find(beams.begin(), beams.end(), hole + 1), beams.end());
    EXPECT_EQ(features.size(), 4u);  // the two wall ends and the two sides of the hole (3.5 cm apart)
    // The hole is no passage: no direction toward it.
    for (const auto &d : paperRules().extract(scan, features))
        EXPECT_GT(std::abs(deg(d.angle)), 30.0);
}

TEST(FeaturePoints, MaxCountAndNeighbourSuppression)
{
    // A saw-tooth wall: many sharp corners.
    Scene s;
    for (int k = -10; k < 10; ++k)
        s.walls.push_back({{2.0 + (k % 2 == 0 ? 0.0 : 0.2), 0.2 * k}, {2.0 + (k % 2 == 0 ? 0.2 : 0.0), 0.2 * (k + 1)}});
    const Scan scan = castScan(s, kOrigin, kMaxRange, 1440);
    const auto all = FeaturePointExtractor().extract(scan);
    EXPECT_GT(all.size(), 10u);

    FeaturePointParams params;
    params.maxPoints = 5;
    EXPECT_EQ(FeaturePointExtractor(params).extract(scan).size(), 5u);

    params.maxPoints = 100;
    params.suppressionRadius = 0.5;
    const auto sparse = FeaturePointExtractor(params).extract(scan);
    ASSERT_GE(sparse.size(), 2u);
    EXPECT_LT(sparse.size(), all.size());
    for (std::size_t i = 0; i < sparse.size(); ++i)
        for (std::size_t j = i + 1; j < sparse.size(); ++j)
            EXPECT_GE((sparse[i].point - sparse[j].point).norm(), 0.5);
}

TEST(FeaturePoints, InvalidParametersAndScansAreRejected)
{
    FeaturePointParams p;
    p.window = 0;
    try
    {
        FeaturePointExtractor e(p);
        FAIL() << "window 0 accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "FeaturePointParams::window must be >= 1 (got 0)");
    }
    p = FeaturePointParams();
    p.smoothnessThreshold = -1.0;
    EXPECT_THROW(FeaturePointExtractor{p}, std::invalid_argument);
    p = FeaturePointParams();
    p.discontinuity.maxBeamGap = 0.0;
    try
    {
        FeaturePointExtractor e(p);
        FAIL() << "maxBeamGap 0 accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "FeaturePointParams::discontinuity.maxBeamGap must be positive and finite (got 0)");
    }

    Scan bad = uniformScan(1.0, 10);
    bad.ranges.pop_back();
    try
    {
        FeaturePointExtractor().extract(bad);
        FAIL() << "size mismatch accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "Scan: angles (10) and ranges (9) differ in size");
    }
    bad = uniformScan(1.0, 10);
    bad.ranges[3] = std::nan("");
    EXPECT_THROW(FeaturePointExtractor().extract(bad), std::invalid_argument);
    bad = uniformScan(1.0, 10);
    std::swap(bad.angles[2], bad.angles[3]);
    EXPECT_THROW(FeaturePointExtractor().extract(bad), std::invalid_argument);
    EXPECT_TRUE(FeaturePointExtractor().extract(Scan()).empty());
}

// ---------------------------------------------------------------------------------------------------------------
// Scan topology

TEST(ScanTopology, LinksWrapAroundAFullCircleOnly)
{
    Scene s;
    s.walls.push_back({{1.0, -0.3}, {1.0, 0.3}});
    const Scan full = castScan(s, kOrigin, kMaxRange);
    const ScanTopology t(full, DiscontinuityParams());
    EXPECT_TRUE(t.fullCircle());
    EXPECT_EQ(t.next(719), 0u);
    EXPECT_EQ(t.prev(0), 719u);
    EXPECT_EQ(t.link(beamAt(0.0)), BeamLink::Continuous);
    EXPECT_EQ(t.link(beamAt(90.0)), BeamLink::Free);
    EXPECT_DOUBLE_EQ(t.freeRange(0.0, 0.0), 1.0);
    EXPECT_DOUBLE_EQ(t.freeRange(M_PI, 0.05), kMaxRange);
    EXPECT_NEAR(t.freeRange(20.0 * kDeg, 5.0 * kDeg), 1.0 / std::cos(16.7 * kDeg), 0.01);

    const Scan half = castScan(s, kOrigin, kMaxRange, 361, M_PI);
    const ScanTopology h(half, DiscontinuityParams());
    EXPECT_FALSE(h.fullCircle());
    EXPECT_EQ(h.next(360), ScanTopology::npos);
    EXPECT_EQ(h.prev(0), ScanTopology::npos);
    EXPECT_EQ(h.link(360), BeamLink::None);
    EXPECT_DOUBLE_EQ(h.freeRange(M_PI, 0.05), 0.0) << "behind a 180 deg scan nothing was seen";
}

// ---------------------------------------------------------------------------------------------------------------
// Interesting directions

TEST(InterestingDirections, Figure3LayoutGivesExactlyThePaperDirections)
{
    const Scan scan = castScan(figure3Scene(), kOrigin, kMaxRange);
    const auto dirs = directionsOf(scan);
    // a from 2 -> 3 (depth jump), one from 4 -> 5 (42 deg < theta0), two from 6 -> 1 (110 deg > theta0); none
    // from 1 -> 2, 3 -> 4, 5 -> 6 (smooth surfaces).
    expectDirections(dirs, kFigure3Directions, 0.3);
    // Free lengths: the depth-jump direction reaches wall B, the others the sensor range.
    EXPECT_NEAR(nearest(dirs, 47.9 * kDeg)->freeLength, 2.5 / std::cos((47.9 - 0.05 / kDeg) * kDeg), 0.05);
    for (double a : {-32.25, -135.1, 132.1})
        EXPECT_DOUBLE_EQ(nearest(dirs, a * kDeg)->freeLength, kMaxRange);
    // Ordered by decreasing free length.
    for (std::size_t k = 1; k < dirs.size(); ++k)
        EXPECT_GE(dirs[k - 1].freeLength, dirs[k].freeLength);
}

TEST(InterestingDirections, Rule1SmoothSurfaceGivesNone)
{
    // A V-shaped wall with a convex corner toward the sensor: ends at 63.4 and 116.6 deg, corner at 90 deg.
    Scene s;
    s.walls.push_back({{1.0, 2.0}, {0.0, 1.2}});
    s.walls.push_back({{0.0, 1.2}, {-1.0, 2.0}});
    const Scan scan = castScan(s, kOrigin, kMaxRange);
    const auto features = FeaturePointExtractor().extract(scan);
    ASSERT_EQ(features.size(), 3u);
    EXPECT_FALSE(features[1].edge);
    EXPECT_NEAR(deg(features[1].angle), 90.0, 0.6);
    const auto dirs = paperRules().extract(scan, features);
    // Only the wide free gap around the back (307 deg): one direction beside each end, none across the wall.
    expectDirections(dirs, {{63.5 - kBias, DirectionRule::FreeGapSide}, {116.5 + kBias, DirectionRule::FreeGapSide}},
                     0.6);
    for (const auto &d : dirs)
        EXPECT_FALSE(deg(d.angle) > 64.0 && deg(d.angle) < 116.0);
}

TEST(InterestingDirections, Rule2DepthJumpGivesOneDirectionPastTheNearerEnd)
{
    // A near wall spanning 30..90 deg inside a closed ring at 4 m: two depth jumps, nothing free.
    Scene s;
    s.walls = ring(4.0);
    s.walls.push_back({1.2 * unitVector(30 * kDeg), 1.2 * unitVector(90 * kDeg)});
    const Scan scan = castScan(s, kOrigin, kMaxRange);
    const auto dirs = directionsOf(scan);
    expectDirections(dirs, {{89.5 + kBias, DirectionRule::DepthJump}, {30.0 - kBias, DirectionRule::DepthJump}}, 0.6);
    for (const auto &d : dirs)
        EXPECT_GT(d.freeLength, 3.9);  // past the near wall, up to the ring
}

TEST(InterestingDirections, Rule3NarrowGapGivesOneDirectionInTheMiddle)
{
    Scene s;
    s.walls = ring(4.0, 60.0, 100.0);
    const Scan scan = castScan(s, kOrigin, kMaxRange);
    const auto dirs = directionsOf(scan);
    expectDirections(dirs, {{80.0, DirectionRule::FreeGapMiddle}}, 1.0);
    EXPECT_DOUBLE_EQ(dirs[0].freeLength, kMaxRange);
}

TEST(InterestingDirections, Rule3WideGapGivesOneDirectionNearEachSide)
{
    Scene s;
    s.walls = ring(4.0, 0.0, 150.0);
    const Scan scan = castScan(s, kOrigin, kMaxRange);
    const auto dirs = directionsOf(scan);
    expectDirections(dirs, {{150.0 - kBias, DirectionRule::FreeGapSide}, {0.0 + kBias, DirectionRule::FreeGapSide}},
                     1.0);
}

TEST(InterestingDirections, Rule3FarHitsBetweenTwoPointsAreAFreeGap)
{
    // A near ring with a gap, a far ring behind it; given only the two near edges, the far hits seen through the
    // gap make it free.
    Scene s;
    s.walls = ring(1.5, 50.0, 110.0);
    const auto far = ring(4.5);
    s.walls.insert(s.walls.end(), far.begin(), far.end());
    const Scan scan = castScan(s, kOrigin, kMaxRange);
    auto features = FeaturePointExtractor().extract(scan);
    std::vector<FeaturePoint> nearEdges;
    for (const auto &f : features)
        if (f.range < 2.0)
            nearEdges.push_back(f);
    ASSERT_EQ(nearEdges.size(), 2u);
    const auto dirs = paperRules().extract(scan, nearEdges);
    expectDirections(dirs, {{80.0, DirectionRule::FreeGapMiddle}}, 1.0);
    // With all features, the two depth jumps into the gap (rule 2) instead.
    expectDirections(paperRules().extract(scan, features),
                     {{110.0 - kBias, DirectionRule::DepthJump}, {50.0 + kBias, DirectionRule::DepthJump}}, 1.0);
}

TEST(InterestingDirections, OneCentimetreNoiseKeepsTheDirections)
{
    const Scene scene = figure3Scene();
    const auto clean = directionsOf(castScan(scene, kOrigin, kMaxRange));
    for (std::uint64_t seed = 0; seed < 20; ++seed)
    {
        std::mt19937_64 rng(seed);
        const auto noisy = directionsOf(castScan(scene, kOrigin, kMaxRange, 720, 2.0 * M_PI, 0.01, &rng));
        ASSERT_EQ(noisy.size(), clean.size()) << "seed " << seed;
        for (const auto &c : clean)
        {
            const auto *d = nearest(noisy, c.angle);
            EXPECT_LT(std::abs(deg(angleDifference(d->angle, c.angle))), 3.0) << "seed " << seed;
            EXPECT_EQ(static_cast<int>(d->rule), static_cast<int>(c.rule)) << "seed " << seed;
        }
    }
}

TEST(InterestingDirections, EmptyScanSpreadsDirectionsFromTheGoal)
{
    const Scan empty = uniformScan(std::numeric_limits<double>::infinity());
    const auto none = directionsOf(empty);
    ASSERT_EQ(none.size(), 4u);  // ceil(2 pi / theta0)
    for (const auto &d : none)
        EXPECT_DOUBLE_EQ(d.freeLength, kMaxRange);
    EXPECT_NEAR(nearest(none, 0.0)->angle, 0.0, 1e-12);

    const Vector2d goal(3.0, 4.0);
    const auto dirs = directionsOf(empty, goal);
    ASSERT_EQ(dirs.size(), 4u);
    EXPECT_EQ(dirs[0].rule, DirectionRule::Goal);
    EXPECT_NEAR(dirs[0].angle, std::atan2(4.0, 3.0), 1e-12);
    EXPECT_DOUBLE_EQ(dirs[0].freeLength, 5.0);
    for (std::size_t i = 0; i < dirs.size(); ++i)
        for (std::size_t j = i + 1; j < dirs.size(); ++j)
            EXPECT_NEAR(std::abs(angleDifference(dirs[i].angle, dirs[j].angle)) / (0.5 * M_PI),
                        std::round(std::abs(angleDifference(dirs[i].angle, dirs[j].angle)) / (0.5 * M_PI)), 1e-9);

    // No beams at all: nothing seen, no direction.
    Scan nothing;
    EXPECT_TRUE(paperRules().extract(nothing, {}, goal).empty());
}

TEST(InterestingDirections, SinglePointGivesDirectionsBesideIt)
{
    Scan scan = uniformScan(std::numeric_limits<double>::infinity());
    scan.ranges[beamAt(0.0)] = 2.0;
    const auto features = FeaturePointExtractor().extract(scan);
    ASSERT_EQ(features.size(), 1u);
    EXPECT_TRUE(features[0].edge);
    const auto dirs = paperRules().extract(scan, features, Vector2d(-3.0, 0.0));
    // The 360 deg gap around it has a side direction bias on each side of the point; they are 2 bias < minAngle
    // apart, so one is kept; and the goal behind.
    ASSERT_EQ(dirs.size(), 2u);
    EXPECT_EQ(dirs[0].rule, DirectionRule::Goal);
    EXPECT_NEAR(dirs[0].angle, M_PI, 1e-12);
    EXPECT_EQ(dirs[1].rule, DirectionRule::FreeGapSide);
    EXPECT_NEAR(std::abs(dirs[1].angle), 0.15, 1e-12);
    EXPECT_DOUBLE_EQ(dirs[1].freeLength, kMaxRange);
}

TEST(InterestingDirections, WallAllAroundAtThirtyCentimetres)
{
    const Scan scan = uniformScan(0.3);
    const auto features = FeaturePointExtractor().extract(scan);
    EXPECT_TRUE(features.empty());
    EXPECT_TRUE(paperRules().extract(scan, features).empty());
    // A goal beyond the wall is not in line of sight; one inside it is.
    EXPECT_TRUE(paperRules().extract(scan, features, Vector2d(1.0, 0.0)).empty());
    const auto inside = paperRules().extract(scan, features, Vector2d(0.0, 0.2));
    ASSERT_EQ(inside.size(), 1u);
    EXPECT_EQ(inside[0].rule, DirectionRule::Goal);
    EXPECT_NEAR(inside[0].angle, 0.5 * M_PI, 1e-12);
    EXPECT_NEAR(inside[0].freeLength, 0.3, 1e-12);  // up to the wall, past the goal
}

TEST(InterestingDirections, GoalOnlyWhenInLineOfSight)
{
    const Scan scan = castScan(figure3Scene(), kOrigin, kMaxRange);
    const auto features = FeaturePointExtractor().extract(scan);
    const InterestingDirectionExtractor extractor = paperRules();
    const auto hidden = extractor.extract(scan, features, Vector2d(0.0, 3.0));  // behind wall A
    for (const auto &d : hidden)
        EXPECT_NE(d.rule, DirectionRule::Goal);
    EXPECT_EQ(hidden.size(), 4u);

    const auto visible = extractor.extract(scan, features, Vector2d(-3.0, 0.0));
    ASSERT_EQ(visible.size(), 5u);
    EXPECT_EQ(visible[0].rule, DirectionRule::Goal);
    EXPECT_NEAR(visible[0].angle, M_PI, 1e-12);
    EXPECT_DOUBLE_EQ(visible[0].freeLength, kMaxRange);  // the ray's whole free length, past the goal 3 m away

    // A far goal beyond the range, 1 deg from the 4 -> 5 bisector: the goal replaces it.
    const Vector2d far = 20.0 * unitVector(-33.25 * kDeg);
    const auto merged = extractor.extract(scan, features, far);
    ASSERT_EQ(merged.size(), 4u);
    EXPECT_EQ(merged[0].rule, DirectionRule::Goal);
    EXPECT_DOUBLE_EQ(merged[0].freeLength, kMaxRange);
    for (const auto &d : merged)
        EXPECT_NE(d.rule, DirectionRule::FreeGapMiddle);
}

TEST(InterestingDirections, LimitedFieldOfViewHasNoWrapAround)
{
    // 180 deg ahead, a wall from -14 to 14 deg: a free gap from each fov edge to the wall, nothing behind.
    Scene s;
    s.walls.push_back({{2.0, -0.5}, {2.0, 0.5}});
    const Scan scan = castScan(s, kOrigin, kMaxRange, 361, M_PI);
    const auto dirs = directionsOf(scan);
    const double edge = deg(std::atan2(0.5, 2.0));  // 14.04
    const double top = 0.5 * (90.0 + std::floor(edge * 2.0) / 2.0);
    expectDirections(dirs, {{top, DirectionRule::FreeGapMiddle}, {-top, DirectionRule::FreeGapMiddle}}, 0.6);

    // Wider than theta0 on one side: a 270 deg fov with the wall on the right.
    const Scan wide = castScan(s, Pose2(0.0, 0.0, 0.25 * M_PI), kMaxRange, 541, 1.5 * M_PI);
    for (const auto &d : directionsOf(wide))
        EXPECT_LE(std::abs(angleDifference(d.angle, 0.25 * M_PI)), 0.75 * M_PI + 1e-9) << deg(d.angle);
}

TEST(InterestingDirections, CloseDirectionsAreMerged)
{
    const Scan scan = castScan(figure3Scene(), kOrigin, kMaxRange);
    const auto features = FeaturePointExtractor().extract(scan);
    DirectionParams p;
    p.minAngle = 1.5;
    p.sampledDirections = 0;  // the rules' directions, merged (sampled ones are never merged)
    const auto dirs = InterestingDirectionExtractor(p).extract(scan, features);
    ASSERT_GE(dirs.size(), 2u);
    EXPECT_LT(dirs.size(), 4u);
    for (std::size_t i = 0; i < dirs.size(); ++i)
        for (std::size_t j = i + 1; j < dirs.size(); ++j)
            EXPECT_GE(std::abs(angleDifference(dirs[i].angle, dirs[j].angle)), 1.5);
}

TEST(InterestingDirections, InvalidInputIsRejected)
{
    DirectionParams p;
    p.theta0 = 0.0;
    try
    {
        InterestingDirectionExtractor e(p);
        FAIL() << "theta0 0 accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "DirectionParams::theta0 must be in (0, 2 pi] (got 0)");
    }
    const Scan scan = uniformScan(1.0, 10);
    FeaturePoint f;
    f.beam = 10;
    try
    {
        paperRules().extract(scan, {f});
        FAIL() << "beam out of range accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(),
                     "InterestingDirectionExtractor::extract: feature beam 10 out of range (scan has 10 beams)");
    }
}

// Sampled directions (DirectionParams::sampledDirections): appended after the rules' directions.

namespace
{
    DirectionParams sampled(unsigned int n)
    {
        DirectionParams p;
        p.sampledDirections = n;
        return p;
    }

    // The directions of \e scan by the rules alone and with \e n sampled directions.
    struct RulesAndSampled
    {
        std::vector<InterestingDirection> rules, all;
    };

    RulesAndSampled withSampled(const Scan &scan, unsigned int n, const std::optional<Vector2d> &goal = std::nullopt)
    {
        const auto features = FeaturePointExtractor().extract(scan);
        return {paperRules().extract(scan, features, goal),
                InterestingDirectionExtractor(sampled(n)).extract(scan, features, goal)};
    }

    void expectSameDirection(const InterestingDirection &a, const InterestingDirection &b)
    {
        EXPECT_DOUBLE_EQ(a.angle, b.angle);
        EXPECT_DOUBLE_EQ(a.freeLength, b.freeLength);
        EXPECT_EQ(a.rule, b.rule);
    }
}  // namespace

TEST(InterestingDirections, SampledDirectionsFollowTheRulesAtEvenWorldAngles)
{
    // Fig. 3(a) seen with a turned sensor: the sampled angles are world angles, not sensor angles.
    const Pose2 turned(0.0, 0.0, 0.7);
    const Scan scan = castScan(figure3Scene(), turned, kMaxRange);
    const unsigned int n = 12;
    const auto [rules, all] = withSampled(scan, n, Vector2d(-3.0, 0.0));
    ASSERT_EQ(rules.size(), 5u);  // the goal and the four of Fig. 3(a)
    ASSERT_EQ(all.size(), rules.size() + n);
    // The rules' directions come first, unchanged, and none is merged away by a sampled one.
    for (std::size_t i = 0; i < rules.size(); ++i)
        expectSameDirection(all[i], rules[i]);
    const ScanTopology topology(scan, DirectionParams().discontinuity);
    for (unsigned int k = 0; k < n; ++k)
    {
        const InterestingDirection &d = all[rules.size() + k];
        EXPECT_EQ(d.rule, DirectionRule::Sampled) << k;
        EXPECT_DOUBLE_EQ(d.angle, wrapAngle(2.0 * M_PI * k / n)) << k;
        EXPECT_DOUBLE_EQ(d.freeLength, topology.freeRange(d.angle, DirectionParams().freeLengthHalfAngle)) << k;
    }
    // Free lengths against the walls: straight up wall A at 1.5 m, to the right wall B at 2.5 m, straight down
    // wall C at 2 m; to the left (180 deg) nothing within range.
    EXPECT_NEAR(all[rules.size() + 3].freeLength, 1.5, 0.01);
    EXPECT_NEAR(all[rules.size() + 0].freeLength, 2.5, 0.01);
    EXPECT_NEAR(all[rules.size() + 9].freeLength, 2.0, 0.01);
    EXPECT_DOUBLE_EQ(all[rules.size() + 6].freeLength, kMaxRange);
}

TEST(InterestingDirections, SampledDirectionsReachTheRingOrThroughItsGap)
{
    // A ring at 4 m with a gap from 60 to 100 deg: of 8 sampled directions only the one at 90 deg leaves it.
    Scene s;
    s.walls = ring(4.0, 60.0, 100.0);
    const Scan scan = castScan(s, kOrigin, kMaxRange);
    const auto [rules, all] = withSampled(scan, 8);
    ASSERT_EQ(rules.size(), 1u);
    ASSERT_EQ(all.size(), 9u);
    for (unsigned int k = 0; k < 8; ++k)
    {
        const InterestingDirection &d = all[1 + k];
        EXPECT_EQ(d.rule, DirectionRule::Sampled) << k;
        EXPECT_NEAR(angleDifference(d.angle, k * 0.25 * M_PI), 0.0, 1e-12) << k;
        if (k == 2)
            EXPECT_DOUBLE_EQ(d.freeLength, kMaxRange);
        else
            EXPECT_NEAR(d.freeLength, 4.0, 0.01) << k;  // the 144-gon's sides are within 1 mm of the circle
    }
}

TEST(InterestingDirections, SampledDirectionsWhereTheRulesGiveNone)
{
    // A wall all around at 0.3 m: no rule applies, but the sampled directions are still there, each 0.3 m free.
    const Scan scan = uniformScan(0.3);
    const auto [rules, all] = withSampled(scan, 5);
    EXPECT_TRUE(rules.empty());
    ASSERT_EQ(all.size(), 5u);
    for (unsigned int k = 0; k < 5; ++k)
    {
        EXPECT_EQ(all[k].rule, DirectionRule::Sampled);
        EXPECT_DOUBLE_EQ(all[k].angle, wrapAngle(2.0 * M_PI * k / 5.0));
        EXPECT_DOUBLE_EQ(all[k].freeLength, 0.3);
    }
    // An empty scan (no beams) gives none, sampled or not.
    EXPECT_TRUE(InterestingDirectionExtractor(sampled(5)).extract(Scan(), {}, Vector2d(1.0, 0.0)).empty());
}

TEST(InterestingDirections, ZeroSampledDirectionsIsThePaper)
{
    // On by default (FRTree's fallback); the rules' directions come first and are the same either way.
    EXPECT_EQ(DirectionParams().sampledDirections, 36u);
    for (const Scan &scan : {castScan(figure3Scene(), kOrigin, kMaxRange), denseForestScan()})
    {
        const auto features = FeaturePointExtractor().extract(scan);
        const auto all = InterestingDirectionExtractor().extract(scan, features, Vector2d(-3.0, 0.0));
        const auto zero = InterestingDirectionExtractor(sampled(0)).extract(scan, features, Vector2d(-3.0, 0.0));
        ASSERT_GT(all.size(), zero.size());
        for (std::size_t i = 0; i < all.size(); ++i)
        {
            if (i < zero.size())
            {
                expectSameDirection(zero[i], all[i]);
                EXPECT_NE(zero[i].rule, DirectionRule::Sampled);
            }
            else
                EXPECT_EQ(all[i].rule, DirectionRule::Sampled);
        }
    }
    // Fig. 3(a) keeps exactly the paper's directions.
    const Scan figure3 = castScan(figure3Scene(), kOrigin, kMaxRange);
    expectDirections(
        InterestingDirectionExtractor(sampled(0)).extract(figure3, FeaturePointExtractor().extract(figure3)),
        kFigure3Directions, 0.3);
}
