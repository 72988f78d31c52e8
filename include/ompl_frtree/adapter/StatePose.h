#ifndef OMPL_FRTREE_ADAPTER_STATE_POSE_
#define OMPL_FRTREE_ADAPTER_STATE_POSE_

#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Pose2.h"

/** \file
    The OMPL adapter: the one place where an SE(2) state of OMPL and a Pose2 are converted into each other (and a
    path into poses), used by the library, its programs and its tests. */

namespace ompl_frtree
{
    /** \brief The pose held by an ompl::base::SE2StateSpace state, its yaw wrapped to [-pi, pi) (wrapAngle): a
        state set with a yaw of +pi or 7 rad reads as the same heading inside OMPL's SO(2) range. */
    Pose2 stateToPose(const ompl::base::State *state);

    /** \brief Writes \e pose into an ompl::base::SE2StateSpace state, its yaw wrapped to [-pi, pi). */
    void poseToState(const Pose2 &pose, ompl::base::State *state);

    /** \brief A state of \e space (an ompl::base::SE2StateSpace) holding \e pose, its yaw wrapped to [-pi, pi):
        e.g. a start or goal state for ProblemDefinition::setStartAndGoalStates. */
    ompl::base::ScopedState<ompl::base::SE2StateSpace> poseScopedState(const ompl::base::StateSpacePtr &space,
                                                                       const Pose2 &pose);

    /** \brief Wraps to [-pi, pi) the yaw of every start state of \e pdef (SE(2) states), and of its goal states
        when the goal is an ompl::base::GoalState or GoalStates: a start facing +pi, or given as 7 rad, is then the
        valid start it means instead of one outside OMPL's SO(2) bounds, and distances to the goal are defined. */
    void wrapProblemYaws(ompl::base::ProblemDefinition &pdef);

    /** \brief An SE2StateSpace whose position bounds are \e bounds (e.g. a World's bounds). */
    ompl::base::StateSpacePtr makeSE2StateSpace(const Box2 &bounds);

    /** \brief The poses of an SE(2) path, in order. */
    std::vector<Pose2> pathPoses(const ompl::geometric::PathGeometric &path);

    /** \brief Appends the poses of \e poses to \e path (states allocated by the path's SpaceInformation). */
    void appendPoses(const std::vector<Pose2> &poses, ompl::geometric::PathGeometric &path);

    /** \brief \e poses with states inserted so that consecutive positions are at most \e maxStep apart and
        consecutive headings at most \e maxYawStep (linear position, shortest-arc heading). Throws
        std::invalid_argument if a step bound is not positive and finite. */
    std::vector<Pose2> densify(const std::vector<Pose2> &poses, double maxStep, double maxYawStep);
}  // namespace ompl_frtree

#endif
