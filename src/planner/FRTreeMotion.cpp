// Execution in time: the robot follows its current trajectory on a simulated clock, a plan takes over a fixed
// latency after it starts (at the first knot of the current trajectory from then on, so every command is held for
// a whole control step), and the robot brakes along its trajectory to rest when no plan takes over.
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "FRTreeImpl.h"

namespace ompl_frtree
{
    using frtree_detail::Clock;
    using frtree_detail::msSince;

    double FRTree::Impl::clock() const
    {
        return timedPath.empty() ? 0.0 : timedPath.back().time;
    }

    void FRTree::Impl::appendState(const Pose2 &at, double time, const Eigen::Vector3d &command)
    {
        // The geometric path holds each pose once: waiting adds time, not a pose.
        if (path.empty() || path.back() != at)
            path.push_back(at);
        timedPath.push_back({at, time, command});
        if (observer && !observerStopped && !observer(timedPath.back()))
            observerStopped = true;
        pose = at;
        velocity = command;
    }

    frtree_detail::PointsByX::PointsByX(std::vector<Eigen::Vector2d> points) : points_(std::move(points))
    {
        std::sort(points_.begin(), points_.end(),
                  [](const Eigen::Vector2d &a, const Eigen::Vector2d &b) { return a.x() < b.x(); });
    }

    bool frtree_detail::PointsByX::meets(const Footprint &footprint, const Pose2 &pose, double margin) const
    {
        const double reach = footprint.circumscribedRadius() + margin;
        auto it = std::lower_bound(points_.begin(), points_.end(), pose.x - reach,
                                   [](const Eigen::Vector2d &p, double x) { return p.x() < x; });
        std::optional<ConvexPolygon> body;  // built only when a point is near the pose
        for (; it != points_.end() && it->x() <= pose.x + reach; ++it)
        {
            if ((*it - pose.position()).squaredNorm() > reach * reach)
                continue;
            if (!body)
                body = footprint.polygonAt(pose);
            if (body->slack(*it) > -margin)
                return true;
        }
        return false;
    }

    bool FRTree::Impl::follow(Sensor &sensor, double until, double &scanMs)
    {
        // Drive the motion's dense states up to time `until`; every recheckDistance, rescan and stop before any
        // pose of the rest of the motion whose footprint would contain a newly seen point (the corridor was wrong
        // there): then the robot stops at once (an emergency stop) and the motion ends.
        if (!motion)
            return true;
        const std::vector<TimedState> &dense = motion->dense;
        for (std::size_t &i = motion->next; i < dense.size() && motion->start + dense[i].time <= until + 1e-9; ++i)
        {
            sinceScan += (dense[i].pose.position() - dense[i - 1].pose.position()).norm();
            if (sinceScan >= recheckDistance)
            {
                sinceScan = 0.0;
                const auto t0 = Clock::now();
                const Scan fresh = scanAt(sensor, dense[i - 1].pose);
                scanMs += msSince(t0);
                const frtree_detail::PointsByX seen(fresh.hitPoints());
                const auto met = std::find_if(dense.begin() + i, dense.end(),
                                              [&](const TimedState &s)
                                              { return seen.meets(robot.footprint, s.pose, optimizerParams.margin); });
                if (met != dense.end())
                {
                    OMPL_DEBUG("FRTree: emergency stop at (%.2f, %.2f): a point newly seen is in the way %.2f m on",
                               dense[i - 1].pose.x, dense[i - 1].pose.y,
                               (met->pose.position() - dense[i - 1].pose.position()).norm());
                    motion.reset();
                    velocity.setZero();
                    ++stats.emergencyStops;
                    return false;
                }
            }
            appendState(dense[i].pose, motion->start + dense[i].time, dense[i].velocity);
        }
        // At the last knot the robot still has its last command, small enough to stop from in one step: a plan
        // taking over now starts from it; waiting, the robot stops (startPlan).
        if (motion->next >= dense.size())
            motion.reset();
        return true;
    }

    void FRTree::Impl::startPlan(Sensor &sensor)
    {
        // The plan takes over planningLatency from now, at the next knot of the current trajectory (its commands
        // are held for whole steps); at rest, or once the trajectory has ended, the robot waits.
        double scanMs = 0.0;
        const double ready = clock() + planningLatency;
        if (motion)
        {
            const double dt = motion->trajectory.dt;
            follow(sensor, motion->start + std::ceil((ready - motion->start) / dt - 1e-9) * dt, scanMs);
        }
        if (!motion && ready > clock())
        {
            // Without acceleration limits the next plan's smoothness starts from the last command, as it did
            // before plans took time; with them the robot has stopped.
            const Eigen::Vector3d last = velocity;
            appendState(pose, ready, Eigen::Vector3d::Zero());
            if (robot.maxAcceleration == 0.0 && robot.maxYawAcceleration == 0.0)
                velocity = last;
        }
        if (scanMs > 0.0)
            stats.scanMs.push_back(scanMs);
        planReady = true;
    }

    void FRTree::Impl::brakeToRest(Sensor &sensor)
    {
        // Every trajectory can end at rest inside its corridor: follow it to its last knot.
        double scanMs = 0.0;
        if (motion)
            follow(sensor, INFINITY, scanMs);
        if (scanMs > 0.0)
            stats.scanMs.push_back(scanMs);
        planReady = false;
    }

    std::size_t FRTree::Impl::cutKnot(const Trajectory &trajectory) const
    {
        // The first knot within replanDistance of the end, at the latest two before the last (the last step
        // stands): a plan starting there takes over while the robot still moves.
        const std::size_t last = trajectory.knots.size() - 1;
        double remaining = trajectory.length();
        for (std::size_t k = 1; k + 2 < last; ++k)
        {
            remaining -= (trajectory.knots[k].position() - trajectory.knots[k - 1].position()).norm();
            if (remaining <= replanDistance)
                return k;
        }
        return last - 2;
    }

    bool FRTree::Impl::execute(Sensor &sensor, const Trajectory &trajectory, double &scanMs, bool driveOn)
    {
        // The trajectory takes over now (its knot 0 is the robot's pose, its start velocity the robot's command);
        // with driveOn the robot follows it up to the cut knot and drives on while the next plan is made.
        plans.push_back({clock(), velocity, trajectory});
        planReady = false;
        sinceScan = 0.0;
        motion = Motion{trajectory, trajectory.densifyTimed(optimizerParams.denseStep, optimizerParams.denseYawStep), 1,
                        clock()};
        // One that ends at the goal is driven to its end: the robot stops there.
        driveOn = driveOn && trajectory.knots.size() > 3 &&
                  (trajectory.knots.back().position() - goalPosition).norm() > goalTolerance;
        const double until = driveOn ? clock() + trajectory.dt * cutKnot(trajectory) : INFINITY;
        return follow(sensor, until, scanMs);
    }
}  // namespace ompl_frtree
