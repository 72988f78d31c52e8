#include "ompl_frtree/optimization/TrajectoryControlPath.h"

#include <stdexcept>

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/geometry/Validation.h"

namespace ompl_frtree
{
    namespace oc = ompl::control;

    oc::SpaceInformationPtr makeCommandSpaceInformation(const ompl::base::StateSpacePtr &space,
                                                        const RobotDescription &robot, double dt, bool allowReverse)
    {
        requirePositive(dt, "makeCommandSpaceInformation: dt");
        const bool omni = robot.model == RobotModel::Omnidirectional;
        auto controls = std::make_shared<oc::RealVectorControlSpace>(space, omni ? 3 : 2);
        ompl::base::RealVectorBounds bounds(omni ? 3 : 2);
        const unsigned int yaw = omni ? 2 : 1;
        for (unsigned int j = 0; j < yaw; ++j)
            bounds.setLow(j, -robot.maxSpeed), bounds.setHigh(j, robot.maxSpeed);
        if (!omni && !allowReverse)
            bounds.setLow(0, 0.0);
        bounds.setLow(yaw, -robot.maxYawRate);
        bounds.setHigh(yaw, robot.maxYawRate);
        controls->setBounds(bounds);
        auto si = std::make_shared<oc::SpaceInformation>(space, controls);
        si->setStatePropagator(
            [yaw](const ompl::base::State *from, const oc::Control *control, double d, ompl::base::State *to)
            {
                const double *u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
                const Eigen::Vector2d body(u[0], yaw == 2 ? u[1] : 0.0);
                const Pose2 start = stateToPose(from);
                const Eigen::Vector2d step = Eigen::Rotation2Dd(start.yaw + 0.5 * d * u[yaw]) * body;
                poseToState(Pose2(start.position() + d * step, start.yaw + d * u[yaw]), to);
            });
        si->setPropagationStepSize(dt);
        si->setMinMaxControlDuration(1, 1);
        return si;
    }

    oc::PathControl toControlPath(const Trajectory &trajectory, const oc::SpaceInformationPtr &si)
    {
        if (trajectory.empty() || trajectory.controls.size() + 1 != trajectory.knots.size())
            throw std::invalid_argument("toControlPath: the trajectory needs N + 1 knots and N controls");
        const auto *space = dynamic_cast<const oc::RealVectorControlSpace *>(si->getControlSpace().get());
        const unsigned int dim = space ? space->getDimension() : 0;
        if (dim != 2 && dim != 3)
            throw std::invalid_argument(
                "toControlPath: the control space must be a RealVectorControlSpace of (v, yaw rate) or (vx, vy, yaw "
                "rate), see makeCommandSpaceInformation");
        oc::PathControl path(si);
        for (std::size_t k = 0; k < trajectory.knots.size(); ++k)
        {
            ompl::base::State *state = si->allocState();
            poseToState(trajectory.knots[k], state);
            path.getStates().push_back(state);
            if (k + 1 == trajectory.knots.size())
                break;
            const Eigen::Vector3d &u = trajectory.controls[k];
            auto *control = si->allocControl()->as<oc::RealVectorControlSpace::ControlType>();
            control->values[0] = u.x();
            if (dim == 3)
                control->values[1] = u.y();
            control->values[dim - 1] = u.z();
            path.getControls().push_back(control);
            path.getControlDurations().push_back(trajectory.dt);
        }
        return path;
    }
}  // namespace ompl_frtree
