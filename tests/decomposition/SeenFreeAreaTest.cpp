// SeenFreeArea: what the scans of a navigation saw free, with the places the robot stood on, inside the bounds:
// nothing behind a limited field of view, beyond a hit or past the bounds counts, and a footprint counts only whole.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "../support/ExceptionMessage.h"
#include "ompl_frtree/decomposition/SeenFreeArea.h"

using namespace ompl_frtree;
using Eigen::Vector2d;
using ompl_frtree::testing::messageOf;

namespace
{
    const Box2 kBounds(Vector2d(-10, -10), Vector2d(10, 10));

    /** \brief A 90 degree scan from \e pose, 91 beams, every beam without a return except those listed in
        \e hits (beam index -> range). */
    Scan quarterScan(const Pose2 &pose, const std::vector<std::pair<std::size_t, double>> &hits = {})
    {
        Scan scan;
        scan.pose = pose;
        scan.maxRange = 5.0;
        for (int i = 0; i <= 90; ++i)
        {
            scan.angles.push_back((i - 45) * M_PI / 180.0);
            scan.ranges.push_back(INFINITY);
        }
        for (const auto &h : hits)
            scan.ranges[h.first] = h.second;
        return scan;
    }
}  // namespace

TEST(SeenFreeArea, HoldsWhatAScanSawAndNothingBehindIt)
{
    SeenFreeArea area(kBounds);
    const ConvexPolygon place = ConvexPolygon::fromBox(Box2(Vector2d(-0.3, -0.2), Vector2d(0.3, 0.2)));
    area.add(quarterScan(Pose2(0, 0, 0)), place);
    EXPECT_TRUE(area.contains({2.0, 0.0}));    // ahead, in view
    EXPECT_TRUE(area.contains({3.0, 2.5}));    // 40 degrees left: in view
    EXPECT_FALSE(area.contains({2.0, 2.5}));   // 51 degrees left: outside the field of view
    EXPECT_FALSE(area.contains({-1.0, 0.0}));  // behind the sensor
    EXPECT_FALSE(area.contains({5.5, 0.0}));   // beyond the range
    EXPECT_TRUE(area.contains({-0.25, 0.1}));  // behind, but where the robot stands
}

TEST(SeenFreeArea, NothingBeyondAHitIsSeen)
{
    SeenFreeArea area(kBounds);
    area.add(quarterScan(Pose2(0, 0, 0), {{44, 2.0}, {45, 2.0}, {46, 2.0}}), ConvexPolygon());
    EXPECT_TRUE(area.contains({1.9, 0.0}));
    EXPECT_FALSE(area.contains({2.0, 0.0}));  // on the obstacle's surface, within the margin
    EXPECT_FALSE(area.contains({2.5, 0.0}));  // in its shadow
    EXPECT_TRUE(area.contains({2.5, 0.3}));   // beside it (7 degrees off, beams without a return)
}

TEST(SeenFreeArea, ScansTogetherCoverWhatNoneCoversAlone)
{
    // One scan looks along +x, one along +y, both from the origin: a point ahead of the second is seen once it
    // is added; one behind both never is.
    SeenFreeArea area(kBounds);
    area.add(quarterScan(Pose2(0, 0, 0)), ConvexPolygon());
    EXPECT_FALSE(area.contains({0.0, 2.0}));
    area.add(quarterScan(Pose2(0, 0, M_PI / 2)), ConvexPolygon());
    EXPECT_TRUE(area.contains({0.0, 2.0}));
    EXPECT_TRUE(area.contains({2.0, 0.0}));
    EXPECT_FALSE(area.contains({-1.5, -1.5}));
    EXPECT_EQ(area.size(), 2u);
    area.clear();
    EXPECT_FALSE(area.contains({2.0, 0.0}));
}

TEST(SeenFreeArea, AFootprintCountsOnlyWhole)
{
    // A 0.6 x 0.4 m box 2 m ahead is seen free; turned across the field of view's edge it is not, nor past the
    // world's bounds although the scan saw no obstacle there.
    SeenFreeArea area(Box2(Vector2d(-10, -10), Vector2d(2.2, 10)));
    area.add(quarterScan(Pose2(0, 0, 0)), ConvexPolygon());
    const Footprint robot = Footprint::box(0.6, 0.4);
    EXPECT_TRUE(area.containsFootprint(robot, Pose2(1.5, 0.0, 0.0)));
    EXPECT_TRUE(area.containsFootprint(robot, Pose2(1.5, 0.8, 0.0)));
    EXPECT_FALSE(area.containsFootprint(robot, Pose2(1.5, 1.4, 0.0)));  // its left corners are outside the view
    EXPECT_FALSE(area.containsFootprint(robot, Pose2(2.0, 0.0, 0.0)));  // its front edge is past the bounds
    EXPECT_TRUE(area.contains({2.1, 0.0}));
}

TEST(SeenFreeArea, APlaceWithoutAScanIsFreeAndNothingAroundIt)
{
    // addPlace: what a planner assumes free about the start. A box turning on the spot sweeps its corners out of
    // its own footprint: only the place grown by the corners' reach holds the turn.
    const Footprint robot = Footprint::box(0.6, 0.4);
    const Pose2 start(0.0, 0.0, M_PI);  // facing away from the scan's view
    std::vector<Pose2> turn;
    for (int k = 0; k <= 10; ++k)
        turn.emplace_back(0.0, 0.0, M_PI - 0.05 * k);
    SeenFreeArea exact(kBounds), grown(kBounds);
    exact.addPlace(robot.polygonAt(start));
    grown.addPlace(robot.polygonAt(start).inflated(0.03));
    EXPECT_EQ(exact.size(), 1u);
    EXPECT_TRUE(exact.containsFootprint(robot, start));
    EXPECT_FALSE(exact.contains({0.31, 0.0}));  // 1 cm past its front edge: no scan saw it
    EXPECT_EQ(exact.firstPoseOutside(robot, turn), 1u);
    EXPECT_EQ(grown.firstPoseOutside(robot, turn), 3u);     // at 0.15 rad a corner is 4.3 cm beyond a side
    EXPECT_EQ(grown.firstPoseOutside(robot, {start}), 1u);  // the one pose is inside: the size
    EXPECT_EQ(exact.firstPoseOutside(robot, {}), 0u);
}

TEST(SeenFreeArea, BadArgumentsAreRefused)
{
    EXPECT_EQ(messageOf([] { SeenFreeArea{Box2()}; }), "SeenFreeArea: the bounds are empty or not finite");
    EXPECT_EQ(messageOf([] { SeenFreeArea(kBounds, 0.0); }),
              "SeenFreeArea: margin must be positive and finite (got 0)");
    EXPECT_EQ(messageOf([] { SeenFreeArea(kBounds, 0.01, -1.0); }),
              "SeenFreeArea: sampleSpacing must be positive and finite (got -1)");
}
