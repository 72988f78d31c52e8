#ifndef OMPL_FRTREE_BASELINES_WORLD_VALIDITY_CHECKER_
#define OMPL_FRTREE_BASELINES_WORLD_VALIDITY_CHECKER_

#include <memory>

#include <ompl/base/StateValidityChecker.h>

#include "ompl_frtree/baselines/FreeRadiusProvider.h"
#include "ompl_frtree/baselines/ObstacleClearance.h"
#include "ompl_frtree/world/CollisionChecker.h"

namespace ompl_frtree
{
    /** \brief Full knowledge of the map: an SE(2) state is valid iff the robot's exact footprint at it is collision
        free in the true World (FCL, bounds are walls; where the closed-form distance from the position to every
        obstacle exceeds the footprint's circumscribed radius, or falls below its inscribed radius, the answer follows
        without FCL). This is what the "known map" baselines (RRTstar, RRTXstatic)
        plan with, and what the benchmark's reference paths are checked with. Thread-safe (CollisionChecker's const
        queries are). Pair it with a FootprintMotionValidator for dense motion checks. */
    class WorldValidityChecker : public ompl::base::StateValidityChecker, public FreeRadiusProvider
    {
    public:
        /** \brief Checks states of \e si (an SE2StateSpace) against \e world (kept alive here) with \e footprint.
            Throws std::invalid_argument if \e world is null or invalid. */
        WorldValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const World> world,
                             const Footprint &footprint, const CollisionParams &params = {});

        /** \brief True iff the footprint at the state touches no obstacle and stays inside the bounds. */
        bool isValid(const ompl::base::State *state) const override;

        /** \brief As isValid(state), and \e dist receives the signed distance (clearance). */
        bool isValid(const ompl::base::State *state, double &dist) const override;

        /** \brief Signed distance from the footprint to the nearest obstacle or wall (negative in collision). */
        double clearance(const ompl::base::State *state) const override;

        /** \brief True iff the footprint at \e pose is collision free (as isValid). */
        bool isValidPose(const Pose2 &pose) const;

        /** \brief A distance (m) such that every pose whose footprint points each stay within it of where they are at
            \e pose is collision free; 0 when unknown or near obstacles. From the closed-form ObstacleClearance:
            the position's clearance minus the circumscribed radius and a small slack. FootprintMotionValidator uses it
            to stride through open space. */
        double freeRadius(const Pose2 &pose) const override;

        /** \brief The exact collision checker (also used for ground-truth path checks). */
        const CollisionChecker &checker() const { return *checker_; }

        /** \brief The world checked against. */
        const std::shared_ptr<const World> &world() const { return world_; }

    private:
        // Margin (m) kept between the closed-form shortcuts and contact, beyond FCL's contact tolerance.
        static constexpr double kSlack = 1e-3;

        std::shared_ptr<const World> world_;
        std::unique_ptr<CollisionChecker> checker_;
        ObstacleClearance clearance_;
        double outer_;  ///< position clearance above which every heading is free
        double inner_;  ///< position clearance below which every heading collides
    };
}  // namespace ompl_frtree

#endif
