#include "ompl_frtree/tree/FreeRegionTree.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_frtree
{
    namespace
    {
        double polylineLength(const std::vector<Eigen::Vector2d> &points)
        {
            double length = 0.0;
            for (std::size_t i = 1; i < points.size(); ++i)
                length += (points[i] - points[i - 1]).norm();
            return length;
        }

        // Consecutive edges share their joint (a replan point); closer points than this are one point.
        constexpr double kJoinTolerance = 1e-9;

        // Appends [begin, end) to `line`, skipping a first point that repeats the current last one.
        template <typename Iterator>
        void appendPolyline(std::vector<Eigen::Vector2d> &line, Iterator begin, Iterator end)
        {
            if (begin != end && !line.empty() && (line.back() - *begin).norm() <= kJoinTolerance)
                ++begin;
            line.insert(line.end(), begin, end);
        }

        void appendRegion(std::vector<ConvexPolygon> &corridor, const ConvexPolygon &region)
        {
            if (!region.isEmpty())
                corridor.push_back(region);
        }
    }  // namespace

    const char *toString(NodeStatus status)
    {
        switch (status)
        {
            case NodeStatus::Open:
                return "open";
            case NodeStatus::Visited:
                return "visited";
            case NodeStatus::Dead:
                return "dead";
            case NodeStatus::Pruned:
                return "pruned";
        }
        return "unknown";
    }

    const char *toString(PruneReason reason)
    {
        switch (reason)
        {
            case PruneReason::None:
                return "none";
            case PruneReason::InvalidSequence:
                return "invalid sequence";
            case PruneReason::BackwardAngle:
                return "backward angle";
            case PruneReason::History:
                return "history";
            case PruneReason::Area:
                return "area";
            case PruneReason::NarrowPassage:
                return "narrow passage";
            case PruneReason::RegionWidth:
                return "region width";
            case PruneReason::MergedWithSibling:
                return "merged with sibling";
            case PruneReason::HandOver:
                return "hand-over";
        }
        return "unknown";
    }

    bool testsTheFootprint(PruneReason reason)
    {
        return reason == PruneReason::Area || reason == PruneReason::NarrowPassage ||
               reason == PruneReason::RegionWidth || reason == PruneReason::HandOver;
    }

    void FreeRegionTree::RegionSet::add(const ConvexPolygon &region)
    {
        if (region.isEmpty())
            return;
        regions.push_back(region);
        boxes.push_back(region.boundingBox());
    }

    bool FreeRegionTree::RegionSet::contains(const Eigen::Vector2d &p) const
    {
        for (std::size_t i = 0; i < regions.size(); ++i)
            if (boxes[i].contains(p) && regions[i].contains(p))
                return true;
        return false;
    }

    FreeRegionTree::FreeRegionTree(const Eigen::Vector2d &start)
    {
        if (!start.allFinite())
            throw std::invalid_argument("FreeRegionTree: start is not finite");
        TreeNode root;
        root.id = 0;
        root.parent = NO_NODE;
        root.replanPoint = start;
        root.status = NodeStatus::Visited;
        nodes_.push_back(std::move(root));
    }

    const TreeNode &FreeRegionTree::node(NodeId id) const
    {
        if (id >= nodes_.size())
            throw std::out_of_range("FreeRegionTree: node id " + std::to_string(id) + " out of range (size " +
                                    std::to_string(nodes_.size()) + ")");
        return nodes_[id];
    }

    TreeNode &FreeRegionTree::mutableNode(NodeId id)
    {
        node(id);  // range check
        return nodes_[id];
    }

    std::vector<Eigen::Vector2d> FreeRegionTree::edgePolyline(const Eigen::Vector2d &from,
                                                              const RegionSequence &sequence,
                                                              const ConvexPolygon &intersectionAB)
    {
        std::vector<Eigen::Vector2d> edge{from};
        for (const ConvexPolygon *region : {&sequence.regions[0], &intersectionAB})
            if (!region->isEmpty())
                edge.push_back(region->centroid());
        edge.push_back(sequence.replanPoint);
        return edge;
    }

    NodeId FreeRegionTree::addChild(NodeId parent, const InterestingDirection &direction,
                                    const RegionSequence &sequence)
    {
        const TreeNode &p = node(parent);
        if (!sequence.replanPoint.allFinite())
            throw std::invalid_argument("FreeRegionTree::addChild: replanPoint is not finite");
        TreeNode child;
        child.id = nodes_.size();
        child.parent = parent;
        child.direction = direction;
        child.sequence = sequence;
        child.intersections[0] = sequence.regions[0].intersection(sequence.regions[1]);
        child.intersections[1] = sequence.regions[1].intersection(sequence.regions[2]);
        child.replanPoint = sequence.replanPoint;
        child.edge = edgePolyline(p.replanPoint, sequence, child.intersections[0]);
        child.edgeLength = polylineLength(child.edge);
        child.rootDistance = p.rootDistance + child.edgeLength;
        child.depth = p.depth + 1;
        nodes_[parent].children.push_back(child.id);
        nodes_.push_back(std::move(child));
        return nodes_.back().id;
    }

    void FreeRegionTree::markVisited(NodeId id, const ConvexPolygon &region)
    {
        mutableNode(id).status = NodeStatus::Visited;
        visited_.add(region);
    }

    void FreeRegionTree::markOpenAgain(NodeId id)
    {
        TreeNode &n = mutableNode(id);
        if (n.status != NodeStatus::Visited || n.expanded)
            throw std::logic_error("FreeRegionTree::markOpenAgain: node " + std::to_string(id) +
                                   " is not a chosen node that was never reached");
        n.status = NodeStatus::Open;
    }

    void FreeRegionTree::markDead(NodeId id, const ConvexPolygon &region)
    {
        mutableNode(id).status = NodeStatus::Dead;
        dead_.add(region);
    }

    void FreeRegionTree::markPruned(NodeId id, PruneReason reason)
    {
        TreeNode &n = mutableNode(id);
        n.status = NodeStatus::Pruned;
        n.pruneReason = reason;
    }

    void FreeRegionTree::reopen(NodeId id)
    {
        TreeNode &n = mutableNode(id);
        if (n.status != NodeStatus::Pruned)
            throw std::logic_error("FreeRegionTree::reopen: node " + std::to_string(id) + " is " + toString(n.status) +
                                   ", not pruned");
        n.status = NodeStatus::Open;
        n.pruneReason = PruneReason::None;
        for (NodeId a = n.parent; a != NO_NODE && nodes_[a].status == NodeStatus::Dead; a = nodes_[a].parent)
            nodes_[a].status = NodeStatus::Visited;
    }

    void FreeRegionTree::markExpanded(NodeId id)
    {
        mutableNode(id).expanded = true;
    }

    void FreeRegionTree::addVisitedRegion(const ConvexPolygon &region)
    {
        visited_.add(region);
    }

    NodeId FreeRegionTree::lowestCommonAncestor(NodeId a, NodeId b) const
    {
        node(a);
        node(b);
        while (nodes_[a].depth > nodes_[b].depth)
            a = nodes_[a].parent;
        while (nodes_[b].depth > nodes_[a].depth)
            b = nodes_[b].parent;
        while (a != b)
        {
            a = nodes_[a].parent;
            b = nodes_[b].parent;
        }
        return a;
    }

    double FreeRegionTree::pathLength(NodeId from, NodeId to) const
    {
        // Each edge is traversed once; its length is the same in both directions.
        const NodeId apex = lowestCommonAncestor(from, to);
        return nodes_[from].rootDistance + nodes_[to].rootDistance - 2.0 * nodes_[apex].rootDistance;
    }

    std::vector<NodeId> FreeRegionTree::pathNodes(NodeId from, NodeId to) const
    {
        const NodeId apex = lowestCommonAncestor(from, to);
        std::vector<NodeId> up;
        for (NodeId n = from; n != apex; n = nodes_[n].parent)
            up.push_back(n);
        up.push_back(apex);
        std::vector<NodeId> down;
        for (NodeId n = to; n != apex; n = nodes_[n].parent)
            down.push_back(n);
        up.insert(up.end(), down.rbegin(), down.rend());
        return up;
    }

    TreePath FreeRegionTree::path(NodeId from, NodeId to) const
    {
        TreePath result;
        result.nodes = pathNodes(from, to);
        result.apex = lowestCommonAncestor(from, to);
        result.length = pathLength(from, to);
        bool descending = false;
        for (NodeId id : result.nodes)
        {
            const TreeNode &n = nodes_[id];
            if (id == result.apex)
            {
                descending = true;
                continue;
            }
            if (descending)
            {
                appendRegion(result.corridor, n.sequence.regions[0]);
                appendRegion(result.corridor, n.sequence.regions[1]);
                appendPolyline(result.polyline, n.edge.begin(), n.edge.end());
            }
            else
            {
                appendRegion(result.corridor, n.sequence.regions[1]);
                appendRegion(result.corridor, n.sequence.regions[0]);
                appendPolyline(result.polyline, n.edge.rbegin(), n.edge.rend());
            }
        }
        if (result.polyline.empty())
            result.polyline.push_back(nodes_[from].replanPoint);
        return result;
    }
}  // namespace ompl_frtree
