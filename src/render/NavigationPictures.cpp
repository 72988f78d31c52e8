#include "ompl_frtree/render/NavigationPictures.h"

#include "ompl_frtree/render/Renderer.h"
#include "ompl_frtree/render/SceneFromRun.h"

namespace ompl_frtree
{
    void writeNavigationPictures(const Scenario &scenario, const FRTree &planner, const std::string &png,
                                 const std::string &svg, const std::string &framesDir, const RenderOptions &options)
    {
        if (!png.empty() || !svg.empty())
        {
            const RenderScene run = sceneFromRun(scenario, planner);
            if (!png.empty())
                renderPng(run, png, options);
            if (!svg.empty())
                renderSvg(run, svg, options);
        }
        if (!framesDir.empty())
            renderFrames(framesFromRun(scenario, planner), framesDir, options, "png");
    }
}  // namespace ompl_frtree
