// Uses the installed baselines component: a PositionGoal on an SE(2) space (the OMPL adapter builds the space).
#include <iostream>

#include <ompl/base/SpaceInformation.h>

#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/baselines/PositionGoal.h"

int main()
{
    auto si = std::make_shared<ompl::base::SpaceInformation>(
        ompl_frtree::makeSE2StateSpace(ompl_frtree::Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 4))));
    const ompl_frtree::PositionGoal goal(si, Eigen::Vector2d(3, 1), 0.2);
    const auto state = ompl_frtree::poseScopedState(si->getStateSpace(), ompl_frtree::Pose2(3, 2, 1.0));
    const double distance = goal.distanceGoal(state.get());
    std::cout << "distance to the goal " << distance << "\n";
    return distance == 1.0 ? 0 : 1;
}
