#ifndef OMPL_FRTREE_DECOMPOSITION_REGION_SEQUENCE_BUILDER_
#define OMPL_FRTREE_DECOMPOSITION_REGION_SEQUENCE_BUILDER_

#include <array>
#include <vector>

#include "ompl_frtree/decomposition/LineSegmentDecomposition.h"
#include "ompl_frtree/decomposition/VisibleBoundary.h"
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

    /** \brief Parameters of the region sequence along a direction.

        Region k is the line-segment decomposition of the sub-segment [fractions[k][0] d, fractions[k][1] d] of the
        ray, d = min(free length, maxLength). The defaults are the authors' ([0.05, 0.45], [0.40, 0.70],
        [0.65, 0.90] of at most 3 m): consecutive sub-segments share 5% of d (0.15 m at 3 m), which both regions
        contain strictly when the ray is free, so their intersection has an interior; Q_C stops 10% short of the
        free length, clear of whatever ended it. */
    struct RegionSequenceParams
    {
        double maxLength{3.0};  ///< the sub-segments are fractions of d = min(free length, maxLength) (m)
        /** \brief Sub-segments as fractions of d: each in [0, 1], start < end, and each start before the previous
            end (overlap) and after the previous start. */
        std::array<std::array<double, 2>, 3> fractions{{{0.05, 0.45}, {0.40, 0.70}, {0.65, 0.90}}};
        /** \brief When two consecutive regions do not overlap (a point between them), the later sub-segment's
            start moves halfway back to the previous start, at most this many times, before the sequence is left
            invalid. */
        int maxRepairs{3};
        /** \brief The hand-over Q_A -> Q_B must hold the robot: when Q_A ∩ Q_B is smaller than this (m^2) or
            narrower than handOverWidth, Q_B's sub-segment reaches back as in a repair (at most maxRepairs times),
            so the lens between the two regions grows toward Q_A where the ray is clear. 0 (with handOverWidth 0):
            only an empty overlap is repaired. */
        double handOverArea{0.0};
        /** \brief The least width (between parallel supporting lines) of Q_A ∩ Q_B before Q_B reaches back (m). */
        double handOverWidth{0.0};
        /** \brief Direction-aware regions: when Q_A, Q_B or Q_C is narrower than this (m), each region in turn is
            grown again around its sub-segment turned by +-tiltStep, +-2 tiltStep, ... +-tiltSteps tiltStep (about
            its start for Q_A, which must keep the robot, about its middle for Q_B and Q_C), and the turn that
            widens the narrowest region most is kept, as long as consecutive regions still overlap (and the
            hand-over keeps handOverArea and handOverWidth). A ray that crosses a gap between two obstacles
            obliquely gets regions narrower than the gap, about its width times the cosine of the angle; turned
            ones run through it. 0: off, the regions of the paper. */
        double tiltWidth{0.0};
        double tiltStep{0.2618};            ///< the turn between two tried sub-segments (rad, 15 degrees)
        int tiltSteps{3};                   ///< turns tried on each side
        DecompositionParams decomposition;  ///< for each region
    };

    /** \brief Builds the three overlapping convex regions along a direction (paper Fig. 3b). */
    class RegionSequenceBuilder
    {
    public:
        /** \brief Throws std::invalid_argument naming the parameter when \e params is invalid. */
        explicit RegionSequenceBuilder(const RegionSequenceParams &params = RegionSequenceParams());

        /** \brief The sequence along the ray from \e origin at world angle \e angle with free length \e length,
            excluding \e obstacles (see visibleBoundaryPoints()). Consecutive regions are repaired to overlap
            (see RegionSequenceParams::maxRepairs), Q_A and Q_B to overlap by handOverArea and handOverWidth; a
            sequence that still has an empty region or overlap is returned with isValid() false, for the tree to
            prune. The replan point is C(Q_B), or the middle of Q_B's sub-segment when Q_B is empty. Throws
            std::invalid_argument for a non-finite origin or angle, or a length that is NaN or negative. */
        RegionSequence build(const Eigen::Vector2d &origin, double angle, double length,
                             const std::vector<Eigen::Vector2d> &obstacles) const;

        /** \brief The sequence along the polyline \e way (at least two finite points), as build() along a ray:
            the sub-segments are the same fractions of its length d (at most maxLength), each region grown around
            the chord between a sub-segment's ends. build() is this along the ray's segment. Throws
            std::invalid_argument for fewer than two points or a non-finite one. */
        RegionSequence buildAlong(const std::vector<Eigen::Vector2d> &way,
                                  const std::vector<Eigen::Vector2d> &obstacles) const;

        /** \brief The decomposition used for each region (also serves seed regions for V and D). */
        const LineSegmentDecomposition &decomposition() const { return decomposition_; }

        /** \brief The parameters in use. */
        const RegionSequenceParams &params() const { return params_; }

    private:
        class ArcLength;

        /** \brief build() and buildAlong() after their checks, along \e path. */
        RegionSequence along(const ArcLength &path, const std::vector<Eigen::Vector2d> &obstacles) const;

        /** \brief How well the sequence holds the robot: the least width of Q_A, Q_B and Q_C over tiltWidth (0
            when one is empty); 1 or more holds it. */
        double fit(const RegionSequence &sequence) const;

        /** \brief Turns the regions of a sequence too narrow for the robot (RegionSequenceParams::tiltWidth). */
        void tilt(RegionSequence &sequence, const std::array<std::array<Eigen::Vector2d, 2>, 3> &segments,
                  const std::vector<Eigen::Vector2d> &obstacles) const;

        RegionSequenceParams params_;
        LineSegmentDecomposition decomposition_;
    };

}  // namespace ompl_frtree

#endif
