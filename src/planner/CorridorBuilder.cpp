#include "ompl_frtree/planner/CorridorBuilder.h"

#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "ompl_frtree/geometry/Validation.h"

namespace ompl_frtree
{
    void CorridorParams::validate() const
    {
        // One region per window would end every window where it starts: the drive would never get on.
        require(maxWindowRegions >= 2, "CorridorParams: maxWindowRegions", "must be at least 2", maxWindowRegions);
        require(bridgeOrientations >= 1, "CorridorParams: bridgeOrientations", "must be at least 1",
                bridgeOrientations);
        requirePositive(bridgeShortAxis, "CorridorParams: bridgeShortAxis");
        require(placementYaws >= 1, "CorridorParams: placementYaws", "must be at least 1", placementYaws);
    }

    CorridorBuilder::CorridorBuilder(Footprint footprint, double margin, DecompositionParams decomposition,
                                     CorridorParams params)
        : footprint_(std::move(footprint)), margin_(margin), decomposition_(decomposition), params_(params)
    {
        params_.validate();
    }

    std::vector<CorridorRegion> CorridorBuilder::buildCorridor(const FreeRegionTree &tree, const TreePath &path,
                                                               const std::vector<ConvexPolygon> &anchors,
                                                               const std::vector<std::vector<ConvexPolygon>> &passages,
                                                               const ConvexPolygon &start, const Pose2 &pose) const
    {
        // Through the tree: up a node's Q_B, Q_A, then the region its parent was expanded from; down the region
        // the parent was expanded from, then the child's Q_A, Q_B. Consecutive regions of this walk overlap by
        // construction (each child's regions grow from where the robot stood when it expanded the parent).
        std::vector<CorridorRegion> corridor{{start, FreeRegionTree::NO_NODE}};
        auto push = [&corridor](const ConvexPolygon &region, NodeId node)
        {
            if (!region.isEmpty())
                corridor.push_back({region, node});
        };
        const auto &nodes = path.nodes;
        for (std::size_t i = 0; i + 1 < nodes.size(); ++i)
        {
            const TreeNode &a = tree.node(nodes[i]);
            const TreeNode &b = tree.node(nodes[i + 1]);
            if (b.id == a.parent)
            {
                for (auto q = passages[a.id].rbegin(); q != passages[a.id].rend(); ++q)
                    push(*q, a.id);
                push(anchors[b.id], b.id);
            }
            else
            {
                push(anchors[a.id], a.id);
                for (const ConvexPolygon &q : passages[b.id])
                    push(q, b.id);
            }
        }
        startFromRobot(corridor, pose);
        return corridor;
    }

    void CorridorBuilder::startFromRobot(std::vector<CorridorRegion> &corridor, const Pose2 &pose) const
    {
        // Start from the last region that already holds the robot: no detour through regions behind it.
        std::size_t first = 0;
        for (std::size_t j = corridor.size(); j-- > 1;)
            if (corridor[j].region.containsFootprint(footprint_, pose, -margin_))
            {
                first = j;
                break;
            }
        corridor.erase(corridor.begin(), corridor.begin() + static_cast<std::ptrdiff_t>(first));
    }

    FootprintPlacement CorridorBuilder::bestPlacement(const ConvexPolygon &meet, const CorridorView &view) const
    {
        if (view.fullView && !params_.placementAlongEdges)
            return meet.bestFootprintPlacement(footprint_);
        // Also the robot's heading (turning least is best; a limited field of view leaves it strips as wide as
        // itself, its own place where unseen) and both ways along every edge: in a strip a long footprint fits only
        // within a few degrees of its axis (the 0.6 x 0.4 m box in 0.43 m: 3 degrees), finer than the samples.
        std::vector<double> yaws{view.pose.yaw};
        const std::vector<double> edges = meet.edgeHeadings();
        yaws.insert(yaws.end(), edges.begin(), edges.end());
        return meet.bestFootprintPlacement(footprint_, params_.placementYaws, yaws);
    }

    double CorridorBuilder::handOverSlack(const ConvexPolygon &a, const ConvexPolygon &b,
                                          const CorridorView &view) const
    {
        return bestPlacement(a.intersection(b), view).slack;
    }

    Eigen::Vector2d CorridorBuilder::handOverPlacement(const CorridorRegion &a, const CorridorRegion &b,
                                                       const CorridorView &view) const
    {
        const ConvexPolygon meet = a.region.intersection(b.region);
        const FootprintPlacement placement = bestPlacement(meet, view);
        return std::isfinite(placement.slack) ? placement.pose.position() : meet.centroid();
    }

    std::optional<ConvexPolygon> CorridorBuilder::bridge(const ConvexPolygon &a, const ConvexPolygon &b,
                                                         const CorridorView &view) const
    {
        // Strips through the meeting place of a and b and the middle between their centroids; with
        // bridgeAlongTheWay also through the points a quarter of the way from either, since a gap crossed at a
        // slant lies off the meeting place.
        if (view.boundary == nullptr || !view.seenFree)
            return std::nullopt;  // nothing seen: nowhere to grow a region
        const ConvexPolygon meet = a.intersection(b);
        const Eigen::Vector2d middle = 0.5 * (a.centroid() + b.centroid());
        const Eigen::Vector2d way = b.centroid() - a.centroid();
        std::vector<Eigen::Vector2d> centres{meet.isEmpty() ? middle : meet.centroid(), middle};
        if (params_.bridgeAlongTheWay)
            centres.insert(centres.end(), {a.centroid() + 0.25 * way, a.centroid() + 0.75 * way});
        return bestStrip(a, b, view, centres);
    }

    std::optional<ConvexPolygon> CorridorBuilder::bestStrip(const ConvexPolygon &a, const ConvexPolygon &b,
                                                            const CorridorView &view,
                                                            const std::vector<Eigen::Vector2d> &centres) const
    {
        // Regions grown from this scan along the segment between the centroids and along segments through each
        // centre in several orientations (a narrow gap is only passable along its axis); the one whose hand-overs
        // with both leave the footprint the most slack.
        const double reach = footprint_.circumscribedRadius();
        DecompositionParams strip = decomposition_;
        strip.maxShortAxis = params_.bridgeShortAxis;
        LineSegmentDecomposition decomposition(strip);
        const int orientations = params_.bridgeOrientations;
        std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> segments{{a.centroid(), b.centroid()}};
        for (const Eigen::Vector2d &centre : centres)
            for (double half : {reach + 0.2, 2.0 * reach + 0.2})
                for (int k = 0; k < orientations; ++k)
                {
                    const Eigen::Vector2d u = half * unitVector(M_PI * k / orientations);
                    segments.emplace_back(centre - u, centre + u);
                }
        std::optional<ConvexPolygon> best;
        double bestSlack = margin_;
        for (const auto &[p, q] : segments)
        {
            if (!view.seenFree(p, q))
                continue;  // a region is only grown where this scan saw free space
            ConvexPolygon candidate = decomposition.decompose(p, q, *view.boundary);
            double slack = handOverSlack(a, candidate, view);
            if (slack < bestSlack)
                continue;  // no better, whatever its hand-over with b
            slack = std::min(slack, handOverSlack(candidate, b, view));
            if (slack >= bestSlack)
            {
                bestSlack = slack;
                best = std::move(candidate);
            }
        }
        return best;
    }

    bool CorridorBuilder::bridgeHandOvers(std::vector<CorridorRegion> &corridor, const CorridorView &view,
                                          std::size_t *failedAt) const
    {
        // A hand-over knot holds the whole footprint in the intersection of two regions: where no heading fits,
        // a bridging region is inserted, or the corridor is impassable (and Ipopt need not be asked).
        for (std::size_t j = 0; j + 1 < corridor.size(); ++j)
        {
            if (handOverSlack(corridor[j].region, corridor[j + 1].region, view) >= margin_)
                continue;
            std::optional<ConvexPolygon> region = bridge(corridor[j].region, corridor[j + 1].region, view);
            if (!region && j + 2 < corridor.size())
            {
                // The next region itself may be too thin (a lens through a gap): bridge over it.
                region = bridge(corridor[j].region, corridor[j + 2].region, view);
                if (region)
                    corridor.erase(corridor.begin() + static_cast<std::ptrdiff_t>(j + 1));
            }
            if (!region)
            {
                OMPL_DEBUG("FRTree: hand-over %zu of %zu (nodes %d -> %d) holds no footprint (slack %.3f), no bridge",
                           j, corridor.size(), static_cast<int>(corridor[j].node),
                           static_cast<int>(corridor[j + 1].node),
                           handOverSlack(corridor[j].region, corridor[j + 1].region, view));
                if (failedAt)
                    *failedAt = j;
                return false;
            }
            corridor.insert(corridor.begin() + static_cast<std::ptrdiff_t>(j + 1), {*region, corridor[j].node});
            ++j;
        }
        return true;
    }

    std::vector<CorridorWindow> CorridorBuilder::windowAttempts(const std::vector<CorridorRegion> &corridor,
                                                                std::size_t first, const Eigen::Vector2d &target,
                                                                const CorridorView &view) const
    {
        // The whole window first; if Ipopt fails there, only into the next region, aiming at the hand-over after
        // it, then just into the hand-over itself (short problems are solved far more reliably).
        const std::size_t full = std::min(corridor.size() - 1, first + params_.maxWindowRegions - 1);
        auto windowTarget = [&](std::size_t end)
        { return end + 1 == corridor.size() ? target : handOverPlacement(corridor[end], corridor[end + 1], view); };
        const std::size_t next = std::min(full, first + 1);
        return {{full, windowTarget(full)},
                {next, windowTarget(next)},
                {next, next > first ? handOverPlacement(corridor[first], corridor[next], view) : target}};
    }

    CorridorProblem CorridorBuilder::windowProblem(const std::vector<CorridorRegion> &corridor, std::size_t first,
                                                   std::size_t last, const Eigen::Vector2d &target, const Pose2 &start,
                                                   const Eigen::Vector3d &startVelocity)
    {
        CorridorProblem problem;
        problem.start = start;
        problem.startVelocity = startVelocity;
        for (std::size_t j = first; j <= last; ++j)
            problem.corridor.push_back(corridor[j].region);
        problem.target = target;
        return problem;
    }
}  // namespace ompl_frtree
