#ifndef OMPL_FRTREE_TREE_REGION_GRAPH_
#define OMPL_FRTREE_TREE_REGION_GRAPH_

#include <limits>
#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/geometry/Pose2.h"
#include "ompl_frtree/tree/FreeRegionTree.h"

namespace ompl_frtree
{
    /** \brief Index of a region in a RegionGraph. */
    using RegionId = std::size_t;

    /** \brief A route through a RegionGraph: the regions to traverse and the points the robot passes. */
    struct RegionRoute
    {
        /** \brief The regions in order, from one that holds the robot to the target region. Empty: no route. */
        std::vector<RegionId> regions;

        /** \brief The start position, then one hand-over placement per consecutive pair of regions. */
        std::vector<Eigen::Vector2d> points;

        /** \brief Length of the polyline through \e points (m); +infinity when there is no route. */
        double length{std::numeric_limits<double>::infinity()};

        /** \brief True iff a route was found. */
        bool found() const { return !regions.empty(); }
    };

    /** \brief The free regions seen so far, across the branches of the tree of free regions, joined wherever two
        overlap so much that the footprint fits in their intersection (a hand-over). The global intermediate-goal
        choice measures the drive to each candidate through it, and the robot drives back through its shortest
        corridor rather than along tree edges. Each region records the tree node it belongs to. */
    class RegionGraph
    {
    public:
        /** \brief A graph for \e footprint: a hand-over needs a placement with at least \e margin of slack, searched
            at 36 evenly spread headings (and along the intersection's edges after setAlongEdges(true)). */
        RegionGraph(const Footprint &footprint, double margin);

        /** \brief Whether regions added from now on are also joined where the footprint fits along an edge. */
        void setAlongEdges(bool alongEdges) { alongEdges_ = alongEdges; }

        /** \brief Add \e region (ignored when empty: returns NO_REGION) belonging to tree node \e owner, joined to
            every region it meets in a hand-over. */
        RegionId add(const ConvexPolygon &region, NodeId owner);

        /** \brief Number of regions. */
        std::size_t size() const { return regions_.size(); }

        /** \brief The region \e id. */
        const ConvexPolygon &region(RegionId id) const { return regions_.at(id).polygon; }

        /** \brief The tree node region \e id belongs to. */
        NodeId owner(RegionId id) const { return regions_.at(id).owner; }

        /** \brief Number of hand-overs (undirected edges). */
        std::size_t edgeCount() const;

        /** \brief Shortest routes from \e pose: Dijkstra from every region that holds the footprint at \e pose
            (with \e tolerance of slack), each label a length to the point where its region is entered. After it,
            routeTo() and distanceTo() answer for any region. */
        void search(const Pose2 &pose, double tolerance);

        /** \brief Length of the shortest route from the searched pose to \e point in region \e target
            (+infinity when unreachable). */
        double distanceTo(RegionId target, const Eigen::Vector2d &point) const;

        /** \brief The shortest route found by the last search() to region \e target. */
        RegionRoute routeTo(RegionId target) const;

        /** \brief No region. */
        static constexpr RegionId NO_REGION = std::numeric_limits<RegionId>::max();

    private:
        struct HandOver
        {
            RegionId to;
            Eigen::Vector2d point;  // a placement of the footprint in the intersection
        };
        struct Region
        {
            ConvexPolygon polygon;
            Box2 box;
            NodeId owner;
            std::vector<HandOver> handOvers;
        };

        Footprint footprint_;
        double margin_;
        bool alongEdges_{false};
        std::vector<Region> regions_;
        // Last search: per region the length to its entry point, the entry point and the region it came from.
        Eigen::Vector2d searchStart_{0.0, 0.0};
        std::vector<double> label_;
        std::vector<Eigen::Vector2d> entry_;
        std::vector<RegionId> previous_;
    };
}  // namespace ompl_frtree

#endif
