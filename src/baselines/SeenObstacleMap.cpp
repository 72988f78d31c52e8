#include "ompl_frtree/baselines/SeenObstacleMap.h"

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
        if (field_)
            std::fill(field_->distance.begin(), field_->distance.end(), static_cast<float>(field_->cap));
    }

    void SeenObstacleMap::enableDistanceField(const Box2 &bounds, double cellSize, double cap)
    {
        if (bounds.isEmpty() || !(cellSize > 0.0 && std::isfinite(cellSize)) || !(cap > 0.0 && std::isfinite(cap)))
            throw std::invalid_argument(
                "SeenObstacleMap::enableDistanceField: needs non-empty bounds, positive cell and cap");
        Field f;
        f.bounds = bounds;
        f.cell = cellSize;
        f.cap = cap;
        f.width = static_cast<long>(std::ceil(bounds.sizes().x() / cellSize));
        f.height = static_cast<long>(std::ceil(bounds.sizes().y() / cellSize));
        f.distance.assign(static_cast<std::size_t>(f.width * f.height), static_cast<float>(cap));
        field_ = std::move(f);
        for (const auto &cell : cells_)
            for (const Eigen::Vector2d &p : cell.second)
                updateField(p);
    }

    long SeenObstacleMap::fieldCell(const Eigen::Vector2d &q) const
    {
        const Eigen::Vector2d rel = (q - field_->bounds.min()) / field_->cell;
        const long ix = static_cast<long>(std::floor(rel.x())), iy = static_cast<long>(std::floor(rel.y()));
        if (ix < 0 || iy < 0 || ix >= field_->width || iy >= field_->height)
            return -1;
        return iy * field_->width + ix;
    }

    void SeenObstacleMap::updateField(const Eigen::Vector2d &point)
    {
        Field &f = *field_;
        const Eigen::Vector2d lo = (point - f.bounds.min()).array() / f.cell - f.cap / f.cell;
        const Eigen::Vector2d hi = (point - f.bounds.min()).array() / f.cell + f.cap / f.cell;
        const long x0 = std::max(0L, static_cast<long>(std::floor(lo.x())));
        const long y0 = std::max(0L, static_cast<long>(std::floor(lo.y())));
        const long x1 = std::min(f.width - 1, static_cast<long>(std::floor(hi.x())));
        const long y1 = std::min(f.height - 1, static_cast<long>(std::floor(hi.y())));
        for (long iy = y0; iy <= y1; ++iy)
            for (long ix = x0; ix <= x1; ++ix)
            {
                const Eigen::Vector2d centre = f.bounds.min() + f.cell * Eigen::Vector2d(ix + 0.5, iy + 0.5);
                float &d = f.distance[static_cast<std::size_t>(iy * f.width + ix)];
                d = std::min(d, static_cast<float>((centre - point).norm()));
            }
    }

    double SeenObstacleMap::distanceLowerBound(const Eigen::Vector2d &q) const
    {
        if (!field_)
            return 0.0;
        const long c = fieldCell(q);
        if (c < 0)
            return 0.0;
        // q lies within half a cell diagonal of its cell's centre (float rounding is covered by the 1e-6 slack).
        const double halfDiagonal = field_->cell * std::sqrt(0.5);
        return std::max(0.0, static_cast<double>(field_->distance[static_cast<std::size_t>(c)]) - halfDiagonal - 1e-6);
    }

    SeenObstacleMap::Key SeenObstacleMap::key(std::int64_t ix, std::int64_t iy) const
    {
        // 32 bits per axis: cells of 1 cm still cover +-21000 km. Shifted as unsigned (a negative index shifted
        // left is undefined behaviour in C++17; UBSan, in frtree_benchmark's receding-horizon planners), the same
        // bits as before.
        const std::uint64_t x = static_cast<std::uint64_t>(ix) << 32;
        const std::uint64_t y = static_cast<std::uint64_t>(iy) & 0xffffffffULL;
        return static_cast<Key>(x ^ y);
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
        if (field_)
            updateField(point);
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
        return nearestToFootprint(footprint, pose, maxDistance).clearance;
    }

    SeenObstacleMap::Nearest SeenObstacleMap::nearestToFootprint(const Footprint &footprint, const Pose2 &pose,
                                                                 double maxDistance) const
    {
        Nearest best{maxDistance, std::nullopt};
        const double reach = footprint.circumscribedRadius() + maxDistance;
        const Eigen::Vector2d r(reach, reach);
        const ConvexPolygon &body = footprint.polygon();
        anyInBox(Box2(pose.position() - r, pose.position() + r),
                 [&](const Eigen::Vector2d &p)
                 {
                     const double d = -body.slack(pose.inverseTransform(p));
                     if (d < best.clearance)
                         best = {d, p};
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

    std::vector<Eigen::Vector2d> SeenObstacleMap::surfacePoints(const Scan &scan, double maxGap, double spacing)
    {
        if (!(spacing > 0.0 && std::isfinite(spacing)))
            throw std::invalid_argument("SeenObstacleMap::surfacePoints: spacing must be positive and finite");
        std::vector<Eigen::Vector2d> out;
        const std::size_t n = scan.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            if (!scan.hit(i))
                continue;
            const Eigen::Vector2d a = scan.endpoint(i);
            out.push_back(a);
            const std::size_t j = (i + 1) % n;  // a full circle wraps around; otherwise the last beam has no next
            if (j == 0 &&
                scan.angles.back() - scan.angles.front() < 2.0 * M_PI - 2.0 * (scan.angles[1] - scan.angles[0]))
                continue;
            if (n < 2 || !scan.hit(j))
                continue;
            const Eigen::Vector2d b = scan.endpoint(j);
            const double gap = (b - a).norm();
            if (gap >= maxGap)
                continue;
            const int steps = static_cast<int>(std::ceil(gap / spacing));
            for (int k = 1; k < steps; ++k)
                out.push_back(a + (b - a) * (static_cast<double>(k) / steps));
        }
        return out;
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
