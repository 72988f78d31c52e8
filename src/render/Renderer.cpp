#include "ompl_frtree/render/Renderer.h"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "RenderDetail.h"

namespace ompl_frtree
{
    using namespace render_detail;

    namespace
    {
        // ---------------------------------------------------------------- the scene

        void requireFinite(const Point &q, const std::string &field)
        {
            if (!q.allFinite())
                throw std::invalid_argument("RenderScene::" + field + " is not finite");
        }

        void validate(const RenderScene &scene)
        {
            if (scene.scenario == nullptr)
                throw std::invalid_argument("RenderScene::scenario is null");
            scene.scenario->world.validate();  // e.g. a grid whose cells do not match its size
            const int n = static_cast<int>(scene.nodes.size());
            for (int i = 0; i < n; ++i)
            {
                const RenderNode &node = scene.nodes[i];
                const std::string name = "nodes[" + std::to_string(i) + "]";
                if (node.parent < -1 || node.parent >= n || node.parent == i)
                    throw std::invalid_argument("RenderScene::" + name + ".parent = " + std::to_string(node.parent) +
                                                " is not -1 or another node's index");
                requireFinite(node.point, name + ".point");
                for (const Point &q : node.edge)
                    requireFinite(q, name + ".edge");
            }
            for (std::size_t i = 0; i < scene.path.size(); ++i)
                if (!scene.path[i].isFinite())
                    throw std::invalid_argument("RenderScene::path[" + std::to_string(i) + "] is not finite");
            if (!scene.pathSpeeds.empty() && scene.pathSpeeds.size() + 1 != scene.path.size())
                throw std::invalid_argument("RenderScene::pathSpeeds has " + std::to_string(scene.pathSpeeds.size()) +
                                            " values for a path of " + std::to_string(scene.path.size()) +
                                            " poses (one per step wanted)");
            for (double v : scene.pathSpeeds)
                if (!std::isfinite(v) || v < 0.0)
                    throw std::invalid_argument("RenderScene::pathSpeeds holds " + std::to_string(v) +
                                                " (speeds are finite and non-negative)");
            for (const Point &q : scene.intermediateGoals)
                requireFinite(q, "intermediateGoals");
            for (const RenderScan &scan : scene.scans)
            {
                requireFinite(scan.origin, "scans.origin");
                for (const Point &q : scan.points)
                    requireFinite(q, "scans.points");
                for (const Point &q : scan.misses)
                    requireFinite(q, "scans.misses");
            }
        }

        void drawScene(cairo_t *cr, const RenderScene &scene, const RenderOptions &options, const ImageFrame &frame)
        {
            const Painter p{cr, frame, options};
            const Scenario &s = *scene.scenario;
            cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
            drawFloor(p);
            clipToWorld(p);
            drawRegions(p, scene.regions, options.palette.region, options.palette.regionOutline);
            drawRegions(p, scene.corridor, options.palette.corridor, options.palette.regionOutline);
            if (options.drawRays)
                drawRays(p, scene.scans);
            drawObstacles(p, s.world);
            drawScanPoints(p, scene.scans);
            cairo_restore(p.cr);
            drawBounds(p);
            drawTreeEdges(p, scene.nodes);
            drawPath(p, scene.path, scene.pathSpeeds, s.robot);
            drawTreeNodes(p, scene.nodes);
            for (const Point &g : scene.intermediateGoals)
                drawGoalRing(p, frame.toImage(g), options.markerRadius, options.palette.intermediateGoal);
            drawStartGoal(p, s);
            if (scene.robot)
                drawRobot(p, s, *scene.robot);
            else if (limitedView(s))
                drawFieldOfView(p, s, s.start);  // the whole run: how the robot looked out at the start
            drawTitle(p, titleOf(scene));
            drawScaleBar(p);
            drawLegend(p, scene);
        }

        // ---------------------------------------------------------------- files

        cairo_status_t writeToStream(void *closure, const unsigned char *data, unsigned int length)
        {
            auto *out = static_cast<std::ofstream *>(closure);
            out->write(reinterpret_cast<const char *>(data), length);
            return out->good() ? CAIRO_STATUS_SUCCESS : CAIRO_STATUS_WRITE_ERROR;
        }

        std::ofstream openOutput(const std::string &file)
        {
            std::ofstream out(file, std::ios::binary | std::ios::trunc);
            if (!out)
                throw std::runtime_error("cannot write " + file);
            return out;
        }

        void finishOutput(std::ofstream &out, cairo_status_t status, const std::string &file)
        {
            out.close();
            if (status != CAIRO_STATUS_SUCCESS || !out)
                throw std::runtime_error(
                    "cannot write " + file + ": " +
                    (status != CAIRO_STATUS_SUCCESS ? cairo_status_to_string(status) : "write error"));
        }

        /** \brief Draw on \e surface, then report the surface's or context's first error. */
        cairo_status_t drawOn(cairo_surface_t *surface, const RenderScene &scene, const RenderOptions &options,
                              const ImageFrame &frame)
        {
            ContextPtr cr(cairo_create(surface));
            drawScene(cr.get(), scene, options, frame);
            const cairo_status_t status = cairo_status(cr.get());
            return status != CAIRO_STATUS_SUCCESS ? status : cairo_surface_status(surface);
        }

        std::string lowerExtension(const std::string &file)
        {
            std::string ext = std::filesystem::path(file).extension().string();
            std::transform(ext.begin(), ext.end(), ext.begin(),
                           [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
            return ext;
        }
    }  // namespace

    ImageFrame imageFrame(const RenderScene &scene, const RenderOptions &options)
    {
        validate(scene);
        const Box2 &bounds = scene.scenario->world.bounds();
        Point panel = legendSize(scene, options);
        const ImageFrame frame(bounds, options, panel);
        // A title wider than map and legend widens the legend panel.
        SurfacePtr scratch(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
        ContextPtr cr(cairo_create(scratch.get()));
        const double title = textWidth(cr.get(), titleOf(scene), titleScale * options.fontSize);
        const double spare = frame.width() - 2.0 * options.margin - title;
        if (spare >= 0.0 || options.legendWidth <= 0)
            return frame;
        panel.x() = std::max<double>(panel.x(), options.legendWidth) - spare;
        return ImageFrame(bounds, options, panel);
    }

    void renderPng(const RenderScene &scene, const std::string &file, const RenderOptions &options)
    {
        const ImageFrame frame = imageFrame(scene, options);
        SurfacePtr surface(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, frame.width(), frame.height()));
        cairo_status_t status = drawOn(surface.get(), scene, options, frame);
        std::ofstream out = openOutput(file);
        if (status == CAIRO_STATUS_SUCCESS)
            status = cairo_surface_write_to_png_stream(surface.get(), writeToStream, &out);
        finishOutput(out, status, file);
    }

    void renderSvg(const RenderScene &scene, const std::string &file, const RenderOptions &options)
    {
        const ImageFrame frame = imageFrame(scene, options);
        std::ofstream out = openOutput(file);
        cairo_status_t status;
        {
            SurfacePtr surface(cairo_svg_surface_create_for_stream(writeToStream, &out, frame.width(), frame.height()));
            cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PX);
            status = drawOn(surface.get(), scene, options, frame);
            cairo_surface_finish(surface.get());  // writes the document
            if (status == CAIRO_STATUS_SUCCESS)
                status = cairo_surface_status(surface.get());
        }
        finishOutput(out, status, file);
    }

    void renderFile(const RenderScene &scene, const std::string &file, const RenderOptions &options)
    {
        const std::string ext = lowerExtension(file);
        if (ext == ".png")
            renderPng(scene, file, options);
        else if (ext == ".svg")
            renderSvg(scene, file, options);
        else
            throw std::invalid_argument("cannot render " + file + ": the extension must be .png or .svg");
    }

    std::vector<std::string> renderFrames(const std::vector<RenderScene> &scenes, const std::string &dir,
                                          const RenderOptions &options, const std::string &extension)
    {
        std::error_code error;
        std::filesystem::create_directories(dir, error);
        if (error || !std::filesystem::is_directory(dir))
            throw std::runtime_error("cannot create directory " + dir +
                                     (error ? ": " + error.message() : ": a file of that name exists"));
        std::vector<std::string> files;
        for (std::size_t i = 0; i < scenes.size(); ++i)
        {
            char name[32];
            std::snprintf(name, sizeof(name), "frame_%03zu.", i);
            files.push_back((std::filesystem::path(dir) / (name + extension)).string());
            renderFile(scenes[i], files.back(), options);
        }
        return files;
    }
}  // namespace ompl_frtree
