#include "ompl_frtree/geometry/Footprint.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ompl_frtree
{
    namespace
    {
        // Vertices closer than this are the same vertex (m).
        constexpr double kSameVertex = 1e-12;
    }  // namespace

    bool Footprint::isValidShape(const std::vector<Eigen::Vector2d> &vertices, std::string *why)
    {
        auto fail = [why](const std::string &message)
        {
            if (why)
                *why = message;
            return false;
        };
        if (vertices.size() < 3)
            return fail("a footprint needs at least 3 vertices");
        for (const auto &v : vertices)
            if (!std::isfinite(v.x()) || !std::isfinite(v.y()))
                return fail("footprint vertices must be finite numbers");
        // A vertex repeated in a row (or the first repeated at the end) is one vertex: a zero-length edge has no
        // direction, and its turn would be lost from the total below.
        std::vector<Eigen::Vector2d> distinct;
        for (const auto &v : vertices)
            if (distinct.empty() || (v - distinct.back()).norm() > kSameVertex)
                distinct.push_back(v);
        while (distinct.size() > 1 && (distinct.front() - distinct.back()).norm() <= kSameVertex)
            distinct.pop_back();
        if (distinct.size() < 3)
            return fail("footprint is degenerate (zero area)");
        // Convex iff every turn has the same sign (collinear turns allowed), and the polygon is simple.
        int sign = 0;
        double turning = 0.0;
        const std::size_t n = distinct.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            const Eigen::Vector2d e1 = distinct[(i + 1) % n] - distinct[i];
            const Eigen::Vector2d e2 = distinct[(i + 2) % n] - distinct[(i + 1) % n];
            const double c = e1.x() * e2.y() - e1.y() * e2.x();
            turning += std::atan2(c, e1.dot(e2));
            if (std::abs(c) <= 1e-12 * e1.norm() * e2.norm())  // collinear, whatever the size of the shape
                continue;
            const int s = c > 0 ? 1 : -1;
            if (sign != 0 && s != sign)
                return fail("footprint is not convex");
            sign = s;
        }
        if (sign == 0 || std::abs(std::abs(turning) - 2.0 * M_PI) > 1e-6)
            return fail(sign == 0 ? "footprint is degenerate (zero area)" : "footprint is not convex");
        const ConvexPolygon polygon = ConvexPolygon::fromPoints(vertices);
        if (polygon.isEmpty() || polygon.area() < kMinimumArea)
        {
            std::ostringstream message;
            message << "footprint is too small: area below " << kMinimumArea << " m^2";
            return fail(message.str());
        }
        return true;
    }

    Footprint::Footprint(const std::vector<Eigen::Vector2d> &bodyVertices)
    {
        std::string why;
        if (!isValidShape(bodyVertices, &why))
            throw std::invalid_argument(why);
        polygon_ = ConvexPolygon::fromPoints(bodyVertices);
        const auto &v = polygon_.vertices();
        minimumWidth_ = polygon_.minimumWidth();
        for (const auto &p : v)
            circumscribedRadius_ = std::max(circumscribedRadius_, p.norm());
        originChordBound_ = 2.0 * std::max(0.0, polygon_.slack(Eigen::Vector2d::Zero()));
    }

    Footprint Footprint::box(double length, double width)
    {
        if (!(length > 0.0) || !(width > 0.0) || !std::isfinite(length) || !std::isfinite(width))
            throw std::invalid_argument("box footprint needs a positive finite length and width");
        // A box too small for the planner's tolerances is 'too small' whatever its sides, also below the distance
        // at which isValidShape merges its corners into fewer than 3 vertices (one message for every such box).
        if (length * width < kMinimumArea)
        {
            std::ostringstream message;
            message << "footprint is too small: area below " << kMinimumArea << " m^2";
            throw std::invalid_argument(message.str());
        }
        const double l = 0.5 * length, w = 0.5 * width;
        return Footprint({{-l, -w}, {l, -w}, {l, w}, {-l, w}});
    }

    Footprint Footprint::grown(double clearance) const
    {
        if (!(clearance >= 0.0) || !std::isfinite(clearance))
            throw std::invalid_argument("footprint clearance must be finite and non-negative");
        std::vector<HalfPlane> moved = polygon_.halfPlanes();
        for (HalfPlane &h : moved)
            h.offset += clearance;
        const double reach = 2.0 * (circumscribedRadius_ + clearance) + 1.0;  // bounds the moved half-planes
        const Box2 bounds(Eigen::Vector2d::Constant(-reach), Eigen::Vector2d::Constant(reach));
        return Footprint(ConvexPolygon::fromHalfPlanes(moved, bounds).vertices());
    }

    std::vector<Eigen::Vector2d> Footprint::verticesAt(const Pose2 &pose) const
    {
        std::vector<Eigen::Vector2d> world;
        world.reserve(vertices().size());
        const Eigen::Matrix2d r = pose.rotation();
        for (const auto &v : vertices())
            world.push_back(pose.position() + r * v);
        return world;
    }

    ConvexPolygon Footprint::polygonAt(const Pose2 &pose) const
    {
        return polygon_.transformed(pose);
    }
}  // namespace ompl_frtree
