#include "ompl_frtree/decomposition/VisibleBoundary.h"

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
        // A scan is a full circle when its wrap-around gap is at most this many mean beam steps.
        constexpr double kWrapSteps = 1.5;
        // Refuse to fill more points than this (a spacing far too small for the scan).
        constexpr std::size_t kMaxPoints = 10000000;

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

        // Distance from o (strictly inside the polygon) along the world angle a to the polygon's boundary.
        double exitDistance(const ConvexPolygon &polygon, const Eigen::Vector2d &o, double a)
        {
            const Eigen::Vector2d d = unitVector(a);
            double t = std::numeric_limits<double>::infinity();
            for (const HalfPlane &h : polygon.halfPlanes())
            {
                const double rate = h.normal.dot(d);
                if (rate > 0.0)
                    t = std::min(t, h.slack(o) / rate);
            }
            return t;
        }

        // The boundary of the polygon around o (strictly inside) from world angle a0 counter-clockwise to a1: its
        // points at both angles, the vertices between, and filling no more than the spacing apart.
        void closeAlong(const ConvexPolygon &polygon, const Eigen::Vector2d &o, double a0, double a1, Filler &fill,
                        std::vector<Eigen::Vector2d> &out)
        {
            std::vector<std::pair<double, Eigen::Vector2d>> corners;  // (turn from a0, point)
            for (const Eigen::Vector2d &v : polygon.vertices())
            {
                const Eigen::Vector2d d = v - o;
                double turn = std::fmod(std::atan2(d.y(), d.x()) - a0, kTwoPi);
                if (turn < 0.0)
                    turn += kTwoPi;
                if (turn > 0.0 && turn < a1 - a0)
                    corners.emplace_back(turn, v);
            }
            std::sort(corners.begin(), corners.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
            Eigen::Vector2d previous = o + exitDistance(polygon, o, a0) * unitVector(a0);
            out.push_back(previous);
            corners.emplace_back(a1 - a0, o + exitDistance(polygon, o, a1) * unitVector(a1));
            for (const auto &corner : corners)
            {
                fill.segment(previous, corner.second);
                out.push_back(corner.second);
                previous = corner.second;
            }
        }

        // The mean angle between neighbouring beams (0 with fewer than two).
        double meanBeamStep(const Scan &scan)
        {
            const std::size_t n = scan.size();
            return n > 1 ? (scan.angles.back() - scan.angles.front()) / static_cast<double>(n - 1) : 0.0;
        }

        // Between neighbouring beams a and b, what hides behind the nearer return may reach sideways up to the farther
        // beam's ray: keep to the nearer range across the gap, then run along the farther ray (a straight segment
        // from near to far would let a trunk's flank bulge across it).
        void fillShadowEdge(const Eigen::Vector2d &o, const Eigen::Vector2d &a, const Eigen::Vector2d &b, Filler &fill,
                            std::vector<Eigen::Vector2d> &out)
        {
            const double ra = (a - o).norm(), rb = (b - o).norm();
            Eigen::Vector2d corner = o;  // both at the sensor
            if (ra <= rb && rb > 0.0)
                corner = o + (ra / rb) * (b - o);
            else if (ra > rb)
                corner = o + (rb / ra) * (a - o);
            fill.segment(a, corner);
            out.push_back(corner);
            fill.segment(corner, b);
        }
    }  // namespace

    bool coversFullCircle(const Scan &scan)
    {
        if (scan.size() < 3)
            return false;
        const double span = scan.angles.back() - scan.angles.front();
        return kTwoPi - span <= kWrapSteps * meanBeamStep(scan);
    }

    bool seesFreeDisc(const Scan &scan, const Eigen::Vector2d &centre, double radius)
    {
        const std::size_t n = scan.size();
        const Eigen::Vector2d d = centre - scan.pose.position();
        const double r = d.norm();
        if (n == 0 || !(r > radius))
            return false;
        const double half = std::asin(radius / r);
        const double a = wrapAngle(std::atan2(d.y(), d.x()) - scan.pose.yaw);
        const bool full = coversFullCircle(scan);
        if (!full && (a - half < scan.angles.front() || a + half > scan.angles.back()))
            return false;
        // The beams inside [a - half, a + half] (unwrapped around the circle when full) and one more each side.
        auto reaches = [&](std::size_t i) { return (scan.hit(i) ? scan.ranges[i] : scan.maxRange) >= r + radius; };
        const long count = static_cast<long>(n);
        long lo = std::lower_bound(scan.angles.begin(), scan.angles.end(), a - half) - scan.angles.begin() - 1;
        long hi = std::upper_bound(scan.angles.begin(), scan.angles.end(), a + half) - scan.angles.begin();
        if (full)
        {
            // Angles below the first beam or above the last wrap around.
            if (a - half < scan.angles.front())
                lo = std::lower_bound(scan.angles.begin(), scan.angles.end(), a - half + kTwoPi) - scan.angles.begin() -
                     1 - count;
            if (a + half > scan.angles.back())
                hi = std::upper_bound(scan.angles.begin(), scan.angles.end(), a + half - kTwoPi) - scan.angles.begin() +
                     count;
        }
        else
        {
            lo = std::max(lo, 0L);
            hi = std::min(hi, count - 1);
        }
        for (long i = lo; i <= hi; ++i)
            if (!reaches(static_cast<std::size_t>(((i % count) + count) % count)))
                return false;
        return true;
    }

    std::vector<Eigen::Vector2d> visibleBoundaryPoints(const Scan &scan, double spacing, const ConvexPolygon &knownFree,
                                                       double beamGapShare)
    {
        requirePositive(spacing, "visibleBoundaryPoints: spacing");
        requireNonNegative(beamGapShare, "visibleBoundaryPoints: beamGapShare");
        if (scan.angles.size() != scan.ranges.size())
            throw std::invalid_argument("visibleBoundaryPoints: Scan angles (" + std::to_string(scan.angles.size()) +
                                        ") and ranges (" + std::to_string(scan.ranges.size()) + ") differ in size");
        const std::size_t n = scan.size();
        std::vector<Eigen::Vector2d> out;
        if (n == 0)
            return out;
        std::vector<Eigen::Vector2d> ends(n);
        // What a corner between two beams can stand out by scales with their gap and the range: hits keep this
        // share of their range (none moves without a share: the boundary is then the paper's, bit for bit).
        const double kept = std::max(0.0, 1.0 - beamGapShare * std::abs(meanBeamStep(scan)));
        const Eigen::Vector2d o = scan.pose.position();
        for (std::size_t i = 0; i < n; ++i)
            ends[i] = beamGapShare > 0.0 && scan.hit(i) ? o + kept * (scan.endpoint(i) - o) : scan.endpoint(i);
        out.reserve(2 * n);
        Filler fill(spacing, out);
        const bool full = coversFullCircle(scan);
        for (std::size_t i = 0; i < n; ++i)
        {
            out.push_back(ends[i]);
            const std::size_t j = i + 1 < n ? i + 1 : 0;
            if (j == 0 && !full)
                break;
            if (scan.hit(i) || scan.hit(j))
            {
                if (beamGapShare > 0.0)
                    fillShadowEdge(o, ends[i], ends[j], fill, out);
                else
                    fill.segment(ends[i], ends[j]);
            }
            else
            {
                const double da = j > i ? scan.angles[j] - scan.angles[i] : scan.angles[j] + kTwoPi - scan.angles[i];
                fill.arc(o, scan.maxRange, scan.worldAngle(i), da);
            }
        }
        if (!full)
        {
            // Nothing outside the fov was seen: close the boundary along its edge rays and, around the unseen side,
            // along the known free polygon (the robot's own place), or else the circle of radius spacing about the
            // sensor, which leaves the sensor's own position free.
            const double first = scan.worldAngle(0), last = scan.worldAngle(n - 1);
            const bool closeAlongFree = knownFree.containsStrictly(o);
            if (closeAlongFree)
                closeAlong(knownFree, o, last, first + kTwoPi, fill, out);
            else
                fill.arc(o, spacing, last, first + kTwoPi - last);
            for (std::size_t i : {std::size_t(0), n - 1})
            {
                const double inner = closeAlongFree ? exitDistance(knownFree, o, scan.worldAngle(i)) : spacing;
                const Eigen::Vector2d start = o + inner * unitVector(scan.worldAngle(i));
                out.push_back(start);
                if ((ends[i] - o).norm() > inner)
                    fill.segment(start, ends[i]);
            }
        }
        return out;
    }
}  // namespace ompl_frtree
