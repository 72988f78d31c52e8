#include "ompl_frtree/world/SimulatedRobot.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "ompl_frtree/geometry/Validation.h"

namespace ompl_frtree
{
    namespace
    {
        // Moves \e value toward \e target by at most \e maxChange.
        double approach(double value, double target, double maxChange)
        {
            return value + std::clamp(target - value, -maxChange, maxChange);
        }

        // Positive, +infinity allowed (no limit).
        void requireLimit(double value, const std::string &what)
        {
            if (value != std::numeric_limits<double>::infinity())
                requirePositive(value, what);
        }
    }  // namespace

    SimulatedRobot::SimulatedRobot(const RobotDescription &robot, const Pose2 &start,
                                   const SimulatedRobotParams &params)
        : robot_(robot), params_(params), pose_(start.x, start.y, wrapAngle(start.yaw))
    {
        requirePositive(robot.maxSpeed, "RobotDescription::maxSpeed");
        requirePositive(robot.maxYawRate, "RobotDescription::maxYawRate");
        requireLimit(params.maxAcceleration, "SimulatedRobotParams::maxAcceleration");
        requireLimit(params.maxYawAcceleration, "SimulatedRobotParams::maxYawAcceleration");
        requirePositive(params.commandTimeout, "SimulatedRobotParams::commandTimeout");
        if (!start.isFinite())
            throw std::invalid_argument("SimulatedRobot: the start pose must be finite");
    }

    BodyVelocity SimulatedRobot::clamp(const BodyVelocity &v) const
    {
        if (!std::isfinite(v.vx) || !std::isfinite(v.vy) || !std::isfinite(v.wz))
            return {};
        BodyVelocity c{v.vx, robot_.model == RobotModel::Unicycle ? 0.0 : v.vy,
                       std::clamp(v.wz, -robot_.maxYawRate, robot_.maxYawRate)};
        // Scaling keeps the direction of travel, which clamping each axis would bend.
        const double speed = std::hypot(c.vx, c.vy);
        if (speed > robot_.maxSpeed)
        {
            c.vx *= robot_.maxSpeed / speed;
            c.vy *= robot_.maxSpeed / speed;
        }
        return c;
    }

    void SimulatedRobot::command(const BodyVelocity &velocity)
    {
        commanded_ = clamp(velocity);
        commandTime_ = time_;
    }

    bool SimulatedRobot::commandStale() const
    {
        return time_ - commandTime_ > params_.commandTimeout;
    }

    void SimulatedRobot::step(double dt)
    {
        if (!(dt > 0.0) || !std::isfinite(dt))
            throw std::invalid_argument("SimulatedRobot::step: dt must be positive and finite");
        const BodyVelocity target = commandStale() ? BodyVelocity{} : commanded_;
        const Eigen::Vector2d linear(velocity_.vx, velocity_.vy);
        Eigen::Vector2d change = Eigen::Vector2d(target.vx, target.vy) - linear;
        const double maxChange = params_.maxAcceleration * dt;
        if (change.norm() > maxChange)
            change *= maxChange / change.norm();
        velocity_ = {linear.x() + change.x(), linear.y() + change.y(),
                     approach(velocity_.wz, target.wz, params_.maxYawAcceleration * dt)};

        // The exact motion under a constant body twist over dt (the SE(2) exponential): an arc.
        const double turn = velocity_.wz * dt;
        const Eigen::Vector2d v(velocity_.vx * dt, velocity_.vy * dt);
        Eigen::Vector2d body = v;
        if (std::abs(turn) > 1e-12)
        {
            const double s = std::sin(turn) / turn, c = (1.0 - std::cos(turn)) / turn;
            body = {s * v.x() - c * v.y(), c * v.x() + s * v.y()};
        }
        pose_ = Pose2(pose_.transform(body), wrapAngle(pose_.yaw + turn));
        time_ += dt;
    }
}  // namespace ompl_frtree
