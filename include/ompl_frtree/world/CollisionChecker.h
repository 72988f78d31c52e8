#ifndef OMPL_FRTREE_WORLD_COLLISION_CHECKER_
#define OMPL_FRTREE_WORLD_COLLISION_CHECKER_

#include <memory>

#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    /** \brief Parameters of the collision checker. */
    struct CollisionParams
    {
        /** \brief Clearance (m) at or below which the footprint counts as touching, i.e. in collision. Exact
            contact is numerically fragile in FCL's narrow phase, so the footprint is inflated by this much for
            collision queries. Default 1e-5 m (10 micrometres). */
        double contactTolerance{1e-5};

        /** \brief Upper bound on the samples of one motionValid call (guards against a hang when the resolution is
            absurdly fine). Default 1e7. */
        double maxMotionSamples{1e7};
    };

    /** \brief Exact collision checking of the robot's footprint against a World with FCL (broad-phase manager;
        bounds count as walls; occupancy-grid cells near the pose are checked directly). Thread-safe for
        concurrent const queries. FCL types stay behind a pimpl.

        2D shapes are extruded into equally tall prisms (circles become spheres centred in the prisms' mid-plane,
        which is exact for vertical prisms). A rectangular footprint becomes an fcl::Boxd, any other convex
        footprint an fcl::Convexd prism. The checker keeps a reference to \e world, which must outlive it and not
        change while it is used. A non-finite pose is reported as in collision. */
    class CollisionChecker
    {
    public:
        /** \brief Builds the broad-phase manager over the world's obstacles. Throws std::invalid_argument if the
            world is invalid (World::validate) or the parameters are out of range. */
        CollisionChecker(const World &world, const Footprint &footprint, const CollisionParams &params = {});
        ~CollisionChecker();
        CollisionChecker(const CollisionChecker &) = delete;
        CollisionChecker &operator=(const CollisionChecker &) = delete;

        /** \brief True iff the footprint at \e pose overlaps (or touches) an obstacle or leaves the bounds. */
        bool inCollision(const Pose2 &pose) const;

        /** \brief True iff every pose between \e from and \e to (linear position, shortest-angle yaw) is collision
            free, sampled so that no footprint point moves more than \e resolution (default 5 mm) between samples.
            Throws std::invalid_argument if \e resolution is not positive and finite, or would need more than
            CollisionParams::maxMotionSamples samples. */
        bool motionValid(const Pose2 &from, const Pose2 &to, double resolution = 0.005) const;

        /** \brief Signed distance from the footprint at \e pose to the nearest obstacle or wall: positive clearance
            when free, negative (penetration depth estimate) when in collision. Clearance comes from FCL's distance
            query (obstacles) and exact 2D geometry (walls, grid cells); penetration into obstacles is FCL's
            contact depth, the deepest over all contacts. Returns -infinity for a non-finite pose. */
        double signedDistance(const Pose2 &pose) const;

        /** \brief The footprint used. */
        const Footprint &footprint() const;

        /** \brief The world checked against. */
        const World &world() const;

        /** \brief The parameters used. */
        const CollisionParams &params() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_frtree

#endif
