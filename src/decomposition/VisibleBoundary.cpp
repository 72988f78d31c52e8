#include "ompl_frtree/decomposition/VisibleBoundary.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace ompl_frtree
{
    namespace
    {
        constexpr double kTwoPi = 2.0 * M_PI;
        // A scan is a full circle when its wrap-around gap is at most this many mean beam steps.
        constexpr double kWrapSteps = 1.5;
        // Refuse to fill more points than this (a spacing far too small for the scan).
        constexpr std::size_t kMaxPoints = 10000000;

        bool isFullCircle(const Scan &scan)
        {
            const std::size_t n = scan.size();
            if (n < 3)
                return false;
            const double span = scan.angles.back() - scan.angles.front();
            return kTwoPi - span <= kWrapSteps * span / static_cast<double>(n - 1);
        }

        // Appends the points strictly between a and b on the segment (or, if arc, on the circle of radius r around
        // o from angle a0 turning by da), no more than spacing apart.
        class Filler
        {
        public:
            Filler(double spacing, std::vector<Eigen::Vector2d> &out) : spacing_(spacing), out_(out) {}

            void segment(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
            {
                const std::size_t k = intervals((b - a).norm());
                for (std::size_t m = 1; m < k; ++m)
                    out_.push_back(a + (static_cast<double>(m) / static_cast<double>(k)) * (b - a));
            }

            void arc(const Eigen::Vector2d &o, double r, double a0, double da)
            {
                const std::size_t k = intervals(r * std::abs(da));
                for (std::size_t m = 1; m < k; ++m)
                    out_.push_back(o + r * unitVector(a0 + da * static_cast<double>(m) / static_cast<double>(k)));
            }

        private:
            std::size_t intervals(double length)
            {
                if (!(length > spacing_))
                    return 1;
                const double k = std::ceil(length / spacing_);
                if (!(k < static_cast<double>(kMaxPoints - out_.size())))
                    throw std::invalid_argument("visibleBoundaryPoints: spacing " + std::to_string(spacing_) +
                                                " is too small for this scan (more than 10 million points)");
                return static_cast<std::size_t>(k);
            }

            double spacing_;
            std::vector<Eigen::Vector2d> &out_;
        };
    }  // namespace

    std::vector<Eigen::Vector2d> visibleBoundaryPoints(const Scan &scan, double spacing)
    {
        if (!(spacing > 0.0) || !std::isfinite(spacing))
            throw std::invalid_argument("visibleBoundaryPoints: spacing must be positive and finite (got " +
                                        std::to_string(spacing) + ")");
        if (scan.angles.size() != scan.ranges.size())
            throw std::invalid_argument("visibleBoundaryPoints: Scan angles (" + std::to_string(scan.angles.size()) +
                                        ") and ranges (" + std::to_string(scan.ranges.size()) + ") differ in size");
        const std::size_t n = scan.size();
        std::vector<Eigen::Vector2d> out;
        if (n == 0)
            return out;
        std::vector<Eigen::Vector2d> ends(n);
        for (std::size_t i = 0; i < n; ++i)
            ends[i] = scan.endpoint(i);
        out.reserve(2 * n);
        Filler fill(spacing, out);
        const bool full = isFullCircle(scan);
        const Eigen::Vector2d o = scan.pose.position();
        for (std::size_t i = 0; i < n; ++i)
        {
            out.push_back(ends[i]);
            const std::size_t j = i + 1 < n ? i + 1 : 0;
            if (j == 0 && !full)
                break;
            if (scan.hit(i) || scan.hit(j))
                fill.segment(ends[i], ends[j]);
            else
            {
                const double da = j > i ? scan.angles[j] - scan.angles[i] : scan.angles[j] + kTwoPi - scan.angles[i];
                fill.arc(o, scan.maxRange, scan.worldAngle(i), da);
            }
        }
        if (!full)
        {
            // Nothing outside the fov was seen: close the boundary along its edge rays and, around the unseen side,
            // along the circle of radius spacing about the sensor, which leaves the sensor's own position free.
            const double first = scan.worldAngle(0), last = scan.worldAngle(n - 1);
            fill.arc(o, spacing, last, first + kTwoPi - last);
            for (std::size_t i : {std::size_t(0), n - 1})
            {
                const Eigen::Vector2d start = o + spacing * unitVector(scan.worldAngle(i));
                out.push_back(start);
                if ((ends[i] - o).norm() > spacing)
                    fill.segment(start, ends[i]);
            }
        }
        return out;
    }
}  // namespace ompl_frtree
