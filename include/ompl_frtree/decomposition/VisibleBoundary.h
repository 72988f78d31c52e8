#ifndef OMPL_FRTREE_DECOMPOSITION_VISIBLE_BOUNDARY_
#define OMPL_FRTREE_DECOMPOSITION_VISIBLE_BOUNDARY_

#include <vector>

#include "ompl_frtree/geometry/Scan.h"

namespace ompl_frtree
{
    /** \brief The obstacle points that bound what \e scan saw free: every hit point, the end point at maximum
        range of every no-return beam, and points filled in wherever two neighbouring end points are more than
        \e spacing apart: along the segment between them (a shadow edge at a range discontinuity, including
        hit <-> no-return transitions, and a sparse surface) or, between two no-return beams, along the max-range
        arc. With a limited field of view, also along its two edge rays from \e spacing out
        to the first and last end points, and around the unseen side on the circle of radius \e spacing about the
        sensor (the sensor saw nothing outside the fov; its own position stays free). So consecutive boundary points are
       at most \e spacing apart around the scan's visibility polygon, and a region keeping more than spacing / 2 from
        every point (DecompositionParams::margin) stays inside what the scan saw free: an obstacle hidden in a
        shadow is never inside it. Throws std::invalid_argument when \e spacing is not positive and finite, when
        angles and ranges differ in size, or when the filling would exceed 10 million points. */
    std::vector<Eigen::Vector2d> visibleBoundaryPoints(const Scan &scan, double spacing = 0.05);
}  // namespace ompl_frtree

#endif
