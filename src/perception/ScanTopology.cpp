#include "ompl_frtree/perception/ScanTopology.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include "ompl_frtree/geometry/Validation.h"

namespace ompl_frtree
{
    namespace
    {
        constexpr double kTwoPi = 2.0 * M_PI;
        // Angles may exceed one turn by rounding only.
        constexpr double kAngleTolerance = 1e-9;
        // A scan is a full circle when its wrap-around gap is at most this many mean beam steps.
        constexpr double kWrapSteps = 1.5;

        [[noreturn]] void fail(const std::string &message)
        {
            throw std::invalid_argument(message);
        }

    }  // namespace

    ScanTopology::ScanTopology(const Scan &scan, const DiscontinuityParams &params) : scan_(scan), params_(params)
    {
        validate(scan);
        validate(params, "DiscontinuityParams");
        const std::size_t n = scan.size();
        if (n >= 3)
        {
            const double span = scan.angles.back() - scan.angles.front();
            const double meanStep = span / static_cast<double>(n - 1);
            fullCircle_ = kTwoPi - span <= std::max(kWrapSteps * meanStep, params.maxBeamGap);
        }
        links_.assign(n, BeamLink::None);
        for (std::size_t i = 0; i < n; ++i)
        {
            const std::size_t j = next(i);
            if (j != npos)
                links_[i] = classify(i, j);
        }
    }

    void ScanTopology::validate(const Scan &scan)
    {
        if (scan.angles.size() != scan.ranges.size())
            fail("Scan: angles (" + std::to_string(scan.angles.size()) + ") and ranges (" +
                 std::to_string(scan.ranges.size()) + ") differ in size");
        if (!scan.pose.isFinite())
            fail("Scan::pose must be finite");
        requirePositive(scan.maxRange, "Scan::maxRange");
        for (std::size_t i = 0; i < scan.size(); ++i)
        {
            if (!std::isfinite(scan.angles[i]))
                fail("Scan::angles[" + std::to_string(i) + "] is not finite");
            if (i > 0 && scan.angles[i] < scan.angles[i - 1])
                fail("Scan::angles must be increasing (angles[" + std::to_string(i) + "] < angles[" +
                     std::to_string(i - 1) + "])");
            if (std::isnan(scan.ranges[i]) || scan.ranges[i] < 0.0)
                fail("Scan::ranges[" + std::to_string(i) + "] must be >= 0 or +infinity (got " +
                     std::to_string(scan.ranges[i]) + ")");
        }
        if (scan.size() > 1 && scan.angles.back() - scan.angles.front() > kTwoPi + kAngleTolerance)
            fail("Scan::angles span more than 2 pi");
    }

    void ScanTopology::validate(const DiscontinuityParams &params, const char *owner)
    {
        requireNonNegative(params.depthJumpRatio, std::string(owner) + ".depthJumpRatio");
        requireNonNegative(params.depthJumpMin, std::string(owner) + ".depthJumpMin");
        requirePositive(params.maxBeamGap, std::string(owner) + ".maxBeamGap");
    }

    BeamLink ScanTopology::classify(std::size_t i, std::size_t j) const
    {
        if (!hit(i) || !hit(j) || angularStep(i) > params_.maxBeamGap)
            return BeamLink::Free;
        const double ri = scan_.ranges[i], rj = scan_.ranges[j];
        const double threshold = std::max(params_.depthJumpMin, params_.depthJumpRatio * std::min(ri, rj));
        return std::abs(ri - rj) > threshold ? BeamLink::DepthJump : BeamLink::Continuous;
    }

    bool ScanTopology::isEdge(std::size_t i) const
    {
        if (!hit(i))
            return false;
        const std::size_t p = prev(i);
        const bool before = p != npos && links_[p] != BeamLink::Continuous;
        const bool after = links_[i] != BeamLink::Continuous && links_[i] != BeamLink::None;
        return before || after;
    }

    double ScanTopology::angularStep(std::size_t i) const
    {
        const std::size_t j = next(i);
        if (j == npos)
            return 0.0;
        const double step = scan_.angles[j] - scan_.angles[i];
        return j > i ? step : step + kTwoPi;
    }

    double ScanTopology::sensorAngle(double a) const
    {
        const double front = scan_.angles.front();
        double t = std::fmod(a - scan_.pose.yaw - front, kTwoPi);
        if (t < 0.0)
            t += kTwoPi;
        return front + t;
    }

    double ScanTopology::minRangeIn(double lo, double hi, double current) const
    {
        const auto &angles = scan_.angles;
        auto it = std::lower_bound(angles.begin(), angles.end(), lo);
        for (; it != angles.end() && *it <= hi; ++it)
            current = std::min(current, range(static_cast<std::size_t>(it - angles.begin())));
        return current;
    }

    double ScanTopology::freeRange(double angle, double halfAngle) const
    {
        const std::size_t n = size();
        if (n == 0)
            return 0.0;
        const auto &angles = scan_.angles;
        double t = sensorAngle(angle);
        if (!fullCircle_ && t > angles.back() + halfAngle)
        {
            // Just before the first beam, or outside the field of view.
            if (t - kTwoPi < angles.front() - halfAngle)
                return 0.0;
            t -= kTwoPi;
        }
        const double inf = std::numeric_limits<double>::infinity();
        double best = minRangeIn(t - halfAngle, t + halfAngle, inf);
        if (fullCircle_)
        {
            best = minRangeIn(t - halfAngle + kTwoPi, t + halfAngle + kTwoPi, best);
            best = minRangeIn(t - halfAngle - kTwoPi, t + halfAngle - kTwoPi, best);
        }
        if (best < inf)
            return best;
        // No beam that close: the two beams bracketing the angle.
        const auto upper = std::upper_bound(angles.begin(), angles.end(), t);
        const std::size_t hi =
            upper == angles.end() ? (fullCircle_ ? 0 : n - 1) : static_cast<std::size_t>(upper - angles.begin());
        const std::size_t lo = hi == 0 ? (fullCircle_ ? n - 1 : 0) : (upper == angles.end() ? n - 1 : hi - 1);
        return std::min(range(lo), range(hi));
    }
}  // namespace ompl_frtree
