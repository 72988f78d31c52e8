#include "ompl_frtree/tree/NarrowPassage.h"

#include <algorithm>
#include <limits>

#include "ompl_frtree/geometry/Segment.h"

namespace ompl_frtree
{
    namespace
    {
        double cross(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return a.x() * b.y() - a.y() * b.x();
        }

        // True iff each segment's end points lie strictly on opposite sides of the other's line.
        bool properlyCross(const Eigen::Vector2d &a0, const Eigen::Vector2d &a1, const Eigen::Vector2d &b0,
                           const Eigen::Vector2d &b1)
        {
            const double o1 = cross(a1 - a0, b0 - a0);
            const double o2 = cross(a1 - a0, b1 - a0);
            const double o3 = cross(b1 - b0, a0 - b0);
            const double o4 = cross(b1 - b0, a1 - b0);
            return o1 * o2 < 0.0 && o3 * o4 < 0.0;
        }

        bool meetsPolyline(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const std::vector<Eigen::Vector2d> &line,
                           double tolerance)
        {
            for (std::size_t i = 1; i < line.size(); ++i)
                if (segmentDistance(a, b, line[i - 1], line[i]) <= tolerance)
                    return true;
            return false;
        }
    }  // namespace

    double segmentDistance(const Eigen::Vector2d &a0, const Eigen::Vector2d &a1, const Eigen::Vector2d &b0,
                           const Eigen::Vector2d &b1)
    {
        if (properlyCross(a0, a1, b0, b1))
            return 0.0;
        return std::min({pointSegmentDistance(a0, b0, b1), pointSegmentDistance(a1, b0, b1),
                         pointSegmentDistance(b0, a0, a1), pointSegmentDistance(b1, a0, a1)});
    }

    double narrowPassageWidth(const ConvexPolygon &from, const ConvexPolygon &to, const ConvexPolygon &intersection,
                              double tolerance)
    {
        if (intersection.isEmpty())
            return 0.0;
        std::vector<Eigen::Vector2d> crossings;
        for (const Eigen::Vector2d &v : intersection.vertices())
            if (from.slack(v) <= tolerance && to.slack(v) <= tolerance)
                crossings.push_back(v);
        const std::vector<Eigen::Vector2d> reference{from.centroid(), intersection.centroid(), to.centroid()};
        double shortest = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < crossings.size(); ++i)
            for (std::size_t j = i + 1; j < crossings.size(); ++j)
            {
                const double length = (crossings[j] - crossings[i]).norm();
                if (length < shortest && meetsPolyline(crossings[i], crossings[j], reference, tolerance))
                    shortest = length;
            }
        return shortest;
    }
}  // namespace ompl_frtree
