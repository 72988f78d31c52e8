#ifndef OMPL_FRTREE_WORLD_COLLISION_CHECKER_
#define OMPL_FRTREE_WORLD_COLLISION_CHECKER_

#include <memory>

#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    /** \brief Exact collision checking of the robot's footprint against a World with FCL (broad-phase manager;
        bounds count as walls; occupancy-grid cells near the pose are checked directly). Thread-safe for
        concurrent const queries. FCL types stay behind a pimpl. */
    class CollisionChecker
    {
    public:
        CollisionChecker(const World &world, const Footprint &footprint);
        ~CollisionChecker();
        CollisionChecker(const CollisionChecker &) = delete;
        CollisionChecker &operator=(const CollisionChecker &) = delete;

        /** \brief True iff the footprint at \e pose overlaps (or touches) an obstacle or leaves the bounds. */
        bool inCollision(const Pose2 &pose) const;

        /** \brief True iff every pose between \e from and \e to (linear position, shortest-angle yaw) is collision
            free, sampled so that no footprint point moves more than \e resolution (default 5 mm) between samples. */
        bool motionValid(const Pose2 &from, const Pose2 &to, double resolution = 0.005) const;

        /** \brief Signed distance from the footprint at \e pose to the nearest obstacle or wall: positive clearance
            when free, negative (penetration depth estimate) when in collision. */
        double signedDistance(const Pose2 &pose) const;

        /** \brief The footprint used. */
        const Footprint &footprint() const;

        /** \brief The world checked against. */
        const World &world() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_frtree

#endif
