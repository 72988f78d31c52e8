#ifndef OMPL_FRTREE_PERCEPTION_INTERESTING_DIRECTION_EXTRACTOR_
#define OMPL_FRTREE_PERCEPTION_INTERESTING_DIRECTION_EXTRACTOR_

#include <optional>
#include <vector>

#include "ompl_frtree/perception/FeaturePointExtractor.h"

namespace ompl_frtree
{
    /** \brief Which of the paper's rules produced a direction. (Rule 1, a smooth surface, produces none.) */
    enum class DirectionRule
    {
        DepthJump,      ///< rule 2: a jump in depth between two feature points
        FreeGapMiddle,  ///< rule 3, gap angle <= theta0: one direction in the middle
        FreeGapSide,    ///< rule 3, gap angle > theta0: one of the two directions near the sides
        Goal,           ///< the goal is in line of sight
        Sampled,        ///< one of DirectionParams::sampledDirections evenly spread directions (an addition)
        Guide           ///< along the way of least cost-to-go, as far as the scan sees it (ExpansionView::guideWay)
    };

    /** \brief Parameters of interesting direction extraction. */
    struct DirectionParams
    {
        double theta0{M_PI / 2.0};         ///< rule 3: wider free gaps get two directions, one near each side (rad)
        double bias{0.15};                 ///< alpha: offset of every side direction toward free space (rad)
        double minAngle{0.5};              ///< directions closer than this are merged, the longer free one kept (rad)
        double minGapWidth{0.2};           ///< rule 3 needs the two points further apart than this (m): no dropouts
        double freeLengthHalfAngle{0.05};  ///< freeLength is the smallest range within this of the angle (rad)
        /** \brief This many directions evenly spread over the full circle (world angles 2 pi k / n) are appended
            to the rules' directions, unmerged, so that a passage the feature points do not point at can still be
            explored; 0 (the paper) adds none. DynamicTreeUpdate uses them only where the rules' children are all
            pruned. 36 (10 degrees apart): on the 29 lattice-feasible 1.0 / m^2 forests of seeds 1-30, FRTree
            reached 18 with none and 26 with 36. */
        unsigned int sampledDirections{36};
        DiscontinuityParams discontinuity;  ///< rule 1/2: what breaks a surface (depth jumps) between beams
    };

    /** \brief An interesting direction: a ray from the scan origin worth exploring. */
    struct InterestingDirection
    {
        double angle{0.0};       ///< world-frame angle of the ray from the sensor position
        double freeLength{0.0};  ///< free distance along the ray (up to the sensor range), m
        /** \brief The rule that produced it. */
        DirectionRule rule{DirectionRule::FreeGapMiddle};
    };

    /** \brief Identifies interesting directions between consecutive feature points with the paper's three rules
        (Algorithm 1 line 2), plus the goal direction when the goal is in line of sight.

        Consecutive feature points are visited clockwise (decreasing angle), including the wrap-around pair of a
        full-circle scan; with a limited field of view the fov edges act as the outermost points (no wrap). For
        each pair the beams between them decide:
        - free (a no-return beam or an angular gap between, or a hit farther than both points by a depth jump):
          rule 3 if the two points are more than minGapWidth apart (a fov edge always is), with gap angle g the
          clockwise angle between the pair: g > theta0 gives two FreeGapSide directions bias inside each side,
          otherwise one FreeGapMiddle direction on the bisector; narrower: none (a one-beam dropout in a wall);
        - else a depth jump between neighbouring beams: rule 2, one DepthJump direction at the nearer beam of the
          largest jump, turned by bias toward the farther side (past the near obstacle's end, into the passage);
        - else one smooth surface: rule 1, none.
        With no feature point and nothing hit, ceil(fov / theta0) FreeGapMiddle directions are spread evenly
        (starting at the goal's bearing for a full circle). Candidates closer than minAngle are merged: the goal
        direction always survives, otherwise the one with the longer freeLength. Then the sampledDirections, if
        any, are appended (not merged: they fill what the rules leave out). */
    class InterestingDirectionExtractor
    {
    public:
        /** \brief Throws std::invalid_argument naming the parameter when \e params is invalid. */
        explicit InterestingDirectionExtractor(const DirectionParams &params = DirectionParams());

        /** \brief The directions of \e scan given its feature points (any order; duplicates ignored); \e goal, if
            given, is added as a Goal direction when the ray to it is free in the scan up to min(goal distance,
            maxRange), with the ray's whole free length (past the goal). Output: the goal direction first, then by
            decreasing freeLength. Throws std::invalid_argument for a malformed scan or a feature beam index out of
            range. */
        std::vector<InterestingDirection> extract(const Scan &scan, const std::vector<FeaturePoint> &features,
                                                  const std::optional<Eigen::Vector2d> &goal = std::nullopt) const;

        /** \brief The parameters in use. */
        const DirectionParams &params() const { return params_; }

    private:
        DirectionParams params_;
    };
}  // namespace ompl_frtree

#endif
