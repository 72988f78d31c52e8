#ifndef OMPL_FRTREE_TREE_INTERMEDIATE_GOAL_SELECTION_
#define OMPL_FRTREE_TREE_INTERMEDIATE_GOAL_SELECTION_

#include <functional>
#include <limits>
#include <vector>

#include "ompl_frtree/tree/FreeRegionTree.h"
#include "ompl_frtree/tree/TreeParams.h"

namespace ompl_frtree
{
    /** \brief A candidate intermediate goal of the set M with its cost. */
    struct GoalCandidate
    {
        NodeId node{0};          ///< the candidate
        double pathLength{0.0};  ///< through the tree, from the node the costs are measured from
        double costToGo{0.0};    ///< straight line from C(Q_C) of the candidate to the goal
        double cost{0.0};        ///< pathLength + costToGo
    };

    /** \brief Whether a goal was selected. */
    enum class GoalSelectionStatus
    {
        Selected,    ///< an intermediate goal was chosen
        Unreachable  ///< nothing is left to explore: the goal is unreachable from what was seen
    };

    /** \brief The outcome of Algorithm 2. */
    struct GoalSelectionResult
    {
        /** \brief Selected or Unreachable. */
        GoalSelectionStatus status{GoalSelectionStatus::Unreachable};

        /** \brief The chosen node n_j (FreeRegionTree::NO_NODE when unreachable). */
        NodeId node{FreeRegionTree::NO_NODE};

        /** \brief Its cost (+infinity when unreachable). */
        double cost{std::numeric_limits<double>::infinity()};

        /** \brief The node the candidates were gathered at and the costs measured from: the current node, or
            the ancestor that backtracking reached. */
        NodeId from{FreeRegionTree::NO_NODE};

        /** \brief True iff the current node offered nothing and the search walked up the tree. */
        bool backtracked{false};

        /** \brief The candidate set M sorted by increasing cost (ties by id). */
        std::vector<GoalCandidate> candidates;

        /** \brief From the robot's current node to the chosen node through the tree: the nodes, the corridor of
            regions (including the way back up when the choice is not below the current node) and the reference
            polyline. Empty when unreachable. */
        TreePath path;

        /** \brief True iff a goal was selected. */
        bool selected() const { return status == GoalSelectionStatus::Selected; }
    };

    /** \brief What the global choice of the intermediate goal needs to cost a candidate node. */
    struct GlobalGoalCosts
    {
        /** \brief Length of the drive from the robot to the node's replan point through the free regions seen so
            far (+infinity: no known way; the length through the tree is used instead). */
        std::function<double(NodeId)> driveLength;

        /** \brief Estimated length from a point to the goal around the obstacles seen so far. */
        std::function<double(const Eigen::Vector2d &)> costToGo;

        /** \brief The cost-to-go counts this many times the drive (>= 1: a weighted A* choice, greedier toward
            the goal, explores fewer frontiers whose optimistic estimate is low only because their way is unseen). */
        double costToGoWeight{1.0};

        /** \brief Added to every candidate that is not below the current node: leaving the branch the robot
            explores must pay, so two frontiers of nearly equal cost do not take turns (m). */
        double branchSwitchCost{0.0};
    };

    /** \brief Algorithm 2 of the paper (Intermediate Goal Selection) with backtracking. The candidates at a node
        n are the feasible nodes below it (open, replan point outside V and D; at a freshly expanded node, its
        kept children) plus the best feasible sibling of n reached through n's parent (the paper's second-best
        child of the parent). When the current node is dead or offers nothing, the search walks up to the
        nearest ancestor with a feasible node below it. The cheapest candidate, by length through the tree plus
        the straight line from the centre of its furthest region to the goal, is marked visited and its seed
        region joins V. */
    class IntermediateGoalSelection
    {
    public:
        /** \brief Throws std::invalid_argument naming the field when \e params is invalid. */
        explicit IntermediateGoalSelection(const TreeParams &params = TreeParams());

        /** \brief Select the next intermediate goal from \e current (where the robot is) towards \e goal.
            Open nodes found inside V or D on the way are marked pruned (History). Throws std::out_of_range for
            a bad id and std::invalid_argument when \e goal is not finite. Never loops: each node is examined at
            most once per call. With \e costs, Algorithm 2's candidates are ranked by those estimates (drive from
            the robot, weighted cost-to-go) instead of the tree path and the straight line. */
        GoalSelectionResult select(FreeRegionTree &tree, NodeId current, const Eigen::Vector2d &goal,
                                   const GlobalGoalCosts *costs = nullptr) const;

        /** \brief The global choice: over every feasible open node of the tree (not only those below the current
            node), the one with the least drive length from the robot plus cost-to-go from its
           TreeNode::furthestPoint(), both from \e costs (plus the branch switch cost where it applies). Marks the
           choice visited like select(); the result's path is the route through the tree (a fallback corridor), from is
           \e current, and backtracked says whether the choice lies outside the current node's subtree. */
        GoalSelectionResult selectGlobal(FreeRegionTree &tree, NodeId current, const Eigen::Vector2d &goal,
                                         const GlobalGoalCosts &costs) const;

        /** \brief The estimated cost-to-go of \e node: the straight line from C(Q_C) to \e goal (unknown space
            assumed free); from the replan point when Q_C is empty. */
        static double costToGo(const TreeNode &node, const Eigen::Vector2d &goal);

        /** \brief The cost-to-go of \e node by \e estimate at C(Q_C). Where the estimate is infinite (the seen
            obstacles seem to enclose C(Q_C)), the straight line plus a penalty that ranks the node after every
            other one while keeping it selectable. */
        static double costToGo(const TreeNode &node, const Eigen::Vector2d &goal,
                               const std::function<double(const Eigen::Vector2d &)> &estimate);

        /** \brief The region that joins V when \e node is chosen: the square of half-size
            TreeParams::visitedSeedHalfSize at its replan point, clipped to its Q_B (known to be free). */
        ConvexPolygon visitedRegion(const TreeNode &node) const;

        /** \brief The parameters in use. */
        const TreeParams &params() const { return params_; }

    private:
        /** \brief Appends the feasible nodes below \e n, not under \e skip, as candidates costed from \e n. */
        void collectBelow(FreeRegionTree &tree, NodeId n, NodeId skip, const Eigen::Vector2d &goal,
                          const GlobalGoalCosts *costs, std::vector<GoalCandidate> &candidates) const;

        /** \brief Appends the cheapest feasible sibling of \e n (if any), costed from \e n. */
        void collectBestSibling(FreeRegionTree &tree, NodeId n, const Eigen::Vector2d &goal,
                                const GlobalGoalCosts *costs, std::vector<GoalCandidate> &candidates) const;

        /** \brief Sorts the candidates, marks the cheapest visited and fills the result's choice and path. */
        void choose(FreeRegionTree &tree, NodeId current, GoalSelectionResult &result) const;

        /** \brief True iff \e id is open and outside V and D; an open node inside them is marked pruned. */
        bool feasible(FreeRegionTree &tree, NodeId id) const;

        TreeParams params_;
    };
}  // namespace ompl_frtree

#endif
