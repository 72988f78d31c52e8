#include "ompl_frtree/planner/SeenObstacleMap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_frtree
{
    SeenObstacleMap::SeenObstacleMap(double cellSize, double minSpacing) : cellSize_(cellSize), minSpacing_(minSpacing)
    {
        if (!(cellSize > 0.0 && std::isfinite(cellSize)))
            throw std::invalid_argument("SeenObstacleMap: cellSize must be positive and finite");
        if (!(minSpacing >= 0.0 && minSpacing < cellSize))
            throw std::invalid_argument("SeenObstacleMap: minSpacing must be in [0, cellSize)");
    }

    void SeenObstacleMap::clear()
    {
        cells_.clear();
        size_ = 0;
    }

    SeenObstacleMap::Key SeenObstacleMap::key(std::int64_t ix, std::int64_t iy) const
    {
        // 32 bits per axis: cells of 1 cm still cover +-21000 km.
        return (ix << 32) ^ (iy & 0xffffffffLL);
    }

    std::int64_t SeenObstacleMap::cellIndex(double v) const
    {
        return static_cast<std::int64_t>(std::floor(v / cellSize_));
    }

    template <typename Visit>
    bool SeenObstacleMap::anyInBox(const Box2 &box, Visit &&visit) const
    {
        const std::int64_t x0 = cellIndex(box.min().x()), x1 = cellIndex(box.max().x());
        const std::int64_t y0 = cellIndex(box.min().y()), y1 = cellIndex(box.max().y());
        for (std::int64_t ix = x0; ix <= x1; ++ix)
            for (std::int64_t iy = y0; iy <= y1; ++iy)
            {
                const auto it = cells_.find(key(ix, iy));
                if (it == cells_.end())
                    continue;
                for (const Eigen::Vector2d &p : it->second)
                    if (visit(p))
                        return true;
            }
        return false;
    }

    bool SeenObstacleMap::addPoint(const Eigen::Vector2d &point)
    {
        if (!point.allFinite())
            return false;
        const Eigen::Vector2d d(minSpacing_, minSpacing_);
        const double spacing2 = minSpacing_ * minSpacing_;
        const bool duplicate = minSpacing_ > 0.0 && anyInBox(Box2(point - d, point + d), [&](const Eigen::Vector2d &p)
                                                             { return (p - point).squaredNorm() < spacing2; });
        if (duplicate)
            return false;
        cells_[key(cellIndex(point.x()), cellIndex(point.y()))].push_back(point);
        ++size_;
        return true;
    }

    std::size_t SeenObstacleMap::addPoints(const std::vector<Eigen::Vector2d> &points)
    {
        std::size_t added = 0;
        for (const Eigen::Vector2d &p : points)
            added += addPoint(p) ? 1 : 0;
        return added;
    }

    bool SeenObstacleMap::footprintHits(const Footprint &footprint, const Pose2 &pose, double margin) const
    {
        // Points are tested in the body frame, so no polygon is built per query (this runs in every isValid).
        const double reach = footprint.circumscribedRadius() + margin;
        const Eigen::Vector2d r(reach, reach);
        const ConvexPolygon &body = footprint.polygon();
        return anyInBox(Box2(pose.position() - r, pose.position() + r),
                        [&](const Eigen::Vector2d &p) { return body.slack(pose.inverseTransform(p)) > -margin; });
    }

    double SeenObstacleMap::footprintClearance(const Footprint &footprint, const Pose2 &pose, double maxDistance) const
    {
        double best = maxDistance;
        const double reach = footprint.circumscribedRadius() + maxDistance;
        const Eigen::Vector2d r(reach, reach);
        const ConvexPolygon &body = footprint.polygon();
        anyInBox(Box2(pose.position() - r, pose.position() + r),
                 [&](const Eigen::Vector2d &p)
                 {
                     best = std::min(best, -body.slack(pose.inverseTransform(p)));
                     return false;
                 });
        return best;
    }

    double SeenObstacleMap::nearestDistance(const Eigen::Vector2d &point, double maxDistance) const
    {
        double best = maxDistance;
        const Eigen::Vector2d d(maxDistance, maxDistance);
        anyInBox(Box2(point - d, point + d),
                 [&](const Eigen::Vector2d &p)
                 {
                     best = std::min(best, (p - point).norm());
                     return false;
                 });
        return best;
    }

    std::vector<Eigen::Vector2d> SeenObstacleMap::points() const
    {
        std::vector<Eigen::Vector2d> all;
        all.reserve(size_);
        for (const auto &cell : cells_)
            all.insert(all.end(), cell.second.begin(), cell.second.end());
        return all;
    }
}  // namespace ompl_frtree
