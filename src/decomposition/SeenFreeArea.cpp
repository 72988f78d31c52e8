#include "ompl_frtree/decomposition/SeenFreeArea.h"

#include <cmath>
#include <stdexcept>

#include "ompl_frtree/decomposition/VisibleBoundary.h"
#include "ompl_frtree/geometry/Validation.h"

namespace ompl_frtree
{
    SeenFreeArea::SeenFreeArea(const Box2 &bounds, double margin, double sampleSpacing)
        : bounds_(bounds), margin_(margin), spacing_(sampleSpacing)
    {
        if (bounds.isEmpty() || !bounds.min().allFinite() || !bounds.max().allFinite())
            throw std::invalid_argument("SeenFreeArea: the bounds are empty or not finite");
        requirePositive(margin, "SeenFreeArea: margin");
        requirePositive(sampleSpacing, "SeenFreeArea: sampleSpacing");
    }

    void SeenFreeArea::clear()
    {
        views_.clear();
    }

    void SeenFreeArea::add(const Scan &scan, const ConvexPolygon &place)
    {
        views_.push_back({scan, place});
    }

    void SeenFreeArea::addPlace(const ConvexPolygon &place)
    {
        views_.push_back({Scan(), place});  // an empty scan sees nothing free (seesFreeDisc)
    }

    bool SeenFreeArea::contains(const Eigen::Vector2d &point) const
    {
        if (!bounds_.contains(point))
            return false;
        // Newest first: the latest view usually holds the robot's next motion.
        for (auto v = views_.rbegin(); v != views_.rend(); ++v)
        {
            if (v->place.contains(point))
                return true;
            const double reach = v->scan.maxRange + margin_;
            if ((point - v->scan.pose.position()).squaredNorm() < reach * reach &&
                seesFreeDisc(v->scan, point, margin_))
                return true;
        }
        return false;
    }

    const std::vector<Eigen::Vector2d> &SeenFreeArea::checkPoints(const Footprint &footprint) const
    {
        const std::vector<Eigen::Vector2d> &vertices = footprint.polygon().vertices();
        if (vertices == cachedVertices_)
            return cachedPoints_;
        cachedVertices_ = vertices;
        cachedPoints_.clear();
        for (std::size_t i = 0; i < vertices.size(); ++i)
        {
            const Eigen::Vector2d &a = vertices[i], &b = vertices[(i + 1) % vertices.size()];
            const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing_)));
            for (int k = 0; k < n; ++k)
                cachedPoints_.push_back(a + (b - a) * (static_cast<double>(k) / n));
        }
        // The inside more sparsely: an obstacle wholly inside the footprint would have shadowed its edges.
        const Box2 box = footprint.polygon().boundingBox();
        const double inner = 2.0 * spacing_;
        for (double x = box.min().x() + inner / 2; x < box.max().x(); x += inner)
            for (double y = box.min().y() + inner / 2; y < box.max().y(); y += inner)
                if (footprint.polygon().containsStrictly({x, y}))
                    cachedPoints_.emplace_back(x, y);
        return cachedPoints_;
    }

    bool SeenFreeArea::containsFootprint(const Footprint &footprint, const Pose2 &pose) const
    {
        const Eigen::Rotation2Dd r(pose.yaw);
        for (const Eigen::Vector2d &p : checkPoints(footprint))
            if (!contains(pose.position() + r * p))
                return false;
        return true;
    }

    std::size_t SeenFreeArea::firstPoseOutside(const Footprint &footprint, const std::vector<Pose2> &path) const
    {
        for (std::size_t i = 0; i < path.size(); ++i)
            if (!containsFootprint(footprint, path[i]))
                return i;
        return path.size();
    }
}  // namespace ompl_frtree
