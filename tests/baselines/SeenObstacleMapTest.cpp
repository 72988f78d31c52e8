// SeenObstacleMap: the obstacle points a sensor-only baseline has seen, hashed into cells.
#include <gtest/gtest.h>

#include <random>

#include "ompl_frtree/baselines/SeenObstacleMap.h"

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
