#ifndef OMPL_FRTREE_BENCHMARKS_SUITE_NARROW_GAP_GENERATOR_
#define OMPL_FRTREE_BENCHMARKS_SUITE_NARROW_GAP_GENERATOR_

#include <cstdint>

#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    namespace bench
    {
        /** \brief Parameters of the narrow-gap worlds (defaults in brackets). */
        struct NarrowGapParams
        {
            double length{15.0};        ///< field along x (m) [15]
            double width{5.0};          ///< field along y (m) [5]
            double wallThickness{0.2};  ///< the wall across the middle (m) [0.2]
            double passableMin{0.46};   ///< width of the passable opening, uniform in [min, max] (m) [0.46]
            double passableMax{0.60};   ///< [0.60]
            double blockedMin{0.28};    ///< width of the opening on the direct line, narrower than the robot [0.28]
            double blockedMax{0.38};    ///< [0.38]
            int trees{8};               ///< trees (radius 0.1-0.2 m) scattered away from the wall and the ends [8]
            double endMargin{0.5};      ///< start and goal this far from the short ends (m) [0.5]
            double lateralMargin{0.8};  ///< start and goal this far from the long sides (m) [0.8]
            std::uint64_t seed{0};      ///< std::mt19937_64 seed
            RobotDescription robot;     ///< 0.6 x 0.4 m box
            LidarParams sensor;         ///< 5 m, 360 degrees, 720 beams
            double goalTolerance{0.3};
        };

        /** \brief A seeded narrow-gap world: a wall across the middle of the field with two openings, one on the
            straight line from start to goal that is narrower than the robot (a trap that looks like the way) and
            one elsewhere that the robot passes only square to the wall; a few trees on either side. Start and goal
            at the short ends at lateral positions drawn from the seed. Throws std::invalid_argument naming a bad
            parameter. */
        Scenario generateNarrowGap(const NarrowGapParams &params);
    }  // namespace bench
}  // namespace ompl_frtree

#endif
