#ifndef OMPL_FRTREE_DECOMPOSITION_VISIBLE_BOUNDARY_
#define OMPL_FRTREE_DECOMPOSITION_VISIBLE_BOUNDARY_

#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Scan.h"

namespace ompl_frtree
{
    /** \brief True iff \e scan covers the full circle (its wrap-around gap is at most 1.5 mean beam steps): then
        visibleBoundaryPoints() closes it around, and otherwise along its field of view's edges. */
    bool coversFullCircle(const Scan &scan);

    /** \brief True iff the disc of \e radius about \e centre lies inside what \e scan saw free: within its field
        of view, and nearer the sensor than every beam (its range, or maxRange for no return) whose angle is in the
        disc's angular extent or next to it, by \e radius. A disc holding the sensor is not seen free. */
    bool seesFreeDisc(const Scan &scan, const Eigen::Vector2d &centre, double radius);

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
        when angles and ranges differ in size, when \e beamGapShare is negative or not finite, or when the filling
        would exceed 10 million points.

        With \e beamGapShare above 0, every hit point first moves towards the sensor by that share of the gap
        between neighbouring beams at its range (its range times the mean angle between beams): between two beams
        the boundary is a straight line, and an obstacle's corner there can stand out of it by about half that gap,
        more than a fixed margin covers at long range (4.4 cm at 5 m with 720 beams). Near the sensor the boundary
        then stays where the beams hit; far off it keeps the clearance the corners need. Between neighbouring beams
        the boundary then also keeps the nearer range up to the farther beam's ray and runs out along that ray: at a
        shadow edge (a jump in range) what hides behind the nearer return can reach sideways up to that ray. */
    std::vector<Eigen::Vector2d> visibleBoundaryPoints(const Scan &scan, double spacing = 0.03,
                                                       const ConvexPolygon &knownFree = ConvexPolygon(),
                                                       double beamGapShare = 0.0);
}  // namespace ompl_frtree

#endif
