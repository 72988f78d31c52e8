#ifndef OMPL_FRTREE_TREE_FREE_REGION_TREE_
#define OMPL_FRTREE_TREE_FREE_REGION_TREE_

#include <array>
#include <cstddef>
#include <limits>
#include <vector>

#include "ompl_frtree/decomposition/RegionSequenceBuilder.h"
#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/perception/InterestingDirectionExtractor.h"

namespace ompl_frtree
{
    /** \brief Index of a node in a FreeRegionTree (its position in the node storage; never reused). */
    using NodeId = std::size_t;

    /** \brief The state of a node. */
    enum class NodeStatus
    {
        Open,     ///< extended and kept by pruning, not yet chosen: a candidate intermediate goal
        Visited,  ///< chosen as an intermediate goal (the root counts as visited: the robot starts there)
        Dead,     ///< expanded and nothing survived pruning: a dead end, its region is in D
        Pruned    ///< removed by pruning (see TreeNode::pruneReason); kept in storage for logs and drawing
    };

    /** \brief Why pruning removed a child (None: it was kept). */
    enum class PruneReason
    {
        None,               ///< kept
        InvalidSequence,    ///< an empty region, consecutive regions without common interior, or a non-finite value
        BackwardAngle,      ///< direction too far from the robot's travel direction
        History,            ///< replan point inside a visited (V) or dead-end (D) region
        Area,               ///< a region or a consecutive intersection smaller than the footprint's area
        NarrowPassage,      ///< the narrowest separating segment Q_A -> Q_B or Q_B -> Q_C is below the minimum width
        RegionWidth,        ///< a region or a consecutive intersection narrower than the footprint's minimum width
        MergedWithSibling,  ///< a preferred sibling points in nearly the same direction
        HandOver            ///< no placement of the footprint in a hand-over of its regions, even bridged (planner)
    };

    /** \brief A short name of \e status ("open", "visited", "dead", "pruned"). */
    const char *toString(NodeStatus status);

    /** \brief A short name of \e reason ("none", "invalid sequence", "backward angle", "history", "area",
        "narrow passage", "region width", "merged with sibling", "hand-over"). */
    const char *toString(PruneReason reason);

    /** \brief True for the reasons that test the robot's footprint against the regions: area, narrow passage,
        region width and hand-over. */
    bool testsTheFootprint(PruneReason reason);

    /** \brief A node of the tree of free regions: a direction explored from its parent's replan point with the
        free regions along it (paper, Sec. "Dynamic Tree Update"). */
    struct TreeNode
    {
        /** \brief This node's id. */
        NodeId id{0};

        /** \brief The parent's id; FreeRegionTree::NO_NODE for the root. */
        NodeId parent{std::numeric_limits<NodeId>::max()};

        /** \brief Children in the order they were added (including pruned ones). */
        std::vector<NodeId> children;

        /** \brief The interesting direction this node explores (unused for the root). */
        InterestingDirection direction;

        /** \brief The free regions {Q_A, Q_B, Q_C} along the direction (empty polygons for the root). */
        RegionSequence sequence;

        /** \brief The consecutive intersections {Q_A ∩ Q_B, Q_B ∩ Q_C}, computed once when the node is added. */
        std::array<ConvexPolygon, 2> intersections;

        /** \brief The replan point p^r = C(Q_B); the start position for the root. */
        Eigen::Vector2d replanPoint{0.0, 0.0};

        /** \brief Open, visited, dead or pruned. */
        NodeStatus status{NodeStatus::Open};

        /** \brief Why the node was pruned (None unless status is Pruned). */
        PruneReason pruneReason{PruneReason::None};

        /** \brief True once Algorithm 1 has run at this node (its children were added and pruned). */
        bool expanded{false};

        /** \brief The edge e from the parent: parent replan point -> C(Q_A) -> C(Q_A ∩ Q_B) -> C(Q_B), the
            reference path through the regions (empty for the root). */
        std::vector<Eigen::Vector2d> edge;

        /** \brief Length of the edge polyline, l_e. */
        double edgeLength{0.0};

        /** \brief Sum of the edge lengths from the root to this node. */
        double rootDistance{0.0};

        /** \brief Number of edges from the root. */
        std::size_t depth{0};

        /** \brief True iff the node has no parent. */
        bool isRoot() const { return parent == std::numeric_limits<NodeId>::max(); }

        /** \brief Where the node's direction leads: C(Q_C), or the replan point when Q_C is empty. */
        const Eigen::Vector2d &furthestPoint() const
        {
            return sequence.regions[2].isEmpty() ? replanPoint : sequence.regions[2].centroid();
        }
    };

    /** \brief A route through the tree between two nodes, up to their lowest common ancestor and down again. */
    struct TreePath
    {
        /** \brief The nodes from the first to the last, both included, through the lowest common ancestor. */
        std::vector<NodeId> nodes;

        /** \brief The lowest common ancestor (an element of nodes). */
        NodeId apex{std::numeric_limits<NodeId>::max()};

        /** \brief The free regions to traverse, in order: on the way up each node's Q_B then Q_A (the way it was
            entered, reversed), on the way down each node's Q_A then Q_B. */
        std::vector<ConvexPolygon> corridor;

        /** \brief The reference polyline: the edges reversed on the way up, then the edges on the way down. */
        std::vector<Eigen::Vector2d> polyline;

        /** \brief Length through the tree (sum of the traversed edge lengths). */
        double length{0.0};
    };

    /** \brief The tree of free regions T rooted at the start position, with the visited regions V and the
        dead-end regions D. Nodes are stored in a vector and addressed by id; they are never removed (pruned
        ones keep status Pruned). Every function taking a NodeId throws std::out_of_range for an id that is
        not in the tree. */
    class FreeRegionTree
    {
    public:
        /** \brief The parent of the root. */
        static constexpr NodeId NO_NODE = std::numeric_limits<NodeId>::max();

        /** \brief A tree with only the root at \e start (status Visited). Throws std::invalid_argument when
            \e start is not finite. */
        explicit FreeRegionTree(const Eigen::Vector2d &start);

        /** \brief The root's id (0). */
        NodeId root() const { return 0; }

        /** \brief Number of nodes, pruned ones included. */
        std::size_t size() const { return nodes_.size(); }

        /** \brief The node with id \e id. */
        const TreeNode &node(NodeId id) const;

        /** \brief All nodes, indexed by id. */
        const std::vector<TreeNode> &nodes() const { return nodes_; }

        /** \brief Reserve storage for \e n nodes. */
        void reserve(std::size_t n) { nodes_.reserve(n); }

        /** \brief Add an Open child of \e parent exploring \e direction with the regions \e sequence; computes
            the intersections and the edge. Throws std::invalid_argument when the replan point is not finite.
            Returns the new id. */
        NodeId addChild(NodeId parent, const InterestingDirection &direction, const RegionSequence &sequence);

        /** \brief Mark \e id visited; \e region (if not empty) joins V. */
        void markVisited(NodeId id, const ConvexPolygon &region);

        /** \brief A chosen node the robot did not reach (its drive was cut short) becomes a candidate again: Visited
            back to Open; the region its choice added to V stays. Throws std::logic_error unless \e id is Visited and
            not expanded. */
        void markOpenAgain(NodeId id);

        /** \brief Mark \e id dead; \e region (if not empty) joins D. */
        void markDead(NodeId id, const ConvexPolygon &region);

        /** \brief Mark \e id pruned for \e reason. */
        void markPruned(NodeId id, PruneReason reason);

        /** \brief Give pruned node \e id a second chance: Open again (pruneReason None), and its dead ancestors
            (up to the first one that is not dead) visited again, so the tree search reaches it through them; their
            dead-end regions stay in D. Throws std::out_of_range for a bad id and
            std::logic_error unless \e id is Pruned. */
        void reopen(NodeId id);

        /** \brief Record that Algorithm 1 ran at \e id. */
        void markExpanded(NodeId id);

        /** \brief Add a region to V without changing any node (e.g. the start region). Empty regions are
            ignored. */
        void addVisitedRegion(const ConvexPolygon &region);

        /** \brief The visited regions V. */
        const std::vector<ConvexPolygon> &visitedRegions() const { return visited_.regions; }

        /** \brief The dead-end regions D. */
        const std::vector<ConvexPolygon> &deadRegions() const { return dead_.regions; }

        /** \brief True iff \e p lies in a region of V. */
        bool inVisitedRegion(const Eigen::Vector2d &p) const { return visited_.contains(p); }

        /** \brief True iff \e p lies in a region of D. */
        bool inDeadRegion(const Eigen::Vector2d &p) const { return dead_.contains(p); }

        /** \brief True iff \e p lies in a region of V or D. */
        bool inHistory(const Eigen::Vector2d &p) const { return inVisitedRegion(p) || inDeadRegion(p); }

        /** \brief The deepest node that is an ancestor of (or equal to) both \e a and \e b. */
        NodeId lowestCommonAncestor(NodeId a, NodeId b) const;

        /** \brief Length through the tree from \e from to \e to: l(from, lca) + l(lca, to). */
        double pathLength(NodeId from, NodeId to) const;

        /** \brief The nodes from \e from to \e to through their lowest common ancestor, both included. */
        std::vector<NodeId> pathNodes(NodeId from, NodeId to) const;

        /** \brief The route from \e from to \e to: nodes, corridor of regions, reference polyline, length. */
        TreePath path(NodeId from, NodeId to) const;

        /** \brief The edge polyline from \e from through C(Q_A), C(Q_A ∩ Q_B) to the replan point of
            \e sequence; empty regions contribute no point. */
        static std::vector<Eigen::Vector2d> edgePolyline(const Eigen::Vector2d &from, const RegionSequence &sequence,
                                                         const ConvexPolygon &intersectionAB);

    private:
        /** \brief A set of regions with their bounding boxes, for a quick rejection in point queries. */
        struct RegionSet
        {
            std::vector<ConvexPolygon> regions;
            std::vector<Box2> boxes;

            void add(const ConvexPolygon &region);
            bool contains(const Eigen::Vector2d &p) const;
        };

        TreeNode &mutableNode(NodeId id);

        std::vector<TreeNode> nodes_;
        RegionSet visited_;
        RegionSet dead_;
    };
}  // namespace ompl_frtree

#endif
