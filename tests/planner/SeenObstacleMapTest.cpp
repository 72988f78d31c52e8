// What the sensor-only baselines know: seen obstacle points (SeenObstacleMap, SeenObstacleValidityChecker) and
// seen-free space (SeenFreeSpace).
#include <gtest/gtest.h>

#include <random>

#include <ompl/base/SpaceInformation.h>

#include "ompl_frtree/planner/SeenFreeSpace.h"
#include "ompl_frtree/planner/SeenObstacleMap.h"
#include "ompl_frtree/planner/SeenObstacleValidityChecker.h"
#include "ompl_frtree/optimization/StatePose.h"

using namespace ompl_frtree;

namespace
{
    const Footprint kBox = Footprint::box(0.6, 0.4);
}

TEST(SeenObstacleMap, FootprintHitsPointsInsideTheInflatedFootprint)
{
    SeenObstacleMap map(0.1);
    map.addPoint({0.35, 0.0});  // 5 cm beyond the front edge of the robot at the origin
    EXPECT_FALSE(map.footprintHits(kBox, {0, 0, 0}, 0.0));
    EXPECT_FALSE(map.footprintHits(kBox, {0, 0, 0}, 0.04));
    EXPECT_TRUE(map.footprintHits(kBox, {0, 0, 0}, 0.06));
    EXPECT_TRUE(map.footprintHits(kBox, {0.1, 0, 0}, 0.0));
    // Turned by 90 degrees the robot reaches only 0.2 m along x.
    EXPECT_FALSE(map.footprintHits(kBox, {0.1, 0, M_PI / 2}, 0.04));
    EXPECT_NEAR(map.footprintClearance(kBox, {0, 0, 0}, 1.0), 0.05, 1e-12);
    EXPECT_NEAR(map.footprintClearance(kBox, {0.1, 0, 0}, 1.0), -0.05, 1e-12);
    EXPECT_DOUBLE_EQ(map.footprintClearance(kBox, {-3, 0, 0}, 0.5), 0.5);
}

TEST(SeenObstacleMap, PointsAcrossCellBordersAndNegativeCoordinatesAreFound)
{
    SeenObstacleMap map(0.1);
    map.addPoints({{-0.31, -0.05}, {5.0, 5.0}});
    EXPECT_TRUE(map.footprintHits(kBox, {-0.05, 0.0, 0.0}, 0.0));
    EXPECT_FALSE(map.footprintHits(kBox, {0.05, 0.0, 0.0}, 0.0));
    EXPECT_NEAR(map.nearestDistance({5.0, 4.0}, 2.0), 1.0, 1e-12);
    EXPECT_DOUBLE_EQ(map.nearestDistance({5.0, 2.0}, 2.0), 2.0);
}

TEST(SeenObstacleMap, DropsDuplicatesAndNonFinitePoints)
{
    SeenObstacleMap map(0.1, 0.005);
    EXPECT_TRUE(map.addPoint({1.0, 1.0}));
    EXPECT_FALSE(map.addPoint({1.003, 1.0}));
    EXPECT_TRUE(map.addPoint({1.006, 1.0}));
    EXPECT_FALSE(map.addPoint({std::nan(""), 1.0}));
    EXPECT_EQ(map.size(), 2u);
    EXPECT_EQ(map.points().size(), 2u);
    map.clear();
    EXPECT_EQ(map.size(), 0u);
    EXPECT_THROW(SeenObstacleMap(0.0), std::invalid_argument);
    EXPECT_THROW(SeenObstacleMap(0.1, 0.2), std::invalid_argument);
}

TEST(SeenObstacleValidityChecker, SeenPointsAndBoundsOnlyUnknownIsFree)
{
    const Box2 bounds(Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 2));
    auto si = std::make_shared<ompl::base::SpaceInformation>(makeSE2StateSpace(bounds));
    auto map = std::make_shared<SeenObstacleMap>();
    SeenObstacleValidityChecker checker(si, map, kBox, bounds, 0.05);
    EXPECT_TRUE(checker.isValidPose({2.0, 1.0, 0.0}));
    map->addPoint({2.33, 1.0});
    EXPECT_FALSE(checker.isValidPose({2.0, 1.0, 0.0}));  // 3 cm from the front edge, inside the 5 cm margin
    checker.setMargin(0.02);
    EXPECT_TRUE(checker.isValidPose({2.0, 1.0, 0.0}));
    EXPECT_FALSE(checker.isValidPose({0.31, 1.0, 0.0}));  // 1 cm from the wall at x = 0
    EXPECT_TRUE(checker.isValidPose({0.33, 1.0, 0.0}));
    EXPECT_FALSE(checker.isValidPose({std::nan(""), 1.0, 0.0}));
    EXPECT_THROW(checker.setMargin(-0.1), std::invalid_argument);
    EXPECT_THROW(SeenObstacleValidityChecker(si, nullptr, kBox, bounds, 0.05), std::invalid_argument);
}

TEST(SeenFreeSpace, BeamsMarkCellsUpToTheirHits)
{
    SeenFreeSpace free(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10)), 0.05);
    Scan scan;
    scan.pose = Pose2(1.02, 5.02, 0.0);
    scan.maxRange = 4.0;
    scan.angles = {0.0, M_PI / 2};
    scan.ranges = {2.0, std::numeric_limits<double>::infinity()};  // a hit 2 m ahead, nothing to the left
    free.addScan(scan, 0.01);
    EXPECT_TRUE(free.isSeenFree({2.5, 5.01}));
    EXPECT_TRUE(free.isSeenFree({2.96, 5.01}));  // the cell before the hit
    EXPECT_FALSE(free.isSeenFree({3.2, 5.01}));  // behind the hit: a shadow
    EXPECT_TRUE(free.isSeenFree({1.01, 8.9}));   // no return: free up to the maximum range
    EXPECT_FALSE(free.isSeenFree({1.01, 9.2}));
    EXPECT_FALSE(free.isSeenFree({2.0, 7.0}));   // no beam went there
    EXPECT_FALSE(free.isSeenFree({-1.0, 5.0}));  // outside the bounds
    free.clear();
    EXPECT_FALSE(free.isSeenFree({2.5, 5.01}));
    EXPECT_EQ(free.seenCount(), 0u);
}

TEST(SeenFreeSpace, FootprintSamplesCoverTheFootprint)
{
    const auto samples = SeenFreeSpace::footprintSamples(kBox, 0.05);
    for (const auto &v : kBox.vertices())
        EXPECT_NE(std::find_if(samples.begin(), samples.end(),
                               [&](const Eigen::Vector2d &s) { return (s - v).norm() < 1e-12; }),
                  samples.end());
    // Every point of the footprint lies within half a diagonal of the spacing of some sample.
    for (double x = -0.3; x <= 0.3; x += 0.01)
        for (double y = -0.2; y <= 0.2; y += 0.01)
        {
            double best = 1e9;
            for (const auto &s : samples)
                best = std::min(best, (s - Eigen::Vector2d(x, y)).norm());
            EXPECT_LE(best, 0.05 * std::sqrt(0.5) + 1e-9);
        }
    for (const auto &s : samples)
        EXPECT_TRUE(kBox.polygon().contains(s, 1e-9));
}

TEST(SeenObstacleMap, SurfacePointsJoinCloseNeighboursOnly)
{
    // Three beams from the origin: two hit a wall 0.1 m apart, the third hits 1 m further away.
    Scan scan;
    scan.pose = Pose2(0.0, 0.0, 0.0);
    scan.maxRange = 5.0;
    scan.angles = {-0.05, 0.0, 0.02};
    scan.ranges = {2.0, 2.0, 3.0};
    const auto points = SeenObstacleMap::surfacePoints(scan, 0.3, 0.01);
    // 3 hits, plus the ~0.1 m segment between the first two sampled every 1 cm (9 inner points); the 1 m depth jump
    // is not joined.
    EXPECT_EQ(points.size(), 3u + 9u);
    for (const auto &p : points)
        EXPECT_TRUE(std::abs(p.norm() - 2.0) < 0.01 || std::abs(p.norm() - 3.0) < 1e-9);
    EXPECT_EQ(SeenObstacleMap::surfacePoints(scan, 0.05, 0.01).size(), 3u);
}

TEST(SeenObstacleMap, DistanceFieldIsALowerBound)
{
    SeenObstacleMap map(0.1);
    map.enableDistanceField(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 4)), 0.05, 0.75);
    map.addPoints({{1.0, 1.0}, {3.0, 2.5}});
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(0.0, 4.0);
    for (int i = 0; i < 2000; ++i)
    {
        const Eigen::Vector2d q(u(rng), u(rng));
        const double truth = std::min((q - Eigen::Vector2d(1.0, 1.0)).norm(), (q - Eigen::Vector2d(3.0, 2.5)).norm());
        const double bound = map.distanceLowerBound(q);
        ASSERT_LE(bound, truth + 1e-9);
        ASSERT_GE(bound, std::min(truth, 0.75) - 0.08);  // tight up to a cell diagonal
    }
    EXPECT_DOUBLE_EQ(map.distanceLowerBound({5.0, 1.0}), 0.0);  // outside the field
}

TEST(SeenObstacleValidityChecker, FreeRadiusNeverClaimsAnInvalidPose)
{
    const Box2 bounds(Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 4));
    auto si = std::make_shared<ompl::base::SpaceInformation>(makeSE2StateSpace(bounds));
    auto map = std::make_shared<SeenObstacleMap>();
    map->enableDistanceField(bounds, 0.05, 0.75);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> x(0.0, 6.0), y(0.0, 4.0), yaw(-M_PI, M_PI);
    for (int i = 0; i < 60; ++i)
        map->addPoint({x(rng), y(rng)});
    SeenObstacleValidityChecker checker(si, map, kBox, bounds, 0.05);
    int proven = 0;
    for (int i = 0; i < 4000; ++i)
    {
        const Pose2 p(x(rng), y(rng), yaw(rng));
        const double r = checker.freeRadius(p);
        if (r <= 0.0)
            continue;
        ++proven;
        // Any pose whose footprint points move at most r: here a translation by r in a random direction.
        const double a = yaw(rng);
        const Pose2 moved(p.x + r * std::cos(a), p.y + r * std::sin(a), p.yaw);
        ASSERT_TRUE(checker.isValidPose(p));
        ASSERT_TRUE(checker.isValidPose(moved));
    }
    EXPECT_GT(proven, 100);
}

TEST(SeenFreeSpace, GrazingBeamsPastASilhouetteVouchOnlyUpToTheCorner)
{
    // Beam 1 (0.0 rad) hits at 2 m; its neighbour beam 2 (0.01 rad) sees nothing within 5 m. Beam 2 passes just
    // beside the corner the first beam hit, so it vouches for free space only up to 2 m.
    SeenFreeSpace free(Box2(Eigen::Vector2d(-1, -1), Eigen::Vector2d(9, 9)), 0.02);
    Scan scan;
    scan.pose = Pose2(0.0, 0.0, 0.0);
    scan.maxRange = 5.0;
    scan.angles = {-0.01, 0.0, 0.01, 0.5};
    scan.ranges = {2.0, 2.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    free.addScan(scan, 0.01);
    const Eigen::Vector2d beyond = 3.0 * unitVector(0.01);
    EXPECT_FALSE(free.isSeenFree(beyond));
    EXPECT_TRUE(free.isSeenFree(1.5 * unitVector(0.01)));
    EXPECT_TRUE(free.isSeenFree(4.5 * unitVector(0.5)));  // a lone beam (neighbours far in angle) keeps its range
}
