#ifndef OMPL_FRTREE_OPTIMIZATION_TRAJECTORY_
#define OMPL_FRTREE_OPTIMIZATION_TRAJECTORY_

#include <cmath>
#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/geometry/Pose2.h"

namespace ompl_frtree
{
    /** \brief The corridor regions a knot must lie in: first..last (indices into the corridor). An ordinary knot
        has first == last; a hand-over knot lies in the intersection of two consecutive regions (last = first+1). */
    struct RegionAssignment
    {
        int first{0};  ///< the first region the knot must lie in
        int last{0};   ///< the last one (first, or first + 1 at a hand-over)

        /** \brief True iff the knot is a hand-over knot. */
        bool isHandOver() const { return last > first; }
    };

    /** \brief A pose of a motion with its time and the body-frame velocity command (vx, vy, yaw rate) that drives
        the robot from the state before to this one (the command a controller sends, e.g. as cmd_vel). */
    struct TimedState
    {
        Pose2 pose;                               ///< where the robot is
        double time{0.0};                         ///< s
        Eigen::Vector3d velocity{0.0, 0.0, 0.0};  ///< body-frame command up to this state
    };

    /** \brief A time-discretised SE(2) trajectory: knots k = 0..N at times k dt, body-frame controls between them,
        and the corridor region(s) each knot was constrained to. Between knots the motion is the linear
        interpolation in position with the shortest rotation in yaw (Pose2::interpolate); every check and
        densify() use that interpolation. */
    struct Trajectory
    {
        /** \brief Knot poses (yaw wrapped to [-pi, pi), see wrapAngle). */
        std::vector<Pose2> knots;

        /** \brief Controls u_k applied from knot k to k+1: body-frame (vx, vy, yaw rate); vy = 0 for a unicycle. */
        std::vector<Eigen::Vector3d> controls;

        /** \brief Time step (s). */
        double dt{0.0};

        /** \brief Region assignment per knot (same size as knots). */
        std::vector<RegionAssignment> regions;

        /** \brief True iff there are no knots. */
        bool empty() const { return knots.empty(); }

        /** \brief Total time (s). */
        double duration() const { return knots.empty() ? 0.0 : dt * static_cast<double>(knots.size() - 1); }

        /** \brief The interpolated pose at time \e t (clamped to [0, duration()]). */
        Pose2 poseAt(double t) const;

        /** \brief The knots with poses inserted between them so that consecutive poses are at most \e maxStep
            apart in position and \e maxYawStep apart in yaw (both knots included). */
        std::vector<Pose2> densify(double maxStep = 0.01, double maxYawStep = M_PI / 180.0) const;

        /** \brief densify() with times (from 0 at knot 0) and, for each pose, the control of the interval that led
            to it (controls[0] for knot 0). */
        std::vector<TimedState> densifyTimed(double maxStep = 0.01, double maxYawStep = M_PI / 180.0) const;

        /** \brief The command at time \e t: u_k for t in [k dt, (k+1) dt), zero from duration() on (the robot
            is at rest at the last knot) and before 0. */
        Eigen::Vector3d velocityAt(double t) const;

        /** \brief The pose and the command at time \e t, for a controller that samples the trajectory. */
        TimedState stateAt(double t) const;

        /** \brief States every \e period seconds from 0 to duration() (the last exactly at duration(), at rest). */
        std::vector<TimedState> sample(double period) const;

        /** \brief Length of the position path (m). */
        double length() const;
    };

    /** \brief Speed and acceleration of a timed path, from its poses and times alone (finite differences). */
    struct MotionFigures
    {
        double maxSpeed{0.0};            ///< m/s, |dp/dt| between consecutive states
        double maxYawRate{0.0};          ///< rad/s
        double maxAcceleration{0.0};     ///< m/s^2, of the body-frame linear velocity, see measureMotion()
        double maxYawAcceleration{0.0};  ///< rad/s^2
        double stoppedTime{0.0};         ///< s spent not moving
    };

    /** \brief One command segment of a timed path (see measureMotion()). */
    struct MotionSegment
    {
        double start{0.0};               ///< s
        double duration{0.0};            ///< s
        Eigen::Vector2d body{0.0, 0.0};  ///< body-frame linear velocity (m/s)
        double yawRate{0.0};             ///< rad/s
        double acceleration{0.0};        ///< change from the segment before, per second (m/s^2; 0 first)
        double yawAcceleration{0.0};     ///< rad/s^2
    };

    /** \brief The command segments of a timed path by finite differences (see measureMotion()). */
    std::vector<MotionSegment> motionSegments(const std::vector<TimedState> &path, double tolerance = 1e-6);

    /** \brief Finite differences of a timed path: between consecutive states the world velocity and yaw rate;
        consecutive steps with the same ones (within \e tolerance) form one command segment, whose body-frame
        velocity is the world velocity turned back by the segment's midpoint heading (the dynamics' scheme). An
        acceleration is the change between consecutive segments' velocities over the longer of their durations
        (a command is held for a whole control step; a stop is reached from the last command of a trajectory).
        States with equal times are skipped. */
    MotionFigures measureMotion(const std::vector<TimedState> &path, double tolerance = 1e-6);

    /** \brief Outcome of the dense corridor check of a trajectory. */
    struct CorridorCheck
    {
        /** \brief True iff the footprint stays inside the corridor for the whole continuous motion. */
        bool inside{false};

        /** \brief A lower bound on the containment slack over the whole motion (m): for each step between
            neighbouring dense poses, the smaller of their best slacks over the allowed regions minus half the
            largest footprint-vertex displacement along the step (every vertex stays within that distance of one of
            the two poses' vertices, so a non-negative value certifies the continuous motion). A step whose poses
            are inside but too close to a boundary for this is halved, up to six times, before it counts. */
        double minSlack{-INFINITY};

        /** \brief The knot interval [k, k+1] where minSlack occurs (-1 if the trajectory is empty). */
        int worstInterval{-1};
    };

    /** \brief The dense check: between knots k and k+1, every pose of the densified motion must have the whole
        footprint inside one region assigned to knot k or k+1, with the slack that certifies the motion up to the
        neighbouring dense poses (CorridorCheck::minSlack). \e maxStep and \e maxYawStep as in
        Trajectory::densify(). A trajectory whose region indices do not fit the corridor fails. */
    CorridorCheck checkInCorridor(const Trajectory &trajectory, const std::vector<ConvexPolygon> &corridor,
                                  const Footprint &footprint, double maxStep = 0.01, double maxYawStep = M_PI / 180.0);
}  // namespace ompl_frtree

#endif
