#include "ompl_frtree/geometry/ConvexPolygon.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/geometry/Segment.h"

namespace ompl_frtree
{
    namespace
    {
        // Below this area a set is treated as having no interior.
        constexpr double kMinArea = 1e-12;
        // Vertices closer than this are merged; turns smaller than this (cross product) are collinear.
        constexpr double kMergeDistance = 1e-10;
        constexpr double kCollinear = 1e-12;

        using Points = std::vector<Eigen::Vector2d>;

        double cross(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return a.x() * b.y() - a.y() * b.x();
        }

        // The least and greatest of normal . R v over the footprint's vertices v turned by R (its support both
        // ways).
        std::pair<double, double> supportRange(const Footprint &footprint, const Eigen::Matrix2d &r,
                                               const Eigen::Vector2d &normal)
        {
            std::pair<double, double> range{std::numeric_limits<double>::infinity(),
                                            -std::numeric_limits<double>::infinity()};
            for (const auto &v : footprint.vertices())
            {
                const double d = normal.dot(r * v);
                range = {std::min(range.first, d), std::max(range.second, d)};
            }
            return range;
        }

        // One Sutherland-Hodgman step: keep the part of convex polygon `in` with normal . x <= offset.
        Points clip(const Points &in, const Eigen::Vector2d &normal, double offset)
        {
            Points out;
            out.reserve(in.size() + 1);
            for (std::size_t i = 0; i < in.size(); ++i)
            {
                const Eigen::Vector2d &p = in[i];
                const Eigen::Vector2d &q = in[(i + 1) % in.size()];
                const double sp = offset - normal.dot(p);
                const double sq = offset - normal.dot(q);
                if (sp >= 0.0)
                    out.push_back(p);
                if ((sp >= 0.0) != (sq >= 0.0))
                    out.push_back(p + (sp / (sp - sq)) * (q - p));
            }
            return out;
        }

        // Drops repeated and collinear vertices of a CCW convex polygon.
        Points simplify(const Points &in)
        {
            Points unique;
            for (const auto &p : in)
                if (unique.empty() || (p - unique.back()).norm() > kMergeDistance)
                    unique.push_back(p);
            while (unique.size() > 1 && (unique.front() - unique.back()).norm() <= kMergeDistance)
                unique.pop_back();
            bool changed = true;
            while (changed && unique.size() >= 3)
            {
                changed = false;
                for (std::size_t i = 0; i < unique.size() && unique.size() >= 3; ++i)
                {
                    const auto &prev = unique[(i + unique.size() - 1) % unique.size()];
                    const auto &next = unique[(i + 1) % unique.size()];
                    if (cross(unique[i] - prev, next - unique[i]) <= kCollinear * (next - prev).norm())
                    {
                        unique.erase(unique.begin() + static_cast<std::ptrdiff_t>(i));
                        changed = true;
                    }
                }
            }
            return unique;
        }

        Points boxVertices(const Box2 &box)
        {
            const Eigen::Vector2d lo = box.min(), hi = box.max();
            return {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
        }
    }  // namespace

    HalfPlane HalfPlane::through(const Eigen::Vector2d &point, const Eigen::Vector2d &normal)
    {
        const Eigen::Vector2d n = normal.normalized();
        return {n, n.dot(point)};
    }

    ConvexPolygon ConvexPolygon::fromConvexVertices(std::vector<Eigen::Vector2d> vertices)
    {
        ConvexPolygon polygon;
        vertices = simplify(vertices);
        if (vertices.size() < 3)
            return polygon;
        double twiceArea = 0.0;
        Eigen::Vector2d weighted(0.0, 0.0);
        const Eigen::Vector2d origin = vertices.front();  // shift for numerical accuracy far from (0, 0)
        for (std::size_t i = 0; i < vertices.size(); ++i)
        {
            const Eigen::Vector2d p = vertices[i] - origin;
            const Eigen::Vector2d q = vertices[(i + 1) % vertices.size()] - origin;
            const double c = cross(p, q);
            twiceArea += c;
            weighted += c * (p + q);
        }
        if (!(0.5 * twiceArea > kMinArea))
            return polygon;
        polygon.area_ = 0.5 * twiceArea;
        polygon.centroid_ = origin + weighted / (3.0 * twiceArea);
        polygon.halfPlanes_.reserve(vertices.size());
        for (std::size_t i = 0; i < vertices.size(); ++i)
        {
            const Eigen::Vector2d edge = vertices[(i + 1) % vertices.size()] - vertices[i];
            polygon.halfPlanes_.push_back(HalfPlane::through(vertices[i], Eigen::Vector2d(edge.y(), -edge.x())));
        }
        polygon.vertices_ = std::move(vertices);
        return polygon;
    }

    ConvexPolygon ConvexPolygon::fromHalfPlanes(const std::vector<HalfPlane> &halfPlanes, const Box2 &bounds)
    {
        if (bounds.isEmpty() || !bounds.min().allFinite() || !bounds.max().allFinite())
            return {};
        Points vertices = boxVertices(bounds);
        for (const auto &h : halfPlanes)
        {
            const double norm = h.normal.norm();
            if (!std::isfinite(norm) || !std::isfinite(h.offset))
                return {};
            if (norm < 1e-15)
            {
                if (h.offset < 0.0)  // 0 . x <= negative: contradictory
                    return {};
                continue;
            }
            vertices = clip(vertices, h.normal / norm, h.offset / norm);
            if (vertices.size() < 3)
                return {};
        }
        return fromConvexVertices(std::move(vertices));
    }

    ConvexPolygon ConvexPolygon::fromPoints(const std::vector<Eigen::Vector2d> &points)
    {
        Points sorted;
        sorted.reserve(points.size());
        for (const auto &p : points)
        {
            if (!p.allFinite())
                return {};
            sorted.push_back(p);
        }
        if (sorted.size() < 3)
            return {};
        std::sort(sorted.begin(), sorted.end(),
                  [](const Eigen::Vector2d &a, const Eigen::Vector2d &b)
                  { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
        // Andrew's monotone chain: lower hull then upper hull, counter-clockwise.
        Points hull(2 * sorted.size());
        std::size_t k = 0;
        auto build = [&](auto begin, auto end, std::size_t floor)
        {
            for (auto it = begin; it != end; ++it)
            {
                while (k >= floor + 2 && cross(hull[k - 1] - hull[k - 2], *it - hull[k - 2]) <= 0.0)
                    --k;
                hull[k++] = *it;
            }
        };
        build(sorted.begin(), sorted.end(), 0);
        build(sorted.rbegin() + 1, sorted.rend(), k - 1);
        hull.resize(k > 1 ? k - 1 : k);
        return fromConvexVertices(std::move(hull));
    }

    ConvexPolygon ConvexPolygon::fromBox(const Box2 &box)
    {
        return fromHalfPlanes({}, box);
    }

    ConvexPolygon ConvexPolygon::fromOrientedBox(const Eigen::Vector2d &center, const Eigen::Vector2d &size, double yaw)
    {
        if (!(size.x() > 0.0 && size.y() > 0.0) || !std::isfinite(yaw) || !center.allFinite())
            return {};
        const Pose2 pose(center, yaw);
        const Eigen::Vector2d h = 0.5 * size;
        return fromConvexVertices({pose.transform({-h.x(), -h.y()}), pose.transform({h.x(), -h.y()}),
                                   pose.transform({h.x(), h.y()}), pose.transform({-h.x(), h.y()})});
    }

    Eigen::MatrixX2d ConvexPolygon::A() const
    {
        Eigen::MatrixX2d a(halfPlanes_.size(), 2);
        for (std::size_t i = 0; i < halfPlanes_.size(); ++i)
            a.row(static_cast<Eigen::Index>(i)) = halfPlanes_[i].normal.transpose();
        return a;
    }

    Eigen::VectorXd ConvexPolygon::b() const
    {
        Eigen::VectorXd v(halfPlanes_.size());
        for (std::size_t i = 0; i < halfPlanes_.size(); ++i)
            v[static_cast<Eigen::Index>(i)] = halfPlanes_[i].offset;
        return v;
    }

    Box2 ConvexPolygon::boundingBox() const
    {
        Box2 box;  // empty
        for (const auto &v : vertices_)
            box.extend(v);
        return box;
    }

    ChebyshevBall ConvexPolygon::chebyshevBall() const
    {
        // maximise r subject to a_i . c + r <= b_i (unit rows): a bounded 3-variable LP, whose optimum lies at a
        // vertex where three constraints are active. Polygons here have few edges, so enumerate the triples.
        ChebyshevBall best;
        if (isEmpty())
            return best;
        best.center = centroid_;
        best.radius = std::max(0.0, slack(centroid_));
        const std::size_t m = halfPlanes_.size();
        for (std::size_t i = 0; i < m; ++i)
            for (std::size_t j = i + 1; j < m; ++j)
                for (std::size_t k = j + 1; k < m; ++k)
                {
                    Eigen::Matrix3d lhs;
                    Eigen::Vector3d rhs;
                    const std::size_t rows[3] = {i, j, k};
                    for (int r = 0; r < 3; ++r)
                    {
                        const HalfPlane &h = halfPlanes_[rows[r]];
                        lhs.row(r) << h.normal.x(), h.normal.y(), 1.0;
                        rhs[r] = h.offset;
                    }
                    if (std::abs(lhs.determinant()) < 1e-12)
                        continue;
                    const Eigen::Vector3d sol = lhs.partialPivLu().solve(rhs);
                    const Eigen::Vector2d c = sol.head<2>();
                    if (sol[2] > best.radius && slack(c) >= sol[2] - 1e-9)
                        best = {c, std::min(sol[2], slack(c))};
                }
        return best;
    }

    double ConvexPolygon::slack(const Eigen::Vector2d &p) const
    {
        if (isEmpty() || !p.allFinite())
            return -std::numeric_limits<double>::infinity();
        double s = std::numeric_limits<double>::infinity();
        for (const auto &h : halfPlanes_)
            s = std::min(s, h.slack(p));
        return s;
    }

    ConvexPolygon ConvexPolygon::intersection(const ConvexPolygon &other) const
    {
        if (isEmpty() || other.isEmpty())
            return {};
        Points vertices = vertices_;
        for (const auto &h : other.halfPlanes_)
        {
            vertices = clip(vertices, h.normal, h.offset);
            if (vertices.size() < 3)
                return {};
        }
        return fromConvexVertices(std::move(vertices));
    }

    bool ConvexPolygon::overlaps(const ConvexPolygon &other, double minArea) const
    {
        if (isEmpty() || other.isEmpty() || !boundingBox().intersects(other.boundingBox()))
            return false;
        return intersection(other).area() > minArea;
    }

    double ConvexPolygon::footprintSlack(const Footprint &footprint, const Pose2 &pose) const
    {
        if (isEmpty())
            return -std::numeric_limits<double>::infinity();
        const Eigen::Matrix2d r = pose.rotation();
        const Eigen::Vector2d t = pose.position();
        double s = std::numeric_limits<double>::infinity();
        for (const auto &v : footprint.vertices())
            s = std::min(s, slack(t + r * v));
        return s;
    }

    bool ConvexPolygon::containsFootprint(const Footprint &footprint, const Pose2 &pose, double tolerance) const
    {
        return footprintSlack(footprint, pose) >= -tolerance;
    }

    std::vector<HalfPlane> ConvexPolygon::footprintPositionRows(const Footprint &footprint, double yaw,
                                                                double clearance) const
    {
        const Eigen::Matrix2d r = Pose2(0.0, 0.0, yaw).rotation();
        std::vector<HalfPlane> rows;
        rows.reserve(halfPlanes_.size());
        for (const HalfPlane &h : halfPlanes_)
            rows.push_back({h.normal, h.offset - supportRange(footprint, r, h.normal).second - clearance});
        return rows;
    }

    FootprintPlacement ConvexPolygon::bestFootprintPlacement(const Footprint &footprint, int yawSamples) const
    {
        return bestFootprintPlacement(footprint, yawSamples, {});
    }

    FootprintPlacement ConvexPolygon::bestFootprintPlacement(const Footprint &footprint, int yawSamples,
                                                             const std::vector<double> &moreYaws) const
    {
        // At a fixed heading the footprint fits at p iff a_j . p <= b_j - max_i a_j . R v_i for every row: the
        // polygon shrunk by the rotated footprint's support. Its Chebyshev centre is the best position.
        FootprintPlacement best;
        if (isEmpty() || (yawSamples < 1 && moreYaws.empty()))
            return best;
        const Box2 box = boundingBox();
        // This polygon's extent along each row's normal, from its lowest vertex to the row: the positions where
        // the footprint fits lie within it shrunk by the turned footprint's extent, so half of what is left bounds
        // the slack at a heading, and a heading that cannot beat the best so far is skipped unsolved.
        std::vector<double> lowest(halfPlanes_.size(), std::numeric_limits<double>::infinity());
        for (std::size_t j = 0; j < halfPlanes_.size(); ++j)
            for (const auto &v : vertices_)
                lowest[j] = std::min(lowest[j], halfPlanes_[j].normal.dot(v));
        std::vector<HalfPlane> rows(halfPlanes_.size());
        const int samples = std::max(yawSamples, 0);
        for (std::size_t k = 0; k < static_cast<std::size_t>(samples) + moreYaws.size(); ++k)
        {
            const double yaw = k < static_cast<std::size_t>(samples)
                                   ? -M_PI + 2.0 * M_PI * static_cast<double>(k) / samples
                                   : moreYaws[k - static_cast<std::size_t>(samples)];
            const Eigen::Matrix2d r = Pose2(0.0, 0.0, yaw).rotation();
            double halfWidth = std::numeric_limits<double>::infinity();
            for (std::size_t j = 0; j < halfPlanes_.size(); ++j)
            {
                const HalfPlane &h = halfPlanes_[j];
                const auto [low, high] = supportRange(footprint, r, h.normal);
                rows[j] = {h.normal, h.offset - high};
                halfWidth = std::min(halfWidth, 0.5 * (rows[j].offset - (lowest[j] - low)));
            }
            if (halfWidth < 0.0 || halfWidth + 1e-9 <= best.slack)
                continue;
            const ConvexPolygon feasible = fromHalfPlanes(rows, box);
            if (feasible.isEmpty())
                continue;
            const ChebyshevBall ball = feasible.chebyshevBall();
            if (ball.radius > best.slack)
                best = {Pose2(ball.center, yaw), ball.radius};
        }
        return best;
    }

    std::vector<double> ConvexPolygon::edgeHeadings() const
    {
        std::vector<double> headings;
        for (std::size_t i = 0; i < vertices_.size(); ++i)
        {
            const Eigen::Vector2d e = vertices_[(i + 1) % vertices_.size()] - vertices_[i];
            headings.push_back(std::atan2(e.y(), e.x()));
            headings.push_back(headings.back() + M_PI);
        }
        return headings;
    }

    Eigen::Vector2d ConvexPolygon::nearestPoint(const Eigen::Vector2d &p) const
    {
        if (isEmpty())
            throw std::invalid_argument("ConvexPolygon::nearestPoint: the polygon is empty");
        if (contains(p, 0.0))
            return p;
        Eigen::Vector2d best = vertices_.front();
        for (std::size_t i = 0; i < vertices_.size(); ++i)
        {
            const Eigen::Vector2d q = nearestPointOnSegment(p, vertices_[i], vertices_[(i + 1) % vertices_.size()]);
            if ((q - p).squaredNorm() < (best - p).squaredNorm())
                best = q;
        }
        return best;
    }

    ConvexPolygon ConvexPolygon::inflated(double distance) const
    {
        if (isEmpty())
            return {};
        std::vector<HalfPlane> rows = halfPlanes_;
        for (HalfPlane &h : rows)
            h.offset += distance;
        // A corner of interior angle a moves distance / sin(a / 2) out: the clipping box must hold that.
        double smallestSine = 1.0;
        const std::size_t n = vertices_.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            const Eigen::Vector2d in = (vertices_[i] - vertices_[(i + n - 1) % n]).normalized();
            const Eigen::Vector2d out = (vertices_[(i + 1) % n] - vertices_[i]).normalized();
            const double interior = M_PI - std::acos(std::clamp(in.dot(out), -1.0, 1.0));
            smallestSine = std::min(smallestSine, std::sin(0.5 * interior));
        }
        const double reach = 2.0 * distance / std::max(smallestSine, 1e-12) + 1.0;
        Box2 box = boundingBox();
        box.extend(box.min() - Eigen::Vector2d::Constant(reach));
        box.extend(box.max() + Eigen::Vector2d::Constant(reach));
        return fromHalfPlanes(rows, box);
    }

    ConvexPolygon ConvexPolygon::transformed(const Pose2 &pose) const
    {
        Points moved;
        moved.reserve(vertices_.size());
        for (const auto &v : vertices_)
            moved.push_back(pose.transform(v));
        return fromConvexVertices(std::move(moved));
    }

    double ConvexPolygon::minimumWidth() const
    {
        if (isEmpty())
            return 0.0;
        double width = std::numeric_limits<double>::infinity();
        for (const HalfPlane &row : halfPlanes())
        {
            double across = 0.0;
            for (const Eigen::Vector2d &v : vertices())
                across = std::max(across, row.slack(v));
            width = std::min(width, across);
        }
        return width;
    }
}  // namespace ompl_frtree
