#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>

#include "TreeTestUtils.h"
#include "ompl_frtree/tree/DynamicTreeUpdate.h"
#include "ompl_frtree/tree/IntermediateGoalSelection.h"

using namespace ompl_frtree;
using namespace ompl_frtree::test;

namespace
{
    // A ray child of a node: its angle and length.
    struct Ray
    {
        double angle;
        double length;
    };

    // The defaults, spelled out so the scenarios below do not shift when a default is tuned.
    TreeParams paperParams()
    {
        TreeParams p;
        p.backwardAngle = 3.0 * M_PI / 4.0;
        p.siblingMergeAngle = 0.7227;
        p.visitedSeedHalfSize = 0.3;
        p.deadSeedHalfSize = 1.0;
        p.areaSafetyFactor = 1.0;
        return p;
    }

    // Runs Algorithm 1 at a node with hand-built children (rays from its replan point).
    struct Explorer
    {
        explicit Explorer(const TreeParams &params = paperParams(), const Eigen::Vector2d &start = {0.0, 0.0})
            : update(paperBox(), params), selection(params), tree(start)
        {
        }

        std::vector<NodeId> expand(NodeId n, const std::vector<Ray> &rays,
                                   const std::vector<Eigen::Vector2d> &obstacles = {})
        {
            std::vector<DirectedSequence> children;
            for (const Ray &r : rays)
                children.push_back(along(tree.node(n).replanPoint, r.angle, r.length));
            const std::vector<NodeId> ids = update.addChildren(tree, n, children);
            update.prune(tree, n, DynamicTreeUpdate::travelDirection(tree, n), obstacles);
            return ids;
        }

        DynamicTreeUpdate update;
        IntermediateGoalSelection selection;
        FreeRegionTree tree;
    };

    std::set<NodeId> candidateSet(const GoalSelectionResult &r)
    {
        std::set<NodeId> ids;
        for (const GoalCandidate &c : r.candidates)
            ids.insert(c.node);
        return ids;
    }

    const GoalCandidate &candidate(const GoalSelectionResult &r, NodeId id)
    {
        for (const GoalCandidate &c : r.candidates)
            if (c.node == id)
                return c;
        throw std::runtime_error("no candidate " + std::to_string(id));
    }

    void expectSamePolygon(const ConvexPolygon &a, const ConvexPolygon &b)
    {
        EXPECT_NEAR(a.area(), b.area(), 1e-12);
        EXPECT_LT((a.centroid() - b.centroid()).norm(), 1e-12);
    }

    // The corridor from a node up to its parent and down to a sibling: Q_B, Q_A of the first, Q_A, Q_B of the
    // second.
    void expectUpAndDown(const FreeRegionTree &tree, const TreePath &path, NodeId up, NodeId down)
    {
        ASSERT_EQ(path.corridor.size(), 4u);
        expectSamePolygon(path.corridor[0], tree.node(up).sequence.regions[1]);
        expectSamePolygon(path.corridor[1], tree.node(up).sequence.regions[0]);
        expectSamePolygon(path.corridor[2], tree.node(down).sequence.regions[0]);
        expectSamePolygon(path.corridor[3], tree.node(down).sequence.regions[1]);
        EXPECT_LT((path.polyline.front() - tree.node(up).replanPoint).norm(), 1e-12);
        EXPECT_LT((path.polyline.back() - tree.node(down).replanPoint).norm(), 1e-12);
    }
}  // namespace

// The paper's Fig. 4, with rays whose regions have known centres: each edge is 0.55 L long and C(Q_C) lies at
// 0.75 L along the ray, so every cost below is computed by hand from the layout.
TEST(IntermediateGoalSelection, PaperFigure4WalkThrough)
{
    Explorer x;
    FreeRegionTree &tree = x.tree;
    const Eigen::Vector2d goal(8.0, 0.3), a(0.0, 0.0);
    const Ray rb{0.5, 2.0}, rc{-0.6, 2.0}, rd{-1.5, 3.0};
    const Ray re{-1.7, 3.0}, rf{1.6, 3.0}, rg{2.5, 2.0};
    const Ray rh{0.8, 2.5}, ri{-1.7, 2.0};
    const auto edge = [](const Ray &r) { return kEdgeFraction * r.length; };
    const auto toGo = [&](const Eigen::Vector2d &from, const Ray &r)
    { return (furthestAlong(from, r.angle, r.length) - goal).norm(); };
    const Eigen::Vector2d pb = replanAlong(a, rb.angle, rb.length), pc = replanAlong(a, rc.angle, rc.length);

    // (a) At n_a: M_a = {b, c, d}; b is the cheapest.
    const std::vector<NodeId> abc = x.expand(tree.root(), {rb, rc, rd});
    const NodeId b = abc[0], c = abc[1], d = abc[2];
    GoalSelectionResult r = x.selection.select(tree, tree.root(), goal);
    ASSERT_TRUE(r.selected());
    EXPECT_EQ(candidateSet(r), (std::set<NodeId>{b, c, d}));
    EXPECT_NEAR(candidate(r, b).cost, edge(rb) + toGo(a, rb), 1e-9);
    EXPECT_NEAR(candidate(r, c).cost, edge(rc) + toGo(a, rc), 1e-9);
    EXPECT_NEAR(candidate(r, d).cost, edge(rd) + toGo(a, rd), 1e-9);
    EXPECT_EQ(r.node, b);
    EXPECT_FALSE(r.backtracked);
    EXPECT_EQ(tree.node(b).status, NodeStatus::Visited);
    EXPECT_EQ(tree.visitedRegions().size(), 1u);
    EXPECT_TRUE(tree.inVisitedRegion(tree.node(b).replanPoint));

    // (b) At n_b: e, f, g extend; M_b = {c, e, f, g} with c, the parent's second-best child, reached back
    // through n_a: l_bc = l_e_ba + l_ac. A long wall makes e, f, g lead away, so c is chosen.
    const std::vector<NodeId> efg = x.expand(b, {re, rf, rg});
    ASSERT_EQ(tree.node(efg[0]).status, NodeStatus::Open);
    r = x.selection.select(tree, b, goal);
    EXPECT_EQ(candidateSet(r), (std::set<NodeId>{c, efg[0], efg[1], efg[2]}));
    EXPECT_NEAR(candidate(r, c).pathLength, edge(rb) + edge(rc), 1e-9);
    EXPECT_NEAR(candidate(r, c).cost, edge(rb) + edge(rc) + toGo(a, rc), 1e-9);
    EXPECT_NEAR(candidate(r, efg[0]).cost, edge(re) + toGo(pb, re), 1e-9);
    EXPECT_NEAR(candidate(r, efg[1]).cost, edge(rf) + toGo(pb, rf), 1e-9);
    EXPECT_NEAR(candidate(r, efg[2]).cost, edge(rg) + toGo(pb, rg), 1e-9);
    EXPECT_EQ(r.node, c);
    EXPECT_EQ(r.from, b);
    expectUpAndDown(tree, r.path, b, c);

    // (c) At n_c: h, i extend; b is visited, so M_c = {h, i, d}; h is chosen.
    const std::vector<NodeId> hi = x.expand(c, {rh, ri});
    const NodeId h = hi[0], i = hi[1];
    r = x.selection.select(tree, c, goal);
    EXPECT_EQ(candidateSet(r), (std::set<NodeId>{h, i, d}));
    EXPECT_NEAR(candidate(r, h).cost, edge(rh) + toGo(pc, rh), 1e-9);
    EXPECT_NEAR(candidate(r, i).cost, edge(ri) + toGo(pc, ri), 1e-9);
    EXPECT_NEAR(candidate(r, d).cost, edge(rc) + edge(rd) + toGo(a, rd), 1e-9);
    EXPECT_EQ(r.node, h);

    // (d) At n_h nothing extends: h is dead, D grows, and backtracking to n_c chooses i, because
    // l_ci < l_ca + l_ad.
    x.expand(h, {});
    EXPECT_EQ(tree.node(h).status, NodeStatus::Dead);
    EXPECT_EQ(tree.deadRegions().size(), 1u);
    r = x.selection.select(tree, h, goal);
    ASSERT_TRUE(r.selected());
    EXPECT_TRUE(r.backtracked);
    EXPECT_EQ(r.from, c);
    EXPECT_EQ(candidateSet(r), (std::set<NodeId>{i, d}));
    EXPECT_NEAR(candidate(r, i).pathLength, edge(ri), 1e-9);
    EXPECT_NEAR(candidate(r, d).pathLength, edge(rc) + edge(rd), 1e-9);
    EXPECT_LT(candidate(r, i).pathLength, candidate(r, d).pathLength);
    EXPECT_EQ(r.node, i);
    EXPECT_NEAR(r.cost, edge(ri) + toGo(pc, ri), 1e-9);
    // The corridor runs from the robot at n_h back to n_c and on to n_i.
    EXPECT_EQ(r.path.nodes, (std::vector<NodeId>{h, c, i}));
    expectUpAndDown(tree, r.path, h, i);
    EXPECT_NEAR(r.path.length, edge(rh) + edge(ri), 1e-9);
}

TEST(IntermediateGoalSelection, UShapedTrapIsLeftOnceItsNodeIsDead)
{
    // A U open towards the start: walls y = +-0.9 for x in [0.8, 2.6] and x = 2.6 between them. The goal lies
    // beyond its back wall.
    std::vector<Eigen::Vector2d> walls = wallPoints({0.8, 0.9}, {2.6, 0.9});
    for (const auto &part : {wallPoints({0.8, -0.9}, {2.6, -0.9}), wallPoints({2.6, -0.9}, {2.6, 0.9})})
        walls.insert(walls.end(), part.begin(), part.end());
    const Box2 trap(Eigen::Vector2d(0.8, -0.9), Eigen::Vector2d(2.6, 0.9));
    const Eigen::Vector2d goal(6.0, 0.0);
    TreeParams params = paperParams();
    params.siblingMergeAngle = 0.2;  // keep both directions into the trap
    Explorer x(params);
    FreeRegionTree &tree = x.tree;
    // Into the trap (t, t2, both cheaper) and around it (o).
    const std::vector<NodeId> root = x.expand(tree.root(), {{0.0, 2.4}, {-0.25, 2.0}, {1.2, 3.0}});
    const NodeId t = root[0], t2 = root[1], o = root[2];
    ASSERT_TRUE(trap.contains(tree.node(t).replanPoint));
    ASSERT_TRUE(trap.contains(tree.node(t2).replanPoint));
    GoalSelectionResult r = x.selection.select(tree, tree.root(), goal);
    ASSERT_EQ(r.node, t);
    EXPECT_LT(candidate(r, t2).cost, candidate(r, o).cost);

    // Inside: towards the side walls and the back wall the free space is too small for the robot; behind is
    // backwards. The node is dead and its region, bounded by the walls, joins D.
    EXPECT_TRUE(tree.deadRegions().empty());
    x.expand(t, {{M_PI / 2.0, 0.7}, {-M_PI / 2.0, 0.7}, {0.0, 1.1}, {M_PI, 3.0}}, walls);
    EXPECT_EQ(tree.node(t).status, NodeStatus::Dead);
    ASSERT_EQ(tree.deadRegions().size(), 1u);
    for (const Eigen::Vector2d &w : walls)
        EXPECT_FALSE(tree.deadRegions()[0].containsStrictly(w));
    EXPECT_TRUE(tree.inDeadRegion(tree.node(t2).replanPoint));

    // The next choice leaves the trap: t2, cheaper but inside D, is pruned; o goes around.
    r = x.selection.select(tree, t, goal);
    ASSERT_TRUE(r.selected());
    EXPECT_TRUE(r.backtracked);
    EXPECT_EQ(r.from, tree.root());
    EXPECT_EQ(r.node, o);
    EXPECT_EQ(candidateSet(r), std::set<NodeId>{o});
    EXPECT_EQ(tree.node(t2).status, NodeStatus::Pruned);
    EXPECT_EQ(tree.node(t2).pruneReason, PruneReason::History);
    EXPECT_FALSE(trap.contains(tree.node(o).replanPoint));
    EXPECT_EQ(r.path.nodes, (std::vector<NodeId>{t, tree.root(), o}));
    expectUpAndDown(tree, r.path, t, o);
}

TEST(IntermediateGoalSelection, ComingBackNearAVisitedRegionNeverReentersIt)
{
    TreeParams params = paperParams();
    params.siblingMergeAngle = 0.1;  // keep x and x2, 0.15 rad apart
    Explorer ex(params);
    FreeRegionTree &tree = ex.tree;
    const Eigen::Vector2d goal(6.0, 0.0);
    const std::vector<NodeId> first = ex.expand(tree.root(), {{0.0, 3.0}, {0.15, 3.0}, {1.0, 3.0}});
    const NodeId x = first[0], x2 = first[1], y = first[2];
    ASSERT_EQ(ex.selection.select(tree, tree.root(), goal).node, x);
    // x2's replan point lies in the region x left in V.
    EXPECT_TRUE(tree.inVisitedRegion(tree.node(x2).replanPoint));

    // Beyond x, x3 turns out to be a dead end.
    const NodeId x3 = ex.expand(x, {{0.5, 3.0}}).front();
    GoalSelectionResult r = ex.selection.select(tree, x, goal);
    EXPECT_EQ(r.node, x3);
    EXPECT_EQ(candidateSet(r), (std::set<NodeId>{x3, y}));  // x2 is inside V: not a candidate
    ex.expand(x3, {});
    ASSERT_EQ(tree.node(x3).status, NodeStatus::Dead);
    ASSERT_FALSE(tree.inDeadRegion(tree.node(x).replanPoint));

    // Backtracking to the root skips x2 (inside V) for y.
    r = ex.selection.select(tree, x3, goal);
    EXPECT_EQ(r.node, y);
    EXPECT_EQ(r.from, tree.root());
    EXPECT_EQ(tree.node(x2).status, NodeStatus::Pruned);
    EXPECT_EQ(tree.node(x2).pruneReason, PruneReason::History);

    // From y the robot comes back near x: a direction whose replan point is x's is pruned by V; another is kept.
    const Eigen::Vector2d py = tree.node(y).replanPoint, px = tree.node(x).replanPoint;
    const double back = std::atan2(px.y() - py.y(), px.x() - py.x());
    const std::vector<NodeId> fromY = ex.expand(y, {{back, (px - py).norm() / kEdgeFraction}, {1.5, 3.0}});
    EXPECT_LT((tree.node(fromY[0]).replanPoint - px).norm(), 1e-9);
    EXPECT_EQ(tree.node(fromY[0]).pruneReason, PruneReason::History);
    EXPECT_EQ(tree.node(fromY[1]).status, NodeStatus::Open);
    // And the tree never chooses a node inside V: the next choice is the other direction.
    r = ex.selection.select(tree, y, goal);
    EXPECT_EQ(r.node, fromY[1]);
    EXPECT_EQ(tree.node(x2).status, NodeStatus::Pruned);
    EXPECT_EQ(tree.node(fromY[0]).status, NodeStatus::Pruned);
}

TEST(IntermediateGoalSelection, DeadRootIsUnreachable)
{
    Explorer x;
    x.expand(x.tree.root(), {});
    EXPECT_EQ(x.tree.node(x.tree.root()).status, NodeStatus::Dead);
    const GoalSelectionResult r = x.selection.select(x.tree, x.tree.root(), Eigen::Vector2d(5.0, 0.0));
    EXPECT_FALSE(r.selected());
    EXPECT_EQ(r.status, GoalSelectionStatus::Unreachable);
    EXPECT_EQ(r.node, FreeRegionTree::NO_NODE);
    EXPECT_EQ(r.from, x.tree.root());
    EXPECT_TRUE(r.candidates.empty());
    EXPECT_TRUE(r.path.nodes.empty());
    EXPECT_EQ(r.cost, std::numeric_limits<double>::infinity());
}

TEST(IntermediateGoalSelection, RepeatedDeadEndsUpToTheRootEndUnreachable)
{
    // Every branch ends in a dead end three levels down; the robot explores them all, then there is nothing
    // left.
    Explorer x;
    FreeRegionTree &tree = x.tree;
    const Eigen::Vector2d goal(10.0, 0.0);
    x.expand(tree.root(), {{0.0, 2.0}, {2.1, 2.0}, {-2.1, 2.0}});
    NodeId current = tree.root();
    std::set<NodeId> chosen;
    GoalSelectionResult r;
    int selections = 0;
    for (; selections <= static_cast<int>(tree.size()) + 1; ++selections)
    {
        r = x.selection.select(tree, current, goal);
        if (!r.selected())
            break;
        EXPECT_TRUE(chosen.insert(r.node).second) << "node " << r.node << " chosen twice";
        current = r.node;
        const double heading = tree.node(current).direction.angle;
        if (tree.node(current).depth < 3)
            x.expand(current, {{heading + 0.6, 2.0}, {heading - 0.6, 2.0}});
        else
            x.expand(current, {});
    }
    EXPECT_FALSE(r.selected());
    EXPECT_GT(selections, 3);
    EXPECT_GT(tree.deadRegions().size(), 1u);
    for (const TreeNode &n : tree.nodes())
        EXPECT_NE(n.status, NodeStatus::Open) << n.id;
    // Asking again gives the same answer.
    EXPECT_FALSE(x.selection.select(tree, current, goal).selected());
    EXPECT_FALSE(x.selection.select(tree, tree.root(), goal).selected());
}

TEST(IntermediateGoalSelection, BacktrackingInATenThousandNodeTree)
{
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    std::uniform_real_distribution<double> length(1.5, 3.0);
    const IntermediateGoalSelection selection(paperParams());
    FreeRegionTree tree(Eigen::Vector2d::Zero());
    tree.reserve(10000);
    const auto grow = [&](NodeId parent)
    {
        const DirectedSequence s = along(tree.node(parent).replanPoint, angle(rng), length(rng));
        return tree.addChild(parent, s.first, s.second);
    };
    while (tree.size() < 9000)
        grow(std::uniform_int_distribution<NodeId>(0, tree.size() - 1)(rng));
    // A chain of 1000 nodes hanging from one of them, ending in a dead end.
    NodeId deadEnd = std::uniform_int_distribution<NodeId>(0, tree.size() - 1)(rng);
    while (tree.size() < 10000)
        deadEnd = grow(deadEnd);
    // Expanded nodes are visited, leaves are open, the chain's end is dead (V and D left empty).
    for (NodeId id = 1; id < tree.size(); ++id)
        if (!tree.node(id).children.empty())
            tree.markVisited(id, ConvexPolygon());
    tree.markDead(deadEnd, ConvexPolygon());
    const Eigen::Vector2d goal(50.0, 0.0);

    // Brute force: o is below x when every node strictly between them is visited.
    const auto below = [&](NodeId x, NodeId o)
    {
        for (NodeId p = tree.node(o).parent; p != FreeRegionTree::NO_NODE; p = tree.node(p).parent)
        {
            if (p == x)
                return true;
            if (tree.node(p).status != NodeStatus::Visited)
                return false;
        }
        return false;
    };
    std::vector<NodeId> open;
    for (const TreeNode &n : tree.nodes())
        if (n.status == NodeStatus::Open)
            open.push_back(n.id);
    NodeId from = tree.node(deadEnd).parent;
    std::vector<NodeId> expected;
    for (; from != FreeRegionTree::NO_NODE; from = tree.node(from).parent)
    {
        for (NodeId o : open)
            if (below(from, o))
                expected.push_back(o);
        if (!expected.empty())
            break;
    }
    ASSERT_FALSE(expected.empty());
    const auto cost = [&](NodeId o)
    { return tree.pathLength(from, o) + IntermediateGoalSelection::costToGo(tree.node(o), goal); };
    if (from != tree.root())
    {
        std::optional<NodeId> sibling;
        for (NodeId s : tree.node(tree.node(from).parent).children)
            if (s != from && tree.node(s).status == NodeStatus::Open && (!sibling || cost(s) < cost(*sibling)))
                sibling = s;
        if (sibling)
            expected.push_back(*sibling);
    }
    const NodeId best =
        *std::min_element(expected.begin(), expected.end(), [&](NodeId p, NodeId q) { return cost(p) < cost(q); });

    const GoalSelectionResult r = selection.select(tree, deadEnd, goal);
    ASSERT_TRUE(r.selected());
    EXPECT_TRUE(r.backtracked);
    EXPECT_EQ(r.from, from);
    EXPECT_EQ(candidateSet(r), std::set<NodeId>(expected.begin(), expected.end()));
    EXPECT_EQ(r.node, best);
    EXPECT_NEAR(r.cost, cost(best), 1e-9);
    EXPECT_EQ(r.path.nodes.front(), deadEnd);
    EXPECT_EQ(r.path.nodes.back(), best);
    EXPECT_GE(r.path.nodes.size(), 1000u);
    EXPECT_EQ(tree.node(best).status, NodeStatus::Visited);
}

TEST(IntermediateGoalSelection, RejectsBadInput)
{
    Explorer x;
    try
    {
        x.selection.select(x.tree, x.tree.root(), Eigen::Vector2d(std::nan(""), 0.0));
        FAIL() << "expected std::invalid_argument";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "IntermediateGoalSelection::select: goal is not finite");
    }
    EXPECT_THROW(x.selection.select(x.tree, 5, Eigen::Vector2d::Zero()), std::out_of_range);
    TreeParams params;
    params.visitedSeedHalfSize = 0.0;
    try
    {
        IntermediateGoalSelection selection(params);
        FAIL() << "expected std::invalid_argument";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "TreeParams: visitedSeedHalfSize must be positive and finite (got 0)");
    }
}

// The global choice: every open node of the tree is a candidate, costed by the drive and cost-to-go it is given,
// and those outside the current node's subtree pay the branch switch cost.
TEST(IntermediateGoalSelection, GlobalChoiceWeighsEveryOpenNodeWithItsCosts)
{
    Explorer x;
    FreeRegionTree &tree = x.tree;
    const Eigen::Vector2d goal(8.0, 0.0);
    const std::vector<NodeId> bcd = x.expand(tree.root(), {{0.0, 2.0}, {1.2, 2.0}, {-1.2, 2.0}});
    GlobalGoalCosts costs;
    costs.driveLength = [&tree](NodeId id) { return (tree.node(id).replanPoint - Eigen::Vector2d(0, 0)).norm(); };
    costs.costToGo = [&goal](const Eigen::Vector2d &p) { return 2.0 * (goal - p).norm(); };
    costs.branchSwitchCost = 0.0;
    GoalSelectionResult r = x.selection.selectGlobal(tree, tree.root(), goal, costs);
    ASSERT_TRUE(r.selected());
    EXPECT_EQ(r.node, bcd[0]);  // straight at the goal
    EXPECT_EQ(tree.node(bcd[0]).status, NodeStatus::Visited);
    // The drive to the replan point, the cost-to-go from C(Q_C), as in Algorithm 2.
    const Eigen::Vector2d pb = tree.node(bcd[0]).replanPoint;
    const Eigen::Vector2d qc = furthestAlong(Eigen::Vector2d(0, 0), 0.0, 2.0);
    EXPECT_LT((tree.node(bcd[0]).furthestPoint() - qc).norm(), 1e-12);
    EXPECT_NEAR(candidate(r, bcd[0]).cost, pb.norm() + 2.0 * (goal - qc).norm(), 1e-9);

    // At b, its children lead back (a wall ahead): the global choice may take c, a sibling, directly, and the
    // branch switch cost decides between c and b's own child when they are nearly equal.
    const std::vector<NodeId> ef = x.expand(bcd[0], {{1.4, 1.5}, {-1.4, 1.5}});
    ASSERT_EQ(tree.node(ef[0]).status, NodeStatus::Open);
    costs.costToGo = [&](const Eigen::Vector2d &p) { return p.y() > 0.5 ? 5.0 : 9.0; };
    costs.driveLength = [&](NodeId id) { return id == bcd[1] ? 1.9 : 1.0; };
    r = x.selection.selectGlobal(tree, bcd[0], goal, costs);
    EXPECT_EQ(candidateSet(r), (std::set<NodeId>{bcd[1], bcd[2], ef[0], ef[1]}));
    EXPECT_EQ(r.node, ef[0]);  // 1.0 + 5.0 below b against 1.9 + 5.0 for c
    EXPECT_FALSE(r.backtracked);

    costs.driveLength = [&](NodeId id) { return id == bcd[1] ? 0.5 : 1.0; };
    Explorer y;  // the same layout, again, to compare with and without the switch cost
    y.expand(y.tree.root(), {{0.0, 2.0}, {1.2, 2.0}, {-1.2, 2.0}});
    y.tree.markVisited(bcd[0], ConvexPolygon());
    y.expand(bcd[0], {{1.4, 1.5}, {-1.4, 1.5}});
    costs.branchSwitchCost = 1.0;
    r = y.selection.selectGlobal(y.tree, bcd[0], goal, costs);
    EXPECT_EQ(r.node, ef[0]);  // c is 0.5 m closer but pays 1 m for leaving b's subtree
    EXPECT_NEAR(candidate(r, bcd[1]).cost, 0.5 + 5.0 + 1.0, 1e-9);
    costs.branchSwitchCost = 0.0;
    r = x.selection.selectGlobal(tree, bcd[0], goal, costs);
    EXPECT_EQ(r.node, bcd[1]);
    EXPECT_TRUE(r.backtracked);
    EXPECT_EQ(r.path.nodes, (std::vector<NodeId>{bcd[0], tree.root(), bcd[1]}));
}

TEST(IntermediateGoalSelection, GlobalChoiceFallsBackToTheTreeWhereNoDriveIsKnown)
{
    Explorer x;
    FreeRegionTree &tree = x.tree;
    const std::vector<NodeId> b = x.expand(tree.root(), {{0.0, 2.0}});
    GlobalGoalCosts costs;
    costs.driveLength = [](NodeId) { return std::numeric_limits<double>::infinity(); };
    costs.costToGo = [](const Eigen::Vector2d &) { return std::numeric_limits<double>::infinity(); };
    const Eigen::Vector2d goal(8.0, 0.0);
    const GoalSelectionResult r = x.selection.selectGlobal(tree, tree.root(), goal, costs);
    ASSERT_TRUE(r.selected());
    EXPECT_NEAR(candidate(r, b[0]).pathLength, tree.pathLength(tree.root(), b[0]), 1e-12);
    // Enclosed by what was seen: still a candidate, after the straight line and a large penalty.
    EXPECT_GT(candidate(r, b[0]).costToGo, 1e3);
    EXPECT_THROW(x.selection.selectGlobal(tree, tree.root(), Eigen::Vector2d(NAN, 0.0), costs), std::invalid_argument);
}
