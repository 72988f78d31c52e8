// RegionGraph: the seen free regions joined at hand-overs that hold the footprint, and routes through them.
#include <gtest/gtest.h>

#include "ompl_frtree/tree/RegionGraph.h"

using namespace ompl_frtree;

namespace
{
    const Footprint kRobot = Footprint::box(0.6, 0.4);

    ConvexPolygon box(double x0, double y0, double x1, double y1)
    {
        return ConvexPolygon::fromBox(Box2(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1)));
    }
}  // namespace

TEST(RegionGraph, JoinsRegionsOnlyWhereTheFootprintFitsTheirIntersection)
{
    RegionGraph graph(kRobot, 0.005);
    const RegionId a = graph.add(box(0, 0, 3, 1), 0);
    const RegionId b = graph.add(box(2, 0, 5, 1), 1);      // overlap 1 x 1: the 0.6 x 0.4 box fits
    const RegionId c = graph.add(box(4.8, 0, 8, 1), 2);    // overlap 0.2 x 1: too thin for a 0.4 m wide robot
    const RegionId d = graph.add(box(10, 0, 12, 1), 3);    // meets nothing
    EXPECT_EQ(graph.edgeCount(), 1u);
    EXPECT_EQ(graph.add(ConvexPolygon(), 4), RegionGraph::NO_REGION);
    EXPECT_EQ(graph.owner(c), 2u);

    graph.search(Pose2(0.5, 0.5, 0.0), 0.0);
    EXPECT_EQ(graph.distanceTo(a, {0.5, 0.5}), 0.0);
    EXPECT_TRUE(std::isfinite(graph.distanceTo(b, {4.5, 0.5})));
    EXPECT_TRUE(std::isinf(graph.distanceTo(c, {6.0, 0.5})));
    EXPECT_TRUE(std::isinf(graph.distanceTo(d, {11.0, 0.5})));
    EXPECT_FALSE(graph.routeTo(c).found());
}

TEST(RegionGraph, RoutesAcrossBranchesByTheShortestWay)
{
    // Two corridors from the start region to the target: a long way round (up, along, down) and a short way
    // through a region that a different tree branch added later. The route takes the short way.
    RegionGraph graph(kRobot, 0.005);
    const RegionId start = graph.add(box(0, 0, 2, 2), 0);
    graph.add(box(0, 1, 2, 9), 1);   // up
    graph.add(box(0, 8, 12, 10), 1); // along the top
    graph.add(box(10, 1, 12, 9), 1); // down
    const RegionId target = graph.add(box(10, 0, 12, 2), 1);
    const RegionId shortcut = graph.add(box(1, 0, 11, 2), 2);
    graph.search(Pose2(1.0, 1.0, 0.0), 0.0);
    const RegionRoute route = graph.routeTo(target);
    ASSERT_TRUE(route.found());
    EXPECT_EQ(route.regions.front(), start);
    EXPECT_EQ(route.regions.back(), target);
    EXPECT_NE(std::find(route.regions.begin(), route.regions.end(), shortcut), route.regions.end());
    EXPECT_LT(graph.distanceTo(target, {11.0, 1.0}), 11.0);
    // Consecutive regions of the route meet in a hand-over, and its points lie in both.
    for (std::size_t k = 1; k < route.regions.size(); ++k)
    {
        const Eigen::Vector2d &p = route.points[k];
        EXPECT_TRUE(graph.region(route.regions[k - 1]).contains(p, 1e-9));
        EXPECT_TRUE(graph.region(route.regions[k]).contains(p, 1e-9));
    }
    EXPECT_NEAR(route.length, graph.distanceTo(target, route.points.back()), 1e-12);
}

TEST(RegionGraph, StartsOnlyFromRegionsThatHoldTheFootprint)
{
    RegionGraph graph(kRobot, 0.005);
    graph.add(box(0, 0, 0.5, 2), 0);  // holds the robot's centre but not its 0.6 m long body along x
    const RegionId wide = graph.add(box(0, 0, 3, 2), 1);
    graph.search(Pose2(0.25, 1.0, 0.0), -0.005);
    EXPECT_TRUE(std::isinf(graph.distanceTo(0, {0.25, 1.0})));
    EXPECT_TRUE(std::isinf(graph.distanceTo(wide, {1.0, 1.0})));  // the body sticks out of the box at x < 0
    graph.search(Pose2(1.0, 1.0, 0.0), -0.005);
    EXPECT_DOUBLE_EQ(graph.distanceTo(wide, {2.0, 1.0}), 1.0);
}
