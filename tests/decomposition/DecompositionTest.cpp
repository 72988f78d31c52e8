// Decomposition: line-segment and seed decomposition, region sequences along a direction, and the visible boundary
// that keeps regions inside what a scan saw free. Property tests over seeded random clouds, checked against
// independent computations (point-segment distances, polygon distances, ground-truth obstacles).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "../support/AnalyticScan.h"
#include "../support/ExceptionMessage.h"
#include "ompl_frtree/decomposition/LineSegmentDecomposition.h"
#include "ompl_frtree/decomposition/RegionSequenceBuilder.h"
#include "ompl_frtree/decomposition/VisibleBoundary.h"
#include "ompl_frtree/world/Lidar.h"
#include "ompl_frtree/world/World.h"

using namespace ompl_frtree;
using namespace ompl_frtree::testing;
using Eigen::Vector2d;

namespace
{
    constexpr double kDeg = M_PI / 180.0;
    constexpr int kTrials = 1000;
    constexpr double kTol = 1e-9;

    double pointSegmentDistance(const Vector2d &p, const Vector2d &a, const Vector2d &b)
    {
        const Vector2d e = b - a;
        const double l2 = e.squaredNorm();
        const double t = l2 > 0.0 ? std::clamp((p - a).dot(e) / l2, 0.0, 1.0) : 0.0;
        return (a + t * e - p).norm();
    }

    // How deep p lies inside the closed polygon through the points (crossing number; 0 outside).
    double depthInside(const std::vector<Vector2d> &polygon, const Vector2d &p)
    {
        bool inside = false;
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t a = 0, b = polygon.size() - 1; a < polygon.size(); b = a++)
        {
            const Vector2d &u = polygon[a], &v = polygon[b];
            if ((u.y() > p.y()) != (v.y() > p.y()) &&
                p.x() < u.x() + (p.y() - u.y()) * (v.x() - u.x()) / (v.y() - u.y()))
                inside = !inside;
            nearest = std::min(nearest, pointSegmentDistance(p, u, v));
        }
        return inside ? nearest : 0.0;
    }

    // Euclidean distance from p to the polygon (0 inside, infinite when empty), from its vertices only.
    double distanceToPolygon(const ConvexPolygon &poly, const Vector2d &p)
    {
        const auto &v = poly.vertices();
        if (poly.isEmpty())
            return std::numeric_limits<double>::infinity();
        bool inside = true;
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < v.size(); ++i)
        {
            const Vector2d &a = v[i], &b = v[(i + 1) % v.size()];
            const Vector2d e = b - a, d = p - a;
            if (e.x() * d.y() - e.y() * d.x() < 0.0)
                inside = false;
            best = std::min(best, pointSegmentDistance(p, a, b));
        }
        return inside ? 0.0 : best;
    }

    double clearance(const std::vector<Vector2d> &points, const Vector2d &a, const Vector2d &b)
    {
        double c = std::numeric_limits<double>::infinity();
        for (const auto &p : points)
            c = std::min(c, pointSegmentDistance(p, a, b));
        return c;
    }

    std::vector<Vector2d> randomCloud(std::mt19937_64 &rng, int count, double half)
    {
        std::uniform_real_distribution<double> u(-half, half);
        std::vector<Vector2d> pts;
        for (int i = 0; i < count; ++i)
            pts.emplace_back(u(rng), u(rng));
        return pts;
    }

    // Vertices inside the local box of segment a -> b (frame at its midpoint).
    void expectInsideLocalBox(const ConvexPolygon &poly, const Vector2d &a, const Vector2d &b,
                              const DecompositionParams &params)
    {
        const double l = (b - a).norm();
        const Vector2d t = l > 0.0 ? Vector2d((b - a) / l) : Vector2d(1.0, 0.0);
        const Vector2d n(-t.y(), t.x()), c = 0.5 * (a + b);
        for (const auto &v : poly.vertices())
        {
            EXPECT_LE(std::abs((v - c).dot(t)), 0.5 * l + params.extension + 1e-7);
            EXPECT_LE(std::abs((v - c).dot(n)), params.halfWidth + 1e-7);
        }
    }

    // Points spread over a convex polygon: vertices, centroid, and points between them.
    std::vector<Vector2d> samplesOf(const ConvexPolygon &poly)
    {
        std::vector<Vector2d> s;
        if (poly.isEmpty())
            return s;
        const Vector2d c = poly.centroid();
        s.push_back(c);
        const auto &v = poly.vertices();
        for (std::size_t i = 0; i < v.size(); ++i)
        {
            const Vector2d &a = v[i], &b = v[(i + 1) % v.size()];
            for (double f : {0.0, 0.25, 0.5, 0.75})
            {
                const Vector2d e = a + f * (b - a);
                for (double g : {1.0, 0.7, 0.4})
                    s.push_back(c + g * (e - c));
            }
        }
        return s;
    }

    // The free distance from the scan toward an angle: the smallest range within +-halfAngle.
    double freeRange(const Scan &scan, double angle, double halfAngle)
    {
        double r = scan.maxRange;
        for (std::size_t i = 0; i < scan.size(); ++i)
            if (std::abs(angleDifference(scan.worldAngle(i), angle)) <= halfAngle && scan.hit(i))
                r = std::min(r, scan.ranges[i]);
        return r;
    }
}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Line-segment decomposition

TEST(Decomposition, ExcludesEveryPoint)
{
    std::mt19937_64 rng(1);
    std::uniform_int_distribution<int> count(0, 300);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    const double margins[] = {0.0, 0.03, 0.1};
    int nonEmpty = 0;
    for (int trial = 0; trial < kTrials; ++trial)
    {
        DecompositionParams params;
        params.margin = margins[trial % 3];
        const LineSegmentDecomposition decomposition(params);
        const auto points = randomCloud(rng, count(rng), 3.0);
        const Vector2d a(u(rng), u(rng)), b(u(rng), u(rng));
        const ConvexPolygon region = decomposition.decompose(a, b, points);
        nonEmpty += region.isEmpty() ? 0 : 1;
        for (const auto &p : points)
        {
            ASSERT_FALSE(region.containsStrictly(p)) << "trial " << trial;
            // Every point keeps the margin from the region.
            ASSERT_GE(distanceToPolygon(region, p), params.margin - 1e-7) << "trial " << trial;
        }
    }
    EXPECT_GT(nonEmpty, kTrials / 2);
}

TEST(Decomposition, ContainsAFreeSegmentAndStaysInItsLocalBox)
{
    std::mt19937_64 rng(2);
    std::uniform_int_distribution<int> count(0, 60);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    const LineSegmentDecomposition decomposition;
    const auto &params = decomposition.params();
    int free = 0;
    for (int trial = 0; trial < kTrials; ++trial)
    {
        const auto points = randomCloud(rng, count(rng), 3.0);
        const Vector2d a(u(rng), u(rng)), b = a + Vector2d(u(rng), u(rng)) * 0.5;
        const ConvexPolygon region = decomposition.decompose(a, b, points);
        expectInsideLocalBox(region, a, b, params);
        EXPECT_LE(region.area(), ((b - a).norm() + 2.0 * params.extension) * 2.0 * params.halfWidth + 1e-9);
        if (clearance(points, a, b) < params.margin)
            continue;
        ++free;
        ASSERT_FALSE(region.isEmpty()) << "trial " << trial;
        EXPECT_TRUE(region.contains(a, kTol)) << "trial " << trial;
        EXPECT_TRUE(region.contains(b, kTol)) << "trial " << trial;
        EXPECT_TRUE(region.contains(0.5 * (a + b), kTol)) << "trial " << trial;
    }
    EXPECT_GT(free, kTrials / 4);
}

TEST(Decomposition, EmptySurroundingsGiveTheLocalBox)
{
    const LineSegmentDecomposition decomposition;
    const auto &p = decomposition.params();
    const ConvexPolygon region = decomposition.decompose({0.0, 0.0}, {2.0, 0.0}, {});
    EXPECT_NEAR(region.area(), (2.0 + 2.0 * p.extension) * 2.0 * p.halfWidth, 1e-9);
    // A point beside the segment cuts one side only.
    const ConvexPolygon cut = decomposition.decompose({0.0, 0.0}, {2.0, 0.0}, {{1.0, 0.5}});
    EXPECT_FALSE(cut.containsStrictly({1.0, 0.5}));
    EXPECT_TRUE(cut.containsStrictly({1.0, 0.5 - p.margin - 0.01}));
    EXPECT_TRUE(cut.containsStrictly({1.0, -0.9}));
    EXPECT_NEAR(cut.slack({1.0, 0.0}), 0.5 - p.margin, 1e-9);
}

TEST(Decomposition, TangentHalfPlaneThatWouldCutTheSegmentIsTurned)
{
    // A point just beyond the segment's end, on the shrunk ellipse's tangent there: the plain tangent line,
    // pulled in by the margin, would cut the end point off although the point is 3.5 cm from it.
    DecompositionParams params;
    params.margin = 0.03;
    const LineSegmentDecomposition decomposition(params);
    const std::vector<Vector2d> points = {{1.0, 0.2}, {2.0, 0.035}};
    const ConvexPolygon region = decomposition.decompose({0.0, 0.0}, {2.0, 0.0}, points);
    EXPECT_TRUE(region.contains({2.0, 0.0}, kTol));
    EXPECT_TRUE(region.contains({0.0, 0.0}, kTol));
    for (const auto &p : points)
        EXPECT_GE(distanceToPolygon(region, p), params.margin - 1e-9);
}

TEST(Decomposition, DegenerateInputsDoNotBreakIt)
{
    const LineSegmentDecomposition decomposition;
    // Zero-length segment: a region around the point.
    const ConvexPolygon dot = decomposition.decompose({1.0, 1.0}, {1.0, 1.0}, {{1.5, 1.0}});
    ASSERT_FALSE(dot.isEmpty());
    EXPECT_TRUE(dot.contains({1.0, 1.0}));
    EXPECT_FALSE(dot.containsStrictly({1.5, 1.0}));
    // A point on the segment (its midpoint): excluded, no NaN.
    const ConvexPolygon blocked = decomposition.decompose({0.0, 0.0}, {2.0, 0.0}, {{1.0, 0.0}});
    EXPECT_FALSE(blocked.containsStrictly({1.0, 0.0}));
    for (const auto &v : blocked.vertices())
        EXPECT_TRUE(std::isfinite(v.x()) && std::isfinite(v.y()));
    // Non-finite obstacle points are ignored; non-finite end points are an error.
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    const ConvexPolygon ignoring = decomposition.decompose({0.0, 0.0}, {2.0, 0.0}, {{nan, 0.0}, {1.0, inf}});
    EXPECT_NEAR(ignoring.area(), decomposition.decompose({0.0, 0.0}, {2.0, 0.0}, {}).area(), 1e-12);
    try
    {
        decomposition.decompose({nan, 0.0}, {1.0, 0.0}, {});
        FAIL() << "NaN accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "LineSegmentDecomposition::decompose: p1 and p2 must be finite");
    }
    DecompositionParams bad;
    bad.halfWidth = 0.0;
    try
    {
        LineSegmentDecomposition d(bad);
        FAIL() << "halfWidth 0 accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "DecompositionParams::halfWidth must be positive and finite (got 0)");
    }
    bad = DecompositionParams();
    bad.margin = -0.1;
    EXPECT_THROW(LineSegmentDecomposition{bad}, std::invalid_argument);
    EXPECT_THROW(decomposition.seed({0.0, 0.0}, {}, 0.0), std::invalid_argument);
}

TEST(Decomposition, SeedRegionExcludesPointsAndHoldsTheFreeDisc)
{
    std::mt19937_64 rng(3);
    std::uniform_int_distribution<int> count(1, 200);
    std::uniform_real_distribution<double> u(-1.0, 1.0), size(0.2, 1.5);
    const LineSegmentDecomposition decomposition;
    const double margin = decomposition.params().margin;
    for (int trial = 0; trial < kTrials; ++trial)
    {
        const auto points = randomCloud(rng, count(rng), 2.0);
        const Vector2d p(u(rng), u(rng));
        const double half = size(rng);
        const ConvexPolygon region = decomposition.seed(p, points, half);
        for (const auto &q : points)
        {
            ASSERT_FALSE(region.containsStrictly(q)) << "trial " << trial;
            ASSERT_GE(distanceToPolygon(region, q), margin - 1e-7) << "trial " << trial;
        }
        for (const auto &v : region.vertices())
            EXPECT_LE((v - p).lpNorm<Eigen::Infinity>(), half + 1e-9);
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto &q : points)
            nearest = std::min(nearest, (q - p).norm());
        const double radius = std::min(nearest - margin, half);
        if (radius <= 0.0)
            continue;
        for (int k = 0; k < 16; ++k)
            EXPECT_TRUE(region.contains(p + radius * unitVector(k * M_PI / 8.0), 1e-7)) << "trial " << trial;
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Region sequences

TEST(RegionSequence, ConsecutiveRegionsOverlapAlongAFreeRay)
{
    std::mt19937_64 rng(4);
    std::uniform_int_distribution<int> count(0, 150);
    std::uniform_real_distribution<double> u(-1.0, 1.0), angle(-M_PI, M_PI);
    const RegionSequenceBuilder builder;
    const auto &f = builder.params().fractions;
    int checked = 0;
    for (int trial = 0; trial < kTrials; ++trial)
    {
        const auto points = randomCloud(rng, count(rng), 4.0);
        const Vector2d origin(u(rng), u(rng));
        const double a = angle(rng);
        const Vector2d dir = unitVector(a);
        // The free length: until the ray passes within 0.1 m of a point.
        double length = 5.0;
        for (const auto &p : points)
        {
            const double along = (p - origin).dot(dir),
                         across = std::abs((p - origin).dot(Vector2d(-dir.y(), dir.x())));
            if (across < 0.1)
                length = std::min(length, std::max(0.0, along - std::sqrt(0.01 - across * across)));
        }
        if (clearance(points, origin, origin) < 0.1 || length < 0.3)
            continue;
        ++checked;
        const RegionSequence seq = builder.build(origin, a, length, points);
        ASSERT_TRUE(seq.isValid()) << "trial " << trial;
        const double d = std::min(length, builder.params().maxLength);
        for (std::size_t k = 0; k < 3; ++k)
        {
            const ConvexPolygon &r = seq.regions[k];
            EXPECT_TRUE(r.contains(origin + f[k][0] * d * dir, kTol)) << "trial " << trial << " region " << k;
            EXPECT_TRUE(r.contains(origin + f[k][1] * d * dir, kTol)) << "trial " << trial << " region " << k;
            for (const auto &p : points)
                ASSERT_FALSE(r.containsStrictly(p)) << "trial " << trial;
            if (k > 0)
            {
                EXPECT_GT(seq.regions[k - 1].intersection(r).area(), 1e-6) << "trial " << trial;
            }
        }
        EXPECT_TRUE(seq.replanPoint.isApprox(seq.regions[1].centroid()));
    }
    EXPECT_GT(checked, kTrials / 4);
}

TEST(RegionSequence, AnyRayGivesPointFreeRegionsAndHonestValidity)
{
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<int> count(0, 300);
    std::uniform_real_distribution<double> u(-1.0, 1.0), angle(-M_PI, M_PI), len(0.0, 6.0);
    const RegionSequenceBuilder builder;
    int invalid = 0;
    for (int trial = 0; trial < kTrials; ++trial)
    {
        const auto points = randomCloud(rng, count(rng), 3.0);
        const RegionSequence seq = builder.build({u(rng), u(rng)}, angle(rng), len(rng), points);
        bool overlaps = true;
        for (std::size_t k = 0; k < 3; ++k)
        {
            for (const auto &p : points)
                ASSERT_FALSE(seq.regions[k].containsStrictly(p)) << "trial " << trial;
            overlaps = overlaps && !seq.regions[k].isEmpty() &&
                       (k == 0 || seq.regions[k - 1].intersection(seq.regions[k]).area() > 1e-9);
        }
        EXPECT_EQ(seq.isValid(), overlaps) << "trial " << trial;
        invalid += seq.isValid() ? 0 : 1;
    }
    EXPECT_LT(invalid, kTrials);
}

TEST(RegionSequence, WallBetweenSubSegmentsMakesItInvalid)
{
    // A dense row of points across the ray at 1.3 m, inside the shared part of Q_A and Q_B ([1.2, 1.35] m):
    // no repair can make them overlap.
    std::vector<Vector2d> wall;
    for (double y = -2.0; y <= 2.0; y += 0.02)
        wall.emplace_back(1.3, y);
    const RegionSequenceBuilder builder;
    const RegionSequence seq = builder.build({0.0, 0.0}, 0.0, 3.0, wall);
    EXPECT_FALSE(seq.isValid());
    for (const auto &r : seq.regions)
        for (const auto &p : wall)
            EXPECT_FALSE(r.containsStrictly(p));
    // Free: valid, replan point C(Q_B) on the ray between 1.2 m and 2.1 m.
    const RegionSequence open = builder.build({0.0, 0.0}, 0.0, 3.0, {});
    ASSERT_TRUE(open.isValid());
    EXPECT_NEAR(open.replanPoint.x(), 1.65, 1e-9);
    EXPECT_NEAR(open.replanPoint.y(), 0.0, 1e-9);
}

TEST(RegionSequence, HandOverGrowsUntilItHoldsTheRobot)
{
    // A corridor 0.48 m wide whose mouth (1.15 m) lies near the end of Q_A's sub-segment [0.15, 1.35]: Q_B is a
    // strip inside the corridor, Q_A is cut off at the mouth, and the lens between them (0.22 m^2) is short of a
    // 0.6 x 0.4 m robot. Reaching back, Q_B's strip covers the corridor's mouth and more of Q_A (0.44 m^2).
    std::vector<Vector2d> corridor;
    for (double x = 1.15; x <= 3.5; x += 0.03)
    {
        corridor.emplace_back(x, 0.24);
        corridor.emplace_back(x, -0.24);
    }
    const double robotArea = 0.24, robotWidth = 0.4;
    const RegionSequence plain = RegionSequenceBuilder().build({0.0, 0.0}, 0.0, 3.0, corridor);
    ASSERT_TRUE(plain.isValid());
    const ConvexPolygon plainLens = plain.regions[0].intersection(plain.regions[1]);
    EXPECT_LT(plainLens.area(), robotArea);

    RegionSequenceParams params;
    params.handOverArea = robotArea;
    params.handOverWidth = robotWidth;
    const RegionSequence grown = RegionSequenceBuilder(params).build({0.0, 0.0}, 0.0, 3.0, corridor);
    ASSERT_TRUE(grown.isValid());
    const ConvexPolygon lens = grown.regions[0].intersection(grown.regions[1]);
    EXPECT_GE(lens.area(), robotArea);
    EXPECT_GE(lens.minimumWidth(), robotWidth);
    // Q_A and Q_C are the plain ones; Q_B still holds its whole sub-segment and no point.
    EXPECT_NEAR(grown.regions[0].area(), plain.regions[0].area(), 1e-12);
    EXPECT_TRUE(grown.regions[1].contains({1.2, 0.0}, kTol) && grown.regions[1].contains({2.1, 0.0}, kTol));
    for (const auto &r : grown.regions)
        for (const auto &p : corridor)
            EXPECT_FALSE(r.containsStrictly(p));
}

TEST(RegionSequence, NarrowRegionsTurnToRunThroughAGapCrossedObliquely)
{
    // Two trees (radius 0.15 m) 0.5 m apart, the gap between them on the ray at Q_B's middle, its passage 40
    // degrees off the ray.
    const double passage = 40.0 * M_PI / 180.0, radius = 0.15, gap = 0.5;
    const Vector2d centre(1.65, 0.0), across(-std::sin(passage), std::cos(passage));
    std::vector<Vector2d> trees;
    for (const int side : {1, -1})
        for (int i = 0; i < 32; ++i)
        {
            const double a = 2.0 * M_PI * i / 32;
            trees.emplace_back(centre + side * (0.5 * gap + radius) * across +
                               radius * Vector2d(std::cos(a), std::sin(a)));
        }
    const RegionSequence plain = RegionSequenceBuilder().build({0.0, 0.0}, 0.0, 3.0, trees);
    RegionSequenceParams params;
    params.tiltWidth = 0.45;
    const RegionSequence turned = RegionSequenceBuilder(params).build({0.0, 0.0}, 0.0, 3.0, trees);
    // Along the ray, Q_B is a strip about 0.5 cos 40 = 0.38 m wide: too narrow for a 0.4 m robot with 5 cm to
    // spare. Turned toward the passage it runs through the gap, and the hand-over grows with it.
    ASSERT_TRUE(plain.isValid());
    EXPECT_LT(plain.regions[1].minimumWidth(), 0.40);
    EXPECT_GE(turned.regions[1].minimumWidth(), params.tiltWidth);
    const ConvexPolygon plainLens = plain.regions[0].intersection(plain.regions[1]);
    const ConvexPolygon lens = turned.regions[0].intersection(turned.regions[1]);
    EXPECT_GE(lens.minimumWidth(), params.tiltWidth);
    EXPECT_GT(lens.area(), plainLens.area());
    // Q_A and Q_C were wide enough: untouched.
    EXPECT_NEAR(turned.regions[0].area(), plain.regions[0].area(), 1e-12);
    EXPECT_NEAR(turned.regions[2].area(), plain.regions[2].area(), 1e-12);
    ASSERT_TRUE(turned.isValid());
    for (const auto &r : turned.regions)
        for (const auto &p : trees)
            EXPECT_FALSE(r.containsStrictly(p));
}

TEST(RegionSequence, AlongAStraightWayItIsTheRaysSequence)
{
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), length(0.5, 5.0);
    const RegionSequenceBuilder builder;
    for (int trial = 0; trial < 50; ++trial)
    {
        const auto points = randomCloud(rng, 60, 4.0);
        const Vector2d origin(0.1, -0.2);
        const double a = angle(rng), l = length(rng);
        const RegionSequence ray = builder.build(origin, a, l, points);
        const RegionSequence way = builder.buildAlong({origin, origin + l * unitVector(a)}, points);
        // The same polygons (the way's direction may differ from the ray's in the last bit, which can change
        // where a polygon's vertex list starts).
        for (std::size_t k = 0; k < 3; ++k)
        {
            ASSERT_EQ(ray.regions[k].vertices().size(), way.regions[k].vertices().size()) << "trial " << trial;
            for (const Vector2d &v : ray.regions[k].vertices())
                EXPECT_TRUE(std::any_of(way.regions[k].vertices().begin(), way.regions[k].vertices().end(),
                                        [&v](const Vector2d &w) { return (v - w).norm() < 1e-9; }))
                    << "trial " << trial << " region " << k;
        }
        EXPECT_LT((ray.replanPoint - way.replanPoint).norm(), 1e-9);
    }
}

TEST(RegionSequence, AlongABentWayTheRegionsFollowItsLegs)
{
    // A wall ahead from x = 1.5, with the way turning up before it: the straight ray's regions would stop at the
    // wall, the way's run up past it.
    std::vector<Vector2d> wall;
    for (double y = -1.0; y <= 1.0; y += 0.02)
        wall.emplace_back(1.5, y);
    const std::vector<Vector2d> way{{0.0, 0.0}, {1.0, 0.0}, {1.0, 2.0}};
    const RegionSequenceBuilder builder;
    const RegionSequence seq = builder.buildAlong(way, wall);
    ASSERT_TRUE(seq.isValid());
    const auto &f = builder.params().fractions;
    const double d = builder.params().maxLength;  // 3 m: the whole way
    const auto at = [](double s) { return s <= 1.0 ? Vector2d(s, 0.0) : Vector2d(1.0, s - 1.0); };
    for (std::size_t k = 0; k < 3; ++k)
    {
        EXPECT_TRUE(seq.regions[k].contains(at(f[k][0] * d), kTol)) << "region " << k;
        EXPECT_TRUE(seq.regions[k].contains(at(f[k][1] * d), kTol)) << "region " << k;
        for (const Vector2d &p : wall)
            EXPECT_FALSE(seq.regions[k].containsStrictly(p)) << "region " << k;
    }
    EXPECT_GT(seq.replanPoint.y(), 0.5);  // C(Q_B) is up the second leg
    EXPECT_EQ(messageOf(
                  [&] {
                      builder.buildAlong({{0.0, 0.0}}, wall);
                  }),
              "RegionSequenceBuilder::buildAlong: the way needs at least two points");
    EXPECT_EQ(messageOf(
                  [&] {
                      builder.buildAlong({{0.0, 0.0}, {NAN, 1.0}}, wall);
                  }),
              "RegionSequenceBuilder::buildAlong: every point of the way must be finite");
}

TEST(RegionSequence, InvalidParametersAreRejected)
{
    RegionSequenceParams p;
    p.fractions[1] = {0.5, 0.7};  // starts after Q_A's end: no overlap
    try
    {
        RegionSequenceBuilder b(p);
        FAIL() << "non-overlapping fractions accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(),
                     "RegionSequenceParams::fractions[1] must start inside RegionSequenceParams::fractions[0] "
                     "(after its start, before its end)");
    }
    p = RegionSequenceParams();
    p.handOverArea = -0.1;
    EXPECT_EQ(messageOf([&] { RegionSequenceBuilder b(p); }),
              "RegionSequenceParams::handOverArea must be finite and >= 0 (got -0.1)");
    p = RegionSequenceParams();
    p.tiltStep = 0.0;
    EXPECT_EQ(messageOf([&] { RegionSequenceBuilder b(p); }),
              "RegionSequenceParams::tiltStep must be positive and finite (got 0)");
    p = RegionSequenceParams();
    p.tiltSteps = -1;
    EXPECT_EQ(messageOf([&] { RegionSequenceBuilder b(p); }), "RegionSequenceParams::tiltSteps must be >= 0 (got -1)");
    p = RegionSequenceParams();
    p.maxLength = 0.0;
    EXPECT_THROW(RegionSequenceBuilder{p}, std::invalid_argument);
    EXPECT_THROW(RegionSequenceBuilder().build({0.0, 0.0}, 0.0, -1.0, {}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------------------------
// Visible boundary

TEST(VisibleBoundary, PointsCloseTheVisibilityPolygon)
{
    std::mt19937_64 rng(6);
    const double spacing = 0.05;
    for (int trial = 0; trial < 50; ++trial)
    {
        Scene s;
        s.circles = randomForest(rng, 30, {-6.0, -6.0}, {6.0, 6.0}, 0.1, 0.4, {0.0, 0.0}, 0.3);
        const Scan scan = castScan(s, Pose2(0.0, 0.0, 0.3), 5.0);
        const auto points = visibleBoundaryPoints(scan, spacing);
        ASSERT_GE(points.size(), scan.size());
        for (std::size_t i = 0; i < points.size(); ++i)
        {
            ASSERT_LE((points[i] - points[(i + 1) % points.size()]).norm(), spacing + 1e-9) << "trial " << trial;
            ASSERT_LE(points[i].norm(), scan.maxRange + 1e-9);
        }
        // Every beam's end point is among them.
        for (std::size_t i = 0; i < scan.size(); i += 37)
            EXPECT_NE(std::find(points.begin(), points.end(), scan.endpoint(i)), points.end());
    }
    EXPECT_THROW(visibleBoundaryPoints(Scan(), 0.0), std::invalid_argument);
    EXPECT_TRUE(visibleBoundaryPoints(Scan()).empty());
}

TEST(VisibleBoundary, HiddenObstacleIsNeverInsideARegion)
{
    // A near circle; a second one entirely in its shadow, never seen by the scan.
    Scene s;
    s.circles.push_back({{1.0, 0.0}, 0.3});
    const Circle hidden{{2.6, 0.0}, 0.2};
    Scene world = s;
    world.circles.push_back(hidden);
    const Scan scan = castScan(world, Pose2(0.0, 0.0, 0.0), 5.0);
    for (std::size_t i = 0; i < scan.size(); ++i)
        ASSERT_FALSE(scan.hit(i) && (scan.endpoint(i) - hidden.center).norm() < hidden.radius + 1e-6)
            << "the hidden circle must not be seen";

    const RegionSequenceBuilder builder;
    auto hiddenInside = [&](const std::vector<Vector2d> &obstacles)
    {
        int inside = 0;
        for (int k = -30; k <= 30; ++k)
        {
            const double a = k * kDeg;
            // Directions beside the near circle, as far as the scan saw free, or the range.
            const RegionSequence seq = builder.build({0.0, 0.0}, a, freeRange(scan, a, 0.05), obstacles);
            for (const auto &r : seq.regions)
                for (const auto &p : samplesOf(r))
                    inside += (p - hidden.center).norm() <= hidden.radius ? 1 : 0;
        }
        return inside;
    };
    EXPECT_EQ(hiddenInside(visibleBoundaryPoints(scan, 0.05)), 0);
    // Built from the hit points alone, the regions reach into the shadow and over the hidden circle.
    EXPECT_GT(hiddenInside(scan.hitPoints()), 0);
}

TEST(VisibleBoundary, RegionsStayInSeenFreeSpace)
{
    // Random forests (some trees hidden behind others, some beyond the range) in a walled 12 x 12 m box; regions
    // along directions around the sensor, as far as the scan saw free: no sampled region point is ever inside a
    // real obstacle.
    std::mt19937_64 rng(7);
    const RegionSequenceBuilder builder;
    long samples = 0;
    for (int trial = 0; trial < 200; ++trial)
    {
        Scene s;
        s.circles = randomForest(rng, 40, {-6.0, -6.0}, {6.0, 6.0}, 0.1, 0.35, {0.0, 0.0}, 0.4);
        s.walls = boxWalls({-6.0, -6.0}, {6.0, 6.0});
        const bool limited = trial % 4 == 3;
        const Pose2 pose(0.0, 0.0, trial * 0.1);
        const Scan scan = limited ? castScan(s, pose, 5.0, 361, M_PI) : castScan(s, pose, 5.0);
        const auto boundary = visibleBoundaryPoints(scan, 0.05);
        for (int k = 0; k < 24; ++k)
        {
            const double a = pose.yaw + (limited ? -80.0 + k * 160.0 / 23.0 : k * 15.0) * kDeg;
            const RegionSequence seq = builder.build({0.0, 0.0}, a, freeRange(scan, a, 0.05), boundary);
            for (const auto &r : seq.regions)
                for (const auto &p : samplesOf(r))
                {
                    ++samples;
                    ASSERT_FALSE(s.occupied(p)) << "trial " << trial << " direction " << k;
                    if (limited)  // never behind a 180 deg sensor by more than the spacing
                    {
                        ASSERT_GE(p.dot(unitVector(pose.yaw)), -0.05) << "trial " << trial;
                    }
                }
        }
    }
    EXPECT_GT(samples, 100000);
}

TEST(VisibleBoundary, RegionsAvoidTheWorldSeenByItsLidar)
{
    // The same guarantee with the world layer's lidar, boxes as well as circles, and 1 cm range noise.
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> ux(-5.0, 5.0), size(0.2, 0.8), yaw(-M_PI, M_PI), radius(0.1, 0.3);
    // The noise needs its share of the margin: 3 cm from points 5 cm apart leaves 5 mm, half a standard deviation
    // (the defaults, 2 cm from points 3 cm apart, are for a noiseless scan).
    RegionSequenceParams params;
    params.decomposition.margin = 0.03;
    const RegionSequenceBuilder builder(params);
    for (int trial = 0; trial < 100; ++trial)
    {
        World world(Box2(Vector2d(-5.0, -5.0), Vector2d(5.0, 5.0)));
        while (world.obstacles().size() < 30)
        {
            const Vector2d c(ux(rng), ux(rng));
            if (c.norm() < 1.0)
                continue;
            if (world.obstacles().size() % 2 == 0)
                world.addObstacle(CircleObstacle{c, radius(rng)});
            else
                world.addObstacle(BoxObstacle{c, {size(rng), size(rng)}, yaw(rng)});
        }
        LidarParams lp;
        lp.noiseStddev = 0.01;
        const Lidar lidar(world, lp);
        const Scan scan = lidar.scan(Pose2(0.0, 0.0, 0.0), &rng);
        const auto boundary = visibleBoundaryPoints(scan, 0.05);
        std::vector<CircleObstacle> circles;
        std::vector<ConvexPolygon> boxes;
        for (const auto &o : world.obstacles())
        {
            if (const auto *c = std::get_if<CircleObstacle>(&o))
                circles.push_back(*c);
            else
                boxes.push_back(obstaclePolygon(o));
        }
        auto occupied = [&](const Vector2d &p)
        {
            return !world.bounds().contains(p) ||
                   std::any_of(circles.begin(), circles.end(),
                               [&](const CircleObstacle &c) { return (p - c.center).norm() <= c.radius; }) ||
                   std::any_of(boxes.begin(), boxes.end(), [&](const ConvexPolygon &b) { return b.contains(p, 0.0); });
        };
        for (int k = 0; k < 24; ++k)
        {
            const double a = k * 15.0 * kDeg;
            const RegionSequence seq = builder.build({0.0, 0.0}, a, freeRange(scan, a, 0.05), boundary);
            for (const auto &r : seq.regions)
                for (const auto &p : samplesOf(r))
                    ASSERT_FALSE(occupied(p)) << "trial " << trial << " direction " << k;
        }
    }
}

TEST(VisibleBoundary, ABeamGapClearanceKeepsRegionsOffACornerBetweenTwoBeams)
{
    // A square's corner points at the lidar 4 m away, half-way between two of its 720 beams: they hit the faces
    // about 1.7 cm behind the tip, so regions 5 mm from the straight boundary between those hits take the tip in.
    // With beamGapShare 0.5 every hit first moves that half gap towards the sensor, and no region reaches the tip.
    LidarParams lp;
    const double gap = 2.0 * M_PI / lp.beams;
    const double angle = -M_PI + (lp.beams / 2 + 0.5) * gap;
    const double side = 0.4;
    const Vector2d tip = 4.0 * unitVector(angle);
    World world(Box2(Vector2d(-6.0, -6.0), Vector2d(6.0, 6.0)));
    world.addObstacle(
        BoxObstacle{tip + 0.5 * std::sqrt(2.0) * side * unitVector(angle), {side, side}, angle + M_PI / 4});
    const Lidar lidar(world, lp);
    const Scan scan = lidar.scan(Pose2(0.0, 0.0, 0.0));
    DecompositionParams params;
    params.margin = 0.005;
    const LineSegmentDecomposition decomposition(params);
    const auto reachesTip = [&](double share)
    {
        // A region grown from the free segment up to 2 cm short of the tip.
        const auto boundary = visibleBoundaryPoints(scan, 0.0075, ConvexPolygon(), share);
        return decomposition.decompose(tip - 1.0 * unitVector(angle), tip - 0.02 * unitVector(angle), boundary)
            .contains(tip, 0.0);
    };
    EXPECT_TRUE(reachesTip(0.0));
    EXPECT_FALSE(reachesTip(0.5));
    // Hits move by the share of the gap at their range; no-return beams stay at the range's end.
    const auto moved = visibleBoundaryPoints(scan, 0.0075, ConvexPolygon(), 0.5);
    for (std::size_t i = 0; i < scan.size(); i += 90)
    {
        if (scan.hit(i))
            continue;
        EXPECT_NE(std::find(moved.begin(), moved.end(), scan.endpoint(i)), moved.end()) << "beam " << i;
    }
    const std::size_t hit = lp.beams / 2;
    ASSERT_TRUE(scan.hit(hit));
    const Vector2d expected = scan.endpoint(hit) * (1.0 - 0.5 * gap);
    EXPECT_TRUE(
        std::any_of(moved.begin(), moved.end(), [&](const Vector2d &p) { return (p - expected).norm() < 1e-9; }));
    EXPECT_EQ(messageOf([&] { visibleBoundaryPoints(scan, 0.0075, ConvexPolygon(), -0.1); }),
              "visibleBoundaryPoints: beamGapShare must be finite and >= 0 (got -0.1)");
}

TEST(VisibleBoundary, ABeamGapClearanceKeepsATrunksFlankBehindAShadowEdge)
{
    // A 0.1 m trunk 3 m off, its silhouette ending 0.9 of a beam gap past the last beam that hits it; the next beam
    // sees nothing. A straight boundary from that hit out to the far beam's end leaves the flank behind the hit,
    // which bulges sideways, on the free side by about 2 cm. The shadow edge keeps the hit's range up to the far ray.
    LidarParams lp;
    const double gap = 2.0 * M_PI / lp.beams;
    const double d = 3.0, radius = 0.1;
    const Vector2d centre = d * unitVector(0.9 * gap - std::asin(radius / d));
    World world(Box2(Vector2d(-6.0, -6.0), Vector2d(6.0, 6.0)));
    world.addObstacle(CircleObstacle{centre, radius});
    const Scan scan = Lidar(world, lp).scan(Pose2(0.0, 0.0, 0.0));
    ASSERT_TRUE(scan.hit(lp.beams / 2));
    ASSERT_FALSE(scan.hit(lp.beams / 2 + 1));
    // How far the trunk stands into the polygon the boundary points enclose (0 when it stays out).
    const auto intrusion = [&](double share)
    {
        const auto boundary = visibleBoundaryPoints(scan, 0.0075, ConvexPolygon(), share);
        double deepest = 0.0;
        for (int k = 0; k < 3600; ++k)
            deepest = std::max(deepest, depthInside(boundary, centre + radius * unitVector(2.0 * M_PI * k / 3600.0)));
        return deepest;
    };
    EXPECT_GT(intrusion(0.0), 0.015);
    EXPECT_EQ(intrusion(0.5), 0.0);
}

TEST(VisibleBoundary, ABeamGapClearanceKeepsATurnedRightAngledCornerOut)
{
    // A square's corner 3 m off anywhere between two beams, turned up to 40 degrees either way (both faces towards
    // the sensor): with beamGapShare 0.5 the tip never lies inside the boundary (to a micrometre), as computed for
    // wedges of 90 degrees (docs/benchmarks.md, "Shorter sequences and a second start for the optimizer"). The paper's
    // boundary (share 0) takes a turned tip in by 2.0 cm on this grid, more than the defaults' 1.5 cm; one without the
    // shadow-edge corner where neighbouring ranges differ little took it in by 1.9 mm (measured; 2.8 mm at worst,
    // computed).
    LidarParams lp;
    const double gap = 2.0 * M_PI / lp.beams;
    const double side = 0.4;
    double deepestPaper = 0.0, deepest = 0.0;
    for (int f = 1; f < 10; ++f)
        for (int turn = -40; turn <= 40; turn += 4)
        {
            const Vector2d tip = 3.0 * unitVector(0.1 * f * gap);
            const double bisector = 0.1 * f * gap + turn * M_PI / 180.0;
            World world(Box2(Vector2d(-6.0, -6.0), Vector2d(6.0, 6.0)));
            world.addObstacle(BoxObstacle{
                tip + 0.5 * std::sqrt(2.0) * side * unitVector(bisector), {side, side}, bisector + M_PI / 4});
            const Scan scan = Lidar(world, lp).scan(Pose2(0.0, 0.0, 0.0));
            deepestPaper =
                std::max(deepestPaper, depthInside(visibleBoundaryPoints(scan, 0.0075, ConvexPolygon(), 0.0), tip));
            deepest = std::max(deepest, depthInside(visibleBoundaryPoints(scan, 0.0075, ConvexPolygon(), 0.5), tip));
        }
    EXPECT_GT(deepestPaper, 0.015) << deepestPaper;
    EXPECT_LT(deepest, 1e-6) << deepest;  // on the boundary at most (rounding)
}

TEST(VisibleBoundary, ALimitedViewIsClosedAlongTheKnownFreePlaceBehindTheSensor)
{
    // A 90 degree view heading +x, nothing in range; the robot's own place a 0.6 x 0.4 m box about the sensor.
    Scene s;
    const Scan scan = castScan(s, Pose2(0.0, 0.0, 0.0), 3.0, 181, M_PI / 2);
    ASSERT_FALSE(coversFullCircle(scan));
    const ConvexPolygon place = ConvexPolygon::fromBox(Box2(Eigen::Vector2d(-0.3, -0.2), Eigen::Vector2d(0.3, 0.2)));
    const double spacing = 0.05;
    auto inView = [](const Eigen::Vector2d &p) { return std::abs(std::atan2(p.y(), p.x())) <= M_PI / 4 + 1e-9; };
    // Outside the view, every point lies on the known free place's boundary, and its back edge is closed.
    const auto along = visibleBoundaryPoints(scan, spacing, place);
    int behind = 0;
    for (const Eigen::Vector2d &p : along)
    {
        if (inView(p))
            continue;
        EXPECT_NEAR(place.slack(p), 0.0, 1e-9) << p.transpose();
        behind += p.x() < -0.3 + 1e-9;
    }
    EXPECT_GE(behind, static_cast<int>(0.4 / spacing));
    // Without it, the unseen side is closed on the circle of radius spacing about the sensor.
    for (const Eigen::Vector2d &p : visibleBoundaryPoints(scan, spacing))
    {
        if (!inView(p))
        {
            EXPECT_NEAR(p.norm(), spacing, 1e-9) << p.transpose();
        }
    }
    // A full circle ignores the known free place.
    const Scan full = castScan(s, Pose2(0.0, 0.0, 0.0), 3.0, 360);
    EXPECT_EQ(visibleBoundaryPoints(full, spacing, place), visibleBoundaryPoints(full, spacing));
}

TEST(VisibleBoundary, SeesAFreeDiscOnlyInsideTheViewAndShortOfEveryReturn)
{
    // A 90 degree view heading +x with a wall 3 m ahead (x = 3).
    Scene s;
    s.walls.push_back({Eigen::Vector2d(3.0, -20.0), Eigen::Vector2d(3.0, 20.0)});
    const Scan scan = castScan(s, Pose2(0.0, 0.0, 0.0), 5.0, 181, M_PI / 2);
    EXPECT_TRUE(seesFreeDisc(scan, Eigen::Vector2d(1.5, 0.0), 0.3));
    EXPECT_FALSE(seesFreeDisc(scan, Eigen::Vector2d(2.8, 0.0), 0.3));   // reaches past the wall
    EXPECT_FALSE(seesFreeDisc(scan, Eigen::Vector2d(-1.5, 0.0), 0.3));  // behind the sensor
    EXPECT_FALSE(seesFreeDisc(scan, Eigen::Vector2d(1.0, 0.9), 0.3));   // across the view's left edge
    EXPECT_FALSE(seesFreeDisc(scan, Eigen::Vector2d(0.1, 0.0), 0.3));   // holds the sensor
}
