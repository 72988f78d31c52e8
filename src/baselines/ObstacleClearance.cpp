#include "ompl_frtree/baselines/ObstacleClearance.h"

#include <algorithm>
#include <limits>

#include "ompl_frtree/geometry/Footprint.h"

namespace ompl_frtree
{
    namespace
    {
        double polygonDistance(const ConvexPolygon &poly, const Eigen::Vector2d &p)
        {
            return (poly.nearestPoint(p) - p).norm();
        }
    }  // namespace

    ObstacleClearance::ObstacleClearance(const World &world) : bounds_(world.bounds()), enabled_(!world.grid())
    {
        for (const Obstacle &o : world.obstacles())
        {
            if (const auto *c = std::get_if<CircleObstacle>(&o))
                circles_.push_back(*c);
            else
                polygons_.emplace_back(obstaclePolygon(o), boundingCircle(o));
        }
    }

    double ObstacleClearance::at(const Eigen::Vector2d &p) const
    {
        if (!enabled_)
            return 0.0;
        double best = std::min({p.x() - bounds_.min().x(), bounds_.max().x() - p.x(), p.y() - bounds_.min().y(),
                                bounds_.max().y() - p.y()});
        for (const CircleObstacle &c : circles_)
            best = std::min(best, (p - c.center).norm() - c.radius);
        for (const auto &poly : polygons_)
            if ((p - poly.second.center).norm() - poly.second.radius < best)  // cheap cull by the bounding circle
                best = std::min(best, polygonDistance(poly.first, p));
        return std::max(0.0, best);
    }

    double ObstacleClearance::inscribedRadius(const Footprint &footprint)
    {
        double r = std::numeric_limits<double>::infinity();
        for (const HalfPlane &h : footprint.polygon().halfPlanes())
            r = std::min(r, h.offset / h.normal.norm());
        return std::max(0.0, r);
    }
}  // namespace ompl_frtree
