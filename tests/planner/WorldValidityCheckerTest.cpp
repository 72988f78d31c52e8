// WorldValidityChecker and FootprintMotionValidator: the known-map checks of the baselines, against geometry
// worked out by hand.
#include <gtest/gtest.h>

#include <random>
#include <thread>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "ompl_frtree/planner/FootprintMotionValidator.h"
#include "ompl_frtree/planner/ObstacleClearance.h"
#include "ompl_frtree/optimization/StatePose.h"
#include "ompl_frtree/planner/WorldValidityChecker.h"

namespace ob = ompl::base;
using namespace ompl_frtree;

namespace
{
    // A 6 m x 4 m world with one box obstacle x in [3, 4], y in [1, 3] and a thin post at (1, 2), radius 0.01.
    struct KnownMap
    {
        KnownMap()
        {
            World w(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 4)));
            w.addObstacle(BoxObstacle{{3.5, 2.0}, {1.0, 2.0}, 0.0});
            w.addObstacle(CircleObstacle{{1.0, 2.0}, 0.01});
            world = std::make_shared<const World>(w);
            si = std::make_shared<ob::SpaceInformation>(makeSE2StateSpace(world->bounds()));
            checker = std::make_shared<WorldValidityChecker>(si, world, Footprint::box(0.6, 0.4));
            si->setStateValidityChecker(checker);
            si->setMotionValidator(std::make_shared<FootprintMotionValidator>(si, Footprint::box(0.6, 0.4), 0.005));
            si->setup();
        }

        bool valid(const Pose2 &p) const
        {
            ob::State *s = si->allocState();
            poseToState(p, s);
            const bool v = si->isValid(s);
            si->freeState(s);
            return v;
        }

        bool motion(const Pose2 &a, const Pose2 &b, double *lastT = nullptr) const
        {
            ob::State *s1 = si->allocState(), *s2 = si->allocState(), *last = si->allocState();
            poseToState(a, s1);
            poseToState(b, s2);
            std::pair<ob::State *, double> lv(last, -1.0);
            const bool ok = si->getMotionValidator()->checkMotion(s1, s2, lv);
            if (!ok && lastT != nullptr)
            {
                *lastT = lv.second;
                EXPECT_TRUE(si->isValid(last)) << "the last valid state of a rejected motion must be valid";
            }
            si->freeState(s1);
            si->freeState(s2);
            si->freeState(last);
            return ok;
        }

        std::shared_ptr<const World> world;
        ob::SpaceInformationPtr si;
        std::shared_ptr<WorldValidityChecker> checker;
    };
}  // namespace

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

TEST(ObstacleClearance, DistancesToCirclesBoxesAndWalls)
{
    World w(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10)));
    w.addObstacle(CircleObstacle{{2.0, 2.0}, 0.5});
    w.addObstacle(BoxObstacle{{7.0, 7.0}, {2.0, 1.0}, 0.0});  // x in [6, 8], y in [6.5, 7.5]
    const ObstacleClearance c(w);
    EXPECT_NEAR(c.at({3.5, 2.0}), 1.0, 1e-12);  // circle
    EXPECT_NEAR(c.at({7.0, 8.5}), 1.0, 1e-12);  // box face
    EXPECT_NEAR(c.at({8.3, 7.9}), 0.5, 1e-12);  // box corner (8, 7.5)
    EXPECT_NEAR(c.at({9.5, 5.0}), 0.5, 1e-12);  // wall
    EXPECT_DOUBLE_EQ(c.at({7.0, 7.0}), 0.0);    // inside the box
    EXPECT_DOUBLE_EQ(c.at({-1.0, 5.0}), 0.0);   // outside the bounds
    EXPECT_TRUE(c.enabled());
    EXPECT_NEAR(ObstacleClearance::inscribedRadius(Footprint::box(0.6, 0.4)), 0.2, 1e-12);
}
