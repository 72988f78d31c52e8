// The corridor step of FRTree: the corridor of free regions between the tree path (or the region graph's route)
// and the trajectory optimizer (Eq. (1)), with a bridging strip wherever a hand-over cannot hold the footprint, and
// the windows of it that one optimization is given.
#ifndef OMPL_FRTREE_PLANNER_CORRIDOR_BUILDER_
#define OMPL_FRTREE_PLANNER_CORRIDOR_BUILDER_

#include <Eigen/Core>

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "ompl_frtree/decomposition/LineSegmentDecomposition.h"
#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/geometry/Pose2.h"
#include "ompl_frtree/optimization/CorridorOptimizer.h"
#include "ompl_frtree/tree/FreeRegionTree.h"

namespace ompl_frtree
{
    /** \brief Settings of the corridor step. */
    struct CorridorParams
    {
        /** \brief At most this many regions go into one optimization; longer corridors are driven in windows, each
            aiming at the hand-over into the next. At least 2: a window must reach past the region it starts in. */
        std::size_t maxWindowRegions{5};

        /** \brief Orientations tried for a region bridging two regions whose overlap cannot hold the footprint. */
        int bridgeOrientations{12};

        /** \brief Bridging regions grow from a thin ellipse (DecompositionParams::maxShortAxis), so they become
            strips as wide as the gap they pass (m). */
        double bridgeShortAxis{0.1};

        /** \brief Bridging strips are also tried through the points a quarter of the way between the two regions'
            centroids, not only through their meeting place and the middle: a gap crossed at a slant lies off the
            meeting place. Off by default: on the dense forests it reached about as many worlds more as it lost
            (docs/benchmarks.md, "Bridges along the way"). */
        bool bridgeAlongTheWay{false};

        /** \brief Evenly spread headings at which a footprint placement is searched in a hand-over. */
        int placementYaws{36};

        /** \brief A hand-over is also searched at the robot's heading and both ways along each of its edges (in a
            strip a long footprint fits only within a few degrees of its axis, finer than the evenly spread
            headings). False: with a full view the evenly spread headings alone, as before (a limited view always
            tries the edges). */
        bool placementAlongEdges{true};

        /** \brief Throws std::invalid_argument naming the first invalid field. */
        void validate() const;
    };

    /** \brief A corridor region and the tree node it belongs to (FreeRegionTree::NO_NODE: built around the robot
        this cycle). */
    struct CorridorRegion
    {
        /** \brief The free region. */
        ConvexPolygon region;
        /** \brief The node it belongs to. */
        NodeId node;
    };

    /** \brief What the corridor step needs of the current navigation: it changes every cycle, so it is passed
        with each call rather than held. */
    struct CorridorView
    {
        /** \brief The robot's pose: a limited field of view tries its heading first in a hand-over. */
        Pose2 pose;
        /** \brief The scan covers the full circle. */
        bool fullView{true};
        /** \brief The visible boundary points bridging regions grow against (must outlive the call). */
        const std::vector<Eigen::Vector2d> *boundary{nullptr};
        /** \brief Whether the segment between two points was seen free: bridging regions grow only there. */
        std::function<bool(const Eigen::Vector2d &, const Eigen::Vector2d &)> seenFree;
    };

    /** \brief One try of the fallback ladder of a window: the corridor up to region \e last, aiming at \e target. */
    struct CorridorWindow
    {
        /** \brief Index of the window's last region in the corridor. */
        std::size_t last;
        /** \brief Where the window aims. */
        Eigen::Vector2d target;
    };

    /** \brief Builds the corridor of free regions the robot drives through, bridges its hand-overs and cuts it
        into windows for the optimizer. Pure: all navigation state comes in through the arguments. */
    class CorridorBuilder
    {
    public:
        /** \brief \e margin is the optimizer's margin the footprint keeps inside every region; \e decomposition
            the settings regions are grown with (bridges use them with a thin ellipse). Validates \e params. */
        CorridorBuilder(Footprint footprint, double margin, DecompositionParams decomposition, CorridorParams params);

        /** \brief The settings. */
        const CorridorParams &params() const { return params_; }

        /** \brief The corridor from \e start along the tree \e path: up a node's passage and its parent's anchor,
            down the parent's anchor and the child's passage (\e anchors and \e passages per node), beginning at the
            last region that already holds the robot at \e pose. */
        std::vector<CorridorRegion> buildCorridor(const FreeRegionTree &tree, const TreePath &path,
                                                  const std::vector<ConvexPolygon> &anchors,
                                                  const std::vector<std::vector<ConvexPolygon>> &passages,
                                                  const ConvexPolygon &start, const Pose2 &pose) const;

        /** \brief Drops the regions before the last one that holds the footprint at \e pose (no detour through
            regions behind the robot). */
        void startFromRobot(std::vector<CorridorRegion> &corridor, const Pose2 &pose) const;

        /** \brief The best footprint placement in \e meet: at CorridorParams::placementYaws headings, the robot's
            and those along the edges (ConvexPolygon::edgeHeadings); with a full view and placementAlongEdges false,
            at 36 evenly spread headings alone. */
        FootprintPlacement bestPlacement(const ConvexPolygon &meet, const CorridorView &view) const;

        /** \brief The slack of the best footprint placement in the intersection of \e a and \e b. */
        double handOverSlack(const ConvexPolygon &a, const ConvexPolygon &b, const CorridorView &view) const;

        /** \brief Where the footprint best fits in the hand-over from \e a to \e b (its centroid if nowhere). */
        Eigen::Vector2d handOverPlacement(const CorridorRegion &a, const CorridorRegion &b,
                                          const CorridorView &view) const;

        /** \brief A thin region through the meeting place of \e a and \e b or points along the way between them
            (CorridorParams::bridgeAlongTheWay) whose hand-overs with both hold the footprint with the margin, or
            none. */
        std::optional<ConvexPolygon> bridge(const ConvexPolygon &a, const ConvexPolygon &b,
                                            const CorridorView &view) const;

        /** \brief Inserts a bridge wherever a hand-over of \e corridor cannot hold the footprint with the margin
            (over a too thin next region if need be); false if one cannot be bridged, then the index of that
            hand-over (from region j to j + 1 of the corridor as it is then) in \e failedAt if given. */
        bool bridgeHandOvers(std::vector<CorridorRegion> &corridor, const CorridorView &view,
                             std::size_t *failedAt = nullptr) const;

        /** \brief The fallback ladder of the window starting at region \e first, in order: the whole window, only
            into the next region aiming at the hand-over after it, just into that hand-over. \e target is the aim
            of the corridor's last region. */
        std::vector<CorridorWindow> windowAttempts(const std::vector<CorridorRegion> &corridor, std::size_t first,
                                                   const Eigen::Vector2d &target, const CorridorView &view) const;

        /** \brief The optimization problem of regions \e first..\e last from \e start at \e startVelocity. */
        static CorridorProblem windowProblem(const std::vector<CorridorRegion> &corridor, std::size_t first,
                                             std::size_t last, const Eigen::Vector2d &target, const Pose2 &start,
                                             const Eigen::Vector3d &startVelocity);

    private:
        /** \brief The bridging strip, along the segment between the centroids of \e a and \e b or through one of
            \e centres, whose hand-overs with both leave the most slack, or none. */
        std::optional<ConvexPolygon> bestStrip(const ConvexPolygon &a, const ConvexPolygon &b, const CorridorView &view,
                                               const std::vector<Eigen::Vector2d> &centres) const;

        Footprint footprint_;
        double margin_;
        DecompositionParams decomposition_;
        CorridorParams params_;
    };
}  // namespace ompl_frtree

#endif
