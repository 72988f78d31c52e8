#ifndef OMPL_FRTREE_TREE_DYNAMIC_TREE_UPDATE_
#define OMPL_FRTREE_TREE_DYNAMIC_TREE_UPDATE_

#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "ompl_frtree/decomposition/RegionSequenceBuilder.h"
#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/geometry/Scan.h"
#include "ompl_frtree/perception/FeaturePointExtractor.h"
#include "ompl_frtree/perception/InterestingDirectionExtractor.h"
#include "ompl_frtree/tree/FreeRegionTree.h"
#include "ompl_frtree/tree/TreeParams.h"

namespace ompl_frtree
{
    /** \brief The outcome of pruning for one child. */
    struct ChildVerdict
    {
        NodeId node{0};                         ///< the child
        PruneReason reason{PruneReason::None};  ///< None: kept
    };

    /** \brief What prune() did at a node. */
    struct PruneReport
    {
        /** \brief One verdict per child that was open when pruning started, in child order. */
        std::vector<ChildVerdict> verdicts;

        /** \brief True iff no child survived and the node was marked dead (its seed region joined D). */
        bool nodeDead{false};

        /** \brief The ids of the kept children. */
        std::vector<NodeId> kept() const;
    };

    /** \brief What expand() did at a node: Algorithm 1 lines 1-8. */
    struct ExpansionReport
    {
        std::vector<FeaturePoint> featurePoints;       ///< line 1
        std::vector<InterestingDirection> directions;  ///< line 2
        std::vector<NodeId> children;                  ///< lines 3-4: one child per direction
        PruneReport prune;                             ///< lines 5-8
    };

    /** \brief How one scan (one view from the node's place) enters Algorithm 1. */
    struct ExpansionView
    {
        /** \brief The scan's visible boundary points to build the regions from (e.g. closed around the robot's own
            place, see visibleBoundaryPoints); null: visibleBoundaryPoints(scan, TreeParams::boundarySpacing). Not
            owned; must outlive the call. */
        const std::vector<Eigen::Vector2d> *boundary{nullptr};
        /** \brief Whether the node is declared dead when none of its children survives. False when more views
            may follow (a sensor with a limited field of view that can still turn to look): settle() decides
            later. */
        bool final{true};
        /** \brief The way of least cost-to-go from the scan's position (CostToGoField::wayFrom), or empty. The part
            of it the scan sees free (from its start), if at least 0.6 m long, is one more direction,
            DirectionRule::Guide: its regions are built along that part (RegionSequenceBuilder::buildAlong), it is
            tested only for the drive to its C(Q_B) (as TreeParams::onlyTheDrive), it neither merges with nor
            absorbs its siblings (its angle is only the way's first leg), and it does not stand in for the rules'
            directions: the sampled ones are still tried when it is all that survives. */
        std::vector<Eigen::Vector2d> guideWay;
        /** \brief Asked when the guide's child fails a test of the footprint (area, narrow passage, region width,
            hand-over) with that child and the reason: another way to guide along (e.g. the field's way once it
            knows the first way's pinch is too tight), or empty to stop. The failed child stays pruned. At most
            TreeParams::maxGuides guides per view. */
        std::function<std::vector<Eigen::Vector2d>(const TreeNode &, PruneReason)> nextGuideWay;
    };

    /** \brief An interesting direction with the region sequence built along it: the material of one child. */
    using DirectedSequence = std::pair<InterestingDirection, RegionSequence>;

    /** \brief Algorithm 1 of the paper (Dynamic Tree Update): at the node where the robot is, extend a child per
        interesting direction of the scan, then prune the children this robot cannot traverse (area, narrow
        passage, region width), that lead back into visited or dead-end regions (history) or backwards (angle),
        and merge near-duplicate siblings. A node with no surviving child is dead and its seed region joins D. */
    class DynamicTreeUpdate
    {
    public:
        /** \brief Throws std::invalid_argument naming the parameter when any parameter set is invalid. */
        explicit DynamicTreeUpdate(const Footprint &footprint, const TreeParams &params = TreeParams(),
                                   const FeaturePointParams &featureParams = FeaturePointParams(),
                                   const DirectionParams &directionParams = DirectionParams(),
                                   const RegionSequenceParams &sequenceParams = RegionSequenceParams());

        /** \brief Algorithm 1 at \e nodeId with the scan taken there: feature points, interesting directions
            (with \e goal when in line of sight), a region sequence per direction against the scan's visible
            boundary points, then prune() with the travel direction of travelDirection(). The sampled directions
            (DirectionParams::sampledDirections) are a fallback: their children are added and pruned only when
            none of the rules' children survives. At the root, the seed
            region of the start joins V first (once). Throws std::out_of_range for a bad id,
            std::logic_error when the node was already expanded or is not visited (an open or pruned node has
            not been reached), and std::invalid_argument for a malformed scan (from the perception layer). */
        ExpansionReport expand(FreeRegionTree &tree, NodeId nodeId, const Scan &scan,
                               const std::optional<Eigen::Vector2d> &goal = std::nullopt,
                               const ExpansionView &view = ExpansionView()) const;

        /** \brief A further view at \e nodeId, already expanded (a sensor with a limited field of view turned to
            look elsewhere from the node's place): Algorithm 1 as in expand() on \e scan, adding children; only the
            new ones are judged, and one pointing within the merge angle of an open child of an earlier view is
            merged into it. The sampled directions are tried only if no child of the node is alive. Throws
            std::logic_error unless the node is expanded and visited. */
        ExpansionReport addView(FreeRegionTree &tree, NodeId nodeId, const Scan &scan,
                                const std::optional<Eigen::Vector2d> &goal = std::nullopt,
                                const ExpansionView &view = ExpansionView()) const;

        /** \brief Once no further view will come: if no child of \e nodeId is open or visited, mark it dead with
            its seed region (grown against \e obstacles) in D, as pruning does. Returns true iff it is dead. */
        bool settle(FreeRegionTree &tree, NodeId nodeId, const std::vector<Eigen::Vector2d> &obstacles) const;

        /** \brief True iff some child of \e nodeId is open or visited (not counting the guide's child, \e countGuide
            false). */
        static bool isAlive(const FreeRegionTree &tree, NodeId nodeId, bool countGuide = true);

        /** \brief Algorithm 1 lines 3-4 with given material: add one open child of \e nodeId per element.
            Returns the new ids in order. */
        std::vector<NodeId> addChildren(FreeRegionTree &tree, NodeId nodeId,
                                        const std::vector<DirectedSequence> &children) const;

        /** \brief Algorithm 1 lines 5-8: check every open child of \e nodeId (check()), merge near-duplicate
            survivors, mark the others pruned; if none is left open, mark the node dead and add the seed region
            grown at its replan point against \e obstacles (within TreeParams::deadSeedHalfSize) to D. With no
            \e travelDirection there is no backward-angle pruning. Marks the node expanded. */
        PruneReport prune(FreeRegionTree &tree, NodeId nodeId, std::optional<double> travelDirection,
                          const std::vector<Eigen::Vector2d> &obstacles = {}) const;

        /** \brief The second chance, for when the tree is exhausted (no open node is left anywhere): reopen every
            child that pruning removed only to keep the search forward-looking, by backward angle or merging with
            a sibling, whose parent was expanded and which passes every other check now (history against the V
            and D of today, then the geometry and the traversability check). Children pruned as untraversable are never
            reopened. Returns the
            reopened ids; none means the tree is truly exhausted. An extension of the paper, whose tree can run
            out in dense forests once the few forward children have all failed. */
        std::vector<NodeId> reconsiderPruned(FreeRegionTree &tree) const;

        /** \brief Whether \e id was pruned only to keep the search forward-looking (backward angle, merged with a
            sibling) below an expanded parent: what reconsiderPruned() and reconsiderChild() test again. */
        static bool prunedByHeuristic(const FreeRegionTree &tree, NodeId id);

        /** \brief reconsiderPruned() for one child, before the tree is exhausted: reopen \e id if it was pruned by
            a heuristic (prunedByHeuristic()) and passes every other check now. Returns whether it was reopened. */
        bool reconsiderChild(FreeRegionTree &tree, NodeId id) const;

        /** \brief The first reason, in the order invalid sequence, backward angle, history, area, narrow
            passage, region width, for which \e child is not traversable; None when it is. */
        PruneReason check(const FreeRegionTree &tree, const TreeNode &child,
                          std::optional<double> travelDirection) const;

        /** \brief The robot's travel direction on arrival at \e nodeId: the node's own direction; none at the
            root (the robot has not travelled yet). */
        static std::optional<double> travelDirection(const FreeRegionTree &tree, NodeId nodeId);

        /** \brief A test a child must pass beyond the geometric ones, e.g. the planner's: can the footprint be
            placed in every hand-over of its regions. */
        using TraversabilityCheck = std::function<bool(const FreeRegionTree &, NodeId)>;

        /** \brief Prune, as PruneReason::HandOver, every child that passes the other checks but fails \e check
            (an empty function: no such test). */
        void setTraversabilityCheck(TraversabilityCheck check) { traversable_ = std::move(check); }

        /** \brief The robot's shape. */
        const Footprint &footprint() const { return footprint_; }

        /** \brief The tree parameters in use. */
        const TreeParams &params() const { return params_; }

        /** \brief The region sequence builder (its decomposition also grows the seed regions of V and D). */
        const RegionSequenceBuilder &sequenceBuilder() const { return sequenceBuilder_; }

    private:
        /** \brief Appends the guide's material to \e material: the part of \e way the scan sees free, if at least
            0.6 m long (ExpansionView::guideWay). */
        void addGuide(std::vector<DirectedSequence> &material, const Scan &scan,
                      const std::vector<Eigen::Vector2d> &way, const std::vector<Eigen::Vector2d> &obstacles) const;

        /** \brief A guide's child and, if it was judged already, its verdict. */
        struct GuideChild
        {
            NodeId node;
            std::optional<PruneReason> reason;
        };

        /** \brief The guide's children of one view: the first along ExpansionView::guideWay, then one along each
            way ExpansionView::nextGuideWay offers while the last fails a test of the footprint (those are pruned
            here, their verdicts appended to \e verdicts). Returns the last child, with its verdict if it was
            judged, or none. */
        std::optional<GuideChild> addGuides(FreeRegionTree &tree, NodeId nodeId, const Scan &scan,
                                            const ExpansionView &view, const std::vector<Eigen::Vector2d> &obstacles,
                                            std::optional<double> travel, std::vector<ChildVerdict> &verdicts) const;

        /** \brief The geometric checks (area, narrow passage, region width) on the regions of \e child. */
        PruneReason checkGeometry(const TreeNode &child) const;

        /** \brief Marks as merged every survivor that points within the merge angle of a preferred survivor or
            of \e keptAngles. */
        void mergeSiblings(const FreeRegionTree &tree, std::vector<ChildVerdict> &verdicts,
                           std::vector<double> keptAngles) const;

        /** \brief prune() of the open \e candidates only, without declaring the node dead when \e final is false
            (more children may follow); a candidate \e judged already keeps its verdict. */
        PruneReport pruneOpen(FreeRegionTree &tree, NodeId nodeId, std::optional<double> travelDirection,
                              const std::vector<Eigen::Vector2d> &obstacles, bool final,
                              const std::vector<NodeId> &candidates,
                              const std::optional<GuideChild> &judged = std::nullopt) const;

        /** \brief expand() and addView() once their preconditions hold. */
        ExpansionReport expandView(FreeRegionTree &tree, NodeId nodeId, const Scan &scan,
                                   const std::optional<Eigen::Vector2d> &goal, const ExpansionView &view) const;

        Footprint footprint_;
        TreeParams params_;
        TraversabilityCheck traversable_;
        FeaturePointExtractor featureExtractor_;
        InterestingDirectionExtractor directionExtractor_;
        RegionSequenceBuilder sequenceBuilder_;
    };
}  // namespace ompl_frtree

#endif
