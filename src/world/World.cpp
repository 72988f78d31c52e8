#include "ompl_frtree/world/World.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_frtree
{
    namespace
    {
        // Why the obstacle is unusable, or an empty string.
        std::string obstacleProblem(const Obstacle &obstacle)
        {
            if (const auto *c = std::get_if<CircleObstacle>(&obstacle))
            {
                if (!c->center.allFinite())
                    return "centre must be finite";
                if (!(c->radius > 0.0) || !std::isfinite(c->radius))
                    return "radius must be positive and finite";
            }
            else if (const auto *b = std::get_if<BoxObstacle>(&obstacle))
            {
                if (!b->center.allFinite() || !std::isfinite(b->yaw))
                    return "centre and yaw must be finite";
                if (!(b->size.x() > 0.0) || !(b->size.y() > 0.0) || !b->size.allFinite())
                    return "size must be positive and finite";
            }
            else if (std::get<PolygonObstacle>(obstacle).polygon.isEmpty())
                return "polygon is empty (degenerate)";
            return {};
        }
    }  // namespace

    BoundingCircle boundingCircle(const Obstacle &obstacle)
    {
        if (const auto *c = std::get_if<CircleObstacle>(&obstacle))
            return {c->center, c->radius};
        if (const auto *b = std::get_if<BoxObstacle>(&obstacle))
            return {b->center, 0.5 * b->size.norm()};
        const ConvexPolygon &polygon = std::get<PolygonObstacle>(obstacle).polygon;
        BoundingCircle circle{polygon.centroid(), 0.0};
        for (const auto &v : polygon.vertices())
            circle.radius = std::max(circle.radius, (v - circle.center).norm());
        return circle;
    }

    ConvexPolygon obstaclePolygon(const Obstacle &obstacle)
    {
        if (const auto *b = std::get_if<BoxObstacle>(&obstacle))
            return ConvexPolygon::fromOrientedBox(b->center, b->size, b->yaw);
        if (const auto *p = std::get_if<PolygonObstacle>(&obstacle))
            return p->polygon;
        throw std::invalid_argument("obstaclePolygon: a circle is not a polygon");
    }

    const char *obstacleKind(const Obstacle &obstacle)
    {
        static const char *const names[] = {"circle", "box", "polygon"};
        return names[obstacle.index()];
    }

    void World::validate() const
    {
        if (bounds_.isEmpty() || !bounds_.min().allFinite() || !bounds_.max().allFinite() ||
            !(bounds_.sizes().minCoeff() > 0.0))
            throw std::invalid_argument("world bounds must be finite with min < max");
        for (std::size_t i = 0; i < obstacles_.size(); ++i)
        {
            const std::string problem = obstacleProblem(obstacles_[i]);
            if (!problem.empty())
                throw std::invalid_argument("world obstacle " + std::to_string(i) + " (" + obstacleKind(obstacles_[i]) +
                                            "): " + problem);
        }
        if (grid_)
        {
            const OccupancyGrid &g = *grid_;
            if (!(g.resolution > 0.0) || !std::isfinite(g.resolution) || !g.origin.allFinite())
                throw std::invalid_argument("world grid: resolution must be positive and origin finite");
            if (g.width < 0 || g.height < 0 ||
                g.occupied.size() != static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.height))
                throw std::invalid_argument("world grid: occupied must hold width*height cells");
        }
    }
}  // namespace ompl_frtree
