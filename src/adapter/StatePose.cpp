#include "ompl_frtree/adapter/StatePose.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/SE2StateSpace.h>

namespace ompl_frtree
{
    Pose2 stateToPose(const ompl::base::State *state)
    {
        const auto *se2 = state->as<ompl::base::SE2StateSpace::StateType>();
        return {se2->getX(), se2->getY(), wrapAngle(se2->getYaw())};
    }

    void poseToState(const Pose2 &pose, ompl::base::State *state)
    {
        auto *se2 = state->as<ompl::base::SE2StateSpace::StateType>();
        se2->setXY(pose.x, pose.y);
        se2->setYaw(wrapAngle(pose.yaw));
    }

    ompl::base::ScopedState<ompl::base::SE2StateSpace> poseScopedState(const ompl::base::StateSpacePtr &space,
                                                                       const Pose2 &pose)
    {
        ompl::base::ScopedState<ompl::base::SE2StateSpace> state(space);
        poseToState(pose, state.get());
        return state;
    }

    void wrapProblemYaws(ompl::base::ProblemDefinition &pdef)
    {
        auto wrap = [](ompl::base::State *state) { poseToState(stateToPose(state), state); };
        for (unsigned int i = 0; i < pdef.getStartStateCount(); ++i)
            wrap(pdef.getStartState(i));
        if (auto *goal = dynamic_cast<ompl::base::GoalState *>(pdef.getGoal().get()))
            wrap(goal->getState());
        else if (auto *goals = dynamic_cast<ompl::base::GoalStates *>(pdef.getGoal().get()))
            for (unsigned int i = 0; i < goals->getStateCount(); ++i)
                wrap(const_cast<ompl::base::State *>(goals->getState(i)));  // its own copies, exposed const only
    }

    ompl::base::StateSpacePtr makeSE2StateSpace(const Box2 &bounds)
    {
        auto space = std::make_shared<ompl::base::SE2StateSpace>();
        ompl::base::RealVectorBounds b(2);
        b.setLow(0, bounds.min().x());
        b.setLow(1, bounds.min().y());
        b.setHigh(0, bounds.max().x());
        b.setHigh(1, bounds.max().y());
        space->setBounds(b);
        return space;
    }

    std::vector<Pose2> pathPoses(const ompl::geometric::PathGeometric &path)
    {
        std::vector<Pose2> poses;
        poses.reserve(path.getStateCount());
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            poses.push_back(stateToPose(path.getState(i)));
        return poses;
    }

    void appendPoses(const std::vector<Pose2> &poses, ompl::geometric::PathGeometric &path)
    {
        const auto &si = path.getSpaceInformation();
        ompl::base::State *state = si->allocState();
        for (const Pose2 &pose : poses)
        {
            poseToState(pose, state);
            path.append(state);  // copies the state
        }
        si->freeState(state);
    }

    std::vector<Pose2> densify(const std::vector<Pose2> &poses, double maxStep, double maxYawStep)
    {
        if (!(maxStep > 0.0 && std::isfinite(maxStep)) || !(maxYawStep > 0.0 && std::isfinite(maxYawStep)))
            throw std::invalid_argument("densify: maxStep and maxYawStep must be positive and finite");
        std::vector<Pose2> dense;
        if (poses.empty())
            return dense;
        dense.push_back(poses.front());
        for (std::size_t i = 1; i < poses.size(); ++i)
        {
            const Pose2 &from = poses[i - 1];
            const Pose2 &to = poses[i];
            const double steps = std::max((to.position() - from.position()).norm() / maxStep,
                                          std::abs(angleDifference(to.yaw, from.yaw)) / maxYawStep);
            const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(steps)));
            for (std::size_t k = 1; k < n; ++k)
                dense.push_back(from.interpolate(to, static_cast<double>(k) / n));
            dense.push_back(to);
        }
        return dense;
    }
}  // namespace ompl_frtree
