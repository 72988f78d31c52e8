#ifndef OMPL_FRTREE_DECOMPOSITION_REGION_SEQUENCE_BUILDER_
#define OMPL_FRTREE_DECOMPOSITION_REGION_SEQUENCE_BUILDER_

#include <array>
#include <vector>

#include "ompl_frtree/decomposition/LineSegmentDecomposition.h"
#include "ompl_frtree/geometry/Scan.h"

namespace ompl_frtree
{
    /** \brief The free regions {Q_A, Q_B, Q_C} along one interesting direction and the replan point C(Q_B). */
    struct RegionSequence
    {
        std::array<ConvexPolygon, 3> regions;   ///< Q_A, Q_B, Q_C
        Eigen::Vector2d replanPoint{0.0, 0.0};  ///< C(Q_B)

        /** \brief True iff every region is non-empty and consecutive regions overlap with non-empty interior. */
        bool isValid() const;
    };

    /** \brief Parameters of the region sequence along a direction. */
    struct RegionSequenceParams
    {
        double maxLength{3.0};  ///< the sub-segments are fractions of d = min(free length, maxLength)
        std::array<std::array<double, 2>, 3> fractions{{{0.05, 0.45}, {0.40, 0.70}, {0.65, 0.90}}};
        DecompositionParams decomposition;  ///< for each region
    };

    /** \brief Builds the three overlapping convex regions along a direction (paper Fig. 3b). */
    class RegionSequenceBuilder
    {
    public:
        /** \brief Throws std::invalid_argument naming the parameter when \e params is invalid. */
        explicit RegionSequenceBuilder(const RegionSequenceParams &params = RegionSequenceParams());

        /** \brief The sequence along the ray from \e origin at world angle \e angle with free length \e length,
            excluding \e obstacles (see visibleBoundaryPoints()). */
        RegionSequence build(const Eigen::Vector2d &origin, double angle, double length,
                             const std::vector<Eigen::Vector2d> &obstacles) const;

        /** \brief The decomposition used for each region (also serves seed regions for V and D). */
        const LineSegmentDecomposition &decomposition() const { return decomposition_; }

        /** \brief The parameters in use. */
        const RegionSequenceParams &params() const { return params_; }

    private:
        RegionSequenceParams params_;
        LineSegmentDecomposition decomposition_;
    };

    /** \brief The obstacle points that bound what \e scan saw free: every hit point, the end point at maximum
        range of every no-return beam, and points filled in along each shadow edge (a range discontinuity between
        neighbouring beams) and along the max-range arc, no more than \e spacing apart. A region that excludes
        them all stays (up to the spacing) inside the scan's visible free space, so an obstacle hidden in a
        shadow is never inside a free region. */
    std::vector<Eigen::Vector2d> visibleBoundaryPoints(const Scan &scan, double spacing = 0.05);
}  // namespace ompl_frtree

#endif
