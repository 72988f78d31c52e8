#include "ompl_frtree/decomposition/RegionSequenceBuilder.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "ompl_frtree/geometry/Validation.h"

namespace ompl_frtree
{
    namespace
    {
        // Strict-containment tolerance of the cheap overlap test (m).
        constexpr double kInteriorTolerance = 1e-9;

        [[noreturn]] void fail(const std::string &message)
        {
            throw std::invalid_argument(message);
        }

        std::string fractionName(std::size_t k)
        {
            return "RegionSequenceParams::fractions[" + std::to_string(k) + "]";
        }

        // True iff consecutive regions share an interior. Cheap first: both strictly contain \e shared, the middle
        // of the shared part of their sub-segments (none when they do not share one).
        bool overlapping(const ConvexPolygon &first, const ConvexPolygon &second,
                         const std::optional<Eigen::Vector2d> &shared)
        {
            if (first.isEmpty() || second.isEmpty())
                return false;
            if (shared && first.containsStrictly(*shared, kInteriorTolerance) &&
                second.containsStrictly(*shared, kInteriorTolerance))
                return true;
            return first.overlaps(second);
        }

        // True iff the hand-over lens Q_A ∩ Q_B is at least \e area large and \e width wide.
        bool holdsHandOver(const ConvexPolygon &qa, const ConvexPolygon &qb, double area, double width)
        {
            if (area <= 0.0 && width <= 0.0)
                return true;
            const ConvexPolygon lens = qa.intersection(qb);
            return lens.area() >= area && lens.minimumWidth() >= width;
        }
    }  // namespace

    // A polyline by arc length: at(s) is the point s along it (clamped to its ends). A ray keeps origin + s u
    // exactly, as before polylines.
    class RegionSequenceBuilder::ArcLength
    {
    public:
        ArcLength(const Eigen::Vector2d &origin, const Eigen::Vector2d &u, double length)
            : legs_{{origin, u, length}}, length_(length)
        {
        }
        explicit ArcLength(const std::vector<Eigen::Vector2d> &way)
        {
            for (std::size_t k = 1; k < way.size(); ++k)
            {
                const double leg = (way[k] - way[k - 1]).norm();
                if (leg > 0.0)
                    legs_.push_back({way[k - 1], (way[k] - way[k - 1]) / leg, leg});
                length_ += leg;
            }
            if (legs_.empty())
                legs_.push_back({way.front(), Eigen::Vector2d::UnitX(), 0.0});
        }
        double length() const { return length_; }
        Eigen::Vector2d at(double s) const
        {
            for (const Leg &leg : legs_)
            {
                if (s <= leg.length || &leg == &legs_.back())
                    return leg.start + std::clamp(s, 0.0, leg.length) * leg.u;
                s -= leg.length;
            }
            return legs_.back().start;
        }

    private:
        struct Leg
        {
            Eigen::Vector2d start, u;
            double length;
        };
        std::vector<Leg> legs_;
        double length_{0.0};
    };

    bool RegionSequence::isValid() const
    {
        for (std::size_t k = 0; k < regions.size(); ++k)
        {
            if (regions[k].isEmpty())
                return false;
            if (k > 0 && !regions[k - 1].overlaps(regions[k]))
                return false;
        }
        return true;
    }

    RegionSequenceBuilder::RegionSequenceBuilder(const RegionSequenceParams &params)
        : params_(params), decomposition_(params.decomposition)
    {
        requirePositive(params.maxLength, "RegionSequenceParams::maxLength");
        for (std::size_t k = 0; k < params.fractions.size(); ++k)
        {
            const auto &f = params.fractions[k];
            if (!(f[0] >= 0.0 && f[0] < f[1] && f[1] <= 1.0))
                fail(fractionName(k) + " must satisfy 0 <= start < end <= 1");
            if (k > 0 && !(f[0] > params.fractions[k - 1][0] && f[0] < params.fractions[k - 1][1]))
                fail(fractionName(k) + " must start inside " + fractionName(k - 1) +
                     " (after its start, before its end)");
        }
        require(params.maxRepairs >= 0, "RegionSequenceParams::maxRepairs", "must be >= 0", params.maxRepairs);
        requireNonNegative(params.handOverArea, "RegionSequenceParams::handOverArea");
        requireNonNegative(params.handOverWidth, "RegionSequenceParams::handOverWidth");
        requireNonNegative(params.tiltWidth, "RegionSequenceParams::tiltWidth");
        requirePositive(params.tiltStep, "RegionSequenceParams::tiltStep");
        require(params.tiltSteps >= 0, "RegionSequenceParams::tiltSteps", "must be >= 0", params.tiltSteps);
    }

    RegionSequence RegionSequenceBuilder::build(const Eigen::Vector2d &origin, double angle, double length,
                                                const std::vector<Eigen::Vector2d> &obstacles) const
    {
        if (!std::isfinite(origin.x()) || !std::isfinite(origin.y()))
            fail("RegionSequenceBuilder::build: origin must be finite");
        if (!std::isfinite(angle))
            fail("RegionSequenceBuilder::build: angle must be finite");
        require(length >= 0.0, "RegionSequenceBuilder::build: length", "must be >= 0", length);
        return along(ArcLength(origin, unitVector(angle), std::min(length, params_.maxLength)), obstacles);
    }

    RegionSequence RegionSequenceBuilder::buildAlong(const std::vector<Eigen::Vector2d> &way,
                                                     const std::vector<Eigen::Vector2d> &obstacles) const
    {
        if (way.size() < 2)
            fail("RegionSequenceBuilder::buildAlong: the way needs at least two points");
        for (const Eigen::Vector2d &p : way)
            if (!p.allFinite())
                fail("RegionSequenceBuilder::buildAlong: every point of the way must be finite");
        return along(ArcLength(way), obstacles);
    }

    RegionSequence RegionSequenceBuilder::along(const ArcLength &path,
                                                const std::vector<Eigen::Vector2d> &obstacles) const
    {
        const double d = std::min(path.length(), params_.maxLength);
        RegionSequence sequence;
        std::array<std::array<Eigen::Vector2d, 2>, 3> segments;
        double previousStart = 0.0, previousEnd = 0.0;
        for (std::size_t k = 0; k < sequence.regions.size(); ++k)
        {
            double start = params_.fractions[k][0] * d;
            const double end = params_.fractions[k][1] * d;
            ConvexPolygon &region = sequence.regions[k];
            region = decomposition_.decompose(path.at(start), path.at(end), obstacles);
            // Repair: reach back toward the previous sub-segment until the two regions overlap (the hand-over,
            // k = 1: by enough to hold the robot).
            const auto repaired = [&]
            {
                const ConvexPolygon &previous = sequence.regions[k - 1];
                const std::optional<Eigen::Vector2d> shared =
                    start < previousEnd ? std::optional<Eigen::Vector2d>(path.at(0.5 * (start + previousEnd)))
                                        : std::nullopt;
                return overlapping(previous, region, shared) &&
                       (k != 1 || holdsHandOver(previous, region, params_.handOverArea, params_.handOverWidth));
            };
            for (int attempt = 0; k > 0 && attempt < params_.maxRepairs && !repaired(); ++attempt)
            {
                start = 0.5 * (start + previousStart);
                region = decomposition_.decompose(path.at(start), path.at(end), obstacles);
            }
            segments[k] = {path.at(start), path.at(end)};
            previousStart = start;
            previousEnd = end;
        }
        if (params_.tiltWidth > 0.0)
            tilt(sequence, segments, obstacles);
        const ConvexPolygon &middle = sequence.regions[1];
        sequence.replanPoint = middle.isEmpty() ? path.at(0.5 * (params_.fractions[1][0] + params_.fractions[1][1]) * d)
                                                : middle.centroid();
        return sequence;
    }

    double RegionSequenceBuilder::fit(const RegionSequence &sequence) const
    {
        double worst = std::numeric_limits<double>::infinity();
        for (const ConvexPolygon &region : sequence.regions)
            worst = std::min(worst, region.isEmpty() ? 0.0 : region.minimumWidth() / params_.tiltWidth);
        return worst;
    }

    void RegionSequenceBuilder::tilt(RegionSequence &sequence,
                                     const std::array<std::array<Eigen::Vector2d, 2>, 3> &segments,
                                     const std::vector<Eigen::Vector2d> &obstacles) const
    {
        auto &q = sequence.regions;
        double best = fit(sequence);
        for (std::size_t k = 0; k < q.size() && best < 1.0; ++k)
        {
            const Eigen::Vector2d &a = segments[k][0], &b = segments[k][1];
            // Q_A turns about its start, near the robot it must keep; the others about their middle.
            const Eigen::Vector2d pivot = k == 0 ? a : Eigen::Vector2d(0.5 * (a + b));
            RegionSequence trial = sequence;
            for (int i = 1; i <= params_.tiltSteps; ++i)
                for (const int side : {1, -1})
                {
                    const Eigen::Rotation2Dd turn(side * i * params_.tiltStep);
                    trial.regions[k] =
                        decomposition_.decompose(pivot + turn * (a - pivot), pivot + turn * (b - pivot), obstacles);
                    const bool handsOver =
                        trial.isValid() &&
                        holdsHandOver(trial.regions[0], trial.regions[1], params_.handOverArea, params_.handOverWidth);
                    const double score = handsOver ? fit(trial) : 0.0;
                    if (score > best)
                    {
                        best = score;
                        q[k] = trial.regions[k];
                    }
                }
        }
    }
}  // namespace ompl_frtree
