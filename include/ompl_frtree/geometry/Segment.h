#ifndef OMPL_FRTREE_GEOMETRY_SEGMENT_
#define OMPL_FRTREE_GEOMETRY_SEGMENT_

#include <algorithm>

#include <Eigen/Core>

namespace ompl_frtree
{
    /** \brief The parameter t in [0, 1] of the point a + t (b - a) of segment [a, b] nearest \e p (0 when the segment
        is a point). */
    inline double nearestSegmentParameter(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        const Eigen::Vector2d d = b - a;
        const double lengthSquared = d.squaredNorm();
        return lengthSquared > 0.0 ? std::clamp((p - a).dot(d) / lengthSquared, 0.0, 1.0) : 0.0;
    }

    /** \brief The point of segment [a, b] nearest \e p. */
    inline Eigen::Vector2d nearestPointOnSegment(const Eigen::Vector2d &p, const Eigen::Vector2d &a,
                                                 const Eigen::Vector2d &b)
    {
        return a + nearestSegmentParameter(p, a, b) * (b - a);
    }

    /** \brief The distance from \e p to segment [a, b]. */
    inline double pointSegmentDistance(const Eigen::Vector2d &p, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        return (nearestPointOnSegment(p, a, b) - p).norm();
    }
}  // namespace ompl_frtree

#endif
