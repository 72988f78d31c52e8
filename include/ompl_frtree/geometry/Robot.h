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
    };
}  // namespace ompl_frtree

#endif
