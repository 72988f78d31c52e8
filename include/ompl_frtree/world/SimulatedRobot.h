#ifndef OMPL_FRTREE_WORLD_SIMULATED_ROBOT_
#define OMPL_FRTREE_WORLD_SIMULATED_ROBOT_

#include <limits>

#include "ompl_frtree/geometry/Robot.h"

namespace ompl_frtree
{
    /** \brief A velocity in the robot's body frame: x forward, y left, yaw rate counter-clockwise. */
    struct BodyVelocity
    {
        double vx{0.0};  ///< m/s along the heading
        double vy{0.0};  ///< m/s to the left (always 0 for a unicycle)
        double wz{0.0};  ///< rad/s
    };

    /** \brief What the simulated robot obeys beyond its RobotDescription. */
    struct SimulatedRobotParams
    {
        /** \brief Largest change of the linear velocity (m/s^2, as a vector); +infinity: none. */
        double maxAcceleration{std::numeric_limits<double>::infinity()};
        /** \brief Largest change of the yaw rate (rad/s^2); +infinity: none. */
        double maxYawAcceleration{std::numeric_limits<double>::infinity()};
        /** \brief A command older than this (s) is stale: the robot brakes to a stop, as a real base does when its
            controller goes quiet. */
        double commandTimeout{0.5};
    };

    /** \brief The true robot of a simulation: integrates velocity commands for its motion model within its speed
        and yaw-rate limits (and acceleration limits, if any), in fixed time steps. Middleware-free: the ROS
        simulator node feeds it cmd_vel; tests feed it directly. It knows no obstacles (no contact physics): a
        collision is for the caller to detect with a CollisionChecker. */
    class SimulatedRobot
    {
    public:
        /** \brief The robot at \e start at rest, time 0. Throws std::invalid_argument if a limit or the timeout is
            not positive and finite (the acceleration limits may be +infinity) or \e start is not finite. */
        SimulatedRobot(const RobotDescription &robot, const Pose2 &start, const SimulatedRobotParams &params = {});

        /** \brief Command \e velocity from now on (a unicycle drops vy; speeds are clamped to the limits). A
            non-finite component makes the command a stop. */
        void command(const BodyVelocity &velocity);

        /** \brief Advance by \e dt seconds (> 0, finite; else std::invalid_argument): the velocity moves toward
            the command within the acceleration limits (toward zero once the command is stale), then the pose
            follows the constant body velocity over the step exactly (an arc). */
        void step(double dt);

        /** \brief The pose in the world (scenario) frame, yaw wrapped to [-pi, pi). */
        const Pose2 &pose() const { return pose_; }
        /** \brief The velocity actually driven, in the body frame. */
        const BodyVelocity &velocity() const { return velocity_; }
        /** \brief The velocity commanded last, clamped to the limits. */
        const BodyVelocity &commanded() const { return commanded_; }
        /** \brief Seconds since the start. */
        double time() const { return time_; }
        /** \brief True iff no command came in the last SimulatedRobotParams::commandTimeout seconds (also before
            the first command). */
        bool commandStale() const;

    private:
        /** \brief \e velocity within the speed and yaw-rate limits and the motion model. */
        BodyVelocity clamp(const BodyVelocity &velocity) const;

        RobotDescription robot_;
        SimulatedRobotParams params_;
        Pose2 pose_;
        BodyVelocity velocity_;
        BodyVelocity commanded_;
        double time_{0.0};
        double commandTime_{-std::numeric_limits<double>::infinity()};
    };
}  // namespace ompl_frtree

#endif
