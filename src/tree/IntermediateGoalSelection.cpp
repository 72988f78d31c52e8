#include "ompl_frtree/tree/IntermediateGoalSelection.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace ompl_frtree
{
    namespace
    {
        GoalCandidate costed(const FreeRegionTree &tree, NodeId from, NodeId id, const Eigen::Vector2d &goal)
        {
            GoalCandidate c;
            c.node = id;
            c.pathLength = tree.pathLength(from, id);
            c.costToGo = IntermediateGoalSelection::costToGo(tree.node(id), goal);
            c.cost = c.pathLength + c.costToGo;
            return c;
        }

        bool cheaper(const GoalCandidate &a, const GoalCandidate &b)
        {
            return a.cost < b.cost || (a.cost == b.cost && a.node < b.node);
        }
    }  // namespace

    IntermediateGoalSelection::IntermediateGoalSelection(const TreeParams &params) : params_(params)
    {
        params_.validate();
    }

    double IntermediateGoalSelection::costToGo(const TreeNode &node, const Eigen::Vector2d &goal)
    {
        const ConvexPolygon &furthest = node.sequence.regions[2];
        const Eigen::Vector2d &from = furthest.isEmpty() ? node.replanPoint : furthest.centroid();
        return (goal - from).norm();
    }

    ConvexPolygon IntermediateGoalSelection::visitedRegion(const TreeNode &node) const
    {
        const Eigen::Vector2d half = Eigen::Vector2d::Constant(params_.visitedSeedHalfSize);
        const ConvexPolygon square = ConvexPolygon::fromBox(Box2(node.replanPoint - half, node.replanPoint + half));
        const ConvexPolygon &middle = node.sequence.regions[1];
        return middle.isEmpty() ? square : square.intersection(middle);
    }

    bool IntermediateGoalSelection::feasible(FreeRegionTree &tree, NodeId id) const
    {
        const TreeNode &n = tree.node(id);
        if (n.status != NodeStatus::Open)
            return false;
        if (!tree.inHistory(n.replanPoint))
            return true;
        tree.markPruned(id, PruneReason::History);
        return false;
    }

    void IntermediateGoalSelection::collectBelow(FreeRegionTree &tree, NodeId n, NodeId skip,
                                                 const Eigen::Vector2d &goal,
                                                 std::vector<GoalCandidate> &candidates) const
    {
        // Depth-first through visited nodes (only they have been expanded); an explicit stack keeps a deep
        // tree from exhausting the call stack.
        std::vector<NodeId> stack{n};
        while (!stack.empty())
        {
            const NodeId id = stack.back();
            stack.pop_back();
            for (NodeId c : tree.node(id).children)
            {
                if (c == skip)
                    continue;
                if (tree.node(c).status == NodeStatus::Visited)
                    stack.push_back(c);
                else if (feasible(tree, c))
                    candidates.push_back(costed(tree, n, c, goal));
            }
        }
    }

    void IntermediateGoalSelection::collectBestSibling(FreeRegionTree &tree, NodeId n, const Eigen::Vector2d &goal,
                                                       std::vector<GoalCandidate> &candidates) const
    {
        const NodeId parent = tree.node(n).parent;
        if (parent == FreeRegionTree::NO_NODE)
            return;
        std::optional<GoalCandidate> best;
        for (NodeId s : tree.node(parent).children)
            if (s != n && feasible(tree, s))
            {
                const GoalCandidate c = costed(tree, n, s, goal);
                if (!best || cheaper(c, *best))
                    best = c;
            }
        if (best)
            candidates.push_back(*best);
    }

    GoalSelectionResult IntermediateGoalSelection::select(FreeRegionTree &tree, NodeId current,
                                                          const Eigen::Vector2d &goal) const
    {
        if (!std::isfinite(goal.x()) || !std::isfinite(goal.y()))
            throw std::invalid_argument("IntermediateGoalSelection::select: goal is not finite");
        GoalSelectionResult result;
        NodeId n = current;
        if (tree.node(current).status != NodeStatus::Dead)
        {
            collectBelow(tree, n, FreeRegionTree::NO_NODE, goal, result.candidates);
            collectBestSibling(tree, n, goal, result.candidates);
        }
        // Backtracking (Algorithm 2, lines 1-4): up to the nearest ancestor with a feasible node below it. The
        // branch we come from was searched already, so each node is examined once.
        while (result.candidates.empty() && n != tree.root())
        {
            result.backtracked = true;
            const NodeId from = n;
            n = tree.node(n).parent;
            collectBelow(tree, n, from, goal, result.candidates);
            if (!result.candidates.empty())
                collectBestSibling(tree, n, goal, result.candidates);
        }
        result.from = n;
        if (result.candidates.empty())
            return result;

        std::sort(result.candidates.begin(), result.candidates.end(), cheaper);
        const GoalCandidate &chosen = result.candidates.front();
        result.status = GoalSelectionStatus::Selected;
        result.node = chosen.node;
        result.cost = chosen.cost;
        tree.markVisited(chosen.node, visitedRegion(tree.node(chosen.node)));
        result.path = tree.path(current, chosen.node);
        return result;
    }
}  // namespace ompl_frtree
