#ifndef OMPL_FRTREE_OPTIMIZATION_REGION_CONTAINMENT_VALIDITY_CHECKER_
#define OMPL_FRTREE_OPTIMIZATION_REGION_CONTAINMENT_VALIDITY_CHECKER_

#include <memory>
#include <mutex>
#include <vector>

#include <ompl/base/StateValidityChecker.h>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Footprint.h"

namespace ompl_frtree
{
    /** \brief An SE(2) state (ompl::base::SE2StateSpace) is valid iff the robot's whole footprint at it lies
        inside at least one region of a set of convex free regions (touching the boundary counts as inside).
        Straddling two overlapping regions without lying inside either is invalid: it is what a corridor
        guarantees, not the union. clearance() is the best containment slack: the largest over regions of the
        smallest slack of the footprint's vertices (m; negative outside every region, -infinity with no regions).
        Thread-safe: setRegions() swaps in a new immutable set while isValid() calls in other threads keep using
        the set they started with. The state space's bounds are not checked. */
    class RegionContainmentValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        /** \brief Throws std::invalid_argument if the state space of \e si is not an SE2StateSpace. */
        RegionContainmentValidityChecker(const ompl::base::SpaceInformationPtr &si, const Footprint &footprint,
                                         std::vector<ConvexPolygon> regions = {});

        /** \brief Replace the region set. */
        void setRegions(std::vector<ConvexPolygon> regions);

        /** \brief The current region set (an immutable snapshot). */
        std::shared_ptr<const std::vector<ConvexPolygon>> regions() const;

        /** \brief True iff the footprint at \e state lies inside at least one region. */
        bool isValid(const ompl::base::State *state) const override;

        /** \brief As isValid(state); \e dist receives the clearance. */
        bool isValid(const ompl::base::State *state, double &dist) const override;

        /** \brief The best containment slack at \e state (see the class description). */
        double clearance(const ompl::base::State *state) const override;

        /** \brief The best containment slack of the footprint at \e pose. */
        double clearance(const Pose2 &pose) const;

        /** \brief The footprint. */
        const Footprint &footprint() const { return footprint_; }

    private:
        Footprint footprint_;
        mutable std::mutex mutex_;  ///< guards the pointer only; the sets themselves are immutable
        std::shared_ptr<const std::vector<ConvexPolygon>> regions_;
    };
}  // namespace ompl_frtree

#endif
