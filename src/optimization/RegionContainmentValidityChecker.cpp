#include "ompl_frtree/optimization/RegionContainmentValidityChecker.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include "ompl_frtree/adapter/StatePose.h"

namespace ompl_frtree
{
    namespace
    {
        const ompl::base::SpaceInformationPtr &requireSE2(const ompl::base::SpaceInformationPtr &si)
        {
            if (!si || dynamic_cast<const ompl::base::SE2StateSpace *>(si->getStateSpace().get()) == nullptr)
                throw std::invalid_argument(
                    "RegionContainmentValidityChecker: the state space must be an "
                    "ompl::base::SE2StateSpace");
            return si;
        }
    }  // namespace

    RegionContainmentValidityChecker::RegionContainmentValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                                       const Footprint &footprint,
                                                                       std::vector<ConvexPolygon> regions)
        : ompl::base::StateValidityChecker(requireSE2(si)),
          footprint_(footprint),
          regions_(std::make_shared<const std::vector<ConvexPolygon>>(std::move(regions)))
    {
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    void RegionContainmentValidityChecker::setRegions(std::vector<ConvexPolygon> regions)
    {
        auto fresh = std::make_shared<const std::vector<ConvexPolygon>>(std::move(regions));
        const std::lock_guard<std::mutex> lock(mutex_);
        regions_.swap(fresh);
    }

    std::shared_ptr<const std::vector<ConvexPolygon>> RegionContainmentValidityChecker::regions() const
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        return regions_;
    }

    double RegionContainmentValidityChecker::clearance(const Pose2 &pose) const
    {
        const std::shared_ptr<const std::vector<ConvexPolygon>> snapshot = regions();
        double best = -std::numeric_limits<double>::infinity();
        for (const ConvexPolygon &region : *snapshot)
            best = std::max(best, region.footprintSlack(footprint_, pose));
        return best;
    }

    double RegionContainmentValidityChecker::clearance(const ompl::base::State *state) const
    {
        return clearance(stateToPose(state));
    }

    bool RegionContainmentValidityChecker::isValid(const ompl::base::State *state) const
    {
        return clearance(state) >= 0.0;
    }

    bool RegionContainmentValidityChecker::isValid(const ompl::base::State *state, double &dist) const
    {
        dist = clearance(state);
        return dist >= 0.0;
    }
}  // namespace ompl_frtree
