#include "ompl_frtree/tree/RegionGraph.h"

#include <algorithm>
#include <cmath>
#include <queue>

namespace ompl_frtree
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        // Headings tried for a hand-over placement: 10 degrees apart, as fine as the tree's own checks.
        constexpr int kHandOverYaws = 36;
    }  // namespace

    RegionGraph::RegionGraph(const Footprint &footprint, double margin) : footprint_(footprint), margin_(margin) {}

    RegionId RegionGraph::add(const ConvexPolygon &polygon, NodeId owner)
    {
        if (polygon.isEmpty())
            return NO_REGION;
        const RegionId id = regions_.size();
        Region region{polygon, polygon.boundingBox(), owner, {}};
        const double minArea = footprint_.area();
        for (RegionId other = 0; other < id; ++other)
        {
            Region &o = regions_[other];
            if (!o.box.intersects(region.box))
                continue;
            const ConvexPolygon meet = o.polygon.intersection(polygon);
            if (meet.isEmpty() || meet.area() < minArea)
                continue;
            const FootprintPlacement placement = meet.bestFootprintPlacement(
                footprint_, kHandOverYaws, alongEdges_ ? meet.edgeHeadings() : std::vector<double>());
            if (!(placement.slack >= margin_))
                continue;
            region.handOvers.push_back({other, placement.pose.position()});
            o.handOvers.push_back({id, placement.pose.position()});
        }
        regions_.push_back(std::move(region));
        return id;
    }

    std::size_t RegionGraph::edgeCount() const
    {
        std::size_t n = 0;
        for (const Region &r : regions_)
            n += r.handOvers.size();
        return n / 2;
    }

    void RegionGraph::search(const Pose2 &pose, double tolerance)
    {
        searchStart_ = pose.position();
        label_.assign(regions_.size(), kInf);
        entry_.assign(regions_.size(), pose.position());
        previous_.assign(regions_.size(), NO_REGION);
        using Entry = std::pair<double, RegionId>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
        for (RegionId id = 0; id < regions_.size(); ++id)
            if (regions_[id].box.contains(pose.position()) &&
                regions_[id].polygon.containsFootprint(footprint_, pose, tolerance))
            {
                label_[id] = 0.0;
                open.emplace(0.0, id);
            }
        // Label-setting over regions: a region's label is the length to the point where it is entered, so the
        // length through a region depends on where the route came in (a good, not exact, estimate of the drive).
        while (!open.empty())
        {
            const auto [d, id] = open.top();
            open.pop();
            if (d > label_[id])
                continue;
            for (const HandOver &h : regions_[id].handOvers)
            {
                const double nd = d + (h.point - entry_[id]).norm();
                if (nd < label_[h.to])
                {
                    label_[h.to] = nd;
                    entry_[h.to] = h.point;
                    previous_[h.to] = id;
                    open.emplace(nd, h.to);
                }
            }
        }
    }

    double RegionGraph::distanceTo(RegionId target, const Eigen::Vector2d &point) const
    {
        if (target >= label_.size() || !std::isfinite(label_[target]))
            return kInf;
        return label_[target] + (point - entry_[target]).norm();
    }

    RegionRoute RegionGraph::routeTo(RegionId target) const
    {
        RegionRoute route;
        if (target >= label_.size() || !std::isfinite(label_[target]))
            return route;
        for (RegionId id = target; id != NO_REGION; id = previous_[id])
        {
            route.regions.push_back(id);
            route.points.push_back(entry_[id]);
        }
        std::reverse(route.regions.begin(), route.regions.end());
        std::reverse(route.points.begin(), route.points.end());
        route.points.front() = searchStart_;
        route.length = label_[target];
        return route;
    }
}  // namespace ompl_frtree
