#ifndef OMPL_FRTREE_BASELINES_OBSTACLE_CLEARANCE_
#define OMPL_FRTREE_BASELINES_OBSTACLE_CLEARANCE_

#include <utility>
#include <vector>

#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    /** \brief Distance from a point to the nearest obstacle or wall of a World, in closed form (circles, boxes,
        polygons, the bounds). Where it exceeds a footprint's circumscribed radius the footprint is free at every
        heading, and where it is below the inscribed radius it collides at every heading: the known-map checks use
        it to skip the exact (FCL) test in most of a world. Worlds with an occupancy grid are not covered:
        enabled() is false and at() returns 0 (the exact test decides). Thread-safe (immutable). */
    class ObstacleClearance
    {
    public:
        /** \brief The clearance of \e world (copied: the obstacles are kept here). */
        explicit ObstacleClearance(const World &world);

        /** \brief Distance from \e p to the nearest obstacle or wall (0 inside one or outside the bounds). */
        double at(const Eigen::Vector2d &p) const;

        /** \brief False for worlds with an occupancy grid. */
        bool enabled() const { return enabled_; }

        /** \brief The radius of the largest disc about the footprint's reference point inside \e footprint. */
        static double inscribedRadius(const Footprint &footprint);

    private:
        Box2 bounds_;
        bool enabled_;
        std::vector<CircleObstacle> circles_;
        std::vector<std::pair<ConvexPolygon, BoundingCircle>> polygons_;
    };
}  // namespace ompl_frtree

#endif
