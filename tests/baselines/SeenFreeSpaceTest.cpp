// SeenFreeSpace: the cells the beams of the scans have seen free.
#include <gtest/gtest.h>

#include "ompl_frtree/baselines/SeenFreeSpace.h"

using namespace ompl_frtree;

namespace
{
    const Footprint kBox = Footprint::box(0.6, 0.4);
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
