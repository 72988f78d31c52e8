#ifndef OMPL_FRTREE_BASELINES_POSITION_GOAL_
#define OMPL_FRTREE_BASELINES_POSITION_GOAL_

#include <Eigen/Core>

#include <ompl/base/goals/GoalState.h>

namespace ompl_frtree
{
    /** \brief A goal position on an SE2StateSpace, reached with any heading within \e tolerance (m) of it: the
        navigation goal of the scenarios. It is a GoalState (so planners that sample the goal, or read its position,
        work unchanged), whose distance ignores the heading: the planar distance to the goal position. */
    class PositionGoal : public ompl::base::GoalState
    {
    public:
        /** \brief Goal at \e position with \e tolerance (> 0); \e yaw is the heading of the sampled goal state.
            Throws std::invalid_argument for a non-finite position or a non-positive tolerance. */
        PositionGoal(const ompl::base::SpaceInformationPtr &si, const Eigen::Vector2d &position, double tolerance,
                     double yaw = 0.0);

        /** \brief Planar distance from the state's position to the goal position. */
        double distanceGoal(const ompl::base::State *state) const override;

        /** \brief The goal position. */
        const Eigen::Vector2d &position() const { return position_; }

    private:
        Eigen::Vector2d position_;
    };
}  // namespace ompl_frtree

#endif
