#include "ompl_frtree/decomposition/LineSegmentDecomposition.h"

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
        // Smallest ellipse semi-axis (m): a zero-length segment, or an obstacle point on the segment.
        constexpr double kMinSemiAxis = 1e-9;
        // A metric gradient shorter than this has no direction (the point is at the ellipse centre).
        constexpr double kMinGradient = 1e-300;

        [[noreturn]] void fail(const std::string &message)
        {
            throw std::invalid_argument(message);
        }

        // An obstacle point in the ellipse frame, with its ellipse metric (u/a)^2 + (v/b)^2.
        struct LocalPoint
        {
            double u, v, metric;
        };

        // The ellipse frame: centre c, long axis t, short axis n = t rotated by +90 deg.
        struct Frame
        {
            Eigen::Vector2d c, t, n;

            Eigen::Vector2d toWorld(double u, double v) const { return c + u * t + v * n; }

            // The world half-plane of the local one nu u + nv v <= offset (unit (nu, nv)).
            HalfPlane halfPlane(double nu, double nv, double offset) const
            {
                const Eigen::Vector2d normal = nu * t + nv * n;
                return {normal, offset + normal.dot(c)};
            }
        };

        // Scratch buffers reused across calls, so the loops do not allocate.
        thread_local std::vector<LocalPoint> tlPoints;
        thread_local std::vector<HalfPlane> tlPlanes;

        // Step 1: the points inside the local box |u| <= hu, |v| <= hv of the frame, in frame coordinates.
        void collect(const std::vector<Eigen::Vector2d> &obstacles, const Frame &f, double hu, double hv,
                     std::vector<LocalPoint> &out)
        {
            out.clear();
            for (const auto &p : obstacles)
            {
                const double dx = p.x() - f.c.x(), dy = p.y() - f.c.y();
                const double u = dx * f.t.x() + dy * f.t.y();
                if (!(std::abs(u) <= hu))  // also drops NaN
                    continue;
                const double v = dx * f.n.x() + dy * f.n.y();
                if (std::abs(v) <= hv)
                    out.push_back({u, v, 0.0});
            }
        }

        // Step 3: the largest short semi-axis b <= b0 leaving no point strictly inside the ellipse (u/a)^2 + (v/b)^2
        // < 1; the end points (+-a, 0) stay on it.
        double shrink(const std::vector<LocalPoint> &points, double a, double b0)
        {
            double b = b0;
            for (const auto &p : points)
            {
                const double s = 1.0 - (p.u / a) * (p.u / a);
                if (s > 0.0 && p.v * p.v < b * b * s)
                    b = std::abs(p.v) / std::sqrt(s);
            }
            return std::max(b, kMinSemiAxis);
        }

        std::size_t argminMetric(const std::vector<LocalPoint> &points, std::size_t count)
        {
            std::size_t best = 0;
            for (std::size_t k = 1; k < count; ++k)
                if (points[k].metric < points[best].metric)
                    best = k;
            return best;
        }

        // Step 4: while points remain, the half-plane through the point o nearest in the ellipse metric, normal to
        // the metric's gradient at o (tangent to the ellipse inflated to o), pulled in by margin; points on or
        // beyond the unshifted line are dropped (at least margin from the region). If the shifted line would cut
        // the segment u in [-s, s] (v = 0) although o is at least margin from it, the normal is the direction from
        // the segment's nearest point to o instead, which keeps the segment inside.
        void excludePoints(std::vector<LocalPoint> &points, double a, double b, double s, double margin,
                           const Frame &frame, std::vector<HalfPlane> &planes)
        {
            for (auto &p : points)
                p.metric = (p.u / a) * (p.u / a) + (p.v / b) * (p.v / b);
            std::size_t count = points.size();
            std::size_t best = count > 0 ? argminMetric(points, count) : 0;
            while (count > 0)
            {
                const LocalPoint o = points[best];
                double nu = o.u / (a * a), nv = o.v / (b * b);
                double norm = std::hypot(nu, nv);
                if (!(norm > kMinGradient))
                {
                    nu = 0.0;
                    nv = 1.0;
                    norm = 1.0;
                }
                nu /= norm;
                nv /= norm;
                const double du = o.u - std::clamp(o.u, -s, s);
                const double distance = std::hypot(du, o.v);
                if (distance >= margin && distance > 0.0 && nu * o.u + nv * o.v - std::abs(nu) * s < margin)
                {
                    nu = du / distance;
                    nv = o.v / distance;
                }
                const double offset = nu * o.u + nv * o.v;
                planes.push_back(frame.halfPlane(nu, nv, offset - margin));

                // Keep the points strictly inside the unshifted line, and find the next nearest among them.
                std::size_t kept = 0;
                best = 0;
                for (std::size_t k = 0; k < count; ++k)
                {
                    const LocalPoint &p = points[k];
                    if (nu * p.u + nv * p.v < offset)
                    {
                        if (kept == 0 || p.metric < points[best].metric)
                            best = kept;
                        points[kept++] = p;
                    }
                }
                count = kept;
            }
        }

        // The local box |u| <= hu, |v| <= hv as half-planes.
        void addBox(const Frame &f, double hu, double hv, std::vector<HalfPlane> &planes)
        {
            planes.push_back(f.halfPlane(1.0, 0.0, hu));
            planes.push_back(f.halfPlane(-1.0, 0.0, hu));
            planes.push_back(f.halfPlane(0.0, 1.0, hv));
            planes.push_back(f.halfPlane(0.0, -1.0, hv));
        }

        Box2 boundingBox(const Frame &f, double hu, double hv)
        {
            Box2 box;
            for (double su : {-1.0, 1.0})
                for (double sv : {-1.0, 1.0})
                    box.extend(f.toWorld(su * hu, sv * hv));
            return box;
        }

        // Steps 1, 4 and 5 around an ellipse of semi-axes a (along t) and b: b shrunk first iff shrinkAxis.
        ConvexPolygon grow(const Frame &frame, double a, double b, double s, double hu, double hv, double margin,
                           bool shrinkAxis, const std::vector<Eigen::Vector2d> &obstacles)
        {
            std::vector<LocalPoint> &points = tlPoints;
            std::vector<HalfPlane> &planes = tlPlanes;
            // Points just outside the box can still be within margin of the region.
            collect(obstacles, frame, hu + margin, hv + margin, points);
            if (shrinkAxis)
                b = shrink(points, a, b);
            planes.clear();
            excludePoints(points, a, b, s, margin, frame, planes);
            addBox(frame, hu, hv, planes);
            return ConvexPolygon::fromHalfPlanes(planes, boundingBox(frame, hu, hv));
        }
    }  // namespace

    LineSegmentDecomposition::LineSegmentDecomposition(const DecompositionParams &params) : params_(params)
    {
        requirePositive(params.halfWidth, "DecompositionParams::halfWidth");
        requireNonNegative(params.extension, "DecompositionParams::extension");
        requireNonNegative(params.margin, "DecompositionParams::margin");
        requirePositive(params.seedRadius, "DecompositionParams::seedRadius");
        require(params.maxShortAxis > 0.0, "DecompositionParams::maxShortAxis", "must be positive",
                params.maxShortAxis);
    }

    ConvexPolygon LineSegmentDecomposition::decompose(const Eigen::Vector2d &p1, const Eigen::Vector2d &p2,
                                                      const std::vector<Eigen::Vector2d> &obstacles) const
    {
        if (!p1.allFinite() || !p2.allFinite())
            fail("LineSegmentDecomposition::decompose: p1 and p2 must be finite");
        const Eigen::Vector2d d = p2 - p1;
        const double length = d.norm();
        const Eigen::Vector2d t = length > kMinSemiAxis ? Eigen::Vector2d(d / length) : Eigen::Vector2d(1.0, 0.0);
        const Frame frame{0.5 * (p1 + p2), t, {-t.y(), t.x()}};
        const double s = 0.5 * length;
        // Step 2: the ellipse through both end points, at most maxShortAxis across, shrunk in step 3.
        const double a = std::max(s, kMinSemiAxis);
        const double b = std::max(std::min(a, params_.maxShortAxis), kMinSemiAxis);
        return grow(frame, a, b, s, s + params_.extension, params_.halfWidth, params_.margin, true, obstacles);
    }

    ConvexPolygon LineSegmentDecomposition::seed(const Eigen::Vector2d &p,
                                                 const std::vector<Eigen::Vector2d> &obstacles, double halfSize) const
    {
        if (!p.allFinite())
            fail("LineSegmentDecomposition::seed: p must be finite");
        requirePositive(halfSize, "LineSegmentDecomposition::seed: halfSize");
        const Frame frame{p, {1.0, 0.0}, {0.0, 1.0}};
        const double r = params_.seedRadius;
        return grow(frame, r, r, 0.0, halfSize, halfSize, params_.margin, false, obstacles);
    }
}  // namespace ompl_frtree
