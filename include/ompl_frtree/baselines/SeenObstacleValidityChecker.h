#ifndef OMPL_FRTREE_BASELINES_SEEN_OBSTACLE_VALIDITY_CHECKER_
#define OMPL_FRTREE_BASELINES_SEEN_OBSTACLE_VALIDITY_CHECKER_

#include <memory>

#include <ompl/base/StateValidityChecker.h>

#include "ompl_frtree/baselines/FreeRadiusProvider.h"
#include "ompl_frtree/baselines/SeenObstacleMap.h"

namespace ompl_frtree
{
    /** \brief What a sensor-only planner knows: an SE(2) state is valid iff the footprint, inflated by \e margin,
        stays inside the bounds and contains no obstacle point seen so far. Unknown space counts as free. The map
        may grow between planning queries (never during one); concurrent const queries are safe. */
    class SeenObstacleValidityChecker : public ompl::base::StateValidityChecker, public FreeRadiusProvider
    {
    public:
        /** \brief Checks states of \e si against \e map (shared, not owned exclusively). Throws
            std::invalid_argument if \e map is null, \e margin is negative or not finite, or \e bounds is empty. */
        SeenObstacleValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                    std::shared_ptr<const SeenObstacleMap> map, const Footprint &footprint,
                                    const Box2 &bounds, double margin);

        /** \brief True iff the footprint at \e state is valid in the sense above. */
        bool isValid(const ompl::base::State *state) const override;

        /** \brief True iff the footprint at \e pose is valid in the sense above. */
        bool isValidPose(const Pose2 &pose) const;

        /** \brief From the map's distance field (SeenObstacleMap::enableDistanceField; 0 without one) and the walls:
            the footprint inflated by the margin lies within the circumscribed radius plus sqrt(2) margin. */
        double freeRadius(const Pose2 &pose) const override;

        /** \brief Changes the margin (m, non-negative, finite; throws std::invalid_argument otherwise). Not during a
            query. */
        void setMargin(double margin);

        /** \brief The margin in use (m). */
        double getMargin() const { return margin_; }

    private:
        static constexpr double kSlack = 1e-6;  ///< keeps proven-free poses strictly clear

        std::shared_ptr<const SeenObstacleMap> map_;
        Footprint footprint_;
        Box2 bounds_;
        Box2 innerBounds_;  ///< the bounds shrunk by the margin: every footprint vertex must lie inside
        double margin_{0.0};
    };
}  // namespace ompl_frtree

#endif
