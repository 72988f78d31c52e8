#ifndef OMPL_FRTREE_BASELINES_FREE_RADIUS_PROVIDER_
#define OMPL_FRTREE_BASELINES_FREE_RADIUS_PROVIDER_

#include "ompl_frtree/geometry/Pose2.h"

namespace ompl_frtree
{
    /** \brief A validity checker that can also prove free neighbourhoods: FootprintMotionValidator strides over
        them instead of checking every resolution step (conservative advancement). */
    class FreeRadiusProvider
    {
    public:
        virtual ~FreeRadiusProvider() = default;

        /** \brief A distance (m) such that every pose whose footprint points each stay within it of where they are
            at \e pose is valid; 0 when nothing can be proven. Must be cheap and thread-safe. */
        virtual double freeRadius(const Pose2 &pose) const = 0;
    };
}  // namespace ompl_frtree

#endif
