#include "ompl_frtree/tree/IntermediateGoalSelection.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace ompl_frtree
{
    namespace
    {
        // Added to the straight-line cost-to-go of a candidate the seen obstacles seem to enclose (m).
        constexpr double kEnclosedPenalty = 1e4;

        // Algorithm 2's cost (through the tree from \e from + straight line), or the given estimates where they
        // know an answer.
        GoalCandidate costed(const FreeRegionTree &tree, NodeId from, NodeId id, const Eigen::Vector2d &goal,
                             const GlobalGoalCosts *costs)
        {
            GoalCandidate c;
            c.node = id;
            const TreeNode &n = tree.node(id);
            c.pathLength = costs ? costs->driveLength(id) : tree.pathLength(from, id);
            if (!std::isfinite(c.pathLength))
                c.pathLength = tree.pathLength(from, id);
            c.costToGo = costs ? IntermediateGoalSelection::costToGo(n, goal, costs->costToGo)
                               : IntermediateGoalSelection::costToGo(n, goal);
            c.cost = c.pathLength + (costs ? costs->costToGoWeight : 1.0) * c.costToGo;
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
        return (goal - node.furthestPoint()).norm();
    }

    double IntermediateGoalSelection::costToGo(const TreeNode &node, const Eigen::Vector2d &goal,
                                               const std::function<double(const Eigen::Vector2d &)> &estimate)
    {
        const double estimated = estimate(node.furthestPoint());
        return std::isfinite(estimated) ? estimated : costToGo(node, goal) + kEnclosedPenalty;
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
        if (!tree.inHistory(params_.historyAtFurthestRegion ? n.furthestPoint() : n.replanPoint))
            return true;
        tree.markPruned(id, PruneReason::History);
        return false;
    }

    void IntermediateGoalSelection::collectBelow(FreeRegionTree &tree, NodeId n, NodeId skip,
                                                 const Eigen::Vector2d &goal, const GlobalGoalCosts *costs,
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
                    candidates.push_back(costed(tree, n, c, goal, costs));
            }
        }
    }

    void IntermediateGoalSelection::collectBestSibling(FreeRegionTree &tree, NodeId n, const Eigen::Vector2d &goal,
                                                       const GlobalGoalCosts *costs,
                                                       std::vector<GoalCandidate> &candidates) const
    {
        const NodeId parent = tree.node(n).parent;
        if (parent == FreeRegionTree::NO_NODE)
            return;
        std::optional<GoalCandidate> best;
        for (NodeId s : tree.node(parent).children)
            if (s != n && feasible(tree, s))
            {
                const GoalCandidate c = costed(tree, n, s, goal, costs);
                if (!best || cheaper(c, *best))
                    best = c;
            }
        if (best)
            candidates.push_back(*best);
    }

    GoalSelectionResult IntermediateGoalSelection::select(FreeRegionTree &tree, NodeId current,
                                                          const Eigen::Vector2d &goal,
                                                          const GlobalGoalCosts *costs) const
    {
        if (!std::isfinite(goal.x()) || !std::isfinite(goal.y()))
            throw std::invalid_argument("IntermediateGoalSelection::select: goal is not finite");
        GoalSelectionResult result;
        NodeId n = current;
        if (tree.node(current).status != NodeStatus::Dead)
        {
            collectBelow(tree, n, FreeRegionTree::NO_NODE, goal, costs, result.candidates);
            collectBestSibling(tree, n, goal, costs, result.candidates);
        }
        // Backtracking (Algorithm 2, lines 1-4): up to the nearest ancestor with a feasible node below it. The
        // branch we come from was searched already, so each node is examined once.
        while (result.candidates.empty() && n != tree.root())
        {
            result.backtracked = true;
            const NodeId from = n;
            n = tree.node(n).parent;
            collectBelow(tree, n, from, goal, costs, result.candidates);
            if (!result.candidates.empty())
                collectBestSibling(tree, n, goal, costs, result.candidates);
        }
        result.from = n;
        choose(tree, current, result);
        return result;
    }

    GoalSelectionResult IntermediateGoalSelection::selectGlobal(FreeRegionTree &tree, NodeId current,
                                                                const Eigen::Vector2d &goal,
                                                                const GlobalGoalCosts &costs) const
    {
        if (!std::isfinite(goal.x()) || !std::isfinite(goal.y()))
            throw std::invalid_argument("IntermediateGoalSelection::selectGlobal: goal is not finite");
        tree.node(current);  // std::out_of_range for a bad id
        GoalSelectionResult result;
        result.from = current;
        for (const TreeNode &n : tree.nodes())
        {
            if (!feasible(tree, n.id))
                continue;
            GoalCandidate c = costed(tree, current, n.id, goal, &costs);
            if (tree.lowestCommonAncestor(current, n.id) != current)
                c.cost += costs.branchSwitchCost;
            result.candidates.push_back(c);
        }
        choose(tree, current, result);
        result.backtracked = result.selected() && tree.lowestCommonAncestor(current, result.node) != current;
        return result;
    }

    void IntermediateGoalSelection::choose(FreeRegionTree &tree, NodeId current, GoalSelectionResult &result) const
    {
        if (result.candidates.empty())
            return;
        std::sort(result.candidates.begin(), result.candidates.end(), cheaper);
        const GoalCandidate &chosen = result.candidates.front();
        result.status = GoalSelectionStatus::Selected;
        result.node = chosen.node;
        result.cost = chosen.cost;
        tree.markVisited(chosen.node, visitedRegion(tree.node(chosen.node)));
        result.path = tree.path(current, chosen.node);
    }
}  // namespace ompl_frtree
