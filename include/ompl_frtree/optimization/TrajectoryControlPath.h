#ifndef OMPL_FRTREE_OPTIMIZATION_TRAJECTORY_CONTROL_PATH_
#define OMPL_FRTREE_OPTIMIZATION_TRAJECTORY_CONTROL_PATH_

#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>

#include "ompl_frtree/geometry/Robot.h"
#include "ompl_frtree/optimization/Trajectory.h"

/** \file
    A Trajectory in OMPL's terms for a controller: the SE(2) states of its knots, the body-frame command held from
    each knot to the next and its duration, as an ompl::control::PathControl. */

namespace ompl_frtree
{
    /** \brief Control-based space information over \e space (an ompl::base::SE2StateSpace) whose controls are the
        body-frame commands of \e robot's model: (vx, vy, yaw rate) for the omnidirectional model, (v, yaw rate)
        for the unicycle, bounded by the robot's speed and yaw-rate limits (v >= 0 without \e allowReverse). Its
        state propagator is the trajectories' own dynamics (CorridorNlp: yaw + d w, position + d R(yaw + d w / 2) v
        for a duration d) with the propagation step \e dt, the trajectories' control step: propagating a
        trajectory's commands (PathControl::interpolate()) gives back its knots. Throws std::invalid_argument if
        \e dt is not positive and finite. */
    ompl::control::SpaceInformationPtr makeCommandSpaceInformation(const ompl::base::StateSpacePtr &space,
                                                                   const RobotDescription &robot, double dt,
                                                                   bool allowReverse = true);

    /** \brief \e trajectory as a control path of \e si (see makeCommandSpaceInformation): state k = knot k,
        control k = the trajectory's command u_k (body frame), held for dt. Throws std::invalid_argument if the
        trajectory is empty, its controls do not match its knots, or the control space of \e si is not a
        RealVectorControlSpace of 2 or 3 dimensions. */
    ompl::control::PathControl toControlPath(const Trajectory &trajectory,
                                             const ompl::control::SpaceInformationPtr &si);
}  // namespace ompl_frtree

#endif
