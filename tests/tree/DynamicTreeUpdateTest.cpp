#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <optional>
#include <set>

#include "../support/ExceptionMessage.h"
#include "TreeTestUtils.h"
#include "ompl_frtree/tree/DynamicTreeUpdate.h"
#include "ompl_frtree/tree/NarrowPassage.h"
#include "ompl_frtree/world/Lidar.h"

using namespace ompl_frtree;
using namespace ompl_frtree::test;

namespace
{
    const Eigen::Vector2d kOrigin(0.0, 0.0);

    // The paper's direction rules alone (DirectionParams' default also appends 36 sampled directions).
    DirectionParams paperDirections()
    {
        DirectionParams p;
        p.sampledDirections = 0;
        return p;
    }

    // Regions on either side of a thin wall along x = 0 with a gap |y| < gap / 2, as a decomposition against the
    // wall points would make them: Q_A tapers from 1.2 m wide at x = -3 to the gap's edges at x = 0 and reaches
    // 0.6 m beyond; Q_B is its mirror image; Q_C is a box further on. No wall point is inside any of them.
    RegionSequence wallGap(double gap)
    {
        const double slope = (0.6 - 0.5 * gap) / 3.0;  // the taper of Q_A's long sides
        const double tip = 0.5 * gap - 0.6 * slope;    // half-width of Q_A at x = 0.6
        RegionSequence s;
        s.regions[0] = ConvexPolygon::fromPoints({{-3.0, -0.6}, {0.6, -tip}, {0.6, tip}, {-3.0, 0.6}});
        s.regions[1] = ConvexPolygon::fromPoints({{3.0, -0.6}, {3.0, 0.6}, {-0.6, tip}, {-0.6, -tip}});
        s.regions[2] = ConvexPolygon::fromBox(Box2(Eigen::Vector2d(2.0, -0.6), Eigen::Vector2d(4.0, 0.6)));
        s.replanPoint = s.regions[1].centroid();
        return s;
    }

    RegionSequence boxes(const Box2 &a, const Box2 &b, const Box2 &c)
    {
        RegionSequence s;
        s.regions = {ConvexPolygon::fromBox(a), ConvexPolygon::fromBox(b), ConvexPolygon::fromBox(c)};
        s.replanPoint = s.regions[1].centroid();
        return s;
    }

    Box2 box(double x0, double y0, double x1, double y1)
    {
        return Box2(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1));
    }

    // The verdict for each child, in child order.
    std::vector<PruneReason> reasons(const PruneReport &report)
    {
        std::vector<PruneReason> r;
        for (const ChildVerdict &v : report.verdicts)
            r.push_back(v.reason);
        return r;
    }
}  // namespace

TEST(DynamicTreeUpdate, NarrowPassageWidthOfAWallGap)
{
    for (double gap : {0.35, 0.45, 0.5})
    {
        const RegionSequence s = wallGap(gap);
        const ConvexPolygon overlap = s.regions[0].intersection(s.regions[1]);
        // The boundaries of Q_A and Q_B cross exactly at the gap's edges (0, +-gap/2).
        EXPECT_NEAR(narrowPassageWidth(s.regions[0], s.regions[1], overlap, 1e-7), gap, 1e-9) << gap;
        // The wall points are outside both regions' interiors.
        for (double y : {0.5 * gap, -0.5 * gap, 0.5, -0.5})
            for (int k = 0; k < 3; ++k)
                EXPECT_FALSE(s.regions[k].containsStrictly(Eigen::Vector2d(0.0, y), 1e-9)) << gap << " " << y;
    }
}

TEST(DynamicTreeUpdate, WallGapPrunedOnlyWhenNarrowerThanTheFootprint)
{
    const Footprint robot = paperBox();
    ASSERT_NEAR(robot.minimumWidth(), 0.4, 1e-12);
    const DynamicTreeUpdate update(robot);
    for (const auto &[gap, expected] : {std::pair<double, PruneReason>{0.35, PruneReason::NarrowPassage},
                                        {0.45, PruneReason::None},
                                        {0.50, PruneReason::None}})
    {
        FreeRegionTree tree(Eigen::Vector2d(-3.5, 0.0));
        update.addChildren(tree, tree.root(), {{direction(0.0, 6.0), wallGap(gap)}});
        const PruneReport report = update.prune(tree, tree.root(), std::nullopt);
        ASSERT_EQ(report.verdicts.size(), 1u);
        EXPECT_EQ(report.verdicts[0].reason, expected) << gap;
        EXPECT_EQ(report.nodeDead, expected != PruneReason::None) << gap;
        EXPECT_EQ(tree.node(1).status, expected == PruneReason::None ? NodeStatus::Open : NodeStatus::Pruned);
    }
    // 0.45 m passes straight (the 0.4 m side across the gap), never sideways (0.6 m): across the gap the box
    // with yaw 0 spans 0.4 m, with yaw pi/2 it spans 0.6 m.
    const auto across = [&](double yaw) { return robot.polygonAt(Pose2(0.0, 0.0, yaw)).boundingBox().sizes().y(); };
    EXPECT_LT(across(0.0), 0.45);
    EXPECT_GT(across(M_PI / 2.0), 0.45);
}

TEST(DynamicTreeUpdate, NarrowPassageBetweenBoxesAndFromQBToQC)
{
    // A 1 m wide corridor: the separating segment is the corridor's cross-section.
    const ConvexPolygon a = ConvexPolygon::fromBox(box(0.0, 0.0, 2.0, 1.0));
    const ConvexPolygon b = ConvexPolygon::fromBox(box(1.0, 0.0, 3.0, 1.0));
    EXPECT_NEAR(narrowPassageWidth(a, b, a.intersection(b), 1e-7), 1.0, 1e-9);
    // One region inside the other: no constriction.
    const ConvexPolygon big = ConvexPolygon::fromBox(box(0.0, 0.0, 4.0, 2.0));
    const ConvexPolygon small = ConvexPolygon::fromBox(box(1.0, 0.5, 2.0, 1.5));
    EXPECT_EQ(narrowPassageWidth(big, small, big.intersection(small), 1e-7), std::numeric_limits<double>::infinity());
    // Disjoint regions: no passage at all.
    const ConvexPolygon far = ConvexPolygon::fromBox(box(5.0, 0.0, 6.0, 1.0));
    EXPECT_EQ(narrowPassageWidth(a, far, a.intersection(far), 1e-7), 0.0);

    // Q_A -> Q_B wide, Q_B -> Q_C through a 0.35 m slot: the second passage prunes the child. (The slot is long
    // enough that its area passes the area test.)
    const DynamicTreeUpdate update(paperBox());
    FreeRegionTree tree(Eigen::Vector2d(0.2, 0.5));
    const RegionSequence slot = boxes(box(0.0, -0.5, 2.0, 1.5), box(1.0, -0.5, 3.0, 1.5), box(2.0, 0.3, 5.0, 0.65));
    const RegionSequence open = boxes(box(0.0, -0.5, 2.0, 1.5), box(1.0, -0.5, 3.0, 1.5), box(2.0, 0.0, 5.0, 1.0));
    update.addChildren(tree, tree.root(), {{direction(0.0, 5.0), slot}});
    update.addChildren(tree, tree.root(), {{direction(1.5, 5.0), open}});
    const PruneReport report = update.prune(tree, tree.root(), std::nullopt);
    EXPECT_EQ(reasons(report), (std::vector<PruneReason>{PruneReason::NarrowPassage, PruneReason::None}));
}

TEST(DynamicTreeUpdate, AreaPruning)
{
    const DynamicTreeUpdate update(paperBox());
    FreeRegionTree tree(Eigen::Vector2d(0.2, 0.0));
    // Q_C of 0.5 x 0.45 = 0.225 m^2 < 0.24 m^2 (the box robot's area).
    const RegionSequence smallQC = boxes(box(0.0, -1, 2, 1), box(1, -1, 3, 1), box(2.5, -0.25, 3.0, 0.2));
    // Q_A ∩ Q_B of 0.1 x 2 = 0.2 m^2.
    const RegionSequence thinOverlap = boxes(box(0.0, -1, 2, 1), box(1.9, -1, 3, 1), box(2.5, -1, 4, 1));
    const RegionSequence fine = boxes(box(0.0, -1, 2, 1), box(1, -1, 3, 1), box(2.5, -1, 4, 1));
    update.addChildren(
        tree, tree.root(),
        {{direction(0.0, 3.0), smallQC}, {direction(1.0, 3.0), thinOverlap}, {direction(2.0, 3.0), fine}});
    const PruneReport report = update.prune(tree, tree.root(), std::nullopt);
    EXPECT_EQ(reasons(report), (std::vector<PruneReason>{PruneReason::Area, PruneReason::Area, PruneReason::None}));
    EXPECT_EQ(report.kept(), std::vector<NodeId>{3});
    // A safety factor raises the bar: a 0.6 x 0.65 m Q_C (0.39 m^2) passes with 1x the footprint's area and fails
    // with 2x.
    const RegionSequence smallish = boxes(box(0, -1, 2, 1), box(1, -1, 3, 1), box(2.4, -0.3, 3.0, 0.35));
    for (double factor : {1.0, 2.0})
    {
        TreeParams params;
        params.areaSafetyFactor = factor;
        const DynamicTreeUpdate scaled(paperBox(), params);
        FreeRegionTree other(Eigen::Vector2d(0.2, 0.0));
        scaled.addChildren(other, other.root(), {{direction(0.0, 3.0), smallish}});
        EXPECT_EQ(reasons(scaled.prune(other, other.root(), std::nullopt)),
                  std::vector<PruneReason>{factor > 1.0 ? PruneReason::Area : PruneReason::None});
    }
}

TEST(DynamicTreeUpdate, QBAndQCNeedNotHoldTheRobotUnlessAsked)
{
    // Q_B ∩ Q_C of 0.1 x 2 m: too small for the robot, but the passage from Q_B into Q_C is 2 m wide.
    const RegionSequence shortOverlap = boxes(box(0, -1, 2, 1), box(1, -1, 3, 1), box(2.9, -1, 5, 1));
    for (bool literal : {false, true})
    {
        TreeParams params;
        params.pruneByFurthestIntersection = literal;
        const DynamicTreeUpdate update(paperBox(), params);
        FreeRegionTree tree(Eigen::Vector2d(0.2, 0.0));
        update.addChildren(tree, tree.root(), {{direction(0.0, 5.0), shortOverlap}});
        EXPECT_EQ(reasons(update.prune(tree, tree.root(), std::nullopt)),
                  std::vector<PruneReason>{literal ? PruneReason::Area : PruneReason::None});
    }
}

TEST(DynamicTreeUpdate, OnlyTheDriveLeavesTheHandOverToTheTraversabilityCheck)
{
    // Q_A ∩ Q_B is 0.1 x 2 m (0.2 m^2, less than the 0.24 m^2 footprint) and Q_C 0.3 x 0.3 m: the paper's tests
    // prune the child for area. Testing only the drive, Q_A and Q_B have room and the hand-over is the
    // traversability check's: kept where it bridges, pruned as a hand-over where it does not; without a check,
    // every test applies. Q_A narrower than the robot fails either way.
    const RegionSequence tight = boxes(box(0, -1, 1.5, 1), box(1.4, -1, 3, 1), box(2.8, -0.15, 3.1, 0.15));
    const RegionSequence thinQA = boxes(box(0, -0.15, 2.5, 0.15), box(1.0, -1, 3, 1), box(2.5, -1, 4, 1));
    ASSERT_NEAR(tight.regions[0].intersection(tight.regions[1]).area(), 0.2, 1e-9);
    struct Case
    {
        bool onlyTheDrive;
        std::optional<bool> bridges;  // the traversability check's answer (none: no check)
        std::vector<PruneReason> expected;
    };
    const std::vector<Case> cases{{false, true, {PruneReason::Area, PruneReason::RegionWidth}},
                                  {true, true, {PruneReason::None, PruneReason::RegionWidth}},
                                  {true, false, {PruneReason::HandOver, PruneReason::RegionWidth}},
                                  {true, std::nullopt, {PruneReason::Area, PruneReason::RegionWidth}}};
    for (const Case &c : cases)
    {
        TreeParams params;
        params.onlyTheDrive = c.onlyTheDrive;
        DynamicTreeUpdate update(paperBox(), params);
        if (c.bridges)
            update.setTraversabilityCheck([&c](const FreeRegionTree &, NodeId) { return *c.bridges; });
        FreeRegionTree tree(Eigen::Vector2d(0.2, 0.0));
        update.addChildren(tree, tree.root(), {{direction(0.0, 3.0), tight}, {direction(1.5, 3.0), thinQA}});
        EXPECT_EQ(reasons(update.prune(tree, tree.root(), std::nullopt)), c.expected)
            << "onlyTheDrive " << c.onlyTheDrive << ", check "
            << (c.bridges ? (*c.bridges ? "bridges" : "fails") : "none");
    }
}

TEST(DynamicTreeUpdate, RegionWidthPruningOfASliver)
{
    // Q_A ∩ Q_B is 0.15 m long and 2 m across: area 0.3 m^2 and a 2 m separating segment pass, but no
    // posture of a 0.4 m wide robot fits in it, so it cannot pass from Q_A to Q_B.
    const RegionSequence sliver = boxes(box(0.0, -1, 1.5, 1), box(1.35, -1, 3, 1), box(2.5, -1, 4, 1));
    ASSERT_NEAR(sliver.regions[0].intersection(sliver.regions[1]).area(), 0.3, 1e-9);
    EXPECT_NEAR(sliver.regions[0].intersection(sliver.regions[1]).minimumWidth(), 0.15, 1e-9);
    for (bool check : {true, false})
    {
        TreeParams params;
        params.pruneByRegionWidth = check;
        const DynamicTreeUpdate update(paperBox(), params);
        FreeRegionTree tree(Eigen::Vector2d(0.2, 0.0));
        update.addChildren(tree, tree.root(), {{direction(0.0, 3.0), sliver}});
        EXPECT_EQ(reasons(update.prune(tree, tree.root(), std::nullopt)),
                  std::vector<PruneReason>{check ? PruneReason::RegionWidth : PruneReason::None});
    }
}

TEST(DynamicTreeUpdate, MinimumWidthOfPolygons)
{
    EXPECT_NEAR(ConvexPolygon::fromBox(box(0, 0, 2, 1)).minimumWidth(), 1.0, 1e-12);
    // A 3-4-5 right triangle: the smallest altitude, 2 * area / 5 = 2.4.
    EXPECT_NEAR(ConvexPolygon::fromPoints({{0, 0}, {4, 0}, {0, 3}}).minimumWidth(), 2.4, 1e-12);
    EXPECT_NEAR(ConvexPolygon::fromOrientedBox({1, 1}, {0.6, 0.4}, 0.7).minimumWidth(), 0.4, 1e-12);
    EXPECT_EQ(ConvexPolygon().minimumWidth(), 0.0);
}

TEST(DynamicTreeUpdate, HistoryPruning)
{
    const DynamicTreeUpdate update(paperBox());
    FreeRegionTree tree(kOrigin);
    const NodeId visited = tree.addChild(tree.root(), direction(-2.0, 3.0), rayRectangles(kOrigin, -2.0, 3.0));
    tree.markVisited(visited, ConvexPolygon::fromBox(Box2(replanAlong(kOrigin, 0.0, 3.0) - Eigen::Vector2d(0.3, 0.3),
                                                          replanAlong(kOrigin, 0.0, 3.0) + Eigen::Vector2d(0.3, 0.3))));
    tree.markDead(tree.addChild(tree.root(), direction(-1.0, 3.0), rayRectangles(kOrigin, -1.0, 3.0)),
                  ConvexPolygon::fromBox(Box2(replanAlong(kOrigin, 1.5, 3.0) - Eigen::Vector2d(0.5, 0.5),
                                              replanAlong(kOrigin, 1.5, 3.0) + Eigen::Vector2d(0.5, 0.5))));
    // Replan points inside V, inside D, and in neither.
    update.addChildren(tree, tree.root(),
                       {along(kOrigin, 0.0, 3.0), along(kOrigin, 1.5, 3.0), along(kOrigin, 3.0, 3.0)});
    const PruneReport report = update.prune(tree, tree.root(), std::nullopt);
    EXPECT_EQ(reasons(report),
              (std::vector<PruneReason>{PruneReason::History, PruneReason::History, PruneReason::None}));
    EXPECT_FALSE(report.nodeDead);
}

TEST(DynamicTreeUpdate, BackwardAnglePruningRelativeToTheTravelDirection)
{
    const DynamicTreeUpdate update(paperBox());
    ASSERT_NEAR(update.params().backwardAngle, 3.0 * M_PI / 4.0, 1e-12);
    {
        FreeRegionTree tree(kOrigin);
        update.addChildren(tree, tree.root(),
                           {along(kOrigin, 0.0, 3.0), along(kOrigin, 2.2, 3.0), along(kOrigin, -2.5, 3.0)});
        EXPECT_EQ(reasons(update.prune(tree, tree.root(), 0.0)),
                  (std::vector<PruneReason>{PruneReason::None, PruneReason::None, PruneReason::BackwardAngle}));
    }
    {
        // Across the +-pi wrap: -3.0 is 0.28 rad from 3.0, 0.5 is 2.5 rad away.
        FreeRegionTree tree(kOrigin);
        update.addChildren(tree, tree.root(), {along(kOrigin, -3.0, 3.0), along(kOrigin, 0.5, 3.0)});
        EXPECT_EQ(reasons(update.prune(tree, tree.root(), 3.0)),
                  (std::vector<PruneReason>{PruneReason::None, PruneReason::BackwardAngle}));
    }
    {
        // No travel direction (the start): nothing is backward.
        FreeRegionTree tree(kOrigin);
        update.addChildren(tree, tree.root(), {along(kOrigin, -2.5, 3.0), along(kOrigin, 0.5, 3.0)});
        EXPECT_EQ(reasons(update.prune(tree, tree.root(), std::nullopt)),
                  (std::vector<PruneReason>{PruneReason::None, PruneReason::None}));
    }
    // The travel direction on arrival is the direction the node explored; none at the root.
    FreeRegionTree tree(kOrigin);
    const NodeId id = update.addChildren(tree, tree.root(), {along(kOrigin, 0.8, 3.0)}).front();
    EXPECT_EQ(DynamicTreeUpdate::travelDirection(tree, tree.root()), std::nullopt);
    EXPECT_EQ(DynamicTreeUpdate::travelDirection(tree, id), std::optional<double>(0.8));
}

TEST(DynamicTreeUpdate, SiblingsInNearlyTheSameDirectionAreMerged)
{
    const auto goalDirection = [](double angle, double length)
    {
        DirectedSequence d = along(kOrigin, angle, length);
        d.first.rule = DirectionRule::Goal;
        return d;
    };
    const std::vector<DirectedSequence> children{along(kOrigin, 0.0, 2.0), along(kOrigin, 0.3, 3.0),
                                                 along(kOrigin, 1.5, 2.0), goalDirection(1.7, 1.5)};
    {
        const DynamicTreeUpdate update(paperBox());
        FreeRegionTree tree(kOrigin);
        update.addChildren(tree, tree.root(), children);
        // The goal direction wins over the longer 1.5; 0.3 (longer) over 0.0.
        EXPECT_EQ(reasons(update.prune(tree, tree.root(), std::nullopt)),
                  (std::vector<PruneReason>{PruneReason::MergedWithSibling, PruneReason::None,
                                            PruneReason::MergedWithSibling, PruneReason::None}));
    }
    {
        // The guide's children neither merge nor absorb, not even beside the goal direction (1.6): a guide's angle
        // is only its way's first leg.
        std::vector<DirectedSequence> withGuide = children;
        for (const double angle : {0.1, 1.6})
        {
            withGuide.push_back(along(kOrigin, angle, 3.5));
            withGuide.back().first.rule = DirectionRule::Guide;
        }
        const DynamicTreeUpdate update(paperBox());
        FreeRegionTree tree(kOrigin);
        update.addChildren(tree, tree.root(), withGuide);
        EXPECT_EQ(
            reasons(update.prune(tree, tree.root(), std::nullopt)),
            (std::vector<PruneReason>{PruneReason::MergedWithSibling, PruneReason::None, PruneReason::MergedWithSibling,
                                      PruneReason::None, PruneReason::None, PruneReason::None}));
    }
    TreeParams noMerging;
    noMerging.siblingMergeAngle = 0.0;
    const DynamicTreeUpdate update(paperBox(), noMerging);
    FreeRegionTree tree(kOrigin);
    update.addChildren(tree, tree.root(), children);
    EXPECT_EQ(update.prune(tree, tree.root(), std::nullopt).kept().size(), 4u);
}

TEST(DynamicTreeUpdate, InvalidSequencesArePruned)
{
    const DynamicTreeUpdate update(paperBox());
    FreeRegionTree tree(kOrigin);
    RegionSequence noQC = rayRectangles(kOrigin, 0.0, 3.0);
    noQC.regions[2] = ConvexPolygon();
    RegionSequence apart = rayRectangles(kOrigin, 1.5, 3.0);
    apart.regions[1] = rectangleAlong(kOrigin, 1.5, 2.0, 2.5, 1.0);  // no overlap with Q_A = [0, 1.8]
    DirectedSequence nanAngle = along(kOrigin, 3.0, 3.0);
    nanAngle.first.angle = std::nan("");
    update.addChildren(tree, tree.root(), {{direction(0.0, 3.0), noQC}, {direction(1.5, 3.0), apart}, nanAngle});
    EXPECT_EQ(reasons(update.prune(tree, tree.root(), 0.0)),
              (std::vector<PruneReason>(3, PruneReason::InvalidSequence)));
}

TEST(DynamicTreeUpdate, NodeWithNoDirectionsIsDeadAndItsRegionJoinsD)
{
    const DynamicTreeUpdate update(paperBox());
    FreeRegionTree tree(kOrigin);
    const NodeId id = update.addChildren(tree, tree.root(), {along(kOrigin, 0.0, 3.0)}).front();
    EXPECT_TRUE(update.addChildren(tree, id, {}).empty());
    const PruneReport report = update.prune(tree, id, 0.0);
    EXPECT_TRUE(report.verdicts.empty());
    EXPECT_TRUE(report.nodeDead);
    EXPECT_EQ(tree.node(id).status, NodeStatus::Dead);
    EXPECT_TRUE(tree.node(id).expanded);
    ASSERT_EQ(tree.deadRegions().size(), 1u);
    EXPECT_TRUE(tree.inDeadRegion(tree.node(id).replanPoint));
    // Without obstacles the seed region fills its square of half-size deadSeedHalfSize (up to the margin).
    const double half = update.params().deadSeedHalfSize;
    EXPECT_TRUE(tree.inDeadRegion(tree.node(id).replanPoint + Eigen::Vector2d(0.8 * half, 0.8 * half)));
    EXPECT_FALSE(tree.inDeadRegion(tree.node(id).replanPoint + Eigen::Vector2d(1.1 * half, 0.0)));
    // Pruning again neither re-adds the region nor revives the node.
    EXPECT_TRUE(update.prune(tree, id, 0.0).nodeDead);
    EXPECT_EQ(tree.deadRegions().size(), 1u);
}

TEST(DynamicTreeUpdate, AllChildrenPrunedMakesTheNodeDeadWithItsRegionShapedByObstacles)
{
    const DynamicTreeUpdate update(paperBox());
    FreeRegionTree tree(kOrigin);
    const NodeId id = update.addChildren(tree, tree.root(), {along(kOrigin, 0.0, 3.0)}).front();
    const Eigen::Vector2d p = tree.node(id).replanPoint;
    // One child points backwards, one runs into a 0.2 m wide strip.
    update.addChildren(tree, id, {along(p, M_PI, 3.0), along(p, 0.0, 3.0, 0.2)});
    // A wall 0.4 m above the node bounds its dead-end region.
    const std::vector<Eigen::Vector2d> wall = wallPoints(p + Eigen::Vector2d(-1.5, 0.4), p + Eigen::Vector2d(1.5, 0.4));
    const PruneReport report = update.prune(tree, id, 0.0, wall);
    EXPECT_EQ(report.verdicts.size(), 2u);
    EXPECT_EQ(report.verdicts[0].reason, PruneReason::BackwardAngle);
    EXPECT_NE(report.verdicts[1].reason, PruneReason::None);
    EXPECT_TRUE(report.nodeDead);
    ASSERT_EQ(tree.deadRegions().size(), 1u);
    EXPECT_TRUE(tree.inDeadRegion(p));
    EXPECT_TRUE(tree.inDeadRegion(p + Eigen::Vector2d(0.0, -0.8)));
    EXPECT_FALSE(tree.inDeadRegion(p + Eigen::Vector2d(0.0, 0.5)));  // beyond the wall
}

TEST(DynamicTreeUpdate, PrunedChildrenAreNotEvaluatedAgain)
{
    const DynamicTreeUpdate update(paperBox());
    FreeRegionTree tree(kOrigin);
    update.addChildren(tree, tree.root(), {along(kOrigin, 0.0, 3.0), along(kOrigin, 2.0, 3.0, 0.2)});
    EXPECT_EQ(update.prune(tree, tree.root(), std::nullopt).verdicts.size(), 2u);
    const PruneReport again = update.prune(tree, tree.root(), std::nullopt);
    ASSERT_EQ(again.verdicts.size(), 1u);
    EXPECT_EQ(again.verdicts[0].node, 1u);
    EXPECT_EQ(again.verdicts[0].reason, PruneReason::None);
}

TEST(DynamicTreeUpdate, RejectsBadInput)
{
    TreeParams params;
    params.backwardAngle = 4.0;
    try
    {
        DynamicTreeUpdate update(paperBox(), params);
        FAIL() << "expected std::invalid_argument";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "TreeParams: backwardAngle must be at most pi, got 4.000000");
    }
    params = TreeParams();
    params.deadSeedHalfSize = -1.0;
    EXPECT_THROW(DynamicTreeUpdate(paperBox(), params), std::invalid_argument);
    params = TreeParams();
    params.maxGuides = 0;
    EXPECT_EQ(ompl_frtree::testing::messageOf([&] { DynamicTreeUpdate update(paperBox(), params); }),
              "TreeParams: maxGuides must be at least 1, got 0");

    const DynamicTreeUpdate update(paperBox());
    FreeRegionTree tree(kOrigin);
    const NodeId open = update.addChildren(tree, tree.root(), {along(kOrigin, 0.0, 3.0)}).front();
    Scan scan;
    try
    {
        update.expand(tree, open, scan);
        FAIL() << "expected std::logic_error";
    }
    catch (const std::logic_error &e)
    {
        EXPECT_STREQ(e.what(), "DynamicTreeUpdate::expand: node 1 is open, not visited");
    }
    update.prune(tree, tree.root(), std::nullopt);
    try
    {
        update.expand(tree, tree.root(), scan);
        FAIL() << "expected std::logic_error";
    }
    catch (const std::logic_error &e)
    {
        EXPECT_STREQ(e.what(), "DynamicTreeUpdate::expand: node 0 was already expanded");
    }
    EXPECT_THROW(update.prune(tree, 42, std::nullopt), std::out_of_range);
    EXPECT_THROW(update.addChildren(tree, 42, {}), std::out_of_range);
}

namespace
{
    // A world with a 0.1 m thick wall along x = 2 with a gap |y| < gap / 2, and the root at the origin.
    World wallWithGap(double gap)
    {
        World world(Box2(Eigen::Vector2d(-2.0, -4.0), Eigen::Vector2d(8.0, 4.0)));
        const double half = 0.5 * gap, length = 4.0 - half;
        world.addObstacle(BoxObstacle{{2.05, half + 0.5 * length}, {0.1, length}, 0.0});
        world.addObstacle(BoxObstacle{{2.05, -half - 0.5 * length}, {0.1, length}, 0.0});
        return world;
    }
}  // namespace

// Algorithm 1 end to end on a lidar scan of a wall with a gap 2 m ahead and the goal behind it: the goal
// direction's regions squeeze through the gap between Q_B and Q_C. The decomposition pulls every half-plane in by
// its margin, so the passage the regions leave is about gap - 2 margin - 0.02 m: with a 0.03 m margin a 0.45 m
// gap leaves 0.37 m (< 0.4 m, pruned), with 0.01 m it leaves 0.41 m (kept). Boundary points 5 cm apart and the
// plain disc of Liu et al., for which these cases were measured (not the planner's 3 cm and thin ellipse).
TEST(DynamicTreeUpdate, ExpandsAScanOfAWallGap)
{
    struct Case
    {
        double gap, margin;
        bool kept;
    };
    for (const Case &c : {Case{0.35, 0.03, false}, Case{0.50, 0.03, true}, Case{0.60, 0.03, true},
                          Case{0.45, 0.03, false}, Case{0.45, 0.01, true}, Case{0.35, 0.01, false}})
    {
        const World world = wallWithGap(c.gap);
        const Scan scan = Lidar(world, LidarParams()).scan(Pose2(0.0, 0.0, 0.0));
        RegionSequenceParams sequence;
        sequence.decomposition.margin = c.margin;
        sequence.decomposition.maxShortAxis = std::numeric_limits<double>::infinity();
        TreeParams treeParams;
        treeParams.boundarySpacing = 0.05;
        const DynamicTreeUpdate update(paperBox(), treeParams, FeaturePointParams(), paperDirections(), sequence);
        FreeRegionTree tree(Eigen::Vector2d::Zero());
        const ExpansionReport report = update.expand(tree, tree.root(), scan, Eigen::Vector2d(5.0, 0.0));
        const std::string label = "gap " + std::to_string(c.gap) + " margin " + std::to_string(c.margin);
        EXPECT_FALSE(report.featurePoints.empty()) << label;
        EXPECT_EQ(report.children.size(), report.directions.size()) << label;
        EXPECT_TRUE(tree.node(tree.root()).expanded);
        // The start's seed region joined V.
        ASSERT_EQ(tree.visitedRegions().size(), 1u) << label;
        EXPECT_TRUE(tree.inVisitedRegion(Eigen::Vector2d::Zero())) << label;
        // The goal is in line of sight through the gap: its direction is a child, kept iff the robot fits.
        const auto goalChild = std::find_if(report.prune.verdicts.begin(), report.prune.verdicts.end(),
                                            [&](const ChildVerdict &v)
                                            { return tree.node(v.node).direction.rule == DirectionRule::Goal; });
        ASSERT_NE(goalChild, report.prune.verdicts.end()) << label;
        EXPECT_NEAR(tree.node(goalChild->node).direction.angle, 0.0, 1e-9) << label;
        EXPECT_EQ(goalChild->reason, c.kept ? PruneReason::None : PruneReason::NarrowPassage) << label;
        // Every region stays clear of the wall: no obstacle corner is inside.
        for (const ChildVerdict &v : report.prune.verdicts)
            for (const ConvexPolygon &q : tree.node(v.node).sequence.regions)
                for (double y : {0.5 * c.gap, -0.5 * c.gap})
                    for (double x : {2.0, 2.1})
                        EXPECT_FALSE(q.containsStrictly(Eigen::Vector2d(x, y))) << label;
    }
}

TEST(DynamicTreeUpdate, TraversabilityCheckPrunesAsHandOverBeforeMerging)
{
    // 0.0 (free 3 m) would absorb 0.3 (free 2 m); 2.0 runs into a 0.2 m strip (area); -2.0 is fine.
    const std::vector<DirectedSequence> children{along(kOrigin, 0.0, 3.0), along(kOrigin, 0.3, 2.0),
                                                 along(kOrigin, 2.0, 3.0, 0.2), along(kOrigin, -2.0, 3.0)};
    {
        const DynamicTreeUpdate update(paperBox());
        FreeRegionTree tree(kOrigin);
        update.addChildren(tree, tree.root(), children);
        EXPECT_EQ(reasons(update.prune(tree, tree.root(), std::nullopt)),
                  (std::vector<PruneReason>{PruneReason::None, PruneReason::MergedWithSibling, PruneReason::Area,
                                            PruneReason::None}));
    }
    // The check refuses child 1 (the 0.0 direction): it is pruned as a hand-over and no longer absorbs 0.3. It is
    // asked only about children that pass every other check.
    std::vector<NodeId> asked;
    DynamicTreeUpdate update(paperBox());
    update.setTraversabilityCheck(
        [&asked](const FreeRegionTree &tree, NodeId id)
        {
            EXPECT_EQ(tree.node(id).status, NodeStatus::Open);
            asked.push_back(id);
            return id != 1;
        });
    FreeRegionTree tree(kOrigin);
    update.addChildren(tree, tree.root(), children);
    const PruneReport report = update.prune(tree, tree.root(), std::nullopt);
    EXPECT_EQ(reasons(report), (std::vector<PruneReason>{PruneReason::HandOver, PruneReason::None, PruneReason::Area,
                                                         PruneReason::None}));
    EXPECT_EQ(asked, (std::vector<NodeId>{1, 2, 4}));
    EXPECT_EQ(tree.node(1).status, NodeStatus::Pruned);
    EXPECT_EQ(tree.node(1).pruneReason, PruneReason::HandOver);
    // A check that refuses everything leaves the node dead.
    update.setTraversabilityCheck([](const FreeRegionTree &, NodeId) { return false; });
    FreeRegionTree refused(kOrigin);
    update.addChildren(refused, refused.root(), children);
    const PruneReport none = update.prune(refused, refused.root(), std::nullopt);
    EXPECT_EQ(reasons(none), (std::vector<PruneReason>{PruneReason::HandOver, PruneReason::HandOver, PruneReason::Area,
                                                       PruneReason::HandOver}));
    EXPECT_TRUE(none.nodeDead);
    // An empty function: no such test.
    update.setTraversabilityCheck({});
    FreeRegionTree unchecked(kOrigin);
    update.addChildren(unchecked, unchecked.root(), children);
    EXPECT_EQ(update.prune(unchecked, unchecked.root(), std::nullopt).kept(), (std::vector<NodeId>{1, 4}));
}

namespace
{
    constexpr unsigned int kSampled = 8;

    DirectionParams withSampledDirections()
    {
        DirectionParams p;
        p.sampledDirections = kSampled;
        return p;
    }

    std::vector<NodeId> childrenByRule(const FreeRegionTree &tree, const std::vector<NodeId> &ids, bool sampled)
    {
        std::vector<NodeId> out;
        for (NodeId id : ids)
            if ((tree.node(id).direction.rule == DirectionRule::Sampled) == sampled)
                out.push_back(id);
        return out;
    }
}  // namespace

// Where a rule direction's child survives, the sampled directions are extracted but get no child.
TEST(DynamicTreeUpdate, SampledDirectionsAreNotUsedWhileARuleChildSurvives)
{
    const Scan scan = Lidar(wallWithGap(0.6), LidarParams()).scan(Pose2(0.0, 0.0, 0.0));
    const DynamicTreeUpdate update(paperBox(), TreeParams(), FeaturePointParams(), withSampledDirections());
    FreeRegionTree tree(Eigen::Vector2d::Zero());
    const ExpansionReport report = update.expand(tree, tree.root(), scan, Eigen::Vector2d(5.0, 0.0));
    const auto sampled = std::count_if(report.directions.begin(), report.directions.end(),
                                       [](const InterestingDirection &d) { return d.rule == DirectionRule::Sampled; });
    EXPECT_EQ(sampled, static_cast<long>(kSampled));
    EXPECT_EQ(report.children.size(), report.directions.size() - kSampled);
    EXPECT_TRUE(childrenByRule(tree, report.children, true).empty());
    EXPECT_EQ(report.prune.verdicts.size(), report.children.size());
    EXPECT_FALSE(report.prune.kept().empty());
    EXPECT_FALSE(report.prune.nodeDead);
    EXPECT_EQ(tree.size(), 1 + report.children.size());
}

// Where every rule child is pruned (here refused by the traversability check), the sampled directions' children
// are added and pruned, and the node lives on through them.
TEST(DynamicTreeUpdate, SampledDirectionsAreTheFallbackWhenEveryRuleChildIsPruned)
{
    const Scan scan = Lidar(wallWithGap(0.6), LidarParams()).scan(Pose2(0.0, 0.0, 0.0));
    DynamicTreeUpdate update(paperBox(), TreeParams(), FeaturePointParams(), withSampledDirections());
    update.setTraversabilityCheck([](const FreeRegionTree &tree, NodeId id)
                                  { return tree.node(id).direction.rule == DirectionRule::Sampled; });
    FreeRegionTree tree(Eigen::Vector2d::Zero());
    const ExpansionReport report = update.expand(tree, tree.root(), scan, Eigen::Vector2d(5.0, 0.0));
    const std::vector<NodeId> rules = childrenByRule(tree, report.children, false);
    const std::vector<NodeId> sampled = childrenByRule(tree, report.children, true);
    ASSERT_FALSE(rules.empty());
    ASSERT_EQ(sampled.size(), kSampled);
    EXPECT_EQ(report.children.size(), report.directions.size());
    // The rules' children first, all refused; then one child per sampled direction, in order.
    for (std::size_t i = 0; i < rules.size(); ++i)
    {
        EXPECT_EQ(report.children[i], rules[i]);
        EXPECT_EQ(tree.node(rules[i]).pruneReason, PruneReason::HandOver);
    }
    for (unsigned int k = 0; k < kSampled; ++k)
        EXPECT_DOUBLE_EQ(tree.node(sampled[k]).direction.angle, wrapAngle(2.0 * M_PI * k / kSampled));
    // Every child has one verdict; some sampled child survives (the open half-plane x < 2 has room), so the node
    // is not dead and no dead region was added.
    ASSERT_EQ(report.prune.verdicts.size(), report.children.size());
    const std::vector<NodeId> kept = report.prune.kept();
    ASSERT_FALSE(kept.empty());
    for (NodeId id : kept)
        EXPECT_EQ(tree.node(id).direction.rule, DirectionRule::Sampled);
    EXPECT_FALSE(report.prune.nodeDead);
    EXPECT_EQ(tree.node(tree.root()).status, NodeStatus::Visited);
    EXPECT_TRUE(tree.deadRegions().empty());

    // Without sampled directions the same refusal leaves the node dead.
    DynamicTreeUpdate paper(paperBox(), TreeParams(), FeaturePointParams(), paperDirections());
    paper.setTraversabilityCheck([](const FreeRegionTree &tree, NodeId id)
                                 { return tree.node(id).direction.rule == DirectionRule::Sampled; });
    FreeRegionTree paperTree(Eigen::Vector2d::Zero());
    const ExpansionReport dead = paper.expand(paperTree, paperTree.root(), scan, Eigen::Vector2d(5.0, 0.0));
    EXPECT_TRUE(dead.prune.nodeDead);
    EXPECT_EQ(paperTree.node(paperTree.root()).status, NodeStatus::Dead);
    EXPECT_EQ(paperTree.deadRegions().size(), 1u);
}

// With the travel direction pointing away from every rule direction, the sampled one along it is used.
TEST(DynamicTreeUpdate, SampledDirectionsAreTheFallbackWhenTheRulesPointBackwards)
{
    // A node at the origin reached travelling in -x (pi), facing the wall with the gap 2 m ahead in +x: with a
    // backward angle of 0.5 rad, only directions within 0.5 rad of pi survive, and the rules give none there.
    const Scan scan = Lidar(wallWithGap(0.6), LidarParams()).scan(Pose2(0.0, 0.0, 0.0));
    TreeParams params;
    params.backwardAngle = 0.5;
    const DynamicTreeUpdate update(paperBox(), params, FeaturePointParams(), withSampledDirections());
    FreeRegionTree tree(Eigen::Vector2d(1.1, 0.0));
    const NodeId node =
        tree.addChild(tree.root(), direction(M_PI, 2.0), rayRectangles(Eigen::Vector2d(1.1, 0.0), M_PI, 2.0));
    ASSERT_LT(tree.node(node).replanPoint.norm(), 1e-9);
    tree.markVisited(node, ConvexPolygon());
    const ExpansionReport report = update.expand(tree, node, scan);
    const std::vector<NodeId> rules = childrenByRule(tree, report.children, false);
    ASSERT_FALSE(rules.empty());
    for (NodeId id : rules)
        EXPECT_EQ(tree.node(id).pruneReason, PruneReason::BackwardAngle) << tree.node(id).direction.angle;
    // Of the sampled directions only the one at pi (k = 4 of 8) is within 0.5 rad of the travel direction.
    const std::vector<NodeId> sampled = childrenByRule(tree, report.children, true);
    ASSERT_EQ(sampled.size(), kSampled);
    EXPECT_EQ(report.prune.kept(), std::vector<NodeId>{sampled[4]});
    for (unsigned int k = 0; k < kSampled; ++k)
        EXPECT_EQ(tree.node(sampled[k]).pruneReason, k == 4 ? PruneReason::None : PruneReason::BackwardAngle) << k;
    EXPECT_FALSE(report.prune.nodeDead);
    EXPECT_EQ(tree.node(node).status, NodeStatus::Visited);
}

TEST(DynamicTreeUpdate, ReconsiderPrunedReopensOnlyHeuristicallyPrunedTraversableChildren)
{
    std::set<NodeId> refused;
    DynamicTreeUpdate update(paperBox());
    update.setTraversabilityCheck([&refused](const FreeRegionTree &, NodeId id) { return refused.count(id) == 0; });
    FreeRegionTree tree(kOrigin);
    // Travelling along +x: 1 kept, 2 merged into 1, 3 backward, 4 backward (refused later), 5 in a 0.2 m strip
    // (area), 6 a hand-over (refused now, allowed later).
    refused = {6};
    update.addChildren(tree, tree.root(),
                       {along(kOrigin, 0.0, 3.0), along(kOrigin, 0.3, 2.0), along(kOrigin, 2.6, 3.0),
                        along(kOrigin, -2.6, 3.0), along(kOrigin, 1.5, 3.0, 0.2), along(kOrigin, -1.5, 3.0)});
    EXPECT_EQ(reasons(update.prune(tree, tree.root(), 0.0)),
              (std::vector<PruneReason>{PruneReason::None, PruneReason::MergedWithSibling, PruneReason::BackwardAngle,
                                        PruneReason::BackwardAngle, PruneReason::Area, PruneReason::HandOver}));
    // A backward-pruned grandchild under the unexpanded node 1 is not considered.
    const NodeId grandchild = update.addChildren(tree, 1, {along(tree.node(1).replanPoint, 0.5, 3.0)}).front();
    tree.markPruned(grandchild, PruneReason::BackwardAngle);

    refused = {4};
    EXPECT_EQ(update.reconsiderPruned(tree), (std::vector<NodeId>{2, 3}));
    for (NodeId id : {2, 3})
    {
        EXPECT_EQ(tree.node(id).status, NodeStatus::Open) << id;
        EXPECT_EQ(tree.node(id).pruneReason, PruneReason::None) << id;
    }
    EXPECT_EQ(tree.node(4).pruneReason, PruneReason::BackwardAngle);
    EXPECT_EQ(tree.node(5).pruneReason, PruneReason::Area);
    EXPECT_EQ(tree.node(6).pruneReason, PruneReason::HandOver);
    EXPECT_EQ(tree.node(grandchild).pruneReason, PruneReason::BackwardAngle);
    // Nothing left to reopen.
    refused.clear();
    EXPECT_EQ(update.reconsiderPruned(tree), std::vector<NodeId>{4});
    EXPECT_TRUE(update.reconsiderPruned(tree).empty());
}

TEST(DynamicTreeUpdate, ReconsiderChildReopensOneHeuristicallyPrunedTraversableChild)
{
    std::set<NodeId> refused{4};
    DynamicTreeUpdate update(paperBox());
    update.setTraversabilityCheck([&refused](const FreeRegionTree &, NodeId id) { return refused.count(id) == 0; });
    FreeRegionTree tree(kOrigin);
    // Travelling along +x: 1 kept, 2 merged into 1, 3 and 4 backward, 5 in a 0.2 m strip (area).
    update.addChildren(tree, tree.root(),
                       {along(kOrigin, 0.0, 3.0), along(kOrigin, 0.3, 2.0), along(kOrigin, 2.6, 3.0),
                        along(kOrigin, -2.6, 3.0), along(kOrigin, 1.5, 3.0, 0.2)});
    ASSERT_EQ(reasons(update.prune(tree, tree.root(), 0.0)),
              (std::vector<PruneReason>{PruneReason::None, PruneReason::MergedWithSibling, PruneReason::BackwardAngle,
                                        PruneReason::BackwardAngle, PruneReason::Area}));
    const NodeId grandchild = update.addChildren(tree, 1, {along(tree.node(1).replanPoint, 0.5, 3.0)}).front();
    tree.markPruned(grandchild, PruneReason::BackwardAngle);
    // Only 3 is reopened: its sibling 2 stays pruned until asked for, 4 is refused by the traversability check, 5
    // was pruned by a test of the footprint, 1 is open already and the grandchild's parent is not expanded.
    EXPECT_TRUE(update.reconsiderChild(tree, 3));
    EXPECT_EQ(tree.node(3).status, NodeStatus::Open);
    EXPECT_EQ(tree.node(2).pruneReason, PruneReason::MergedWithSibling);
    for (NodeId id : {NodeId{1}, NodeId{3}, NodeId{4}, NodeId{5}, grandchild})
        EXPECT_FALSE(update.reconsiderChild(tree, id)) << id;
    EXPECT_EQ(tree.node(4).pruneReason, PruneReason::BackwardAngle);
    EXPECT_EQ(tree.node(5).pruneReason, PruneReason::Area);
    EXPECT_TRUE(update.reconsiderChild(tree, 2));
    EXPECT_EQ(tree.node(2).status, NodeStatus::Open);
}

TEST(DynamicTreeUpdate, ReconsiderPrunedRevivesADeadParentButNotIntoHistory)
{
    const DynamicTreeUpdate update(paperBox());
    FreeRegionTree tree(kOrigin);
    const NodeId id = update.addChildren(tree, tree.root(), {along(kOrigin, 0.0, 3.0)}).front();
    const Eigen::Vector2d p = tree.node(id).replanPoint;
    tree.markVisited(id, ConvexPolygon());
    // Arrived along +x: both children are backward; the 4 m one along -x has its replan point beyond the node's
    // dead-end region, the 1.6 m one inside it once the node is dead.
    update.addChildren(tree, id, {along(p, M_PI, 4.0), along(p, 0.5 * M_PI + 1.0, 1.6)});
    const PruneReport report = update.prune(tree, id, 0.0);
    EXPECT_EQ(reasons(report), (std::vector<PruneReason>{PruneReason::BackwardAngle, PruneReason::BackwardAngle}));
    ASSERT_TRUE(report.nodeDead);
    ASSERT_TRUE(tree.inDeadRegion(tree.node(3).replanPoint));
    ASSERT_FALSE(tree.inDeadRegion(tree.node(2).replanPoint));
    EXPECT_EQ(update.check(tree, tree.node(3), std::nullopt), PruneReason::History);
    EXPECT_EQ(update.reconsiderPruned(tree), std::vector<NodeId>{2});
    EXPECT_EQ(tree.node(2).status, NodeStatus::Open);
    EXPECT_EQ(tree.node(3).status, NodeStatus::Pruned);
    EXPECT_EQ(tree.node(id).status, NodeStatus::Visited);
}

// The way of least cost-to-go (ExpansionView::guideWay) gives one more child, built along the part of the way the
// scan sees free, and it does not stand in for the rules' children: the sampled directions are still tried when it
// is all that survives.
TEST(DynamicTreeUpdate, TheGuideWayIsAChildAlongItsSeenPartAndLeavesTheSampledFallback)
{
    const Scan scan = Lidar(wallWithGap(0.6), LidarParams()).scan(Pose2(0.0, 0.0, 0.0));
    DynamicTreeUpdate update(paperBox(), TreeParams(), FeaturePointParams(), withSampledDirections());
    update.setTraversabilityCheck(
        [](const FreeRegionTree &tree, NodeId id)
        {
            return tree.node(id).direction.rule != DirectionRule::Goal &&
                   tree.node(id).direction.rule != DirectionRule::FreeGapMiddle &&
                   tree.node(id).direction.rule != DirectionRule::FreeGapSide;
        });
    FreeRegionTree tree(Eigen::Vector2d::Zero());
    ExpansionView view;
    // Ahead, up, then on into the wall at x = 2 (it has no gap at y = 0.9): the seen part ends at the wall.
    view.guideWay = {{0.0, 0.0}, {1.5, 0.0}, {1.5, 0.9}, {4.0, 0.9}};
    const ExpansionReport report = update.expand(tree, tree.root(), scan, Eigen::Vector2d(5.0, 0.0), view);
    const auto guides = std::count_if(report.children.begin(), report.children.end(),
                                      [&](NodeId id) { return tree.node(id).direction.rule == DirectionRule::Guide; });
    ASSERT_EQ(guides, 1);
    const TreeNode &guide = tree.node(report.children.front());
    ASSERT_EQ(guide.direction.rule, DirectionRule::Guide);
    EXPECT_NEAR(guide.direction.angle, 0.0, 1e-9);
    EXPECT_GT(guide.direction.freeLength, 2.7);  // 1.5 + 0.9 + about 0.45 to the wall
    EXPECT_LT(guide.direction.freeLength, 2.9);
    EXPECT_EQ(guide.status, NodeStatus::Open);
    EXPECT_GT(guide.replanPoint.y(), 0.05);  // C(Q_B) lies by the bend, off the first leg
    EXPECT_TRUE(guide.sequence.regions[2].contains(Eigen::Vector2d(1.5, 0.4)));
    for (const ConvexPolygon &q : guide.sequence.regions)
        for (double y : {0.5, 0.9, 1.5})
            EXPECT_FALSE(q.containsStrictly(Eigen::Vector2d(2.05, y)));
    // The rules' children were refused and the guide's survived: the sampled directions were tried all the same.
    EXPECT_EQ(childrenByRule(tree, report.children, true).size(), kSampled);

    // A way the scan sees free for less than 0.6 m gives no child.
    FreeRegionTree shortTree(Eigen::Vector2d::Zero());
    view.guideWay = {{0.0, 0.0}, {0.2, 0.0}};
    const ExpansionReport none = update.expand(shortTree, shortTree.root(), scan, Eigen::Vector2d(5.0, 0.0), view);
    for (NodeId id : none.children)
        EXPECT_NE(shortTree.node(id).direction.rule, DirectionRule::Guide);
}

// When the guide's child fails a test of the footprint, ExpansionView::nextGuideWay is asked for another way with
// that child and the reason, and the next guide's child is built along it; at most TreeParams::maxGuides in all.
TEST(DynamicTreeUpdate, AGuideThatFailsTheFootprintIsFollowedByTheNextWay)
{
    const Scan scan = Lidar(wallWithGap(0.6), LidarParams()).scan(Pose2(0.0, 0.0, 0.0));
    // The bent way of TheGuideWayIsAChildAlongItsSeenPartAndLeavesTheSampledFallback ends at the wall (about 2.8 m
    // seen); the straight one runs on through the gap. Guides seen for less than 3 m fail their hand-overs here.
    const std::vector<Eigen::Vector2d> bent{{0.0, 0.0}, {1.5, 0.0}, {1.5, 0.9}, {4.0, 0.9}};
    const std::vector<Eigen::Vector2d> straight{{0.0, 0.0}, {4.0, 0.0}};
    const auto run = [&](int maxGuides, const std::vector<Eigen::Vector2d> &next, std::vector<ChildVerdict> &asked)
    {
        TreeParams params;
        params.maxGuides = maxGuides;
        DynamicTreeUpdate update(paperBox(), params);
        update.setTraversabilityCheck(
            [](const FreeRegionTree &tree, NodeId id) {
                return tree.node(id).direction.rule != DirectionRule::Guide || tree.node(id).direction.freeLength > 3.0;
            });
        auto tree = std::make_shared<FreeRegionTree>(Eigen::Vector2d::Zero());
        ExpansionView view;
        view.guideWay = bent;
        view.nextGuideWay = [&](const TreeNode &failed, PruneReason reason)
        {
            asked.push_back({failed.id, reason});
            return next;
        };
        const ExpansionReport report = update.expand(*tree, tree->root(), scan, Eigen::Vector2d(5.0, 0.0), view);
        std::vector<NodeId> guides;
        for (NodeId id : report.children)
            if (tree->node(id).direction.rule == DirectionRule::Guide)
                guides.push_back(id);
        return std::make_pair(tree, guides);
    };

    std::vector<ChildVerdict> asked;
    const auto [tree, guides] = run(3, straight, asked);
    ASSERT_EQ(guides.size(), 2u);
    EXPECT_EQ(tree->node(guides[0]).status, NodeStatus::Pruned);
    EXPECT_EQ(tree->node(guides[0]).pruneReason, PruneReason::HandOver);
    EXPECT_LT(tree->node(guides[0]).direction.freeLength, 2.9);
    EXPECT_EQ(tree->node(guides[1]).status, NodeStatus::Open);
    EXPECT_GT(tree->node(guides[1]).direction.freeLength, 3.0);
    ASSERT_EQ(asked.size(), 1u);
    EXPECT_EQ(asked[0].node, guides[0]);
    EXPECT_EQ(asked[0].reason, PruneReason::HandOver);

    // A next way that fails as well: three guides, the callback asked twice (not after the last).
    std::vector<ChildVerdict> again;
    const auto [bentTree, bentGuides] = run(3, bent, again);
    ASSERT_EQ(bentGuides.size(), 3u);
    for (NodeId id : bentGuides)
        EXPECT_EQ(bentTree->node(id).pruneReason, PruneReason::HandOver);
    EXPECT_EQ(again.size(), 2u);

    // One guide at most: never asked.
    std::vector<ChildVerdict> never;
    EXPECT_EQ(run(1, straight, never).second.size(), 1u);
    EXPECT_TRUE(never.empty());
}
