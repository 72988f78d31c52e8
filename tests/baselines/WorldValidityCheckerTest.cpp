// WorldValidityChecker: the known-map state check of the baselines, against geometry worked out by hand.
#include <gtest/gtest.h>

#include <random>
#include <thread>

#include <ompl/base/SpaceInformation.h>

#include "../support/KnownMap.h"
#include "ompl_frtree/baselines/WorldValidityChecker.h"
#include "ompl_frtree/adapter/StatePose.h"

namespace ob = ompl::base;
using namespace ompl_frtree;
using ompl_frtree::testing::KnownMap;

TEST(WorldValidityChecker, ExactFootprintAgainstObstaclesAndWalls)
{
    KnownMap m;
    // The 0.6 m long robot at x = 2.6 ends at x = 2.9, 0.1 m short of the box; at x = 2.8 it overlaps by 0.1 m.
    EXPECT_TRUE(m.valid({2.6, 2.0, 0.0}));
    EXPECT_FALSE(m.valid({2.8, 2.0, 0.0}));
    // Turned by 90 degrees it is only 0.4 m long along x: x = 2.75 leaves 0.05 m.
    EXPECT_TRUE(m.valid({2.75, 2.0, M_PI / 2}));
    EXPECT_FALSE(m.valid({2.75, 2.0, 0.0}));
    // The bounds are walls: 0.2 m half-width at y = 0.19 crosses y = 0.
    EXPECT_TRUE(m.valid({5.0, 0.25, 0.0}));
    EXPECT_FALSE(m.valid({5.0, 0.19, 0.0}));
}

TEST(WorldValidityChecker, ClearanceIsTheSignedDistance)
{
    KnownMap m;
    ob::State *s = m.si->allocState();
    poseToState({2.5, 2.0, 0.0}, s);  // front edge at x = 2.8, the box at x = 3: 0.2 m; the post is further
    EXPECT_NEAR(m.checker->clearance(s), 0.2, 1e-3);
    double dist = 0.0;
    EXPECT_TRUE(m.checker->isValid(s, dist));
    EXPECT_NEAR(dist, 0.2, 1e-3);
    poseToState({2.8, 2.0, 0.0}, s);
    EXPECT_LT(m.checker->clearance(s), 0.0);
    m.si->freeState(s);
    EXPECT_EQ(m.checker->getSpecs().clearanceComputationType, ob::StateValidityCheckerSpecs::EXACT);
}

TEST(WorldValidityChecker, ConcurrentQueriesAgreeWithSequentialOnes)
{
    KnownMap m;
    std::vector<Pose2> poses;
    for (int i = 0; i < 400; ++i)
        poses.emplace_back(0.3 + 0.0135 * i, 0.25 + 0.0087 * i, 0.05 * i);
    std::vector<char> expected(poses.size()), a(poses.size()), b(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i)
        expected[i] = m.valid(poses[i]);
    auto run = [&](std::vector<char> &out)
    {
        for (std::size_t i = 0; i < poses.size(); ++i)
            out[i] = m.valid(poses[i]);
    };
    std::thread t1(run, std::ref(a)), t2(run, std::ref(b));
    t1.join();
    t2.join();
    EXPECT_EQ(a, expected);
    EXPECT_EQ(b, expected);
}

TEST(WorldValidityChecker, ClosedFormShortcutsAgreeWithTheExactCheck)
{
    // A cluttered 6 m x 4 m world: circles, rotated boxes and a polygon; the shortcut must never change a verdict.
    World w(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 4)));
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> x(0.0, 6.0), y(0.0, 4.0), r(0.05, 0.3), yaw(-M_PI, M_PI);
    for (int i = 0; i < 12; ++i)
        w.addObstacle(CircleObstacle{{x(rng), y(rng)}, r(rng)});
    for (int i = 0; i < 8; ++i)
        w.addObstacle(BoxObstacle{{x(rng), y(rng)}, {r(rng) + 0.1, r(rng)}, yaw(rng)});
    w.addObstacle(PolygonObstacle{ConvexPolygon::fromPoints({{4.0, 0.5}, {4.6, 0.7}, {4.3, 1.2}})});
    auto world = std::make_shared<const World>(w);
    auto si = std::make_shared<ob::SpaceInformation>(makeSE2StateSpace(world->bounds()));
    const WorldValidityChecker checker(si, world, Footprint::box(0.6, 0.4));
    int free = 0;
    for (int i = 0; i < 5000; ++i)
    {
        const Pose2 p(x(rng), y(rng), yaw(rng));
        const bool exact = !checker.checker().inCollision(p);
        ASSERT_EQ(checker.isValidPose(p), exact) << "pose " << p.x << " " << p.y << " " << p.yaw;
        free += exact ? 1 : 0;
        if (checker.freeRadius(p) > 0.0)
        {
            ASSERT_TRUE(exact);
        }
    }
    EXPECT_GT(free, 500);  // both verdicts occur
    EXPECT_LT(free, 4500);
}
