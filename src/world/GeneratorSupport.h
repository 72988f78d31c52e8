// Internal (not installed): what the forest and maze generators share.
#ifndef OMPL_FRTREE_SRC_WORLD_GENERATOR_SUPPORT_
#define OMPL_FRTREE_SRC_WORLD_GENERATOR_SUPPORT_

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree::generator
{
    /** \brief Throws std::invalid_argument "NAME: problem (got VALUE)" unless \e ok. */
    template <typename T>
    void require(bool ok, const char *name, const char *problem, const T &value)
    {
        if (ok)
            return;
        std::ostringstream s;
        s << name << ": " << problem << " (got " << value << ")";
        throw std::invalid_argument(s.str());
    }

    /** \brief True iff \e v is finite and > 0. */
    inline bool positive(double v)
    {
        return std::isfinite(v) && v > 0.0;
    }

    /** \brief Throws as require() does unless \e value is finite and > 0. */
    inline void requirePositive(double value, const char *name)
    {
        require(positive(value), name, "must be positive and finite", value);
    }

    /** \brief Throws as require() does unless \e value is finite and >= 0. */
    inline void requireNonNegative(double value, const char *name)
    {
        require(std::isfinite(value) && value >= 0.0, name, "must be finite and >= 0", value);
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
