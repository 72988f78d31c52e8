#ifndef OMPL_FRTREE_WORLD_GROUND_TRUTH_
#define OMPL_FRTREE_WORLD_GROUND_TRUTH_

#include <cstddef>
#include <vector>

#include "ompl_frtree/world/CollisionChecker.h"

namespace ompl_frtree
{
    /** \brief The verdict of checking a driven path against the true world with the exact footprint. */
    struct PathCheck
    {
        bool collisionFree{true};       ///< no pose and no motion between consecutive poses touches an obstacle or wall
        std::size_t firstCollision{0};  ///< index of the first pose whose motion (from the previous pose) collides
        double length{0.0};             ///< length of the path's positions (m)
        double maxStep{0.0};            ///< largest position step between consecutive poses (m)
        double maxYawStep{0.0};         ///< largest heading step between consecutive poses (rad)
    };

    /** \brief Checks \e path densely against the world behind \e checker: every pose, and every motion between
        consecutive poses (CollisionChecker::motionValid at \e resolution of footprint travel), so the verdict does not
        depend on how dense the path is. */
    PathCheck checkPath(const CollisionChecker &checker, const std::vector<Pose2> &path, double resolution = 0.005);

    /** \brief Length of the positions of \e path (m). */
    double pathLength(const std::vector<Pose2> &path);

    /** \brief The BARN challenge's score of a navigation: reached x OT / clip(\e travelTime, 2 OT, 8 OT), with the
        optimal time OT = \e referenceLength / \e maxSpeed (the reference path driven at the maximum speed); 0 when
        not reached (or not safely: pass reached && collision free). */
    double barnScore(bool reached, double travelTime, double referenceLength, double maxSpeed);
}  // namespace ompl_frtree

#endif
