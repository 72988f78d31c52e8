#ifndef OMPL_FRTREE_TREE_NARROW_PASSAGE_
#define OMPL_FRTREE_TREE_NARROW_PASSAGE_

#include "ompl_frtree/geometry/ConvexPolygon.h"

namespace ompl_frtree
{
    /** \brief The narrow passage test of the paper (Fig. 3c): the length of the shortest segment between two
        vertices of \e intersection (= \e from ∩ \e to) that separates \e from ∪ \e to and meets the reference
        path C(from) -> C(intersection) -> C(to). Only vertices on both boundaries (where the boundaries of the
        two regions cross, up to \e tolerance) can end such a segment: any other vertex of the intersection is
        interior to the union. Returns 0 when the intersection is empty and +infinity when no such segment
        exists (no constriction between the regions, e.g. one contains the other). */
    double narrowPassageWidth(const ConvexPolygon &from, const ConvexPolygon &to, const ConvexPolygon &intersection,
                              double tolerance);

    /** \brief The distance between the closed segments \e a0 -> \e a1 and \e b0 -> \e b1 (0 when they cross;
        either may be a single point). */
    double segmentDistance(const Eigen::Vector2d &a0, const Eigen::Vector2d &a1, const Eigen::Vector2d &b0,
                           const Eigen::Vector2d &b1);
}  // namespace ompl_frtree

#endif
