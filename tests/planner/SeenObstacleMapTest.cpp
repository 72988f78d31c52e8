// What the sensor-only baselines know: seen obstacle points (SeenObstacleMap, SeenObstacleValidityChecker) and
// seen-free space (SeenFreeSpace).
#include <gtest/gtest.h>

#include <ompl/base/SpaceInformation.h>

#include "ompl_frtree/planner/SeenFreeSpace.h"
#include "ompl_frtree/planner/SeenObstacleMap.h"
#include "ompl_frtree/planner/SeenObstacleValidityChecker.h"
#include "ompl_frtree/planner/StatePose.h"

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
