// Internal (not installed): what the forest and maze generators share.
#ifndef OMPL_FRTREE_SRC_WORLD_GENERATOR_SUPPORT_
#define OMPL_FRTREE_SRC_WORLD_GENERATOR_SUPPORT_

#include <cmath>

#include "ompl_frtree/geometry/Validation.h"
#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree::generator
{
    /** \brief True iff \e v is finite and > 0. */
    inline bool positive(double v)
    {
        return std::isfinite(v) && v > 0.0;
    }

    /** \brief A scenario with the given bounds and the robot, sensor and tolerance of \e params. */
    template <typename Params>
    Scenario emptyScenario(const Params &params, const Box2 &bounds)
    {
        Scenario s;
        s.name = params.name;
        s.world.setBounds(bounds);
        s.robot = params.robot;
        s.sensor = params.sensor;
        s.goalTolerance = params.goalTolerance;
        return s;
    }
}  // namespace ompl_frtree::generator

#endif
