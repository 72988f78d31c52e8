#ifndef OMPL_FRTREE_RENDER_RENDERER_
#define OMPL_FRTREE_RENDER_RENDERER_

#include <string>
#include <vector>

#include "ompl_frtree/render/ImageFrame.h"
#include "ompl_frtree/render/RenderOptions.h"
#include "ompl_frtree/render/RenderScene.h"

namespace ompl_frtree
{
    /** \brief The layout \e scene will be drawn with (image size, world-to-image transform). Throws
        std::invalid_argument as renderPng does. */
    ImageFrame imageFrame(const RenderScene &scene, const RenderOptions &options = RenderOptions());

    /** \brief Draw \e scene into the PNG file \e file. Throws std::invalid_argument naming the field for a bad
        scene (no scenario, an invalid world as World::validate reports it, a node's parent out of range, a
        non-finite point) or bad options, and std::runtime_error naming \e file if it cannot be written. */
    void renderPng(const RenderScene &scene, const std::string &file, const RenderOptions &options = RenderOptions());

    /** \brief Draw \e scene into the SVG file \e file, with the same drawing code and layout as renderPng (one
        pixel = one SVG point). Throws as renderPng does. */
    void renderSvg(const RenderScene &scene, const std::string &file, const RenderOptions &options = RenderOptions());

    /** \brief renderPng or renderSvg by the extension of \e file (".png" or ".svg", any case). Throws
        std::invalid_argument naming \e file for another extension, otherwise as renderPng does. */
    void renderFile(const RenderScene &scene, const std::string &file, const RenderOptions &options = RenderOptions());

    /** \brief One picture per scene, for a step-by-step view: DIR/frame_000.EXT, DIR/frame_001.EXT, ... with
        \e extension "png" or "svg". Creates \e dir (and its parents) if needed. Returns the files written.
        Throws std::runtime_error naming \e dir if it cannot be created, otherwise as renderFile does. */
    std::vector<std::string> renderFrames(const std::vector<RenderScene> &scenes, const std::string &dir,
                                          const RenderOptions &options = RenderOptions(),
                                          const std::string &extension = "png");
}  // namespace ompl_frtree

#endif
