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
        Goal            ///< the goal is in line of sight
    };

    /** \brief Parameters of interesting direction extraction. */
    struct DirectionParams
    {
        double theta0{M_PI / 2.0};   ///< rule 3: wider gaps get two directions (rad)
        double bias{0.15};           ///< alpha: offset of every direction toward free space (rad)
        double minAngle{0.5};        ///< directions closer than this are merged (rad)
        double depthJumpRatio{0.3};  ///< rule 2: relative range change that counts as a depth jump
    };

    /** \brief An interesting direction: a ray from the scan origin worth exploring. */
    struct InterestingDirection
    {
        double angle{0.0};       ///< world-frame angle of the ray from the sensor position
        double freeLength{0.0};  ///< free distance along the ray (up to the sensor range), m
        DirectionRule rule{DirectionRule::FreeGapMiddle};
    };

    /** \brief Identifies interesting directions between consecutive feature points with the paper's three rules
        (Algorithm 1 line 2), plus the goal direction when the goal is in line of sight. */
    class InterestingDirectionExtractor
    {
    public:
        /** \brief Throws std::invalid_argument naming the parameter when \e params is invalid. */
        explicit InterestingDirectionExtractor(const DirectionParams &params = DirectionParams());

        /** \brief The directions of \e scan given its feature points (ordered by angle); \e goal, if given, is
            added as a direction when the straight ray to it is free within the scan. */
        std::vector<InterestingDirection> extract(const Scan &scan, const std::vector<FeaturePoint> &features,
                                                  const std::optional<Eigen::Vector2d> &goal = std::nullopt) const;

        /** \brief The parameters in use. */
        const DirectionParams &params() const { return params_; }

    private:
        DirectionParams params_;
    };
}  // namespace ompl_frtree

#endif
