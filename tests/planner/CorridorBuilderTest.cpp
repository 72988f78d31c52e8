// CorridorBuilder: the corridor of free regions from a tree path, bridges at hand-overs too tight for the
// footprint, and the windows one optimization is given.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "ompl_frtree/planner/CorridorBuilder.h"

using namespace ompl_frtree;

namespace
{
    const Footprint kRobot = Footprint::box(0.6, 0.4);
    constexpr double kMargin = 0.005;

    ConvexPolygon box(double x0, double y0, double x1, double y1)
    {
        return ConvexPolygon::fromBox(Box2(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1)));
    }

    RegionSequence sequence(const ConvexPolygon &qa, const ConvexPolygon &qb, const ConvexPolygon &qc)
    {
        RegionSequence s;
        s.regions = {qa, qb, qc};
        s.replanPoint = qb.centroid();
        return s;
    }

    CorridorBuilder builder(CorridorParams params = CorridorParams())
    {
        DecompositionParams decomposition;
        decomposition.margin = 0.02;
        return CorridorBuilder(kRobot, kMargin, decomposition, params);
    }

    // A view from the robot at the start of a straight hall 1 m wide along x (walls at y = -0.05 and 1.05),
    // everything in it seen free.
    struct Hall
    {
        std::vector<Eigen::Vector2d> boundary;
        CorridorView view;

        Hall()
        {
            for (double x = -1.0; x <= 7.0; x += 0.03)
            {
                boundary.emplace_back(x, -0.05);
                boundary.emplace_back(x, 1.05);
            }
            view.pose = Pose2(0.5, 0.5, 0.0);
            view.boundary = &boundary;
            view.seenFree = [](const Eigen::Vector2d &, const Eigen::Vector2d &) { return true; };
        }
    };

    void expectPassable(const CorridorBuilder &b, const std::vector<CorridorRegion> &corridor, const CorridorView &view)
    {
        for (std::size_t j = 0; j + 1 < corridor.size(); ++j)
        {
            EXPECT_TRUE(corridor[j].region.overlaps(corridor[j + 1].region)) << "hand-over " << j;
            EXPECT_GE(b.handOverSlack(corridor[j].region, corridor[j + 1].region, view), kMargin) << "hand-over " << j;
        }
    }

    // A bridge from a to c exists, both its hand-overs hold the footprint, and it was grown only against what was
    // seen: it stays between the walls.
    void expectBridged(const CorridorBuilder &b, const ConvexPolygon &a, const ConvexPolygon &c, const Hall &hall)
    {
        const std::optional<ConvexPolygon> strip = b.bridge(a, c, hall.view);
        ASSERT_TRUE(strip.has_value());
        EXPECT_GE(b.handOverSlack(a, *strip, hall.view), kMargin);
        EXPECT_GE(b.handOverSlack(*strip, c, hall.view), kMargin);
        for (const Eigen::Vector2d &p : hall.boundary)
            EXPECT_LE(strip->slack(p), 1e-9);
    }
}  // namespace

TEST(CorridorBuilder, BuildsOverlappingCorridorsAlongTheTreeBothWays)
{
    // Root -> 1 -> 2 along the hall: each node's passage (its Q_A, Q_B) grows from its parent's anchor.
    FreeRegionTree tree(Eigen::Vector2d(0.5, 0.5));
    const RegionSequence s1 = sequence(box(1.5, 0, 3.5, 1), box(3, 0, 5, 1), box(4.5, 0, 6, 1));
    const NodeId n1 = tree.addChild(tree.root(), InterestingDirection(), s1);
    const RegionSequence s2 = sequence(box(6, 0, 8, 1), box(7.5, 0, 9.5, 1), box(9, 0, 11, 1));
    const NodeId n2 = tree.addChild(n1, InterestingDirection(), s2);
    const std::vector<ConvexPolygon> anchors{box(0, 0, 2, 1), box(4.5, 0, 6.5, 1), ConvexPolygon()};
    const std::vector<std::vector<ConvexPolygon>> passages{
        {}, {s1.regions[0], s1.regions[1]}, {s2.regions[0], s2.regions[1]}};
    const CorridorBuilder b = builder();
    const Hall hall;

    // Down from the root: the robot's region is behind the root's anchor, which holds it too, so it is dropped.
    const std::vector<CorridorRegion> down =
        b.buildCorridor(tree, tree.path(tree.root(), n2), anchors, passages, box(0, 0, 1, 1), hall.view.pose);
    ASSERT_EQ(down.size(), 6u);
    EXPECT_EQ(down.front().node, tree.root());
    EXPECT_EQ(down.back().node, n2);
    EXPECT_EQ(down.back().region.vertices(), s2.regions[1].vertices());
    expectPassable(b, down, hall.view);

    // Back up from node 2, standing in its Q_B: the same regions reversed.
    const Pose2 atEnd(8.5, 0.5, M_PI);
    const std::vector<CorridorRegion> up =
        b.buildCorridor(tree, tree.path(n2, tree.root()), anchors, passages, s2.regions[1], atEnd);
    ASSERT_EQ(up.size(), 6u);
    for (std::size_t j = 0; j < up.size(); ++j)
        EXPECT_EQ(up[j].region.vertices(), down[down.size() - 1 - j].region.vertices()) << j;
    expectPassable(b, up, hall.view);
}

TEST(CorridorBuilder, StartsFromTheLastRegionHoldingTheRobot)
{
    const CorridorBuilder b = builder();
    std::vector<CorridorRegion> corridor{{box(0, 0, 2, 1), 0}, {box(1, 0, 3, 1), 1}, {box(2.5, 0, 4, 1), 2}};
    b.startFromRobot(corridor, Pose2(1.5, 0.5, 0.0));
    ASSERT_EQ(corridor.size(), 2u);
    EXPECT_EQ(corridor.front().node, 1u);
}

TEST(CorridorBuilder, BridgesAHandOverTooThinForTheFootprint)
{
    // Two regions of the hall meeting in a 0.2 m sliver: the 0.4 m wide robot fits there at no heading.
    const Hall hall;
    const CorridorBuilder b = builder();
    const ConvexPolygon a = box(0, 0, 2, 1);
    const ConvexPolygon c = box(1.8, 0, 4, 1);
    ASSERT_LT(b.handOverSlack(a, c, hall.view), kMargin);

    expectBridged(b, a, c, hall);

    std::vector<CorridorRegion> corridor{{a, 0}, {c, 1}};
    ASSERT_TRUE(b.bridgeHandOvers(corridor, hall.view));
    ASSERT_EQ(corridor.size(), 3u);
    EXPECT_EQ(corridor[1].node, 0u);  // the bridge belongs to the region it leaves
    expectPassable(b, corridor, hall.view);
}

TEST(CorridorBuilder, ABridgeIsAlsoGrownThroughPointsAlongTheWayBetweenTheRegions)
{
    // The hall seen free only in the box x <= 2.34, 0.05 <= y <= 0.95 (convex: a segment lies in it when its ends
    // do): the regions meet in a 0.1 m sliver at x = 1.9-2.0, and every segment through it or through the middle
    // between the centroids reaches out of the box. The strip through the point a quarter of the way from a's
    // centroid (x = 1.74) is grown along the hall and holds both hand-overs.
    Hall hall;
    hall.view.seenFree = [](const Eigen::Vector2d &p, const Eigen::Vector2d &q)
    {
        auto seen = [](const Eigen::Vector2d &x) { return x.x() <= 2.34 && x.y() >= 0.05 && x.y() <= 0.95; };
        return seen(p) && seen(q);
    };
    const ConvexPolygon a = box(0, 0, 2, 1);
    const ConvexPolygon c = box(1.9, 0, 6, 1);
    ASSERT_FALSE(CorridorParams().bridgeAlongTheWay);  // the default: the meeting place and the middle alone
    EXPECT_FALSE(builder().bridge(a, c, hall.view).has_value());

    CorridorParams alongTheWay;
    alongTheWay.bridgeAlongTheWay = true;
    expectBridged(builder(alongTheWay), a, c, hall);
}

TEST(CorridorBuilder, AHandOverInATightGapIsTriedAlongItsEdges)
{
    // Two regions running through a gap meet in a 0.43 m wide strip turned 5 degrees, halfway between two of the 36
    // evenly spread headings: the 0.6 x 0.4 m robot fits it only within about 3 degrees of its axis (0.6 sin a +
    // 0.4 cos a across it), so only the headings along the strip's edges hold it, with 1.5 cm each side.
    const double turn = 5.0 * M_PI / 180.0;
    const Eigen::Vector2d along(std::cos(turn), std::sin(turn));
    const ConvexPolygon a = ConvexPolygon::fromOrientedBox(Eigen::Vector2d(2.0, 1.0) - 0.6 * along, {2.4, 0.43}, turn);
    const ConvexPolygon b = ConvexPolygon::fromOrientedBox(Eigen::Vector2d(2.0, 1.0) + 0.6 * along, {2.4, 0.43}, turn);
    CorridorView view;
    view.pose = Pose2(0.5, 0.9, 0.0);  // the robot's heading is no help
    EXPECT_NEAR(builder().handOverSlack(a, b, view), 0.015, 1e-9);
    CorridorParams evenOnly;
    evenOnly.placementAlongEdges = false;
    EXPECT_LT(builder(evenOnly).handOverSlack(a, b, view), 0.0);
    // A limited field of view always tries the edges.
    view.fullView = false;
    EXPECT_NEAR(builder(evenOnly).handOverSlack(a, b, view), 0.015, 1e-9);
}

TEST(CorridorBuilder, DoesNotBridgeWhereNothingWasSeenFree)
{
    Hall hall;
    hall.view.seenFree = [](const Eigen::Vector2d &, const Eigen::Vector2d &) { return false; };
    const CorridorBuilder b = builder();
    std::vector<CorridorRegion> corridor{{box(0, 0, 2, 1), 0}, {box(1.8, 0, 4, 1), 1}};
    EXPECT_FALSE(b.bridge(corridor[0].region, corridor[1].region, hall.view).has_value());
    std::size_t failedAt = 42;
    EXPECT_FALSE(b.bridgeHandOvers(corridor, hall.view, &failedAt));
    EXPECT_EQ(failedAt, 0u);
    // The first hand-over (1 x 1 m) holds the footprint, the second (0.2 m long) does not: it is the one named.
    std::vector<CorridorRegion> longer{{box(0, 0, 2, 1), 0}, {box(1, 0, 3, 1), 1}, {box(2.8, 0, 5, 1), 2}};
    EXPECT_FALSE(b.bridgeHandOvers(longer, hall.view, &failedAt));
    EXPECT_EQ(failedAt, 1u);
}

TEST(CorridorBuilder, WindowsAimAtHandOversThatHoldTheFootprint)
{
    // Eight regions 1 m apart, overlapping by 1 m: windows of at most maxWindowRegions regions.
    const Hall hall;
    CorridorParams params;
    params.maxWindowRegions = 3;
    const CorridorBuilder b = builder(params);
    std::vector<CorridorRegion> corridor;
    for (int k = 0; k < 8; ++k)
        corridor.push_back({box(k, 0, k + 2.0, 1), static_cast<NodeId>(k)});
    const Eigen::Vector2d target(8.5, 0.5);

    const std::vector<CorridorWindow> ladder = b.windowAttempts(corridor, 0, target, hall.view);
    ASSERT_EQ(ladder.size(), 3u);
    EXPECT_EQ(ladder[0].last, 2u);  // the whole window
    EXPECT_EQ(ladder[1].last, 1u);  // only into the next region, aiming at the hand-over after it
    EXPECT_EQ(ladder[2].last, 1u);  // just into the hand-over itself
    auto aimsInto = [&](std::size_t j, const Eigen::Vector2d &p)
    { return corridor[j].region.contains(p) && corridor[j + 1].region.contains(p); };
    EXPECT_TRUE(aimsInto(2, ladder[0].target));
    EXPECT_TRUE(aimsInto(1, ladder[1].target));
    EXPECT_TRUE(aimsInto(0, ladder[2].target));

    // The last window aims at the corridor's target.
    const std::vector<CorridorWindow> last = b.windowAttempts(corridor, 6, target, hall.view);
    EXPECT_EQ(last[0].last, 7u);
    EXPECT_EQ(last[0].target, target);

    const CorridorProblem problem =
        CorridorBuilder::windowProblem(corridor, 2, 4, ladder[0].target, hall.view.pose, Eigen::Vector3d(0.3, 0, 0));
    EXPECT_EQ(problem.corridor.size(), 3u);
    EXPECT_EQ(problem.corridor.front().vertices(), corridor[2].region.vertices());
    EXPECT_EQ(problem.startVelocity.x(), 0.3);
}

TEST(CorridorBuilder, ValidateRejectsABadFieldByName)
{
    CorridorParams params;
    EXPECT_NO_THROW(params.validate());
    params.bridgeShortAxis = -0.1;
    try
    {
        params.validate();
        FAIL() << "a negative bridgeShortAxis was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()), "CorridorParams: bridgeShortAxis must be positive and finite (got -0.1)");
    }
    params = CorridorParams();
    params.maxWindowRegions = 1;
    try
    {
        builder(params);
        FAIL() << "a window of one region was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()), "CorridorParams: maxWindowRegions must be at least 2 (got 1)");
    }
    params = CorridorParams();
    params.bridgeOrientations = 0;
    EXPECT_THROW(params.validate(), std::invalid_argument);
    params = CorridorParams();
    params.placementYaws = 0;
    EXPECT_THROW(params.validate(), std::invalid_argument);
}
