#ifndef OMPL_FRTREE_WORLD_SDF_WORLD_READER_
#define OMPL_FRTREE_WORLD_SDF_WORLD_READER_

#include <string>
#include <vector>

#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    /** \brief Where readSdfWorld looks for the models a world includes. */
    struct SdfReadOptions
    {
        /** \brief Directories searched in order for `model://NAME` (each holding NAME/model.config or
            NAME/model.sdf), as GAZEBO_MODEL_PATH lists them. */
        std::vector<std::string> modelPath;
        /** \brief The most levels of nested models and includes (guards against an include cycle). */
        int maxDepth{16};
    };

    /** \brief The obstacles of a Gazebo world as the 2-D world sees them. */
    struct SdfWorld
    {
        std::string name;                 ///< the world's name attribute (may be empty)
        std::vector<Obstacle> obstacles;  ///< circles (cylinders, spheres) and boxes, world frame
        /** \brief What was left out, one "FILE:LINE: ELEMENT: message" each: models that are not static, geometry
            other than cylinder, box, sphere and plane, the saved state of a world. */
        std::vector<std::string> warnings;
    };

    /** \brief Reads the static models of the first world of a Gazebo SDF file (docs/ros.md, "Importing a Gazebo
        world"): each collision's cylinder (a circle of its radius), box (its x and y sides) or sphere (a circle),
        placed by the model pose composed with the link and collision poses (nested models and includes compose
        likewise; an include's pose replaces the included model's own). `<include><uri>model://NAME</uri>` is
        resolved from SdfReadOptions::modelPath. Planes (the ground) are skipped. Only rotations about z are
        supported: a pose with roll or pitch is an error.

        Throws ScenarioError, its message "FILE:LINE: ELEMENT: message" with the element as a path such as
        `world/model[pillar]/link[base]/collision[c]/geometry/box/size`, for: an unreadable file, an XML syntax
        error, a missing <world>, a malformed pose or size, a tilted pose, a non-positive size, an include that
        cannot be resolved, nesting deeper than SdfReadOptions::maxDepth, more obstacles than
        ScenarioLimits::maxObstacles. */
    SdfWorld readSdfWorld(const std::string &path, const SdfReadOptions &options = {});

    /** \brief The directories of a GAZEBO_MODEL_PATH-style list ("a:b:c"; empty entries dropped). */
    std::vector<std::string> splitModelPath(const std::string &list);
}  // namespace ompl_frtree

#endif
