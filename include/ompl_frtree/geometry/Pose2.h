#ifndef OMPL_FRTREE_GEOMETRY_POSE2_
#define OMPL_FRTREE_GEOMETRY_POSE2_

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace ompl_frtree
{
    /** \brief Wrap an angle to [-pi, pi), the range of OMPL's SO2StateSpace (+pi itself is outside it: such a
        state is not a valid start, and SO2StateSpace::distance asserts on it). Every yaw the project hands to OMPL
        or compares with OMPL states goes through this one function. NaN stays NaN. */
    inline double wrapAngle(double a)
    {
        a = std::remainder(a, 2.0 * M_PI);  // exact, in [-pi, pi]
        return a >= M_PI ? a - 2.0 * M_PI : a;
    }

    /** \brief Signed shortest rotation from \e from to \e to, in [-pi, pi). */
    inline double angleDifference(double to, double from)
    {
        return wrapAngle(to - from);
    }

    /** \brief Unit vector at angle \e a. */
    inline Eigen::Vector2d unitVector(double a)
    {
        return {std::cos(a), std::sin(a)};
    }

    /** \brief A planar pose: position and heading (yaw, rad), i.e. an element of SE(2). */
    struct Pose2
    {
        double x{0.0};    ///< position x (m)
        double y{0.0};    ///< position y (m)
        double yaw{0.0};  ///< heading (rad), counter-clockwise from the x axis

        /** \brief The origin, heading 0. */
        Pose2() = default;
        /** \brief The pose (\e px, \e py) with heading \e pyaw. */
        Pose2(double px, double py, double pyaw) : x(px), y(py), yaw(pyaw) {}
        /** \brief The pose at position \e p with heading \e pyaw. */
        Pose2(const Eigen::Vector2d &p, double pyaw) : x(p.x()), y(p.y()), yaw(pyaw) {}

        /** \brief The position as a vector. */
        Eigen::Vector2d position() const { return {x, y}; }

        /** \brief Exactly the same pose (every component equal): a robot standing still, waiting. */
        bool operator==(const Pose2 &other) const { return x == other.x && y == other.y && yaw == other.yaw; }
        /** \brief Not exactly the same pose. */
        bool operator!=(const Pose2 &other) const { return !(*this == other); }

        /** \brief Rotation matrix R(yaw). */
        Eigen::Matrix2d rotation() const { return Eigen::Rotation2Dd(yaw).toRotationMatrix(); }

        /** \brief Map a body-frame point to the world frame: p + R(yaw) v. */
        Eigen::Vector2d transform(const Eigen::Vector2d &body) const { return position() + rotation() * body; }

        /** \brief Map a world-frame point to the body frame. */
        Eigen::Vector2d inverseTransform(const Eigen::Vector2d &world) const
        {
            return rotation().transpose() * (world - position());
        }

        /** \brief Pose a fraction t in [0, 1] of the way to \e to: linear in position, shortest rotation in yaw. */
        Pose2 interpolate(const Pose2 &to, double t) const
        {
            return {x + t * (to.x - x), y + t * (to.y - y), wrapAngle(yaw + t * angleDifference(to.yaw, yaw))};
        }

        /** \brief The pose \e local (given in this pose's frame) in the world frame, e.g. a sensor's mounting pose
            on the robot: position transform(local.position()), heading yaw + local.yaw (not wrapped). */
        Pose2 compose(const Pose2 &local) const { return {transform(local.position()), yaw + local.yaw}; }

        /** \brief True iff all three components are finite. */
        bool isFinite() const { return std::isfinite(x) && std::isfinite(y) && std::isfinite(yaw); }
    };
}  // namespace ompl_frtree

#endif
