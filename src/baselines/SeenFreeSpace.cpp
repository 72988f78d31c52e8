#include "ompl_frtree/baselines/SeenFreeSpace.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_frtree
{
    namespace
    {
        // Beams at most this far apart (rad) are neighbours; sparser scans have none.
        constexpr double kNeighbourAngle = 0.05;
    }  // namespace

    SeenFreeSpace::SeenFreeSpace(const Box2 &bounds, double cellSize) : bounds_(bounds), cellSize_(cellSize)
    {
        if (!(cellSize > 0.0 && std::isfinite(cellSize)))
            throw std::invalid_argument("SeenFreeSpace: cellSize must be positive and finite");
        if (bounds.isEmpty() || !bounds.min().allFinite() || !bounds.max().allFinite() || bounds.volume() <= 0.0)
            throw std::invalid_argument("SeenFreeSpace: bounds must be finite and non-empty");
        width_ = static_cast<long>(std::ceil(bounds.sizes().x() / cellSize));
        height_ = static_cast<long>(std::ceil(bounds.sizes().y() / cellSize));
        seen_.assign(static_cast<std::size_t>(width_ * height_), false);
    }

    void SeenFreeSpace::clear()
    {
        std::fill(seen_.begin(), seen_.end(), false);
        seenCount_ = 0;
    }

    long SeenFreeSpace::cellOf(const Eigen::Vector2d &point) const
    {
        if (!point.allFinite())
            return -1;
        const Eigen::Vector2d rel = (point - bounds_.min()) / cellSize_;
        const long ix = static_cast<long>(std::floor(rel.x()));
        const long iy = static_cast<long>(std::floor(rel.y()));
        if (ix < 0 || iy < 0 || ix >= width_ || iy >= height_)
            return -1;
        return iy * width_ + ix;
    }

    void SeenFreeSpace::mark(const Eigen::Vector2d &point)
    {
        const long c = cellOf(point);
        if (c < 0 || seen_[static_cast<std::size_t>(c)])
            return;
        seen_[static_cast<std::size_t>(c)] = true;
        ++seenCount_;
    }

    void SeenFreeSpace::addScan(const Scan &scan, double hitClearance)
    {
        // Samples at a third of a cell along each beam: a cell the beam only grazes may stay unseen, which errs on
        // the safe side.
        const double step = cellSize_ / 3.0;
        const Eigen::Vector2d origin = scan.pose.position();
        const std::size_t n = scan.size();
        auto range = [&](std::size_t i) { return scan.hit(i) ? scan.ranges[i] : scan.maxRange; };
        for (std::size_t i = 0; i < n; ++i)
        {
            // A beam vouches for free space only up to the nearest hit among itself and its two neighbours: a beam
            // grazing past an obstacle's silhouette corner would otherwise mark cells holding its unseen back side.
            double nearest = range(i);
            for (const std::size_t j : {(i + 1) % n, (i + n - 1) % n})
                if (j != i && std::abs(angleDifference(scan.angles[j], scan.angles[i])) <= kNeighbourAngle)
                    nearest = std::min(nearest, range(j));
            const double reach = nearest < scan.maxRange ? nearest - hitClearance : scan.maxRange;
            if (!(reach > 0.0))
                continue;
            const Eigen::Vector2d dir = unitVector(scan.worldAngle(i));
            for (double s = 0.0; s <= reach; s += step)
                mark(origin + s * dir);
        }
    }

    bool SeenFreeSpace::isSeenFree(const Eigen::Vector2d &point) const
    {
        const long c = cellOf(point);
        return c >= 0 && seen_[static_cast<std::size_t>(c)];
    }

    bool SeenFreeSpace::containsAll(const std::vector<Eigen::Vector2d> &samples, const Pose2 &pose) const
    {
        return std::all_of(samples.begin(), samples.end(),
                           [&](const Eigen::Vector2d &b) { return isSeenFree(pose.transform(b)); });
    }

    std::vector<Eigen::Vector2d> SeenFreeSpace::footprintSamples(const Footprint &footprint, double spacing)
    {
        if (!(spacing > 0.0 && std::isfinite(spacing)))
            throw std::invalid_argument("SeenFreeSpace::footprintSamples: spacing must be positive and finite");
        const ConvexPolygon &body = footprint.polygon();
        std::vector<Eigen::Vector2d> samples;
        const auto &v = body.vertices();
        for (std::size_t i = 0; i < v.size(); ++i)
        {
            const Eigen::Vector2d &a = v[i];
            const Eigen::Vector2d &b = v[(i + 1) % v.size()];
            const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
            for (int k = 0; k < n; ++k)
                samples.push_back(a + (b - a) * (static_cast<double>(k) / n));
        }
        const Box2 box = body.boundingBox();
        for (double x = box.min().x() + spacing / 2; x < box.max().x(); x += spacing)
            for (double y = box.min().y() + spacing / 2; y < box.max().y(); y += spacing)
                if (body.containsStrictly({x, y}))
                    samples.emplace_back(x, y);
        return samples;
    }
}  // namespace ompl_frtree
