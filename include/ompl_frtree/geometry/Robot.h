#ifndef OMPL_FRTREE_GEOMETRY_ROBOT_
#define OMPL_FRTREE_GEOMETRY_ROBOT_

#include "ompl_frtree/geometry/Footprint.h"

namespace ompl_frtree
{
    /** \brief The robot's motion model. */
    enum class RobotModel
    {
        Omnidirectional,  ///< body-frame vx, vy and yaw rate
        Unicycle          ///< forward speed and yaw rate
    };

    /** \brief The robot: exact footprint, motion model and limits. */
    struct RobotDescription
    {
        Footprint footprint{Footprint::box(0.6, 0.4)};  ///< exact shape (default a 0.6 x 0.4 m box)
        RobotModel model{RobotModel::Omnidirectional};  ///< motion model of the trajectory optimization
        double maxSpeed{1.0};                           ///< m/s
        double maxYawRate{1.5};                         ///< rad/s
        /** \brief Limit on the change of the body-frame linear velocity command per second (m/s^2): each control
            step's (vx, vy) differs from the one before by at most maxAcceleration * the step's duration (the
            convention of ROS local planners' acc_lim_x). 0: no limit (the default, today's trajectories); the
            FRTree authors' robot: 0.4. */
        double maxAcceleration{0.0};
        /** \brief The same limit on the yaw rate command (rad/s^2; 0: no limit). */
        double maxYawAcceleration{0.0};
    };
}  // namespace ompl_frtree

#endif
