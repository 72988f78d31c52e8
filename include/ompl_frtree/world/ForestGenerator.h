#ifndef OMPL_FRTREE_WORLD_FOREST_GENERATOR_
#define OMPL_FRTREE_WORLD_FOREST_GENERATOR_

#include <cstdint>
#include <string>

#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    /** \brief Parameters of the random forest (the paper's 15 m x 5 m benchmark). Defaults in braces. */
    struct ForestParams
    {
        double length{15.0};         ///< extent along x (m); start and goal sit at the two short ends
        double width{5.0};           ///< extent along y (m)
        double density{0.7};         ///< obstacles per m^2: round(density x length x width) obstacles
        std::uint64_t seed{0};       ///< everything random comes from std::mt19937_64(seed)
        double circleFraction{0.7};  ///< probability that an obstacle is a tree trunk (circle); else a box
        double minRadius{0.1};       ///< circle radius range (m), uniform
        double maxRadius{0.2};       ///< upper end of the circle radius range (m)
        double minBoxSide{0.15};     ///< box side range (m), each side uniform; yaw uniform in [0, pi)
        double maxBoxSide{0.35};     ///< upper end of the box side range (m)
        double clearance{1.0};       ///< no obstacle point within this distance of the start or goal position (m)
        double minGap{0.1};          ///< smallest gap between two obstacles' bounding circles (m)
        double endMargin{0.5};       ///< distance of start and goal from the short ends (m)
        double lateralMargin{1.0};   ///< start and goal keep this far from the long sides (m), where they can
        int maxAttempts{20000};      ///< rejection-sampling budget per obstacle
        std::string name{"forest"};  ///< Scenario::name of the result
        RobotDescription robot;      ///< 0.6 x 0.4 m box
        LidarParams sensor;          ///< range 5 m, 360 degrees, 720 beams
        double goalTolerance{0.3};   ///< Scenario::goalTolerance of the result (m)
    };

    /** \brief A seeded random forest: circles (radius 0.1-0.2 m) and small rotated boxes (sides 0.15-0.35 m),
        placed by rejection sampling so they keep minGap apart and lie inside the bounds, none within clearance of
        the start or the goal. Start and goal lie endMargin from the short ends at lateral positions drawn from the
        seed; the start faces the goal. The forest is usually traversable but this is not guaranteed. Deterministic
        for a given seed. Throws std::invalid_argument "NAME: problem" for a bad parameter, including a density too
        high to place every obstacle. */
    Scenario generateForest(const ForestParams &params);
}  // namespace ompl_frtree

#endif
