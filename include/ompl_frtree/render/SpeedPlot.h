#ifndef OMPL_FRTREE_RENDER_SPEED_PLOT_
#define OMPL_FRTREE_RENDER_SPEED_PLOT_

#include <string>
#include <vector>

#include "ompl_frtree/optimization/Trajectory.h"

namespace ompl_frtree
{
    /** \brief Writes a PNG of speed (top) and acceleration (bottom) over time of a timed path, both by finite
        differences (motionSegments()), with the limits \e maxSpeed and \e maxAcceleration as dashed lines.
        Throws std::invalid_argument for a path shorter than two states or non-positive limits, and
        std::runtime_error when \e png cannot be written. */
    void renderSpeedPlot(const std::vector<TimedState> &path, double maxSpeed, double maxAcceleration,
                         const std::string &png);
}  // namespace ompl_frtree

#endif
