#include "ompl_frtree/optimization/CorridorReference.h"

#include <algorithm>
#include <cmath>
#include <optional>

namespace ompl_frtree
{
    namespace
    {
        /** \brief Segments shorter than this have no direction (m). */
        constexpr double kMinSegment = 1e-6;

        /** \brief \e angle plus the multiple of \e period that brings it closest to \e reference. */
        double unwrapNear(double angle, double reference, double period)
        {
            return angle + period * std::round((reference - angle) / period);
        }

        /** \brief Largest t in [0, 1] with \e from + t (\e to - \e from) inside \e region with slack \e clearance
            (0 if \e from itself is not). */
        double clipFraction(const ConvexPolygon &region, const Eigen::Vector2d &from, const Eigen::Vector2d &to,
                            double clearance)
        {
            if (region.slack(from) < clearance)
                return 0.0;
            const Eigen::Vector2d d = to - from;
            double t = 1.0;
            for (const HalfPlane &h : region.halfPlanes())
            {
                const double rate = h.normal.dot(d);
                if (rate > 0.0)
                    t = std::min(t, (h.slack(from) - clearance) / rate);
            }
            return std::max(0.0, t);
        }

        /** \brief Headings of a turn are checked this far apart: the 0.36 m corner of the default box moves 0.1 mm
            past a region's edge at most in between, far less than any clearance. */
        constexpr double kTurnStep = M_PI / 90.0;

        /** \brief True iff the footprint at \e p keeps \e clearance inside \e region at every heading from \e from
            to \e to. */
        bool fitsTurn(const ConvexPolygon &region, const Footprint &footprint, const Eigen::Vector2d &p, double from,
                      double to, double clearance)
        {
            const int n = 1 + static_cast<int>(std::ceil(std::abs(to - from) / kTurnStep));
            for (int k = 0; k <= n; ++k)
                if (region.footprintSlack(footprint, Pose2(p, from + (to - from) * k / n)) < clearance)
                    return false;
            return true;
        }

        /** \brief The point of \e region farthest inside it where the footprint keeps \e clearance at every heading
            from \e from to \e to (kTurnStep apart): the Chebyshev centre of the intersection over those headings of
            the region shrunk by the turned footprint's support (each convex, so the intersection is). */
        std::optional<Eigen::Vector2d> turnPoint(const ConvexPolygon &region, const Footprint &footprint, double from,
                                                 double to, double clearance)
        {
            const int n = 1 + static_cast<int>(std::ceil(std::abs(to - from) / kTurnStep));
            std::vector<HalfPlane> rows;
            for (int k = 0; k <= n; ++k)
            {
                const std::vector<HalfPlane> atHeading =
                    region.footprintPositionRows(footprint, from + (to - from) * k / n, clearance);
                rows.insert(rows.end(), atHeading.begin(), atHeading.end());
            }
            const ConvexPolygon feasible = ConvexPolygon::fromHalfPlanes(rows, region.boundingBox());
            if (feasible.isEmpty())
                return std::nullopt;
            return feasible.chebyshevBall().center;
        }

        /** \brief The best placement in \e region at the heading nearest \e yaw (either way, kTurnStep apart) where
            the footprint keeps \e clearance; none if it fits at no heading. */
        std::optional<Pose2> nearestFit(const ConvexPolygon &region, const Footprint &footprint, double yaw,
                                        double clearance)
        {
            const int steps = static_cast<int>(std::round(M_PI / kTurnStep));
            for (int j = 0; j <= steps; ++j)
                for (const double sign : {1.0, -1.0})
                {
                    const double heading = yaw + sign * j * kTurnStep;
                    const FootprintPlacement p = region.bestFootprintPlacement(footprint, 0, {heading});
                    if (p.slack >= clearance)
                        return Pose2(p.pose.position(), heading);
                }
            return std::nullopt;
        }

        /** \brief \e from translated towards \e target as far as the footprint keeps \e clearance in \e region
            (\e from itself if it does not). */
        Pose2 towards(const ConvexPolygon &region, const Footprint &footprint, const Pose2 &from,
                      const Eigen::Vector2d &target, double clearance)
        {
            const Eigen::Vector2d d = target - from.position();
            double t = 1.0;
            const ConvexPolygon body = footprint.polygonAt(from);
            for (const Eigen::Vector2d &w : body.vertices())
                t = std::min(t, clipFraction(region, w, w + d, clearance));
            return Pose2(from.position() + t * d, from.yaw);
        }

        /** \brief A turn that no single point holds is made in parts of at most this much (rad), each in place. */
        constexpr double kStairStep = M_PI / 18.0;

        /** \brief The turn from \e from to \e to in \e parts equal parts, each made in place at its turnPoint and
            joined by translations (both ends of each lie where the footprint fits that heading: convex, so the
            translation does too). None if a part fits nowhere. */
        std::optional<std::vector<Pose2>> stairs(const ConvexPolygon &region, const Footprint &footprint, double from,
                                                 double to, int parts, double clearance)
        {
            std::vector<Pose2> way;
            for (int k = 0; k < parts; ++k)
            {
                const double a = from + (to - from) * k / parts, b = from + (to - from) * (k + 1) / parts;
                const std::optional<Eigen::Vector2d> p = turnPoint(region, footprint, a, b, clearance);
                if (!p)
                    return std::nullopt;
                way.emplace_back(*p, a);
                way.emplace_back(*p, b);
            }
            return way;
        }

        /** \brief The poses between \e enter and \e leave (both in \e region) of a way that translates and turns
            in place where the footprint fits the turn: at \e enter or \e leave, else at one point, else in parts
            of kStairStep, either way round. \e leave's heading is unwrapped to the turn made. None if no part of
            the turn fits anywhere. */
        std::optional<std::vector<Pose2>> turnWay(const ConvexPolygon &region, const Footprint &footprint,
                                                  const Pose2 &enter, Pose2 &leave, double clearance)
        {
            const double d = leave.yaw - enter.yaw;
            if (std::abs(d) < 1e-12)
                return std::vector<Pose2>{};
            const double turns[2] = {d, d - std::copysign(2.0 * M_PI, d)};
            for (const double turn : turns)
                for (const Eigen::Vector2d &p : {enter.position(), leave.position()})
                    if (fitsTurn(region, footprint, p, enter.yaw, enter.yaw + turn, clearance))
                    {
                        leave.yaw = enter.yaw + turn;
                        return std::vector<Pose2>{Pose2(p, p == enter.position() ? leave.yaw : enter.yaw)};
                    }
            for (const double turn : turns)
                for (const int parts : {1, static_cast<int>(std::ceil(std::abs(turn) / kStairStep))})
                    if (std::optional<std::vector<Pose2>> way =
                            stairs(region, footprint, enter.yaw, enter.yaw + turn, parts, clearance))
                    {
                        leave.yaw = enter.yaw + turn;
                        return way;
                    }
            return std::nullopt;
        }
    }  // namespace

    CorridorReference::CorridorReference(const CorridorProblem &problem, const Footprint &footprint,
                                         const ReferenceOptions &options)
        : turnRadius_(footprint.circumscribedRadius())
    {
        if (options.pivot)
        {
            constructed_ = buildPivoting(problem, footprint, options.pivotClearance);
            return;
        }
        const std::vector<ConvexPolygon> &corridor = problem.corridor;
        const bool given = problem.handOverPoses.size() + 1 == corridor.size();
        points_.push_back(problem.start.position());
        std::vector<ConvexPolygon> intersections;  // only needed to place the hand-overs the problem does not give
        for (std::size_t i = 0; i + 1 < corridor.size(); ++i)
            if (given)
                points_.push_back(problem.handOverPoses[i].position());
            else
            {
                intersections.push_back(corridor[i].intersection(corridor[i + 1]));
                points_.push_back(intersections.back().centroid());
            }
        const Eigen::Vector2d last = points_.back();
        if (problem.goal)
            points_.push_back(problem.goal->position());
        else
            points_.push_back(last + clipFraction(corridor.back(), last, problem.target, options.endClearance) *
                                         (problem.target - last));

        // Anchor headings: segment directions (lines when reversible), bisected at hand-overs.
        const double period = options.reversible ? M_PI : 2.0 * M_PI;
        anchorYaws_.push_back(problem.start.yaw);
        double previousDirection = problem.start.yaw;
        std::vector<double> directions;
        for (std::size_t i = 0; i + 1 < points_.size(); ++i)
        {
            const Eigen::Vector2d d = points_[i + 1] - points_[i];
            if (d.norm() > kMinSegment)
                previousDirection = unwrapNear(std::atan2(d.y(), d.x()), previousDirection, period);
            directions.push_back(previousDirection);
        }
        for (std::size_t i = 1; i + 1 < points_.size(); ++i)
        {
            if (given)
                anchorYaws_.push_back(unwrapNear(problem.handOverPoses[i - 1].yaw, anchorYaws_.back(), 2.0 * M_PI));
            else
            {
                anchorYaws_.push_back(0.5 * (directions[i - 1] + directions[i]));
                fitHandOver(i - 1, intersections[i - 1], footprint, options);
            }
        }
        anchorYaws_.push_back(problem.goal ? unwrapNear(problem.goal->yaw, directions.back(), 2.0 * M_PI)
                                           : directions.back());
    }

    bool CorridorReference::buildPivoting(const CorridorProblem &problem, const Footprint &footprint, double clearance)
    {
        const std::vector<ConvexPolygon> &corridor = problem.corridor;
        Pose2 at = problem.start;
        points_.assign(1, at.position());
        anchorYaws_.assign(1, at.yaw);
        for (std::size_t i = 0; i < corridor.size(); ++i)
        {
            std::optional<Pose2> next;
            if (i + 1 < corridor.size())
                next = nearestFit(corridor[i].intersection(corridor[i + 1]), footprint, at.yaw, clearance);
            else if (problem.goal)
                next = *problem.goal;
            else
                next = towards(corridor[i], footprint, at, problem.target, clearance);
            if (!next)
                return false;
            std::optional<std::vector<Pose2>> way = turnWay(corridor[i], footprint, at, *next, clearance);
            if (!way)
                return false;
            turns_.push_back(std::move(*way));
            points_.push_back(next->position());
            anchorYaws_.push_back(next->yaw);
            at = *next;
        }
        return true;
    }

    std::vector<Pose2> CorridorReference::leg(std::size_t i) const
    {
        std::vector<Pose2> poses{Pose2(points_[i], anchorYaws_[i])};
        if (i < turns_.size())
            poses.insert(poses.end(), turns_[i].begin(), turns_[i].end());
        poses.emplace_back(points_[i + 1], anchorYaws_[i + 1]);
        return poses;
    }

    void CorridorReference::fitHandOver(std::size_t i, const ConvexPolygon &intersection, const Footprint &footprint,
                                        const ReferenceOptions &options)
    {
        Eigen::Vector2d &point = points_[i + 1];
        double &yaw = anchorYaws_[i + 1];
        double best = intersection.footprintSlack(footprint, Pose2(point, yaw));
        if (best >= options.comfortSlack)
            return;
        const Eigen::Vector2d candidates[2] = {point, intersection.chebyshevBall().center};
        const double bisector = yaw;
        const int steps = static_cast<int>(std::floor(options.yawRange / options.yawStep));
        for (const Eigen::Vector2d &p : candidates)
            for (int j = -steps; j <= steps; ++j)
            {
                const double candidateYaw = bisector + j * options.yawStep;
                const double slack = intersection.footprintSlack(footprint, Pose2(p, candidateYaw));
                if (slack > best)
                {
                    best = slack;
                    point = p;
                    yaw = candidateYaw;
                }
            }
    }

    namespace
    {
        /** \brief Approximate projection of \e p into the regions first..last shrunk by \e clearance: a few passes
            of projections onto the violated half-planes (exact for one violated row, close for corners). */
        Eigen::Vector2d projectInto(Eigen::Vector2d p, const std::vector<ConvexPolygon> &corridor, int first, int last,
                                    double clearance)
        {
            constexpr int kPasses = 3;
            for (int pass = 0; pass < kPasses; ++pass)
                for (int r = first; r <= last; ++r)
                    for (const HalfPlane &h : corridor[r].halfPlanes())
                    {
                        const double excess = clearance - h.slack(p);
                        if (excess > 0.0)
                            p -= excess * h.normal;
                    }
            return p;
        }
    }  // namespace

    void CorridorReference::smooth(std::vector<Pose2> &knots, const std::vector<RegionAssignment> &assignment,
                                   const std::vector<ConvexPolygon> &corridor, const Eigen::Vector2d &target,
                                   bool lastFixed, double clearance, int sweeps)
    {
        const std::size_t last = knots.size() - 1;
        for (int sweep = 0; sweep < sweeps; ++sweep)
            for (std::size_t k = 1; k <= last; ++k)
            {
                if (k == last && lastFixed)
                    break;
                const Eigen::Vector2d pull = k < last ? 0.5 * (knots[k - 1].position() + knots[k + 1].position())
                                                      : 0.5 * (knots[k].position() + target);
                const Eigen::Vector2d moved =
                    projectInto(pull, corridor, assignment[k].first, assignment[k].last, clearance);
                // Keep the knot where it was if the shrunk region has no room (the projection did not converge).
                bool inside = true;
                for (int r = assignment[k].first; r <= assignment[k].last; ++r)
                    inside = inside && corridor[r].slack(moved) >= 0.0;
                if (inside)
                {
                    knots[k].x = moved.x();
                    knots[k].y = moved.y();
                }
            }
    }

    template <typename StepCost>
    double CorridorReference::legSum(std::size_t i, StepCost cost) const
    {
        const std::vector<Pose2> poses = leg(i);
        double total = 0.0;
        for (std::size_t j = 0; j + 1 < poses.size(); ++j)
            total += cost(poses[j], poses[j + 1]);
        return total;
    }

    double CorridorReference::length() const
    {
        double total = 0.0;
        for (std::size_t i = 0; i + 1 < points_.size(); ++i)
            total += legSum(i, [](const Pose2 &a, const Pose2 &b) { return (b.position() - a.position()).norm(); });
        return total;
    }

    double CorridorReference::totalRotation() const
    {
        double total = 0.0;
        for (std::size_t i = 0; i + 1 < points_.size(); ++i)
            total += legSum(i, [](const Pose2 &a, const Pose2 &b) { return std::abs(b.yaw - a.yaw); });
        return total;
    }

    std::vector<double> CorridorReference::segmentDurations(double speed, double yawRate) const
    {
        std::vector<double> durations;
        for (std::size_t i = 0; i + 1 < points_.size(); ++i)
            durations.push_back(legSum(
                i, [&](const Pose2 &a, const Pose2 &b)
                { return std::max((b.position() - a.position()).norm() / speed, std::abs(b.yaw - a.yaw) / yawRate); }));
        return durations;
    }

    std::vector<int> CorridorReference::handOverKnots(const std::vector<double> &durations, int steps,
                                                      bool lastKnotFixed) const
    {
        const int handOverCount = static_cast<int>(durations.size()) - 1;
        double total = 0.0;
        for (double d : durations)
            total += d;
        const int maxLast = lastKnotFixed ? steps - 1 : steps;
        std::vector<int> handOvers;
        double elapsed = 0.0;
        for (int i = 0; i < handOverCount; ++i)
        {
            elapsed += durations[i];
            const double fraction = total > 0.0 ? elapsed / total : (i + 1.0) / (handOverCount + 1.0);
            const int lo = handOvers.empty() ? 1 : handOvers.back() + 1;
            const int hi = maxLast - (handOverCount - 1 - i);
            handOvers.push_back(std::clamp(static_cast<int>(std::lround(fraction * steps)), lo, std::max(lo, hi)));
        }
        return handOvers;
    }

    std::vector<RegionAssignment> CorridorReference::assignment(const std::vector<int> &handOvers, int steps)
    {
        std::vector<RegionAssignment> regions(steps + 1);
        for (int k = 0; k <= steps; ++k)
        {
            const int before =
                static_cast<int>(std::count_if(handOvers.begin(), handOvers.end(), [k](int h) { return h < k; }));
            const bool handOver = std::find(handOvers.begin(), handOvers.end(), k) != handOvers.end();
            regions[k] = {before, before + (handOver ? 1 : 0)};
        }
        return regions;
    }

    std::vector<Pose2> CorridorReference::knots(const std::vector<int> &handOvers, int steps) const
    {
        std::vector<int> anchorsAt{0};
        anchorsAt.insert(anchorsAt.end(), handOvers.begin(), handOvers.end());
        anchorsAt.push_back(steps);
        std::vector<Pose2> knots(steps + 1);
        for (std::size_t i = 0; i + 1 < anchorsAt.size(); ++i)
        {
            const int from = anchorsAt[i], to = anchorsAt[i + 1];
            // A segment without knots of its own (the last hand-over is the last knot) keeps its start point.
            for (int k = from; k <= to && to > from; ++k)
                knots[k] = along(i, static_cast<double>(k - from) / (to - from));
        }
        return knots;
    }

    Pose2 CorridorReference::along(std::size_t i, double t) const
    {
        // Along leg i by the way its footprint's farthest corner moves (translation plus turn at the circumscribed
        // radius); a leg of one segment is interpolated linearly, as the corner's way is then proportional.
        const std::vector<Pose2> poses = leg(i);
        std::vector<double> ways;
        double total = 0.0;
        for (std::size_t j = 0; j + 1 < poses.size(); ++j)
        {
            ways.push_back((poses[j + 1].position() - poses[j].position()).norm() +
                           turnRadius_ * std::abs(poses[j + 1].yaw - poses[j].yaw));
            total += ways.back();
        }
        double rest = t * total;
        std::size_t j = 0;
        while (j + 1 < ways.size() && rest > ways[j])
            rest -= ways[j++];
        const double u = ways.size() == 1 ? t : ways[j] > 0.0 ? std::min(1.0, rest / ways[j]) : 1.0;
        const Pose2 &a = poses[j], &b = poses[j + 1];
        return Pose2(a.position() + u * (b.position() - a.position()), a.yaw + u * (b.yaw - a.yaw));
    }
}  // namespace ompl_frtree
