// The renderer's drawing of the world: its floor, bounds, obstacles and grid, and the scans (see Renderer.cpp for the
// scene and the files).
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
        // ---------------------------------------------------------------- the world

        /** \brief Append the world bounds' rectangle. */
        void traceBounds(const Painter &p)
        {
            const Box2 &w = p.frame.world();
            tracePoints(p,
                        {w.corner(Box2::BottomLeft), w.corner(Box2::BottomRight), w.corner(Box2::TopRight),
                         w.corner(Box2::TopLeft)},
                        true);
        }

        /** \brief Restrict drawing to the world (scans, grids and the sensor range may reach beyond it);
            undone by cairo_restore. */
        void clipToWorld(const Painter &p)
        {
            cairo_save(p.cr);
            cairo_new_path(p.cr);
            traceBounds(p);
            cairo_clip(p.cr);
        }

        void drawFloor(const Painter &p)
        {
            const RenderPalette &c = p.options.palette;
            setColour(p.cr, c.background);
            cairo_paint(p.cr);
            cairo_new_path(p.cr);
            traceBounds(p);
            setColour(p.cr, c.worldFloor);
            cairo_fill(p.cr);
        }

        void drawBounds(const Painter &p)
        {
            cairo_new_path(p.cr);
            traceBounds(p);
            stroke(p, p.options.palette.bounds, 2.0 * p.options.outlineWidth, false);
        }

        /** \brief Append the obstacle's outline to the current path. */
        void traceObstacle(const Painter &p, const Obstacle &obstacle)
        {
            if (const auto *c = std::get_if<CircleObstacle>(&obstacle))
                traceCircle(p, c->center, p.frame.toPixels(c->radius));
            else if (const auto *b = std::get_if<BoxObstacle>(&obstacle))
                tracePoints(p, ConvexPolygon::fromOrientedBox(b->center, b->size, b->yaw).vertices(), true);
            else if (const auto *g = std::get_if<PolygonObstacle>(&obstacle))
                tracePoints(p, g->polygon.vertices(), true);
        }

        /** \brief Occupied cells, one rectangle per run of occupied cells in a row (keeps the SVG small). */
        void traceGrid(const Painter &p, const OccupancyGrid &grid)
        {
            for (int row = 0; row < grid.height; ++row)
            {
                int col = 0;
                while (col < grid.width)
                {
                    if (!grid.isOccupied(row, col))
                    {
                        ++col;
                        continue;
                    }
                    const int first = col;
                    while (col < grid.width && grid.isOccupied(row, col))
                        ++col;
                    const Point lo = grid.origin + grid.resolution * Point(first, row);
                    const Point hi = grid.origin + grid.resolution * Point(col, row + 1);
                    tracePoints(p, {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}}, true);
                }
            }
        }

        void drawObstacles(const Painter &p, const World &world)
        {
            cairo_new_path(p.cr);
            for (const Obstacle &o : world.obstacles())
                traceObstacle(p, o);
            if (world.grid())
                traceGrid(p, *world.grid());
            setColour(p.cr, p.options.palette.obstacle);
            cairo_fill(p.cr);
        }

        void drawRays(const Painter &p, const std::vector<RenderScan> &scans)
        {
            cairo_new_path(p.cr);
            for (const RenderScan &scan : scans)
                for (const auto *ends : {&scan.points, &scan.misses})
                    for (const Point &q : *ends)
                    {
                        moveTo(p, scan.origin);
                        lineTo(p, q);
                    }
            stroke(p, p.options.palette.scanRay, p.options.outlineWidth, false);
        }

        void drawScanPoints(const Painter &p, const std::vector<RenderScan> &scans)
        {
            // Each dot is a zero-length segment with round caps: tens of thousands of points stay a small SVG.
            cairo_new_path(p.cr);
            for (const RenderScan &scan : scans)
                for (const Point &q : scan.points)
                {
                    moveTo(p, q);
                    lineTo(p, q);
                }
            cairo_set_line_cap(p.cr, CAIRO_LINE_CAP_ROUND);
            stroke(p, p.options.palette.scanPoint, 2.0 * p.options.scanPointRadius, false);
            cairo_set_line_cap(p.cr, CAIRO_LINE_CAP_BUTT);
        }
    }  // namespace render_detail
}  // namespace ompl_frtree
