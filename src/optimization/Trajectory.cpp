#include "ompl_frtree/optimization/Trajectory.h"

#include <algorithm>
#include <limits>

namespace ompl_frtree
{
    namespace
    {
        /** \brief Number of equal sub-steps between two poses for the given position and yaw resolution. */
        int subSteps(const Pose2 &a, const Pose2 &b, double maxStep, double maxYawStep)
        {
            const double dp = (b.position() - a.position()).norm();
            const double dyaw = std::abs(angleDifference(b.yaw, a.yaw));
            return std::max(
                {1, static_cast<int>(std::ceil(dp / maxStep)), static_cast<int>(std::ceil(dyaw / maxYawStep))});
        }

        /** \brief Best footprint slack at \e pose over the regions first..last. */
        double bestSlack(const std::vector<ConvexPolygon> &corridor, int first, int last, const Footprint &footprint,
                         const Pose2 &pose)
        {
            double best = -std::numeric_limits<double>::infinity();
            for (int r = first; r <= last; ++r)
                best = std::max(best, corridor[r].footprintSlack(footprint, pose));
            return best;
        }
    }  // namespace

    Pose2 Trajectory::poseAt(double t) const
    {
        if (knots.empty())
            return Pose2();
        if (knots.size() == 1 || !(t > 0.0))
            return knots.front();
        const double s = t / dt;
        const std::size_t k = static_cast<std::size_t>(std::floor(s));
        if (k + 1 >= knots.size())
            return knots.back();
        return knots[k].interpolate(knots[k + 1], s - static_cast<double>(k));
    }

    std::vector<Pose2> Trajectory::densify(double maxStep, double maxYawStep) const
    {
        std::vector<Pose2> dense;
        for (const TimedState &s : densifyTimed(maxStep, maxYawStep))
            dense.push_back(s.pose);
        return dense;
    }

    std::vector<TimedState> Trajectory::densifyTimed(double maxStep, double maxYawStep) const
    {
        std::vector<TimedState> dense;
        if (knots.empty())
            return dense;
        auto command = [this](std::size_t k) { return k < controls.size() ? controls[k] : Eigen::Vector3d::Zero(); };
        dense.push_back({knots.front(), 0.0, command(0)});
        for (std::size_t k = 0; k + 1 < knots.size(); ++k)
        {
            const int n = subSteps(knots[k], knots[k + 1], maxStep, maxYawStep);
            for (int i = 1; i <= n; ++i)
            {
                const double s = static_cast<double>(i) / n;
                dense.push_back({knots[k].interpolate(knots[k + 1], s), (static_cast<double>(k) + s) * dt, command(k)});
            }
        }
        return dense;
    }

    Eigen::Vector3d Trajectory::velocityAt(double t) const
    {
        if (!(t >= 0.0) || t >= duration() || controls.empty())
            return Eigen::Vector3d::Zero();
        const std::size_t k = std::min(static_cast<std::size_t>(std::floor(t / dt)), controls.size() - 1);
        return controls[k];
    }

    TimedState Trajectory::stateAt(double t) const
    {
        return {poseAt(t), t, velocityAt(t)};
    }

    std::vector<TimedState> Trajectory::sample(double period) const
    {
        std::vector<TimedState> states;
        if (knots.empty() || !(period > 0.0))
            return states;
        const double end = duration();
        for (double t = 0.0; t < end - 1e-9 * period; t = static_cast<double>(states.size()) * period)
            states.push_back(stateAt(t));
        states.push_back(stateAt(end));
        return states;
    }

    std::vector<MotionSegment> motionSegments(const std::vector<TimedState> &path, double tolerance)
    {
        // Steps with the same world velocity and yaw rate are one command; its body-frame velocity is the world
        // velocity turned back by its midpoint heading (the dynamics' scheme).
        std::vector<MotionSegment> out;
        Eigen::Vector2d world(0.0, 0.0);
        double startYaw = 0.0;
        auto finish = [&]
        {
            MotionSegment &m = out.back();
            m.body = Eigen::Rotation2Dd(-(startYaw + 0.5 * m.yawRate * m.duration)) * world;
            if (out.size() < 2)
                return;
            const MotionSegment &before = out[out.size() - 2];
            const double period = std::max(m.duration, before.duration);
            m.acceleration = (m.body - before.body).norm() / period;
            m.yawAcceleration = std::abs(m.yawRate - before.yawRate) / period;
        };
        for (std::size_t i = 1; i < path.size(); ++i)
        {
            const double dt = path[i].time - path[i - 1].time;
            if (!(dt > 0.0))
                continue;
            const Eigen::Vector2d v = (path[i].pose.position() - path[i - 1].pose.position()) / dt;
            const double w = angleDifference(path[i].pose.yaw, path[i - 1].pose.yaw) / dt;
            if (!out.empty() && (world - v).norm() <= tolerance && std::abs(out.back().yawRate - w) <= tolerance)
            {
                out.back().duration += dt;
                continue;
            }
            if (!out.empty())
                finish();
            out.push_back({path[i - 1].time, dt, {0.0, 0.0}, w, 0.0, 0.0});
            world = v;
            startYaw = path[i - 1].pose.yaw;
        }
        if (!out.empty())
            finish();
        return out;
    }

    MotionFigures measureMotion(const std::vector<TimedState> &path, double tolerance)
    {
        MotionFigures f;
        for (const MotionSegment &m : motionSegments(path, tolerance))
        {
            f.maxSpeed = std::max(f.maxSpeed, m.body.norm());
            f.maxYawRate = std::max(f.maxYawRate, std::abs(m.yawRate));
            f.maxAcceleration = std::max(f.maxAcceleration, m.acceleration);
            f.maxYawAcceleration = std::max(f.maxYawAcceleration, m.yawAcceleration);
            if (m.body.norm() <= tolerance && std::abs(m.yawRate) <= tolerance)
                f.stoppedTime += m.duration;
        }
        return f;
    }

    double Trajectory::length() const
    {
        double total = 0.0;
        for (std::size_t k = 0; k + 1 < knots.size(); ++k)
            total += (knots[k + 1].position() - knots[k].position()).norm();
        return total;
    }

    namespace
    {
        /** \brief Certifies the motion between two dense poses: a footprint vertex moves at most \e step along
            it, so a slack of step / 2 at both ends keeps every vertex inside the region of the nearer end. Where
            that fails with both ends inside, the step is halved (up to kMaxDepth times) before giving up. */
        class DenseCertifier
        {
        public:
            DenseCertifier(const std::vector<ConvexPolygon> &corridor, const Footprint &footprint)
                : corridor_(corridor), footprint_(footprint)
            {
            }

            /** \brief The certified slack of the motion from \e a (slack \e sa) to \e b (slack \e sb). */
            double certify(const Pose2 &a, double sa, const Pose2 &b, double sb, double step, int first, int last,
                           int depth = 0) const
            {
                const double certified = std::min(sa, sb) - 0.5 * step;
                if (certified >= 0.0 || std::min(sa, sb) < 0.0 || depth >= kMaxDepth)
                    return certified;
                const Pose2 middle = a.interpolate(b, 0.5);
                const double sm = slack(middle, first, last);
                return std::min(certify(a, sa, middle, sm, 0.5 * step, first, last, depth + 1),
                                certify(middle, sm, b, sb, 0.5 * step, first, last, depth + 1));
            }

            double slack(const Pose2 &pose, int first, int last) const
            {
                return bestSlack(corridor_, first, last, footprint_, pose);
            }

        private:
            static constexpr int kMaxDepth = 6;
            const std::vector<ConvexPolygon> &corridor_;
            const Footprint &footprint_;
        };
    }  // namespace

    CorridorCheck checkInCorridor(const Trajectory &trajectory, const std::vector<ConvexPolygon> &corridor,
                                  const Footprint &footprint, double maxStep, double maxYawStep)
    {
        CorridorCheck check;
        const std::vector<Pose2> &knots = trajectory.knots;
        const int regionCount = static_cast<int>(corridor.size());
        if (knots.empty() || trajectory.regions.size() != knots.size())
            return check;
        for (const RegionAssignment &a : trajectory.regions)
            if (a.first < 0 || a.last < a.first || a.last >= regionCount)
                return check;
        const DenseCertifier certifier(corridor, footprint);
        const double radius = footprint.circumscribedRadius();
        check.minSlack = certifier.slack(knots[0], trajectory.regions[0].first, trajectory.regions[0].last);
        check.worstInterval = 0;
        for (std::size_t k = 0; k + 1 < knots.size(); ++k)
        {
            const int first = trajectory.regions[k].first, last = trajectory.regions[k + 1].last;
            const int n = subSteps(knots[k], knots[k + 1], maxStep, maxYawStep);
            const double step = ((knots[k + 1].position() - knots[k].position()).norm() +
                                 radius * std::abs(angleDifference(knots[k + 1].yaw, knots[k].yaw))) /
                                n;
            Pose2 previous = knots[k];
            double previousSlack = certifier.slack(previous, first, last);
            for (int i = 1; i <= n; ++i)
            {
                const Pose2 pose = knots[k].interpolate(knots[k + 1], static_cast<double>(i) / n);
                const double slack = certifier.slack(pose, first, last);
                const double certified = certifier.certify(previous, previousSlack, pose, slack, step, first, last);
                if (certified < check.minSlack)
                {
                    check.minSlack = certified;
                    check.worstInterval = static_cast<int>(k);
                }
                previous = pose;
                previousSlack = slack;
            }
        }
        check.inside = check.minSlack >= 0.0;
        return check;
    }
}  // namespace ompl_frtree
