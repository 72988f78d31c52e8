// FootprintMotionValidator: dense motion checks of a rigid footprint, against geometry worked out by hand.
#include <gtest/gtest.h>

#include <ompl/base/SpaceInformation.h>

#include "../support/KnownMap.h"
#include "ompl_frtree/baselines/FootprintMotionValidator.h"
#include "ompl_frtree/adapter/StatePose.h"

namespace ob = ompl::base;
using namespace ompl_frtree;
using ompl_frtree::testing::KnownMap;

TEST(FootprintMotionValidator, RejectsASweepThroughAThinPostBetweenValidEnds)
{
    KnownMap m;
    // Both ends clear the 1 cm post at (1, 2), but the straight motion drives through it.
    ASSERT_TRUE(m.valid({0.5, 2.0, 0.0}));
    ASSERT_TRUE(m.valid({1.5, 2.0, 0.0}));
    double t = -1.0;
    EXPECT_FALSE(m.motion({0.5, 2.0, 0.0}, {1.5, 2.0, 0.0}, &t));
    // The front edge (x + 0.3) meets the post at x = 0.99 - 0.3 = 0.69, 0.19 of the way.
    EXPECT_GT(t, 0.17);
    EXPECT_LE(t, 0.19);
    // Beside the post (0.2 m half width plus 0.01 m) the motion is fine.
    EXPECT_TRUE(m.motion({0.5, 2.25, 0.0}, {1.5, 2.25, 0.0}));
}

TEST(FootprintMotionValidator, RejectsARotationWhoseCornerSweepsAnObstacle)
{
    KnownMap m;
    // At x = 2.66 the robot ends 0.04 m short of the box both at yaw 0 and at yaw pi (same rectangle), but turning
    // by pi in place sweeps its corners (radius 0.36 m) 0.02 m into the box.
    ASSERT_TRUE(m.valid({2.66, 2.0, 0.0}));
    ASSERT_TRUE(m.valid({2.66, 2.0, M_PI - 1e-9}));
    EXPECT_FALSE(m.motion({2.66, 2.0, 0.0}, {2.66, 2.0, M_PI - 1e-9}));
}

TEST(FootprintMotionValidator, StepCountBoundsFootprintTravel)
{
    // 1 m of translation and 0.5 rad of rotation at radius 0.36 m: 1.18 m of travel, 236 steps of 5 mm.
    EXPECT_EQ(FootprintMotionValidator::stepCount({0, 0, 0}, {1, 0, 0.5}, 0.36, 0.005), 236u);
    EXPECT_EQ(FootprintMotionValidator::stepCount({0, 0, 0}, {0, 0, 0}, 0.36, 0.005), 1u);
    auto si =
        std::make_shared<ob::SpaceInformation>(makeSE2StateSpace(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1))));
    EXPECT_THROW(FootprintMotionValidator(si, Footprint::box(0.6, 0.4), 0.0), std::invalid_argument);
}
