#ifndef OMPL_FRTREE_DECOMPOSITION_LINE_SEGMENT_DECOMPOSITION_
#define OMPL_FRTREE_DECOMPOSITION_LINE_SEGMENT_DECOMPOSITION_

#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"

namespace ompl_frtree
{
    /** \brief Parameters of the line-segment decomposition (Liu et al. 2017). */
    struct DecompositionParams
    {
        double halfWidth{1.0};   ///< local box: half-width beside the segment (m)
        double extension{0.3};   ///< local box: extension before the start and after the end (m)
        double margin{0.03};     ///< every half-plane is pulled in by this much: safety against sparse points (m)
        double seedRadius{0.1};  ///< seed variant: initial disc radius (m)
    };

    /** \brief Convex free region around a segment or a point, excluding a set of obstacle points
        (safe flight corridor decomposition in 2D, see docs and shared algorithm notes). */
    class LineSegmentDecomposition
    {
    public:
        /** \brief Throws std::invalid_argument naming the parameter when \e params is invalid. */
        explicit LineSegmentDecomposition(const DecompositionParams &params = DecompositionParams());

        /** \brief The region around segment \e p1 -> \e p2: no obstacle point strictly inside; contains the
            segment when the segment is at least margin away from every point; always bounded by the local box. */
        ConvexPolygon decompose(const Eigen::Vector2d &p1, const Eigen::Vector2d &p2,
                                const std::vector<Eigen::Vector2d> &obstacles) const;

        /** \brief The seed variant: a region grown from a small disc at \e p, inside a square of half-size
            \e halfSize around it. */
        ConvexPolygon seed(const Eigen::Vector2d &p, const std::vector<Eigen::Vector2d> &obstacles,
                           double halfSize) const;

        /** \brief The parameters in use. */
        const DecompositionParams &params() const { return params_; }

    private:
        DecompositionParams params_;
    };
}  // namespace ompl_frtree

#endif
