#ifndef OMPL_FRTREE_BASELINES_FOOTPRINT_MOTION_VALIDATOR_
#define OMPL_FRTREE_BASELINES_FOOTPRINT_MOTION_VALIDATOR_

#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include "ompl_frtree/geometry/Footprint.h"

namespace ompl_frtree
{
    /** \brief Dense motion checking for a rigid footprint on an SE2StateSpace: a motion (linear position,
        shortest-arc heading) is valid iff the states along it are valid, sampled so that no point of the footprint
        moves more than \e resolution between two checked states (translation plus circumscribed radius times the
        rotation). Unlike DiscreteMotionValidator, the density is in metres of footprint travel, independent of the
        size of the workspace and of the heading weight of the state space's metric. Uses the SpaceInformation's
        StateValidityChecker; as OMPL's validators do, it assumes the first state is valid. With a checker that is a
        FreeRadiusProvider (WorldValidityChecker, SeenObstacleValidityChecker) it strides over the free radius proven
        around each checked pose (conservative advancement), so motions through open space cost a few distance
        evaluations instead of one check per resolution step. */
    class FootprintMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /** \brief A validator for \e si with the footprint's circumscribed radius and \e resolution (m, default
            5 mm). Throws std::invalid_argument if \e resolution is not positive and finite. */
        FootprintMotionValidator(const ompl::base::SpaceInformationPtr &si, const Footprint &footprint,
                                 double resolution = 0.005);

        /** \brief True iff every checked state from \e s1 (excluded) to \e s2 is valid. */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;

        /** \brief As checkMotion(s1, s2); on failure \e lastValid receives the last valid checked state (if its
            state is allocated) and its fraction of the way from \e s1. */
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /** \brief Number of equal steps from \e from to \e to so that no point within \e radius of the reference
            point moves more than \e resolution per step (at least 1). */
        static unsigned int stepCount(const Pose2 &from, const Pose2 &to, double radius, double resolution);

        /** \brief The footprint travel between checked states (m). */
        double resolution() const { return resolution_; }

    private:
        double radius_;
        double resolution_;
    };
}  // namespace ompl_frtree

#endif
