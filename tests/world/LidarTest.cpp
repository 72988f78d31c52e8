// Lidar: ranges against analytic values for every shape, the walls and grid cells; beam layout; noise.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "ompl_frtree/world/Lidar.h"

#include "../support/GridWorld.h"

using namespace ompl_frtree;
using Eigen::Vector2d;

namespace
{
    constexpr double kTol = 1e-9;
    const Box2 kBounds(Vector2d(0, 0), Vector2d(20, 10));

    World worldWith(const std::vector<Obstacle> &obstacles)
    {
        World w(kBounds);
        for (const auto &o : obstacles)
            w.addObstacle(o);
        return w;
    }

    LidarParams params(double range, double fovDeg, int beams)
    {
        LidarParams p;
        p.range = range;
        p.fovDeg = fovDeg;
        p.beams = beams;
        return p;
    }

    // Analytic distance from o along angle a to the walls of kBounds (o inside).
    double wallDistance(const Vector2d &o, double a)
    {
        const double dx = std::cos(a), dy = std::sin(a);
        double t = std::numeric_limits<double>::infinity();
        if (std::abs(dx) > 1e-12)
            t = std::min(t, dx > 0 ? (20.0 - o.x()) / dx : -o.x() / dx);
        if (std::abs(dy) > 1e-12)
            t = std::min(t, dy > 0 ? (10.0 - o.y()) / dy : -o.y() / dy);
        return t;
    }

    // Analytic distance to a circle of radius r at distance d straight ahead, for a ray at angle a off that line.
    double circleDistance(double d, double r, double a)
    {
        const double s = d * std::sin(a);
        if (std::abs(s) > r || std::cos(a) <= 0.0)
            return std::numeric_limits<double>::infinity();
        return d * std::cos(a) - std::sqrt(r * r - s * s);
    }

    // Independent ray / rotated box: slab method in the box's own frame.
    double boxDistance(const BoxObstacle &b, const Vector2d &o, double a)
    {
        const Eigen::Rotation2Dd inv(-b.yaw);
        const Vector2d p = inv * (o - b.center), d = inv * Vector2d(std::cos(a), std::sin(a));
        double t0 = -1e300, t1 = 1e300;
        for (int i = 0; i < 2; ++i)
        {
            const double h = 0.5 * b.size[i];
            if (std::abs(d[i]) < 1e-15)
            {
                if (std::abs(p[i]) > h)
                    return std::numeric_limits<double>::infinity();
                continue;
            }
            double lo = (-h - p[i]) / d[i], hi = (h - p[i]) / d[i];
            if (lo > hi)
                std::swap(lo, hi);
            t0 = std::max(t0, lo);
            t1 = std::min(t1, hi);
        }
        return t0 <= t1 && t1 >= 0.0 ? std::max(t0, 0.0) : std::numeric_limits<double>::infinity();
    }

    // A random forest of circles, boxes and polygons over kBounds (overlaps allowed).
    World randomForest(std::mt19937_64 &rng, int count)
    {
        std::uniform_real_distribution<double> ux(0.5, 19.5), uy(0.5, 9.5), us(0.1, 0.5), uyaw(-M_PI, M_PI);
        World w(kBounds);
        for (int i = 0; i < count; ++i)
        {
            const Vector2d c(ux(rng), uy(rng));
            if (i % 3 == 0)
                w.addObstacle(CircleObstacle{c, us(rng)});
            else if (i % 3 == 1)
                w.addObstacle(BoxObstacle{c, {us(rng), us(rng)}, uyaw(rng)});
            else
            {
                std::vector<Vector2d> points;
                for (int k = 0; k < 6; ++k)
                    points.push_back(c + us(rng) * Vector2d(std::cos(uyaw(rng)), std::sin(uyaw(rng))));
                w.addObstacle(PolygonObstacle{ConvexPolygon::fromPoints(points)});
            }
        }
        return w;
    }
}  // namespace

TEST(Lidar, CircleRangesMatchAnalytic)
{
    const World w = worldWith({CircleObstacle{{10.0, 5.0}, 1.0}});
    const Lidar lidar(w, params(30.0, 360.0, 720));
    const Vector2d o(5.0, 5.0);
    EXPECT_NEAR(lidar.castRay(o, 0.0, 30.0), 4.0, kTol);
    const Scan scan = lidar.scan({o, 0.0});
    int circleHits = 0;
    for (std::size_t k = 0; k < scan.size(); ++k)
    {
        const double a = scan.angles[k];
        const double expected = std::min(circleDistance(5.0, 1.0, a), wallDistance(o, a));
        EXPECT_NEAR(scan.ranges[k], expected, kTol) << "beam " << k;
        circleHits += circleDistance(5.0, 1.0, a) < wallDistance(o, a);
    }
    // The circle subtends 2 asin(1/5) = 23.07 degrees: 46 or 47 beams at 0.5 degree spacing.
    EXPECT_GE(circleHits, 46);
    EXPECT_LE(circleHits, 47);
}

TEST(Lidar, RotatedBoxRangesMatchAnalytic)
{
    const BoxObstacle box{{10.0, 5.0}, {2.0, 1.0}, 0.3};
    const World w = worldWith({box});
    const Lidar lidar(w, params(30.0, 90.0, 91));
    const Pose2 pose(4.0, 4.0, 0.2);
    const Scan scan = lidar.scan(pose);
    int boxHits = 0;
    for (std::size_t k = 0; k < scan.size(); ++k)
    {
        const double a = pose.yaw + scan.angles[k];
        const double b = boxDistance(box, pose.position(), a);
        EXPECT_NEAR(scan.ranges[k], std::min(b, wallDistance(pose.position(), a)), kTol) << "beam " << k;
        boxHits += std::isfinite(b);
    }
    EXPECT_GT(boxHits, 5);
}

TEST(Lidar, PolygonRangesMatchAnalytic)
{
    const World w = worldWith({PolygonObstacle{ConvexPolygon::fromPoints({{8, 3}, {12, 3}, {10, 7}})}});
    const Lidar lidar(w, params(30.0, 360.0, 8));
    // Straight up from below hits the bottom edge y = 3; from the left at y = 5 hits the edge x = 8 + (y - 3)/2.
    EXPECT_NEAR(lidar.castRay({10.0, 1.0}, M_PI / 2.0, 30.0), 2.0, kTol);
    EXPECT_NEAR(lidar.castRay({5.0, 5.0}, 0.0, 30.0), 4.0, kTol);
    // Through the apex region, downwards from above: the apex (10, 7).
    EXPECT_NEAR(lidar.castRay({10.0, 9.0}, -M_PI / 2.0, 30.0), 2.0, kTol);
    // Passing beside it.
    EXPECT_NEAR(lidar.castRay({5.0, 8.0}, 0.0, 30.0), 15.0, kTol);
}

TEST(Lidar, WallsAndNoReturn)
{
    const World w(kBounds);
    const Vector2d o(3.0, 4.0);
    const Lidar lidar(w, params(30.0, 360.0, 4));
    EXPECT_NEAR(lidar.castRay(o, 0.0, 30.0), 17.0, kTol);
    EXPECT_NEAR(lidar.castRay(o, M_PI / 2.0, 30.0), 6.0, kTol);
    EXPECT_NEAR(lidar.castRay(o, 3.0 * M_PI / 4.0, 30.0), 3.0 * std::sqrt(2.0), kTol);
    EXPECT_NEAR(lidar.castRay(o, -M_PI / 2.0, 30.0), 4.0, kTol);
    // Beyond the range: no return.
    EXPECT_EQ(lidar.castRay(o, 0.0, 10.0), std::numeric_limits<double>::infinity());
    const Lidar shortLidar(w, params(5.0, 360.0, 4));
    const Scan scan = shortLidar.scan({o, 0.0});  // beams at -pi, -pi/2, 0, pi/2
    ASSERT_EQ(scan.size(), 4u);
    EXPECT_NEAR(scan.ranges[0], 3.0, kTol);
    EXPECT_NEAR(scan.ranges[1], 4.0, kTol);
    EXPECT_FALSE(scan.hit(2));
    EXPECT_EQ(scan.ranges[2], std::numeric_limits<double>::infinity());
    EXPECT_TRUE((scan.endpoint(2) - Vector2d(8.0, 4.0)).norm() < kTol);
    EXPECT_FALSE(scan.hit(3));
    EXPECT_EQ(scan.hitPoints().size(), 2u);
}

TEST(Lidar, GridCellsMatchAnalytic)
{
    // A 0.1 m grid over [0, 20] x [0, 10] with the column of cells x in [10.0, 10.1] occupied, and one cell
    // [4.0, 4.1] x [7.0, 7.1].
    OccupancyGrid grid = ompl_frtree::testing::freeGrid(0.1, 200, 100);
    for (int row = 0; row < 100; ++row)
        ompl_frtree::testing::occupy(grid, row, 100);
    ompl_frtree::testing::occupy(grid, 70, 40);
    const World w = ompl_frtree::testing::gridWorld(kBounds, grid);
    const Lidar lidar(w, params(30.0, 360.0, 4));
    const Vector2d o(5.03, 3.07);
    EXPECT_NEAR(lidar.castRay(o, 0.0, 30.0), 4.97, kTol);
    EXPECT_NEAR(lidar.castRay(o, M_PI / 6.0, 30.0), 4.97 / std::cos(M_PI / 6.0), 1e-9);
    EXPECT_NEAR(lidar.castRay(o, M_PI, 30.0), 5.03, kTol);  // the left wall
    // From the right side of the column, looking left: its right face x = 10.1.
    EXPECT_NEAR(lidar.castRay({12.0, 5.55}, M_PI, 30.0), 1.9, kTol);
    // The single cell, hit from below through its bottom face.
    EXPECT_NEAR(lidar.castRay({4.05, 2.0}, M_PI / 2.0, 30.0), 5.0, kTol);
    // Just beside it.
    EXPECT_NEAR(lidar.castRay({4.15, 2.0}, M_PI / 2.0, 30.0), 8.0, kTol);
    // A sensor inside an occupied cell reads 0; a grid smaller than the world ends at its edge.
    EXPECT_NEAR(lidar.castRay({10.05, 5.0}, 1.0, 30.0), 0.0, kTol);
}

TEST(Lidar, FieldOfViewAndOrdering)
{
    const World w(kBounds);
    const Lidar half(w, params(5.0, 180.0, 181));
    const auto angles = half.beamAngles();
    ASSERT_EQ(angles.size(), 181u);
    EXPECT_NEAR(angles.front(), -M_PI / 2.0, kTol);
    EXPECT_NEAR(angles.back(), M_PI / 2.0, kTol);
    for (std::size_t k = 1; k < angles.size(); ++k)
        EXPECT_NEAR(angles[k] - angles[k - 1], M_PI / 180.0, kTol);
    const Lidar full(w, params(5.0, 360.0, 720));
    const auto fa = full.beamAngles();
    EXPECT_NEAR(fa.front(), -M_PI, kTol);
    EXPECT_NEAR(fa.back(), M_PI - M_PI / 360.0, kTol);
    EXPECT_NEAR(Lidar(w, params(5.0, 90.0, 1)).beamAngles().front(), 0.0, kTol);
    // The scan is centred on the heading: an obstacle straight ahead of a robot facing 1 rad is hit by beam 0 rad.
    const Pose2 pose(8.0, 4.0, 1.0);
    const World wc = worldWith({CircleObstacle{pose.transform({2.0, 0.0}), 0.05}});
    const Scan scan = Lidar(wc, params(5.0, 180.0, 181)).scan(pose);
    EXPECT_NEAR(scan.ranges[90], 1.95, kTol);
    EXPECT_FALSE(scan.hit(80));
    // Only the half plane ahead is seen: an obstacle behind is not.
    const World wb = worldWith({CircleObstacle{pose.transform({-2.0, 0.0}), 0.5}});
    const Scan behind = Lidar(wb, params(5.0, 180.0, 181)).scan(pose);
    EXPECT_TRUE(behind.hitPoints().empty());
}

TEST(Lidar, AnyHeadingScansAsItsWrappedEquivalent)
{
    // A heading of +-pi or beyond [-pi, pi) sees what the same heading inside the range sees, and the scan's
    // pose carries the wrapped heading (what the planners compare with OMPL states).
    std::mt19937_64 rng(5);
    const World w = randomForest(rng, 40);
    for (const double fov : {360.0, 120.0})
    {
        const Lidar lidar(w, params(6.0, fov, 360));
        for (double yaw : {M_PI, -M_PI, 2.0 * M_PI, -3.0 * M_PI, 7.0, 40.0})
        {
            const Scan a = lidar.scan({10.0, 5.0, yaw});
            const Scan b = lidar.scan({10.0, 5.0, wrapAngle(yaw)});
            EXPECT_EQ(a.pose.yaw, wrapAngle(yaw)) << yaw;
            ASSERT_EQ(a.size(), b.size());
            for (std::size_t k = 0; k < a.size(); ++k)
                ASSERT_EQ(a.ranges[k], b.ranges[k]) << "yaw " << yaw << " beam " << k;
        }
    }
}

TEST(Lidar, ScanMatchesCastRayOnRandomForest)
{
    // The per-scan culling and angular bucketing must not lose any hit: compare with the unculled castRay.
    std::mt19937_64 rng(11);
    const World w = randomForest(rng, 120);
    std::uniform_real_distribution<double> ux(0.0, 20.0), uy(0.0, 10.0), uyaw(-M_PI, M_PI);
    for (const auto &p : {params(5.0, 360.0, 720), params(8.0, 270.0, 541), params(3.0, 359.0, 100)})
    {
        const Lidar lidar(w, p);
        for (int i = 0; i < 20; ++i)
        {
            const Pose2 pose(ux(rng), uy(rng), uyaw(rng));
            const Scan scan = lidar.scan(pose);
            for (std::size_t k = 0; k < scan.size(); ++k)
            {
                const double expected = lidar.castRay(pose.position(), scan.worldAngle(k), p.range);
                if (std::isinf(expected))
                {
                    EXPECT_TRUE(std::isinf(scan.ranges[k]));
                }
                else
                {
                    EXPECT_NEAR(scan.ranges[k], expected, kTol) << "pose " << i << " beam " << k;
                }
            }
        }
    }
}

TEST(Lidar, SensorInsideObstacleReadsZero)
{
    const World w = worldWith({CircleObstacle{{5.0, 5.0}, 1.0}, BoxObstacle{{10.0, 5.0}, {1.0, 1.0}, 0.4}});
    const Lidar lidar(w, params(5.0, 360.0, 36));
    for (const Vector2d &o : {Vector2d(5.2, 5.1), Vector2d(10.1, 5.0)})
    {
        const Scan scan = lidar.scan({o, 0.3});
        for (std::size_t k = 0; k < scan.size(); ++k)
            EXPECT_EQ(scan.ranges[k], 0.0);
    }
}

TEST(Lidar, SeededNoiseIsReproducible)
{
    const World w(kBounds);
    LidarParams p = params(30.0, 360.0, 360);
    p.noiseStddev = 0.02;
    const Lidar lidar(w, p);
    const Lidar exact(w, params(30.0, 360.0, 360));
    const Pose2 pose(7.0, 3.0, 0.4);
    std::mt19937_64 a(42), b(42), c(43);
    const Scan sa = lidar.scan(pose, &a), sb = lidar.scan(pose, &b), sc = lidar.scan(pose, &c);
    const Scan truth = exact.scan(pose);
    EXPECT_EQ(sa.ranges, sb.ranges);
    EXPECT_NE(sa.ranges, sc.ranges);
    double sum = 0.0, sumSq = 0.0;
    for (std::size_t k = 0; k < sa.size(); ++k)
    {
        const double e = sa.ranges[k] - truth.ranges[k];
        sum += e;
        sumSq += e * e;
    }
    const double n = static_cast<double>(sa.size());
    EXPECT_NEAR(sum / n, 0.0, 0.006);  // 3 standard errors
    EXPECT_NEAR(std::sqrt(sumSq / n), 0.02, 0.004);
    EXPECT_THROW(lidar.scan(pose), std::invalid_argument);
}

TEST(Lidar, SeededDropoutDropsHitsAtItsRate)
{
    // Dropped beams: a beam that hits reads +infinity with the dropout probability, and only such a beam; the
    // others read their exact range. 3600 beams inside a closed room (every beam hits a wall), four poses.
    const World w(kBounds);
    LidarParams p = params(30.0, 360.0, 3600);
    p.dropoutProbability = 0.2;
    const Lidar lidar(w, p);
    const Lidar exact(w, params(30.0, 360.0, 3600));
    std::mt19937_64 rng(7), again(7);
    std::size_t dropped = 0, beams = 0;
    for (const Pose2 &pose : {Pose2(7.0, 3.0, 0.4), Pose2(2.0, 8.0, -2.0), Pose2(15.0, 5.0, 3.0), Pose2(10, 1, 1)})
    {
        const Scan noisy = lidar.scan(pose, &rng), truth = exact.scan(pose);
        EXPECT_EQ(noisy.ranges, lidar.scan(pose, &again).ranges);  // the same seed drops the same beams
        ASSERT_EQ(noisy.size(), truth.size());
        for (std::size_t k = 0; k < noisy.size(); ++k)
        {
            ASSERT_TRUE(truth.hit(k));
            if (noisy.hit(k))
                EXPECT_EQ(noisy.ranges[k], truth.ranges[k]) << "beam " << k;  // no range noise configured
            else
                ++dropped;
        }
        beams += noisy.size();
    }
    // Binomial(14400, 0.2): mean 2880, standard deviation 48; 4 standard deviations either side.
    EXPECT_NEAR(static_cast<double>(dropped), 0.2 * beams, 4.0 * std::sqrt(0.2 * 0.8 * beams));
    // A beam with nothing in range is no return whatever the draw, and consumes none.
    LidarParams open = params(1.0, 360.0, 36);
    open.dropoutProbability = 0.5;
    std::mt19937_64 unused(3), fresh(3);
    const Scan none = Lidar(w, open).scan(Pose2(10.0, 5.0, 0.0), &unused);
    for (std::size_t k = 0; k < none.size(); ++k)
        EXPECT_FALSE(none.hit(k));
    EXPECT_EQ(unused(), fresh());
    EXPECT_THROW(lidar.scan(Pose2(7.0, 3.0, 0.0)), std::invalid_argument);
}

TEST(Lidar, DropoutAndNoiseTogether)
{
    // Noise on the kept returns only, dropout 0 leaves the noise draws exactly as before the dropout model.
    const World w(kBounds);
    LidarParams noisy = params(30.0, 360.0, 720);
    noisy.noiseStddev = 0.02;
    LidarParams both = noisy;
    both.dropoutProbability = 0.1;
    LidarParams zero = noisy;
    zero.dropoutProbability = 0.0;
    const Pose2 pose(7.0, 3.0, 0.4);
    std::mt19937_64 a(5), b(5), c(5);
    EXPECT_EQ(Lidar(w, noisy).scan(pose, &a).ranges, Lidar(w, zero).scan(pose, &b).ranges);
    const Scan s = Lidar(w, both).scan(pose, &c), truth = Lidar(w, params(30.0, 360.0, 720)).scan(pose);
    std::size_t kept = 0;
    for (std::size_t k = 0; k < s.size(); ++k)
        if (s.hit(k))
        {
            ++kept;
            EXPECT_LT(std::abs(s.ranges[k] - truth.ranges[k]), 0.02 * 6.0) << "beam " << k;
        }
    EXPECT_GT(kept, 720u * 8 / 10);
    EXPECT_LT(kept, 720u);
}

TEST(Lidar, SensorFramePointsMatchWorldPoints)
{
    const World w = worldWith({CircleObstacle{{10.0, 5.0}, 1.0}});
    const Pose2 pose(6.0, 4.0, 0.7);
    const Scan scan = Lidar(w, params(5.0, 360.0, 90)).scan(pose);
    const auto world = scan.hitPoints();
    const auto sensor = sensorFrameHitPoints(scan);
    ASSERT_EQ(world.size(), sensor.size());
    ASSERT_FALSE(world.empty());
    for (std::size_t i = 0; i < world.size(); ++i)
        EXPECT_LT((pose.transform(sensor[i]) - world[i]).norm(), kTol);
}

TEST(Lidar, BadParametersAreRejected)
{
    const World w(kBounds);
    EXPECT_THROW(Lidar(w, params(0.0, 360.0, 10)), std::invalid_argument);
    EXPECT_THROW(Lidar(w, params(5.0, 361.0, 10)), std::invalid_argument);
    EXPECT_THROW(Lidar(w, params(5.0, 0.0, 10)), std::invalid_argument);
    EXPECT_THROW(Lidar(w, params(5.0, 360.0, 0)), std::invalid_argument);
    EXPECT_THROW(Lidar(w, params(5.0, 360.0, 10)).scan({NAN, 0.0, 0.0}), std::invalid_argument);
    // The noise model's parameters, with the whole message (it names the field and its range).
    auto refusal = [&w](double noise, double dropout)
    {
        LidarParams p = params(5.0, 360.0, 10);
        p.noiseStddev = noise;
        p.dropoutProbability = dropout;
        try
        {
            Lidar lidar(w, p);
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    for (double dropout : {-0.1, 1.0, 1.5, double(NAN), std::numeric_limits<double>::infinity()})
        EXPECT_EQ(refusal(0.0, dropout), "LidarParams::dropoutProbability must be in [0, 1)") << dropout;
    for (double noise : {-0.01, double(NAN), std::numeric_limits<double>::infinity()})
        EXPECT_EQ(refusal(noise, 0.0), "LidarParams::noiseStddev must be finite and >= 0") << noise;
    EXPECT_EQ(refusal(0.0, 0.999), "accepted");
    EXPECT_EQ(refusal(0.05, 0.0), "accepted");
    LidarParams dropping = params(5.0, 360.0, 10);
    dropping.dropoutProbability = 0.1;
    try
    {
        Lidar(w, dropping).scan(Pose2(1.0, 1.0, 0.0));
        ADD_FAILURE() << "a dropout scan without a generator";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "Lidar::scan: noise needs a random generator");
    }
}

TEST(Lidar, OneBeamScansMeasureOneRay)
{
    // With 360 degrees the single beam is the first of -pi + k 2pi/N: straight behind; with less, straight ahead.
    const World w = worldWith({CircleObstacle{{12.0, 5.0}, 0.5}});
    const Pose2 pose(10.0, 5.0, 0.0);
    const Scan behind = Lidar(w, params(5.0, 360.0, 1)).scan(pose);
    ASSERT_EQ(behind.size(), 1u);
    EXPECT_NEAR(behind.angles[0], -M_PI, kTol);
    EXPECT_TRUE(std::isinf(behind.ranges[0]));  // 10 m to the wall, beyond the 5 m range
    const Scan ahead = Lidar(w, params(5.0, 1e-6, 1)).scan(pose);
    ASSERT_EQ(ahead.size(), 1u);
    EXPECT_NEAR(ahead.angles[0], 0.0, kTol);
    EXPECT_NEAR(ahead.ranges[0], 1.5, kTol);
}
