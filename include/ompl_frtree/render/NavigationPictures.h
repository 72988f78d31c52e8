#ifndef OMPL_FRTREE_RENDER_NAVIGATION_PICTURES_
#define OMPL_FRTREE_RENDER_NAVIGATION_PICTURES_

#include <string>

#include "ompl_frtree/planner/FRTree.h"
#include "ompl_frtree/render/RenderOptions.h"
#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    /** \brief The pictures of the last solve of \e planner on \e scenario, in one call: the whole run as PNG to
        \e png and as SVG to \e svg, and one PNG per replanning (DIR/frame_000.png, ...) into the directory
        \e framesDir. An empty name skips that output. Throws as renderPng and renderFrames do (a
        std::runtime_error naming an unwritable file or directory). */
    void writeNavigationPictures(const Scenario &scenario, const FRTree &planner, const std::string &png,
                                 const std::string &svg, const std::string &framesDir,
                                 const RenderOptions &options = RenderOptions());
}  // namespace ompl_frtree

#endif
