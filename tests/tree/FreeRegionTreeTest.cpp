#include <gtest/gtest.h>

#include <random>
#include <set>
#include <string>

#include "TreeTestUtils.h"
#include "ompl_frtree/tree/FreeRegionTree.h"

using namespace ompl_frtree;
using namespace ompl_frtree::test;

namespace
{
    double polylineLength(const std::vector<Eigen::Vector2d> &line)
    {
        double length = 0.0;
        for (std::size_t i = 1; i < line.size(); ++i)
            length += (line[i] - line[i - 1]).norm();
        return length;
    }

    NodeId addAlong(FreeRegionTree &tree, NodeId parent, double angle, double length)
    {
        const DirectedSequence child = along(tree.node(parent).replanPoint, angle, length);
        return tree.addChild(parent, child.first, child.second);
    }

    void expectSamePolygon(const ConvexPolygon &a, const ConvexPolygon &b)
    {
        EXPECT_NEAR(a.area(), b.area(), 1e-12);
        EXPECT_LT((a.centroid() - b.centroid()).norm(), 1e-12);
    }
}  // namespace

TEST(FreeRegionTree, RootIsTheVisitedStart)
{
    const FreeRegionTree tree(Eigen::Vector2d(1.0, -2.0));
    ASSERT_EQ(tree.size(), 1u);
    const TreeNode &root = tree.node(tree.root());
    EXPECT_TRUE(root.isRoot());
    EXPECT_EQ(root.status, NodeStatus::Visited);
    EXPECT_EQ(root.replanPoint, Eigen::Vector2d(1.0, -2.0));
    EXPECT_TRUE(root.edge.empty());
    EXPECT_EQ(root.depth, 0u);
    EXPECT_TRUE(tree.visitedRegions().empty());
    EXPECT_TRUE(tree.deadRegions().empty());
}

TEST(FreeRegionTree, RejectsNonFiniteStartAndBadIds)
{
    try
    {
        FreeRegionTree tree(Eigen::Vector2d(std::nan(""), 0.0));
        FAIL() << "expected std::invalid_argument";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "FreeRegionTree: start is not finite");
    }
    FreeRegionTree tree(Eigen::Vector2d::Zero());
    try
    {
        tree.node(7);
        FAIL() << "expected std::out_of_range";
    }
    catch (const std::out_of_range &e)
    {
        EXPECT_STREQ(e.what(), "FreeRegionTree: node id 7 out of range (size 1)");
    }
    const DirectedSequence child = along(Eigen::Vector2d::Zero(), 0.0, 2.0);
    EXPECT_THROW(tree.addChild(3, child.first, child.second), std::out_of_range);
    EXPECT_THROW(tree.markVisited(3, ConvexPolygon()), std::out_of_range);
    EXPECT_THROW(tree.pathLength(0, 3), std::out_of_range);
    RegionSequence bad = child.second;
    bad.replanPoint.x() = std::numeric_limits<double>::infinity();
    try
    {
        tree.addChild(0, child.first, bad);
        FAIL() << "expected std::invalid_argument";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "FreeRegionTree::addChild: replanPoint is not finite");
    }
    EXPECT_EQ(tree.size(), 1u);
}

TEST(FreeRegionTree, EdgeRunsThroughTheRegionCentres)
{
    FreeRegionTree tree(Eigen::Vector2d(1.0, 1.0));
    const double angle = 0.7, length = 3.0;
    const NodeId id = addAlong(tree, tree.root(), angle, length);
    const TreeNode &n = tree.node(id);
    EXPECT_EQ(n.parent, tree.root());
    EXPECT_EQ(n.status, NodeStatus::Open);
    EXPECT_EQ(n.depth, 1u);
    EXPECT_EQ(tree.node(tree.root()).children, std::vector<NodeId>{id});
    // parent replan point -> C(Q_A) -> C(Q_A ∩ Q_B) -> C(Q_B), all on the ray at 0, 0.3 L, 0.45 L, 0.55 L.
    ASSERT_EQ(n.edge.size(), 4u);
    const Eigen::Vector2d origin(1.0, 1.0);
    const double fractions[] = {0.0, 0.3, 0.45, 0.55};
    for (std::size_t i = 0; i < 4; ++i)
        EXPECT_LT((n.edge[i] - (origin + fractions[i] * length * unitVector(angle))).norm(), 1e-9) << i;
    EXPECT_NEAR(n.edgeLength, kEdgeFraction * length, 1e-9);
    EXPECT_NEAR(n.rootDistance, n.edgeLength, 1e-12);
    EXPECT_EQ(n.replanPoint, n.sequence.replanPoint);
    // The cached intersections: Q_A ∩ Q_B and Q_B ∩ Q_C are 0.3 L x 1 rectangles.
    EXPECT_NEAR(n.intersections[0].area(), 0.3 * length, 1e-9);
    EXPECT_NEAR(n.intersections[1].area(), 0.3 * length, 1e-9);
}

TEST(FreeRegionTree, EdgeOfOffsetRegions)
{
    FreeRegionTree tree(Eigen::Vector2d::Zero());
    RegionSequence s;
    s.regions[0] = ConvexPolygon::fromBox(Box2(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(2.0, 1.0)));
    s.regions[1] = ConvexPolygon::fromBox(Box2(Eigen::Vector2d(1.5, 0.5), Eigen::Vector2d(3.0, 2.0)));
    s.regions[2] = ConvexPolygon::fromBox(Box2(Eigen::Vector2d(2.5, 1.5), Eigen::Vector2d(4.0, 3.0)));
    s.replanPoint = s.regions[1].centroid();
    const NodeId id = tree.addChild(tree.root(), direction(0.5, 3.0), s);
    // (0,0) -> (1, 0.5) -> (1.75, 0.75) -> (2.25, 1.25)
    const double expected = std::hypot(1.0, 0.5) + std::hypot(0.75, 0.25) + std::hypot(0.5, 0.5);
    EXPECT_NEAR(tree.node(id).edgeLength, expected, 1e-9);
    ASSERT_EQ(tree.node(id).edge.size(), 4u);
    EXPECT_LT((tree.node(id).edge[2] - Eigen::Vector2d(1.75, 0.75)).norm(), 1e-9);
}

TEST(FreeRegionTree, PathLengthThroughTheLowestCommonAncestor)
{
    FreeRegionTree tree(Eigen::Vector2d::Zero());
    const NodeId a = addAlong(tree, tree.root(), 0.0, 2.0);  // edge 1.1
    const NodeId a1 = addAlong(tree, a, 0.5, 3.0);           // edge 1.65
    const NodeId a2 = addAlong(tree, a, -0.5, 1.0);          // edge 0.55
    const NodeId b = addAlong(tree, tree.root(), 2.0, 4.0);  // edge 2.2
    EXPECT_EQ(tree.lowestCommonAncestor(a1, a2), a);
    EXPECT_EQ(tree.lowestCommonAncestor(a1, b), tree.root());
    EXPECT_EQ(tree.lowestCommonAncestor(a1, a), a);
    EXPECT_EQ(tree.lowestCommonAncestor(b, b), b);
    EXPECT_NEAR(tree.pathLength(a1, a2), 1.65 + 0.55, 1e-9);
    EXPECT_NEAR(tree.pathLength(a1, b), 1.65 + 1.1 + 2.2, 1e-9);
    EXPECT_NEAR(tree.pathLength(b, a1), tree.pathLength(a1, b), 1e-12);
    EXPECT_NEAR(tree.pathLength(a, a1), 1.65, 1e-9);
    EXPECT_EQ(tree.pathLength(a, a), 0.0);
    EXPECT_EQ(tree.pathNodes(a1, b), (std::vector<NodeId>{a1, a, tree.root(), b}));
    EXPECT_EQ(tree.pathNodes(a, a2), (std::vector<NodeId>{a, a2}));
}

TEST(FreeRegionTree, CorridorGoesBackUpThroughTheAncestors)
{
    FreeRegionTree tree(Eigen::Vector2d::Zero());
    const NodeId a = addAlong(tree, tree.root(), 0.0, 2.0);
    const NodeId a1 = addAlong(tree, a, 0.5, 3.0);
    const NodeId b = addAlong(tree, tree.root(), 2.0, 4.0);
    const TreePath path = tree.path(a1, b);
    EXPECT_EQ(path.apex, tree.root());
    EXPECT_EQ(path.nodes, (std::vector<NodeId>{a1, a, tree.root(), b}));
    // Up: each node's own regions reversed (Q_B, Q_A); down: the target's (Q_A, Q_B).
    const auto q = [&](NodeId id, int k) -> const ConvexPolygon & { return tree.node(id).sequence.regions[k]; };
    ASSERT_EQ(path.corridor.size(), 6u);
    expectSamePolygon(path.corridor[0], q(a1, 1));
    expectSamePolygon(path.corridor[1], q(a1, 0));
    expectSamePolygon(path.corridor[2], q(a, 1));
    expectSamePolygon(path.corridor[3], q(a, 0));
    expectSamePolygon(path.corridor[4], q(b, 0));
    expectSamePolygon(path.corridor[5], q(b, 1));
    // Consecutive corridor regions overlap, so the robot can pass from each to the next.
    for (std::size_t i = 1; i < path.corridor.size(); ++i)
        EXPECT_TRUE(path.corridor[i - 1].overlaps(path.corridor[i])) << i;
    // The polyline runs from replan point to replan point through every node on the way.
    EXPECT_LT((path.polyline.front() - tree.node(a1).replanPoint).norm(), 1e-12);
    EXPECT_LT((path.polyline.back() - tree.node(b).replanPoint).norm(), 1e-12);
    for (NodeId id : path.nodes)
    {
        const auto hit =
            std::find_if(path.polyline.begin(), path.polyline.end(),
                         [&](const Eigen::Vector2d &p) { return (p - tree.node(id).replanPoint).norm() < 1e-12; });
        EXPECT_NE(hit, path.polyline.end()) << id;
    }
    EXPECT_NEAR(polylineLength(path.polyline), path.length, 1e-9);
    EXPECT_NEAR(path.length, 1.65 + 1.1 + 2.2, 1e-9);
    // A path to itself is the single point.
    const TreePath still = tree.path(a, a);
    EXPECT_TRUE(still.corridor.empty());
    ASSERT_EQ(still.polyline.size(), 1u);
    EXPECT_EQ(still.length, 0.0);
}

TEST(FreeRegionTree, VisitedAndDeadRegions)
{
    FreeRegionTree tree(Eigen::Vector2d::Zero());
    const NodeId a = addAlong(tree, tree.root(), 0.0, 2.0);
    const NodeId b = addAlong(tree, tree.root(), M_PI, 2.0);
    tree.markVisited(a, ConvexPolygon::fromBox(Box2(Eigen::Vector2d(0.5, -0.5), Eigen::Vector2d(1.5, 0.5))));
    tree.markDead(b, ConvexPolygon::fromBox(Box2(Eigen::Vector2d(-1.5, -0.5), Eigen::Vector2d(-0.5, 0.5))));
    tree.markVisited(tree.root(), ConvexPolygon());  // empty regions do not join V
    EXPECT_EQ(tree.node(a).status, NodeStatus::Visited);
    EXPECT_EQ(tree.node(b).status, NodeStatus::Dead);
    EXPECT_EQ(tree.visitedRegions().size(), 1u);
    EXPECT_EQ(tree.deadRegions().size(), 1u);
    EXPECT_TRUE(tree.inVisitedRegion(Eigen::Vector2d(1.0, 0.2)));
    EXPECT_FALSE(tree.inDeadRegion(Eigen::Vector2d(1.0, 0.2)));
    EXPECT_TRUE(tree.inDeadRegion(Eigen::Vector2d(-1.0, 0.2)));
    EXPECT_TRUE(tree.inHistory(Eigen::Vector2d(-1.0, 0.2)));
    EXPECT_FALSE(tree.inHistory(Eigen::Vector2d(0.0, 0.0)));
    EXPECT_FALSE(tree.inHistory(Eigen::Vector2d(1.0, 0.7)));
    tree.markPruned(a, PruneReason::NarrowPassage);
    EXPECT_EQ(tree.node(a).status, NodeStatus::Pruned);
    EXPECT_EQ(tree.node(a).pruneReason, PruneReason::NarrowPassage);
    EXPECT_STREQ(toString(PruneReason::NarrowPassage), "narrow passage");
    EXPECT_STREQ(toString(NodeStatus::Dead), "dead");
}

TEST(FreeRegionTree, TenThousandNodesAgreeWithABruteForceWalk)
{
    std::mt19937_64 rng(20240615);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    std::uniform_real_distribution<double> length(0.5, 3.0);
    FreeRegionTree tree(Eigen::Vector2d::Zero());
    tree.reserve(10000);
    while (tree.size() < 10000)
    {
        const NodeId parent = std::uniform_int_distribution<NodeId>(0, tree.size() - 1)(rng);
        addAlong(tree, parent, angle(rng), length(rng));
    }
    ASSERT_EQ(tree.size(), 10000u);
    // Ancestor chains by brute force; the path length is the sum of the edges off the common chain.
    const auto chain = [&](NodeId n)
    {
        std::vector<NodeId> up;
        for (; n != FreeRegionTree::NO_NODE; n = tree.node(n).parent)
            up.push_back(n);
        return up;
    };
    std::uniform_int_distribution<NodeId> pick(0, tree.size() - 1);
    for (int trial = 0; trial < 300; ++trial)
    {
        const NodeId u = pick(rng), v = pick(rng);
        const std::vector<NodeId> cu = chain(u), cv = chain(v);
        const std::set<NodeId> su(cu.begin(), cu.end());
        NodeId lca = FreeRegionTree::NO_NODE;
        double length = 0.0;
        for (NodeId n : cv)
        {
            if (su.count(n))
            {
                lca = n;
                break;
            }
            length += tree.node(n).edgeLength;
        }
        for (NodeId n : cu)
        {
            if (n == lca)
                break;
            length += tree.node(n).edgeLength;
        }
        EXPECT_EQ(tree.lowestCommonAncestor(u, v), lca);
        EXPECT_NEAR(tree.pathLength(u, v), length, 1e-6);
        const TreePath path = tree.path(u, v);
        EXPECT_EQ(path.nodes.front(), u);
        EXPECT_EQ(path.nodes.back(), v);
        EXPECT_NEAR(polylineLength(path.polyline), length, 1e-6);
        EXPECT_EQ(path.corridor.size(), 2 * (path.nodes.size() - 1));
    }
}

TEST(FreeRegionTree, ReopenMakesAPrunedNodeOpenAndItsDeadAncestorsVisited)
{
    // root -> a (dead) -> b (dead) -> c (pruned), with d a dead child of the root beside a.
    FreeRegionTree tree(Eigen::Vector2d::Zero());
    const NodeId a = addAlong(tree, tree.root(), 0.0, 2.0);
    const NodeId d = addAlong(tree, tree.root(), M_PI, 2.0);
    const NodeId b = addAlong(tree, a, 0.5, 2.0);
    const NodeId c = addAlong(tree, b, -0.5, 2.0);
    const ConvexPolygon deadRegion =
        ConvexPolygon::fromBox(Box2(Eigen::Vector2d(0.5, -0.5), Eigen::Vector2d(1.5, 0.5)));
    tree.markPruned(c, PruneReason::BackwardAngle);
    tree.markDead(b, deadRegion);
    tree.markDead(a, deadRegion);
    tree.markDead(d, deadRegion);
    tree.reopen(c);
    EXPECT_EQ(tree.node(c).status, NodeStatus::Open);
    EXPECT_EQ(tree.node(c).pruneReason, PruneReason::None);
    EXPECT_EQ(tree.node(b).status, NodeStatus::Visited);
    EXPECT_EQ(tree.node(a).status, NodeStatus::Visited);
    EXPECT_EQ(tree.node(tree.root()).status, NodeStatus::Visited);
    // Not an ancestor: stays dead.
    EXPECT_EQ(tree.node(d).status, NodeStatus::Dead);
    // The other fields are untouched.
    EXPECT_EQ(tree.node(c).parent, b);
    EXPECT_EQ(tree.node(c).depth, 3u);

    // With live ancestors only the node changes.
    const NodeId e = addAlong(tree, a, -0.5, 2.0);
    tree.markPruned(e, PruneReason::MergedWithSibling);
    tree.reopen(e);
    EXPECT_EQ(tree.node(e).status, NodeStatus::Open);
    EXPECT_EQ(tree.node(a).status, NodeStatus::Visited);
}

TEST(FreeRegionTree, ReopenRejectsNodesThatAreNotPruned)
{
    FreeRegionTree tree(Eigen::Vector2d::Zero());
    const NodeId open = addAlong(tree, tree.root(), 0.0, 2.0);
    const NodeId dead = addAlong(tree, tree.root(), M_PI, 2.0);
    tree.markDead(dead, ConvexPolygon());
    for (const auto &[id, message] :
         {std::pair<NodeId, std::string>{open, "FreeRegionTree::reopen: node 1 is open, not pruned"},
          {dead, "FreeRegionTree::reopen: node 2 is dead, not pruned"},
          {tree.root(), "FreeRegionTree::reopen: node 0 is visited, not pruned"}})
    {
        try
        {
            tree.reopen(id);
            FAIL() << "expected std::logic_error for node " << id;
        }
        catch (const std::logic_error &e)
        {
            EXPECT_STREQ(e.what(), message.c_str());
        }
    }
    EXPECT_EQ(tree.node(open).status, NodeStatus::Open);
    EXPECT_EQ(tree.node(dead).status, NodeStatus::Dead);
    try
    {
        tree.reopen(9);
        FAIL() << "expected std::out_of_range";
    }
    catch (const std::out_of_range &e)
    {
        EXPECT_STREQ(e.what(), "FreeRegionTree: node id 9 out of range (size 3)");
    }
    EXPECT_STREQ(toString(PruneReason::HandOver), "hand-over");
}
