#ifndef OMPL_FRTREE_SRC_WORLD_BOUNDED_FILE_
#define OMPL_FRTREE_SRC_WORLD_BOUNDED_FILE_

#include <string>

namespace ompl_frtree
{
    /** \brief The whole text of \e path, a regular file of at most ScenarioLimits::maxFileBytes. Throws
        ScenarioError (no line, no field): "not a regular file", "cannot open file: REASON", "file too large (N
        bytes, at most M)" or "cannot read file". Shared by the scenario and the Gazebo world readers. */
    std::string readBoundedFile(const std::string &path);
}  // namespace ompl_frtree

#endif
