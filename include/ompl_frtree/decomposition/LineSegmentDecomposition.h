#ifndef OMPL_FRTREE_DECOMPOSITION_LINE_SEGMENT_DECOMPOSITION_
#define OMPL_FRTREE_DECOMPOSITION_LINE_SEGMENT_DECOMPOSITION_

#include <limits>
#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"

namespace ompl_frtree
{
    /** \brief Parameters of the line-segment decomposition (Liu et al. 2017). */
    struct DecompositionParams
    {
        double halfWidth{1.0};  ///< local box: half-width beside the segment (m)
        double extension{0.3};  ///< local box: extension before the start and after the end (m)
        /** \brief Clearance (m): every obstacle half-plane is pulled in by this much, so every obstacle point is at
            least margin from the region. With points no more than 2 margin apart along a boundary (the default
            TreeParams::boundarySpacing 0.03 < 2 x 0.02), no region can cross the boundary between them; with
            OptimizerParams::margin's 5 mm more for the footprint, 2.5 cm in all from what was seen, which leaves a
            0.4 m wide robot through a 0.45 m gap. */
        double margin{0.02};
        double seedRadius{0.1};  ///< seed variant: the disc it starts from; contained when the points are clear of it
        /** \brief Largest initial short semi-axis of the ellipse around a segment (m): the ellipse starts as the
            disc through the end points, no wider than this across the segment. A thin ellipse makes the tangent
            half-planes at points beside the segment nearly parallel to it, so a segment through a narrow gap
            gets a strip as wide as the gap rather than a lens that narrows on both sides of it.
            Infinity gives the plain disc of Liu et al. */
        double maxShortAxis{0.3};
    };

    /** \brief Convex free region around a segment or a point, excluding a set of obstacle points
        (safe flight corridor decomposition in 2D, see the shared algorithm notes).

        For a segment p1 -> p2 (length L, frame u along it from its midpoint, v across):
        1. keep the points with |u| <= L/2 + extension + margin and |v| <= halfWidth + margin (the local box,
           grown by margin because points just outside it can still be that close to the region);
        2. the ellipse has semi-axes a = L/2 (through both end points) and b = min(a, maxShortAxis);
        3. its short semi-axis b shrinks until no point is strictly inside: b = min |v| / sqrt(1 - (u/a)^2);
        4. while points remain: for the one nearest in the ellipse metric, o, the half-plane tangent to the
           ellipse inflated to o, pulled in by margin; every point on or beyond the (unshifted) tangent is then
           excluded with clearance and dropped. When the pulled-in line would cut the segment although o is at
           least margin from it, the half-plane is normal to the direction from the segment's nearest point to o
           instead, so the segment always stays inside;
        5. clip by the local box (|u| <= L/2 + extension, |v| <= halfWidth).
        No point is then strictly inside and every point in the grown box is at least margin from the region; the
        region contains the segment when every point is at least margin from it; it is always bounded by the local
        box. One pass, no solver: O(points in the box x half-planes). Non-finite obstacle points are ignored. */
    class LineSegmentDecomposition
    {
    public:
        /** \brief Throws std::invalid_argument naming the parameter when \e params is invalid. */
        explicit LineSegmentDecomposition(const DecompositionParams &params = DecompositionParams());

        /** \brief The region around segment \e p1 -> \e p2: no obstacle point strictly inside; contains the
            segment when the segment is at least margin away from every point; always bounded by the local box.
            May be empty (a point on the segment with margin > 0). Throws std::invalid_argument for a non-finite
            end point. */
        ConvexPolygon decompose(const Eigen::Vector2d &p1, const Eigen::Vector2d &p2,
                                const std::vector<Eigen::Vector2d> &obstacles) const;

        /** \brief The seed variant: a region grown from the disc of radius seedRadius at \e p (step 4 straight
            away: the disc metric orders points by distance to \e p), inside the axis-aligned square of half-size
            \e halfSize around it. Contains the disc of radius min(d - margin, halfSize) around \e p, d the distance to
            the nearest point. Throws std::invalid_argument for a non-finite \e p or \e halfSize not positive. */
        ConvexPolygon seed(const Eigen::Vector2d &p, const std::vector<Eigen::Vector2d> &obstacles,
                           double halfSize) const;

        /** \brief The parameters in use. */
        const DecompositionParams &params() const { return params_; }

    private:
        DecompositionParams params_;
    };
}  // namespace ompl_frtree

#endif
