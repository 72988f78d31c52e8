#include "ompl_frtree/perception/InterestingDirectionExtractor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "ompl_frtree/geometry/Validation.h"
#include "ompl_frtree/perception/ScanTopology.h"

namespace ompl_frtree
{
    namespace
    {
        constexpr double kTwoPi = 2.0 * M_PI;
        // A goal closer than this to the sensor has no bearing (m).
        constexpr double kMinGoalDistance = 1e-9;
        // Rounding slack of the line-of-sight test (m).
        constexpr double kRangeTolerance = 1e-9;

        void check(bool ok, const std::string &field, const std::string &rule, double value)
        {
            require(ok, "DirectionParams::" + field, rule, value);
        }

        enum class PairRule
        {
            SmoothSurface,  // rule 1
            DepthJump,      // rule 2
            FreeGap         // rule 3
        };

        // Two consecutive feature points, visited clockwise from `from` to `to`. Beam indices; on a limited field of
        // view `from` may be n (the fov's counter-clockwise edge) and `to` may be -1 (its clockwise edge). On a full
        // circle from == to is the whole circle around a single feature point.
        struct FeaturePair
        {
            long from;
            long to;
        };

        // The beams and links between the two points of a pair, walking clockwise.
        class PairWalk
        {
        public:
            PairWalk(const ScanTopology &topology, const FeaturePair &pair) : topology_(topology), pair_(pair) {}

            // f(beam) for every beam strictly between the two points.
            template <class F>
            void forEachBetween(F f) const
            {
                const long n = static_cast<long>(topology_.size());
                if (topology_.fullCircle())
                {
                    const long count = pair_.from == pair_.to ? n - 1 : mod(pair_.from - pair_.to - 1, n);
                    for (long k = 0; k < count; ++k)
                        f(static_cast<std::size_t>(mod(pair_.from - 1 - k, n)));
                }
                else
                    for (long i = pair_.from - 1; i > pair_.to; --i)
                        f(static_cast<std::size_t>(i));
            }

            // f(i) for every link (i, next(i)) crossed on the way.
            template <class F>
            void forEachLink(F f) const
            {
                const long n = static_cast<long>(topology_.size());
                if (topology_.fullCircle())
                {
                    const long count = pair_.from == pair_.to ? n : mod(pair_.from - pair_.to, n);
                    for (long k = 0; k < count; ++k)
                        f(static_cast<std::size_t>(mod(pair_.from - 1 - k, n)));
                }
                else
                    for (long i = std::min(pair_.from - 1, n - 2); i >= std::max(pair_.to, 0L); --i)
                        f(static_cast<std::size_t>(i));
            }

            // World angle of the pair's counter-clockwise end (a fov edge for a virtual point).
            double fromAngle() const { return topology_.angle(clampBeam(pair_.from)); }

            // Clockwise angle from `from` to `to`, in (0, 2 pi] on a full circle.
            double gap() const
            {
                const double g = fromAngle() - topology_.angle(clampBeam(pair_.to));
                if (!topology_.fullCircle())
                    return g;
                return pair_.from == pair_.to ? kTwoPi : g - kTwoPi * std::floor(g / kTwoPi);
            }

            // Distance between the pair's two points; infinite when one is a fov edge.
            double chord() const
            {
                const long n = static_cast<long>(topology_.size());
                if (pair_.from == pair_.to || pair_.from >= n || pair_.to < 0)
                    return std::numeric_limits<double>::infinity();
                const Scan &scan = topology_.scan();
                return (scan.endpoint(static_cast<std::size_t>(pair_.from)) -
                        scan.endpoint(static_cast<std::size_t>(pair_.to)))
                    .norm();
            }

            // The larger range of the pair's real points, or -1 when both are fov edges.
            double farthestEnd() const
            {
                double r = -1.0;
                for (long i : {pair_.from, pair_.to})
                    if (i >= 0 && i < static_cast<long>(topology_.size()))
                        r = std::max(r, topology_.range(static_cast<std::size_t>(i)));
                return r;
            }

        private:
            static long mod(long a, long n) { return ((a % n) + n) % n; }

            std::size_t clampBeam(long i) const
            {
                return static_cast<std::size_t>(std::clamp(i, 0L, static_cast<long>(topology_.size()) - 1));
            }

            const ScanTopology &topology_;
            FeaturePair pair_;
        };

        // Which rule applies to a pair; `jump` receives the link of the largest relative depth jump.
        PairRule classify(const ScanTopology &topology, const PairWalk &walk, const DiscontinuityParams &params,
                          std::size_t &jump)
        {
            bool free = false;
            double largest = 0.0;
            jump = ScanTopology::npos;
            walk.forEachBetween([&](std::size_t i) { free = free || !topology.hit(i); });
            walk.forEachLink(
                [&](std::size_t i)
                {
                    const BeamLink link = topology.link(i);
                    free = free || link == BeamLink::Free;
                    if (link != BeamLink::DepthJump)
                        return;
                    const double a = topology.range(i), b = topology.range(topology.next(i));
                    const double relative = std::abs(a - b) / std::max(std::min(a, b), 1e-12);
                    if (relative > largest)
                    {
                        largest = relative;
                        jump = i;
                    }
                });
            if (free)
                return PairRule::FreeGap;
            // Hits seen through the gap, farther than both points by a depth jump: free between them.
            const double ref = walk.farthestEnd();
            if (ref >= 0.0)
            {
                const double far = ref + std::max(params.depthJumpMin, params.depthJumpRatio * ref);
                bool seesBehind = false;
                walk.forEachBetween([&](std::size_t i) { seesBehind = seesBehind || topology.range(i) > far; });
                if (seesBehind)
                    return PairRule::FreeGap;
            }
            return jump != ScanTopology::npos ? PairRule::DepthJump : PairRule::SmoothSurface;
        }
    }  // namespace

    InterestingDirectionExtractor::InterestingDirectionExtractor(const DirectionParams &params) : params_(params)
    {
        check(params.theta0 > 0.0 && params.theta0 <= kTwoPi, "theta0", "must be in (0, 2 pi]", params.theta0);
        check(params.bias >= 0.0 && params.bias < M_PI, "bias", "must be in [0, pi)", params.bias);
        check(params.minAngle >= 0.0 && params.minAngle <= M_PI, "minAngle", "must be in [0, pi]", params.minAngle);
        check(params.minGapWidth >= 0.0 && std::isfinite(params.minGapWidth), "minGapWidth", "must be finite and >= 0",
              params.minGapWidth);
        check(params.freeLengthHalfAngle >= 0.0 && params.freeLengthHalfAngle < M_PI, "freeLengthHalfAngle",
              "must be in [0, pi)", params.freeLengthHalfAngle);
        ScanTopology::validate(params.discontinuity, "DirectionParams::discontinuity");
    }

    namespace
    {
        // Collects candidate directions with their free length.
        class Candidates
        {
        public:
            Candidates(const ScanTopology &topology, double halfAngle) : topology_(topology), halfAngle_(halfAngle) {}

            void add(double angle, DirectionRule rule)
            {
                const double a = wrapAngle(angle);
                list_.push_back({a, topology_.freeRange(a, halfAngle_), rule});
            }

            std::vector<InterestingDirection> &list() { return list_; }

        private:
            const ScanTopology &topology_;
            double halfAngle_;
            std::vector<InterestingDirection> list_;
        };

        // Rules 2 and 3 for one pair (rule 1 adds nothing).
        void addPairDirections(const ScanTopology &topology, const FeaturePair &pair, const DirectionParams &params,
                               Candidates &out)
        {
            const PairWalk walk(topology, pair);
            std::size_t jump = ScanTopology::npos;
            switch (classify(topology, walk, params.discontinuity, jump))
            {
                case PairRule::SmoothSurface:
                    return;
                case PairRule::DepthJump:
                {
                    // Past the end of the nearer surface, turned toward the farther side.
                    const std::size_t other = topology.next(jump);
                    if (topology.range(jump) < topology.range(other))
                        out.add(topology.angle(jump) + params.bias, DirectionRule::DepthJump);
                    else
                        out.add(topology.angle(other) - params.bias, DirectionRule::DepthJump);
                    return;
                }
                case PairRule::FreeGap:
                {
                    if (!(walk.chord() > params.minGapWidth))
                        return;
                    const double from = walk.fromAngle(), gap = walk.gap();
                    if (gap > params.theta0)
                    {
                        out.add(from - params.bias, DirectionRule::FreeGapSide);
                        out.add(from - gap + params.bias, DirectionRule::FreeGapSide);
                    }
                    else
                        out.add(from - 0.5 * gap, DirectionRule::FreeGapMiddle);
                    return;
                }
            }
        }

        // Nothing to go by: directions spread evenly over the field of view.
        void addSpread(const ScanTopology &topology, double theta0, const std::optional<double> &goalAngle,
                       Candidates &out)
        {
            const Scan &scan = topology.scan();
            const double fov = topology.fullCircle() ? kTwoPi : scan.angles.back() - scan.angles.front();
            const int count = std::max(1, static_cast<int>(std::ceil(fov / theta0 - 1e-9)));
            const double step = fov / count;
            const double start =
                topology.fullCircle() ? goalAngle.value_or(scan.pose.yaw) : topology.angle(0) + 0.5 * step;
            for (int k = 0; k < count; ++k)
                out.add(start + k * step, DirectionRule::FreeGapMiddle);
        }

        bool seesFreeSpace(const ScanTopology &topology)
        {
            for (std::size_t i = 0; i < topology.size(); ++i)
                if (!topology.hit(i) || topology.link(i) == BeamLink::Free)
                    return true;
            return false;
        }

        // Keeps the goal direction and, among directions closer than minAngle, the one that is free longer.
        std::vector<InterestingDirection> merge(std::vector<InterestingDirection> candidates, double minAngle)
        {
            std::stable_sort(candidates.begin(), candidates.end(),
                             [](const InterestingDirection &a, const InterestingDirection &b)
                             {
                                 const bool ga = a.rule == DirectionRule::Goal, gb = b.rule == DirectionRule::Goal;
                                 return ga != gb ? ga : a.freeLength > b.freeLength;
                             });
            std::vector<InterestingDirection> kept;
            for (const auto &c : candidates)
                if (std::none_of(kept.begin(), kept.end(),
                                 [&](const InterestingDirection &k)
                                 { return std::abs(angleDifference(c.angle, k.angle)) < minAngle; }))
                    kept.push_back(c);
            return kept;
        }
    }  // namespace

    std::vector<InterestingDirection> InterestingDirectionExtractor::extract(
        const Scan &scan, const std::vector<FeaturePoint> &features, const std::optional<Eigen::Vector2d> &goal) const
    {
        const ScanTopology topology(scan, params_.discontinuity);
        const long n = static_cast<long>(topology.size());
        std::vector<long> beams;
        beams.reserve(features.size());
        for (const auto &f : features)
        {
            if (f.beam >= topology.size())
                throw std::invalid_argument("InterestingDirectionExtractor::extract: feature beam " +
                                            std::to_string(f.beam) + " out of range (scan has " + std::to_string(n) +
                                            " beams)");
            beams.push_back(static_cast<long>(f.beam));
        }
        std::sort(beams.begin(), beams.end());
        beams.erase(std::unique(beams.begin(), beams.end()), beams.end());

        std::optional<double> goalAngle;
        double goalDistance = 0.0;
        if (goal)
        {
            const Eigen::Vector2d d = *goal - scan.pose.position();
            goalDistance = d.norm();
            if (goalDistance > kMinGoalDistance && std::isfinite(goalDistance))
                goalAngle = std::atan2(d.y(), d.x());
        }

        Candidates candidates(topology, params_.freeLengthHalfAngle);
        if (beams.empty())
        {
            // Without beams nothing was seen: no direction at all, not even toward the goal.
            if (n > 0 && seesFreeSpace(topology))
                addSpread(topology, params_.theta0, goalAngle, candidates);
        }
        else
        {
            // Clockwise: from the last feature point down to the first, then around (or to the fov edges).
            const bool full = topology.fullCircle();
            if (!full)
                addPairDirections(topology, {n, beams.back()}, params_, candidates);
            for (std::size_t k = beams.size() - 1; k > 0; --k)
                addPairDirections(topology, {beams[k], beams[k - 1]}, params_, candidates);
            addPairDirections(topology,
                              full ? FeaturePair{beams.front(), beams.back()} : FeaturePair{beams.front(), -1}, params_,
                              candidates);
        }

        if (goalAngle && n > 0 &&
            topology.freeRange(*goalAngle, 0.0) >= std::min(goalDistance, scan.maxRange) - kRangeTolerance)
            // Free as far as the ray is, past the goal too: a goal just ahead then lies well inside the regions
            // along it, rather than at the tip of regions too short to hold the robot.
            candidates.list().push_back(
                {*goalAngle, topology.freeRange(*goalAngle, params_.freeLengthHalfAngle), DirectionRule::Goal});
        std::vector<InterestingDirection> directions = merge(std::move(candidates.list()), params_.minAngle);
        Candidates sampled(topology, params_.freeLengthHalfAngle);
        for (unsigned int k = 0; n > 0 && k < params_.sampledDirections; ++k)
            sampled.add(kTwoPi * k / params_.sampledDirections, DirectionRule::Sampled);
        directions.insert(directions.end(), sampled.list().begin(), sampled.list().end());
        return directions;
    }
}  // namespace ompl_frtree
