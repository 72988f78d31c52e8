// The renderer's drawing primitives: colours, paths, markers and text on a Painter (see Renderer.cpp for the scene
// and the files).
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
        // ---------------------------------------------------------------- primitives

        void setColour(cairo_t *cr, const RenderColour &c)
        {
            cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a);
        }

        void moveTo(const Painter &p, const Point &world)
        {
            const Point q = p.frame.toImage(world);
            cairo_move_to(p.cr, q.x(), q.y());
        }

        void lineTo(const Painter &p, const Point &world)
        {
            const Point q = p.frame.toImage(world);
            cairo_line_to(p.cr, q.x(), q.y());
        }

        /** \brief Append a polyline (or, when \e closed, a polygon) of world points to the current path. */
        void tracePoints(const Painter &p, const std::vector<Point> &points, bool closed)
        {
            if (points.empty())
                return;
            moveTo(p, points.front());
            for (std::size_t i = 1; i < points.size(); ++i)
                lineTo(p, points[i]);
            if (closed)
                cairo_close_path(p.cr);
        }

        /** \brief Append a circle of world centre \e centre and radius \e radius pixels. */
        void traceCircle(const Painter &p, const Point &centre, double radius)
        {
            const Point q = p.frame.toImage(centre);
            cairo_new_sub_path(p.cr);
            cairo_arc(p.cr, q.x(), q.y(), radius, 0.0, 2.0 * M_PI);
        }

        /** \brief Fill the current path with \e fill, then stroke it with \e stroke at \e width (0: no stroke). */
        void fillStroke(cairo_t *cr, const RenderColour &fill, const RenderColour &stroke, double width)
        {
            setColour(cr, fill);
            if (width <= 0.0)
            {
                cairo_fill(cr);
                return;
            }
            cairo_fill_preserve(cr);
            setColour(cr, stroke);
            cairo_set_line_width(cr, width);
            cairo_stroke(cr);
        }

        /** \brief Stroke the current path, dashed or solid. */
        void stroke(const Painter &p, const RenderColour &colour, double width, bool dashed)
        {
            const double dash[] = {p.options.dashLength, 0.6 * p.options.dashLength};
            cairo_set_dash(p.cr, dash, dashed ? 2 : 0, 0.0);
            setColour(p.cr, colour);
            cairo_set_line_width(p.cr, width);
            cairo_stroke(p.cr);
            cairo_set_dash(p.cr, nullptr, 0, 0.0);
        }

        /** \brief Append a diamond of \e radius pixels centred at image point \e q. */
        void traceDiamond(cairo_t *cr, const Point &q, double radius)
        {
            cairo_move_to(cr, q.x(), q.y() - radius);
            cairo_line_to(cr, q.x() + radius, q.y());
            cairo_line_to(cr, q.x(), q.y() + radius);
            cairo_line_to(cr, q.x() - radius, q.y());
            cairo_close_path(cr);
        }

        /** \brief An intermediate goal: a hollow diamond, so the marker of the node beneath stays visible. */
        void drawGoalRing(const Painter &p, const Point &q, double radius, const RenderColour &colour)
        {
            cairo_new_path(p.cr);
            traceDiamond(p.cr, q, radius);
            stroke(p, p.options.palette.outline, 3.0 * p.options.outlineWidth + 2.0, false);
            cairo_new_path(p.cr);
            traceDiamond(p.cr, q, radius);
            stroke(p, colour, 3.0 * p.options.outlineWidth, false);
        }

        /** \brief A marker of \e radius pixels centred at image point \e q. */
        void drawMarkerAt(const Painter &p, Marker marker, const Point &q, double radius, const RenderColour &colour)
        {
            cairo_t *cr = p.cr;
            const double outline = p.options.outlineWidth;
            cairo_new_path(cr);
            switch (marker)
            {
                case Marker::Disc:
                    cairo_arc(cr, q.x(), q.y(), radius, 0.0, 2.0 * M_PI);
                    break;
                case Marker::Square:
                    cairo_rectangle(cr, q.x() - radius, q.y() - radius, 2.0 * radius, 2.0 * radius);
                    break;
                case Marker::Star:
                    for (int i = 0; i < 2 * starPoints; ++i)
                    {
                        const double r = i % 2 == 0 ? radius : starInnerRatio * radius;
                        const double a = -M_PI / 2.0 + i * M_PI / starPoints;
                        cairo_line_to(cr, q.x() + r * std::cos(a), q.y() + r * std::sin(a));
                    }
                    cairo_close_path(cr);
                    break;
                case Marker::Cross:
                    cairo_move_to(cr, q.x() - radius, q.y() - radius);
                    cairo_line_to(cr, q.x() + radius, q.y() + radius);
                    cairo_move_to(cr, q.x() - radius, q.y() + radius);
                    cairo_line_to(cr, q.x() + radius, q.y() - radius);
                    setColour(cr, colour);
                    cairo_set_line_width(cr, 0.6 * radius);
                    cairo_stroke(cr);
                    return;
            }
            fillStroke(cr, colour, p.options.palette.outline, outline);
        }

        void drawMarker(const Painter &p, Marker marker, const Point &world, double radius, const RenderColour &colour)
        {
            drawMarkerAt(p, marker, p.frame.toImage(world), radius, colour);
        }

        void showText(const Painter &p, const Point &baseline, const std::string &text, double size)
        {
            cairo_select_font_face(p.cr, fontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
            cairo_set_font_size(p.cr, size);
            setColour(p.cr, p.options.palette.text);
            cairo_move_to(p.cr, baseline.x(), baseline.y());
            cairo_show_text(p.cr, text.c_str());
        }

        double textWidth(cairo_t *cr, const std::string &text, double size)
        {
            cairo_select_font_face(cr, fontFamily, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
            cairo_set_font_size(cr, size);
            cairo_text_extents_t extents;
            cairo_text_extents(cr, text.c_str(), &extents);
            return extents.x_advance;
        }

        const RenderColour &statusColour(const RenderPalette &palette, RenderNodeStatus status)
        {
            switch (status)
            {
                case RenderNodeStatus::Visited:
                    return palette.visited;
                case RenderNodeStatus::Dead:
                    return palette.dead;
                case RenderNodeStatus::Pruned:
                    return palette.pruned;
                case RenderNodeStatus::Open:
                    break;
            }
            return palette.open;
        }

        Marker statusMarker(RenderNodeStatus status)
        {
            switch (status)
            {
                case RenderNodeStatus::Visited:
                    return Marker::Square;
                case RenderNodeStatus::Dead:
                    return Marker::Cross;
                case RenderNodeStatus::Pruned:
                case RenderNodeStatus::Open:
                    break;
            }
            return Marker::Disc;
        }
    }  // namespace render_detail
}  // namespace ompl_frtree
