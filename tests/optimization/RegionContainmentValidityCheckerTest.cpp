// RegionContainmentValidityChecker: the whole footprint inside one region, straddling two overlapping regions
// (invalid unless inside one of them), exact clearance values, region swaps while other threads check.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/optimization/RegionContainmentValidityChecker.h"

using namespace ompl_frtree;
using Eigen::Vector2d;
namespace ob = ompl::base;

namespace
{
    const Footprint kRobot = Footprint::box(0.6, 0.4);

    ConvexPolygon box(double x0, double y0, double x1, double y1)
    {
        return ConvexPolygon::fromBox(Box2(Vector2d(x0, y0), Vector2d(x1, y1)));
    }

    struct Fixture
    {
        ob::SpaceInformationPtr si;
        ob::State *state;

        Fixture()
        {
            auto space = std::make_shared<ob::SE2StateSpace>();
            ob::RealVectorBounds bounds(2);
            bounds.setLow(-10);
            bounds.setHigh(10);
            space->setBounds(bounds);
            si = std::make_shared<ob::SpaceInformation>(space);
            state = si->allocState();
        }
        ~Fixture() { si->freeState(state); }
        const ob::State *at(double x, double y, double yaw)
        {
            poseToState(Pose2(x, y, yaw), state);
            return state;
        }
    };
}  // namespace

TEST(RegionContainmentValidityChecker, InsideOneRegion)
{
    Fixture f;
    RegionContainmentValidityChecker checker(f.si, kRobot, {box(0, 0, 2, 2)});
    EXPECT_EQ(checker.getSpecs().clearanceComputationType, ob::StateValidityCheckerSpecs::EXACT);
    // Centred, facing +x: the front and back are 1 - 0.3 from the walls, the sides 1 - 0.2.
    EXPECT_TRUE(checker.isValid(f.at(1, 1, 0)));
    EXPECT_NEAR(checker.clearance(f.at(1, 1, 0)), 0.7, 1e-12);
    // Turned by 90 degrees nothing changes in a square; at 45 degrees a corner reaches (0.3 + 0.2) / sqrt(2).
    EXPECT_NEAR(checker.clearance(f.at(1, 1, M_PI / 2)), 0.7, 1e-12);
    EXPECT_NEAR(checker.clearance(f.at(1, 1, M_PI / 4)), 1.0 - 0.5 / std::sqrt(2.0), 1e-12);
    // Touching the wall counts as inside; 1 mm further does not.
    EXPECT_TRUE(checker.isValid(f.at(1.7, 1, 0)));
    EXPECT_NEAR(checker.clearance(f.at(1.7, 1, 0)), 0.0, 1e-12);
    double dist = 0.0;
    EXPECT_FALSE(checker.isValid(f.at(1.701, 1, 0), dist));
    EXPECT_NEAR(dist, -0.001, 1e-12);
    // The centre inside but a corner out: invalid.
    EXPECT_FALSE(checker.isValid(f.at(1.8, 1, 0)));
}

TEST(RegionContainmentValidityChecker, StraddlingTwoRegionsIsInvalid)
{
    Fixture f;
    // An L of two overlapping boxes: their union contains the footprint at the corner at 45 degrees, but
    // neither box does.
    const std::vector<ConvexPolygon> regions{box(0, 0, 2, 0.6), box(1.4, 0, 2, 2)};
    RegionContainmentValidityChecker checker(f.si, kRobot, regions);
    const Pose2 straddling(1.55, 0.55, M_PI / 4);
    const Footprint &robot = kRobot;
    for (const Vector2d &v : robot.verticesAt(straddling))
        EXPECT_TRUE(regions[0].contains(v) || regions[1].contains(v));
    EXPECT_FALSE(checker.isValid(f.at(straddling.x, straddling.y, straddling.yaw)));
    EXPECT_LT(checker.clearance(straddling), 0.0);
    EXPECT_NEAR(checker.clearance(straddling),
                std::max(regions[0].footprintSlack(kRobot, straddling), regions[1].footprintSlack(kRobot, straddling)),
                1e-12);
    // Inside the first box only, and inside the second only: the best slack over the regions.
    EXPECT_TRUE(checker.isValid(f.at(0.5, 0.3, 0)));
    EXPECT_NEAR(checker.clearance(f.at(0.5, 0.3, 0)), 0.1, 1e-12);
    EXPECT_TRUE(checker.isValid(f.at(1.7, 1.5, M_PI / 2)));
    EXPECT_NEAR(checker.clearance(f.at(1.7, 1.5, M_PI / 2)), 0.1, 1e-12);
    // At the far end of the first arm: inside the first box (slack 0.1 to x = 2 and to y = 0), not inside the
    // second (the rear sticks out 0.1 past x = 1.4).
    EXPECT_NEAR(checker.clearance(f.at(1.6, 0.3, 0)), 0.1, 1e-12);
}

TEST(RegionContainmentValidityChecker, NoRegionsAndNonSE2Spaces)
{
    Fixture f;
    RegionContainmentValidityChecker checker(f.si, kRobot);
    EXPECT_FALSE(checker.isValid(f.at(0, 0, 0)));
    EXPECT_EQ(checker.clearance(f.at(0, 0, 0)), -std::numeric_limits<double>::infinity());
    auto plane = std::make_shared<ob::RealVectorStateSpace>(2);
    plane->setBounds(-1, 1);
    EXPECT_THROW(RegionContainmentValidityChecker(std::make_shared<ob::SpaceInformation>(plane), kRobot),
                 std::invalid_argument);
}

TEST(RegionContainmentValidityChecker, RegionSwapsWhileOtherThreadsCheck)
{
    Fixture f;
    RegionContainmentValidityChecker checker(f.si, kRobot, {box(0, 0, 2, 2)});
    // Two region sets that disagree: with the first the pose is valid with clearance 0.7, with the second invalid
    // with clearance -0.3 (the robot's rear at x = 0.7 is 0.3 short of the box starting at x = 1).
    const std::vector<ConvexPolygon> inside{box(0, 0, 2, 2)}, outside{box(1.0, 0, 5, 2)};
    std::atomic<bool> stop{false};
    std::atomic<int> bad{0};
    std::vector<std::thread> readers;
    for (int t = 0; t < 2; ++t)
        readers.emplace_back(
            [&]
            {
                auto space = f.si->getStateSpace();
                ob::State *s = f.si->allocState();
                poseToState(Pose2(1, 1, 0), s);
                while (!stop)
                {
                    const double c = checker.clearance(s);
                    if (std::abs(c - 0.7) > 1e-12 && std::abs(c + 0.3) > 1e-12)
                        ++bad;
                }
                f.si->freeState(s);
            });
    for (int i = 0; i < 2000; ++i)
        checker.setRegions(i % 2 == 0 ? outside : inside);
    stop = true;
    for (std::thread &t : readers)
        t.join();
    EXPECT_EQ(bad.load(), 0);
    EXPECT_EQ(checker.regions()->size(), 1u);
}
