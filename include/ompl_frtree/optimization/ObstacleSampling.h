#ifndef OMPL_FRTREE_OPTIMIZATION_OBSTACLE_SAMPLING_
#define OMPL_FRTREE_OPTIMIZATION_OBSTACLE_SAMPLING_

#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    /** \brief Points on the boundary of everything a known World blocks, no more than \e spacing apart along it:
        the outlines of its circles, boxes and polygons, its bounds (walls), and the edges between occupied and free
        grid cells (and the grid's outer edges of occupied cells). Only points inside \e roi are returned (all when
        \e roi is empty). With \e spacing at most twice the decomposition's margin, a LineSegmentDecomposition
        region that excludes these points with its margin never crosses an obstacle boundary (see
        DecompositionParams::margin). Throws std::invalid_argument if \e spacing is not positive and finite or
        the sampling would exceed \e maxPoints points. */
    std::vector<Eigen::Vector2d> sampleObstacleBoundaries(const World &world, double spacing, const Box2 &roi = Box2(),
                                                          std::size_t maxPoints = 10000000);
}  // namespace ompl_frtree

#endif
