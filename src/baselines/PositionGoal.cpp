#include "ompl_frtree/baselines/PositionGoal.h"

#include <cmath>
#include <stdexcept>

#include "ompl_frtree/adapter/StatePose.h"

namespace ompl_frtree
{
    PositionGoal::PositionGoal(const ompl::base::SpaceInformationPtr &si, const Eigen::Vector2d &position,
                               double tolerance, double yaw)
        : ompl::base::GoalState(si), position_(position)
    {
        if (!position.allFinite() || !std::isfinite(yaw))
            throw std::invalid_argument("PositionGoal: position and yaw must be finite");
        if (!(tolerance > 0.0 && std::isfinite(tolerance)))
            throw std::invalid_argument("PositionGoal: tolerance must be positive and finite");
        ompl::base::State *state = si->allocState();
        poseToState(Pose2(position, yaw), state);
        setState(state);
        si->freeState(state);
        setThreshold(tolerance);
    }

    double PositionGoal::distanceGoal(const ompl::base::State *state) const
    {
        return (stateToPose(state).position() - position_).norm();
    }
}  // namespace ompl_frtree
