// The renderer's drawing of the annotations: scale bar, title and legend (see Renderer.cpp for the scene and the
// files).
#include "RenderDetail.h"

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

namespace ompl_frtree
{
    namespace render_detail
    {
        // ---------------------------------------------------------------- annotations

        /** \brief The largest 1, 2 or 5 times a power of ten not above \e limit. */
        double niceLength(double limit)
        {
            const double decade = std::pow(10.0, std::floor(std::log10(limit)));
            for (double m : {5.0, 2.0, 1.0})
                if (m * decade <= limit)
                    return m * decade;
            return decade;
        }

        std::string formatMetres(double metres)
        {
            std::ostringstream os;
            os << metres << " m";
            return os.str();
        }

        void drawScaleBar(const Painter &p)
        {
            const double size = p.options.fontSize;
            const double metres = niceLength(scaleBarFraction * p.frame.world().sizes().x());
            const double length = p.frame.toPixels(metres);
            const Point left = p.frame.scaleBarOrigin() + Point(0.0, 1.2 * size);
            const double tick = 0.4 * size;
            cairo_new_path(p.cr);
            cairo_move_to(p.cr, left.x(), left.y() - tick);
            cairo_line_to(p.cr, left.x(), left.y());
            cairo_line_to(p.cr, left.x() + length, left.y());
            cairo_line_to(p.cr, left.x() + length, left.y() - tick);
            stroke(p, p.options.palette.text, 2.0 * p.options.outlineWidth, false);
            const std::string label = formatMetres(metres);
            showText(p, left + Point(0.5 * (length - textWidth(p.cr, label, size)), 1.2 * size), label, size);
        }

        std::string titleOf(const RenderScene &scene)
        {
            return scene.title.empty() ? scene.scenario->name : scene.title;
        }

        void drawTitle(const Painter &p, const std::string &title)
        {
            const double size = titleScale * p.options.fontSize;
            showText(p, p.frame.titleOrigin() + Point(0.0, size), title, size);
        }

        /** \brief One legend row: a swatch drawn in a box of the given centre, and a label. */
        struct LegendRow
        {
            std::string label;
            std::function<void(const Painter &, const Point &centre, double halfSize)> swatch;
        };

        std::function<void(const Painter &, const Point &, double)> areaSwatch(RenderColour fill, RenderColour line)
        {
            return [fill, line](const Painter &p, const Point &c, double h)
            {
                cairo_new_path(p.cr);
                cairo_rectangle(p.cr, c.x() - h, c.y() - 0.7 * h, 2.0 * h, 1.4 * h);
                fillStroke(p.cr, fill, line, p.options.outlineWidth);
            };
        }

        std::function<void(const Painter &, const Point &, double)> lineSwatch(RenderColour colour, double width,
                                                                               bool dashed)
        {
            return [colour, width, dashed](const Painter &p, const Point &c, double h)
            {
                cairo_new_path(p.cr);
                cairo_move_to(p.cr, c.x() - h, c.y());
                cairo_line_to(p.cr, c.x() + h, c.y());
                stroke(p, colour, width, dashed);
            };
        }

        std::function<void(const Painter &, const Point &, double)> markerSwatch(Marker marker, RenderColour colour,
                                                                                 double radius)
        {
            return [marker, colour, radius](const Painter &p, const Point &c, double)
            { drawMarkerAt(p, marker, c, radius, colour); };
        }

        std::function<void(const Painter &, const Point &, double)> goalRingSwatch(RenderColour colour, double radius)
        {
            return [colour, radius](const Painter &p, const Point &c, double) { drawGoalRing(p, c, radius, colour); };
        }

        /** \brief A tree status: the edge as a line with the node's marker on it. */
        std::function<void(const Painter &, const Point &, double)> statusSwatch(RenderNodeStatus status,
                                                                                 const RenderOptions &o)
        {
            const EdgeStyle style = edgeStyle(o, status);
            const auto line = lineSwatch(style.colour, style.width, style.dashed);
            const auto marker =
                markerSwatch(statusMarker(status), statusColour(o.palette, status), nodeRadius(o, status));
            return [line, marker](const Painter &p, const Point &c, double h)
            {
                line(p, c, h);
                marker(p, c, h);
            };
        }

        std::function<void(const Painter &, const Point &, double)> dotsSwatch(RenderColour colour, double radius)
        {
            return [colour, radius](const Painter &p, const Point &c, double h)
            {
                cairo_new_path(p.cr);
                for (int i = -1; i <= 1; ++i)
                {
                    cairo_new_sub_path(p.cr);
                    cairo_arc(p.cr, c.x() + 0.6 * i * h, c.y() + 0.25 * i * h, radius, 0.0, 2.0 * M_PI);
                }
                setColour(p.cr, colour);
                cairo_fill(p.cr);
            };
        }

        /** \brief The speed scale: four pieces of line from slow to fast. */
        std::function<void(const Painter &, const Point &, double)> speedSwatch(double maxSpeed, double width)
        {
            return [maxSpeed, width](const Painter &p, const Point &c, double h)
            {
                for (int i = 0; i < 4; ++i)
                {
                    cairo_new_path(p.cr);
                    cairo_move_to(p.cr, c.x() - h + 0.5 * h * i, c.y());
                    cairo_line_to(p.cr, c.x() - h + 0.5 * h * (i + 1), c.y());
                    stroke(p, speedColour((i + 0.5) / 4.0 * maxSpeed, maxSpeed), width, false);
                }
            };
        }

        std::vector<LegendRow> legendRows(const RenderScene &scene, const RenderOptions &o)
        {
            const RenderPalette &c = o.palette;
            RenderColour startFill = c.start;
            startFill.a *= 0.35;
            RenderColour none = c.footprint;
            none.a = 0.0;
            std::vector<LegendRow> rows{{"obstacle", areaSwatch(c.obstacle, c.obstacle)},
                                        {"free region", areaSwatch(c.region, c.regionOutline)},
                                        {"scan points", dotsSwatch(c.scanPoint, 1.5 * o.scanPointRadius)},
                                        {"open node", statusSwatch(RenderNodeStatus::Open, o)},
                                        {"visited node", statusSwatch(RenderNodeStatus::Visited, o)},
                                        {"dead node", statusSwatch(RenderNodeStatus::Dead, o)},
                                        {"intermediate goal", goalRingSwatch(c.intermediateGoal, o.markerRadius)},
                                        {"trajectory", lineSwatch(c.path, o.pathWidth, false)},
                                        {"footprint", areaSwatch(none, c.footprint)},
                                        {"start", areaSwatch(startFill, c.start)},
                                        {"goal", markerSwatch(Marker::Star, c.goal, o.markerRadius)},
                                        {"goal tolerance", lineSwatch(c.goal, 2.0 * o.outlineWidth, true)}};
            if (!scene.pathSpeeds.empty())
            {
                std::ostringstream label;
                label << "trajectory, speed 0 (blue) to " << scene.scenario->robot.maxSpeed << " m/s (red)";
                for (LegendRow &row : rows)
                    if (row.label == "trajectory")
                        row = {label.str(), speedSwatch(scene.scenario->robot.maxSpeed, o.pathWidth)};
            }
            if (o.drawPruned)
                rows.insert(rows.begin() + 6, {"pruned node", statusSwatch(RenderNodeStatus::Pruned, o)});
            if (o.drawRays && !scene.scans.empty())
            {
                RenderColour rays = c.scanRay;
                rays.a = std::max(rays.a, rayLegendAlpha);
                rows.insert(rows.begin() + 3, {"scan rays", lineSwatch(rays, 2.0 * o.outlineWidth, false)});
            }
            if (!scene.corridor.empty())
                rows.insert(rows.begin() + 2, {"corridor", areaSwatch(c.corridor, c.regionOutline)});
            if (scene.robot)
                rows.push_back({"robot", areaSwatch(c.robot, c.footprint)});
            if (scene.robot || limitedView(*scene.scenario))
                rows.push_back({limitedView(*scene.scenario) ? "field of view" : "sensor range",
                                lineSwatch(c.sensorRange, 2.0 * o.outlineWidth, true)});
            return rows;
        }

        /** \brief Half the side of a legend swatch. */
        double swatchHalf(const RenderOptions &o)
        {
            return swatchFontSizes * o.fontSize;
        }

        /** \brief Where a legend row's label starts, right of its swatch. */
        double labelOffset(const RenderOptions &o)
        {
            return 2.0 * swatchHalf(o) + labelGapFontSizes * o.fontSize;
        }

        /** \brief Width and height of the legend: its rows, a gap, the notes; measured with a scratch surface,
            since the image's size depends on it. */
        Point legendSize(const RenderScene &scene, const RenderOptions &o)
        {
            if (o.legendWidth <= 0)
                return Point::Zero();
            const std::vector<LegendRow> rows = legendRows(scene, o);
            SurfacePtr scratch(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1));
            ContextPtr cr(cairo_create(scratch.get()));
            double width = 0.0;
            for (const LegendRow &r : rows)
                width = std::max(width, labelOffset(o) + textWidth(cr.get(), r.label, o.fontSize));
            for (const std::string &note : scene.notes)
                width = std::max(width, textWidth(cr.get(), note, o.fontSize));
            const double count = rows.size() + (scene.notes.empty() ? 0.0 : scene.notes.size() + 1.0);
            return {std::ceil(width), count * o.legendRowHeight * o.fontSize};
        }

        void drawLegend(const Painter &p, const RenderScene &scene)
        {
            const RenderOptions &o = p.options;
            if (o.legendWidth <= 0)
                return;
            const double row = o.legendRowHeight * o.fontSize;
            const double half = swatchHalf(o);
            const double baseline = 0.5 * row + baselineFontSizes * o.fontSize;  // text centred on the row
            Point top = p.frame.legendOrigin();
            for (const LegendRow &r : legendRows(scene, o))
            {
                r.swatch(p, top + Point(half, 0.5 * row), half);
                showText(p, top + Point(labelOffset(o), baseline), r.label, o.fontSize);
                top.y() += row;
            }
            top.y() += row;
            for (const std::string &note : scene.notes)
            {
                showText(p, top + Point(0.0, baseline), note, o.fontSize);
                top.y() += row;
            }
        }
    }  // namespace render_detail
}  // namespace ompl_frtree
