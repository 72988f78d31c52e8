#include "ompl_frtree/optimization/CorridorReference.h"

#include <algorithm>
#include <cmath>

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
    }  // namespace

    CorridorReference::CorridorReference(const CorridorProblem &problem, const Footprint &footprint,
                                         const ReferenceOptions &options)
    {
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

    double CorridorReference::length() const
    {
        double total = 0.0;
        for (std::size_t i = 0; i + 1 < points_.size(); ++i)
            total += (points_[i + 1] - points_[i]).norm();
        return total;
    }

    double CorridorReference::totalRotation() const
    {
        double total = 0.0;
        for (std::size_t i = 0; i + 1 < anchorYaws_.size(); ++i)
            total += std::abs(anchorYaws_[i + 1] - anchorYaws_[i]);
        return total;
    }

    std::vector<double> CorridorReference::segmentDurations(double speed, double yawRate) const
    {
        std::vector<double> durations;
        for (std::size_t i = 0; i + 1 < points_.size(); ++i)
            durations.push_back(std::max((points_[i + 1] - points_[i]).norm() / speed,
                                         std::abs(anchorYaws_[i + 1] - anchorYaws_[i]) / yawRate));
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
            {
                const double t = static_cast<double>(k - from) / (to - from);
                knots[k] = Pose2(points_[i] + t * (points_[i + 1] - points_[i]),
                                 anchorYaws_[i] + t * (anchorYaws_[i + 1] - anchorYaws_[i]));
            }
        }
        return knots;
    }
}  // namespace ompl_frtree
