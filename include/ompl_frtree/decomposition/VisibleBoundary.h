#ifndef OMPL_FRTREE_DECOMPOSITION_VISIBLE_BOUNDARY_
#define OMPL_FRTREE_DECOMPOSITION_VISIBLE_BOUNDARY_

#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Scan.h"

namespace ompl_frtree
{
    /** \brief The obstacle points that bound what \e scan saw free: every hit point, the end point at maximum
        range of every no-return beam, and points filled in wherever two neighbouring end points are more than
        \e spacing apart: along the segment between them (a shadow edge at a range discontinuity, including
        hit <-> no-return transitions, and a sparse surface) or, between two no-return beams, along the max-range
        arc. With a limited field of view, also along its two edge rays out to the first and last end points, and
        around the unseen side: along the boundary of \e knownFree when it holds the sensor strictly inside (free
        space the sensor did not see, such as the robot's own place: what the robot stands on is free), else on the
        circle of radius \e spacing about the sensor (the sensor saw nothing outside the fov; its own position
        stays free). The edge rays start where that closing meets them. So consecutive boundary points are at most
        \e spacing apart around the scan's visibility polygon (united with \e knownFree), and a region keeping
        more than spacing / 2 from every point (DecompositionParams::margin) stays inside what the scan saw free or
        \e knownFree holds: an obstacle hidden in a shadow or behind the sensor is never inside it. \e knownFree
        is ignored for a full-circle scan. Throws std::invalid_argument when \e spacing is not positive and finite,
        when angles and ranges differ in size, or when the filling would exceed 10 million points. */
    /** \brief True iff \e scan covers the full circle (its wrap-around gap is at most 1.5 mean beam steps): then
        visibleBoundaryPoints() closes it around, and otherwise along its field of view's edges. */
    bool coversFullCircle(const Scan &scan);

    /** \brief True iff the disc of \e radius about \e centre lies inside what \e scan saw free: within its field
        of view, and nearer the sensor than every beam (its range, or maxRange for no return) whose angle is in the
        disc's angular extent or next to it, by \e radius. A disc holding the sensor is not seen free. */
    bool seesFreeDisc(const Scan &scan, const Eigen::Vector2d &centre, double radius);

    std::vector<Eigen::Vector2d> visibleBoundaryPoints(const Scan &scan, double spacing = 0.03,
                                                       const ConvexPolygon &knownFree = ConvexPolygon());
}  // namespace ompl_frtree

#endif
