// SeenObstacleValidityChecker: a pose is valid unless its footprint holds a seen obstacle point or leaves the bounds.
#include <gtest/gtest.h>

#include <random>

#include <ompl/base/SpaceInformation.h>

#include "ompl_frtree/baselines/SeenObstacleValidityChecker.h"
#include "ompl_frtree/adapter/StatePose.h"

using namespace ompl_frtree;

namespace
{
    const Footprint kBox = Footprint::box(0.6, 0.4);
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
