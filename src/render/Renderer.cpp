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

namespace ompl_frtree
{
    namespace
    {
        using Point = Eigen::Vector2d;

        /** \brief Font family of every text (fontconfig picks the installed sans-serif font). */
        constexpr const char *fontFamily = "sans-serif";
        /** \brief Half a legend swatch, a label's gap after it, and a label's baseline below the row's middle,
            in font sizes. */
        constexpr double swatchFontSizes = 0.9;
        constexpr double labelGapFontSizes = 0.6;
        constexpr double baselineFontSizes = 0.35;
        /** \brief Title font size relative to RenderOptions::fontSize. */
        constexpr double titleScale = 1.3;
        /** \brief Fraction of the map width the scale bar aims for (at most). */
        constexpr double scaleBarFraction = 0.25;
        /** \brief Points of the star marker. */
        constexpr int starPoints = 5;
        /** \brief Opacity of the scan ray legend swatch: one faint ray would be invisible there, while in the
            map many rays overlap. */
        constexpr double rayLegendAlpha = 0.35;
        /** \brief Marker size of pruned nodes relative to the others. */
        constexpr double prunedScale = 0.6;
        /** \brief Straight pieces of the arc of a limited field of view. */
        constexpr int fovArcSteps = 64;
        /** \brief Inner to outer radius of the star marker. */
        constexpr double starInnerRatio = 0.45;

        /** \brief Marker shapes: status is told by shape as well as by colour. */
        enum class Marker
        {
            Disc,
            Square,
            Cross,
            Star
        };

        /** \brief What a drawing function needs: the context, the layout and the style. */
        struct Painter
        {
            cairo_t *cr;
            const ImageFrame &frame;
            const RenderOptions &options;
        };

        struct SurfaceDeleter
        {
            void operator()(cairo_surface_t *s) const { cairo_surface_destroy(s); }
        };
        struct ContextDeleter
        {
            void operator()(cairo_t *c) const { cairo_destroy(c); }
        };
        using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
        using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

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

        void drawRegions(const Painter &p, const std::vector<ConvexPolygon> &regions, const RenderColour &fill,
                         const RenderColour &outline)
        {
            // Overlapping regions would add up to an opaque blot: draw them opaque in a group and paint the group
            // translucent, so the union has one tint and every outline shows once.
            const auto layer = [&](const RenderColour &colour, bool outlines)
            {
                cairo_push_group(p.cr);
                RenderColour opaque = colour;
                opaque.a = 1.0;
                for (const ConvexPolygon &region : regions)
                {
                    cairo_new_path(p.cr);
                    tracePoints(p, region.vertices(), true);
                    if (outlines)
                        stroke(p, opaque, p.options.outlineWidth, false);
                    else
                        fillStroke(p.cr, opaque, opaque, 0.0);
                }
                cairo_pop_group_to_source(p.cr);
                cairo_paint_with_alpha(p.cr, colour.a);
            };
            if (regions.empty())
                return;
            layer(fill, false);
            layer(outline, true);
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

        // ---------------------------------------------------------------- the tree

        /** \brief How the edge to a node of \e status is stroked: open and visited solid, dead dashed, pruned thin
            and dashed. */
        struct EdgeStyle
        {
            RenderColour colour;
            double width;
            bool dashed;
        };

        EdgeStyle edgeStyle(const RenderOptions &o, RenderNodeStatus status)
        {
            const bool pruned = status == RenderNodeStatus::Pruned;
            return {statusColour(o.palette, status), pruned ? o.outlineWidth : o.edgeWidth,
                    status == RenderNodeStatus::Dead || pruned};
        }

        double nodeRadius(const RenderOptions &o, RenderNodeStatus status)
        {
            return (status == RenderNodeStatus::Pruned ? prunedScale : 1.0) * o.nodeRadius;
        }

        void drawEdge(const Painter &p, const std::vector<RenderNode> &nodes, const RenderNode &node)
        {
            cairo_new_path(p.cr);
            if (node.edge.empty())
            {
                moveTo(p, nodes[node.parent].point);
                lineTo(p, node.point);
            }
            else
                tracePoints(p, node.edge, false);
            const EdgeStyle style = edgeStyle(p.options, node.status);
            stroke(p, style.colour, style.width, style.dashed);
        }

        bool shown(const Painter &p, const RenderNode &node)
        {
            return node.status != RenderNodeStatus::Pruned || p.options.drawPruned;
        }

        void drawTreeEdges(const Painter &p, const std::vector<RenderNode> &nodes)
        {
            // Pruned edges first: they must not hide the kept ones.
            for (const bool pruned : {true, false})
                for (const RenderNode &node : nodes)
                    if (node.parent >= 0 && shown(p, node) && (node.status == RenderNodeStatus::Pruned) == pruned)
                        drawEdge(p, nodes, node);
        }

        /** \brief Node markers, drawn above the trajectory: visited replan points lie on it. */
        void drawTreeNodes(const Painter &p, const std::vector<RenderNode> &nodes)
        {
            for (const RenderNode &node : nodes)
                if (shown(p, node))
                    drawMarker(p, statusMarker(node.status), node.point, nodeRadius(p.options, node.status),
                               statusColour(p.options.palette, node.status));
        }

        // ---------------------------------------------------------------- the robot

        void traceFootprint(const Painter &p, const Footprint &footprint, const Pose2 &pose)
        {
            tracePoints(p, footprint.verticesAt(pose), true);
        }

        /** \brief The poses at which the footprint is drawn: every \e spacing metres of path, and the last. */
        std::vector<Pose2> footprintPoses(const std::vector<Pose2> &path, double spacing)
        {
            std::vector<Pose2> poses;
            if (spacing <= 0.0 || path.empty())
                return poses;
            double travelled = 0.0;
            for (std::size_t i = 1; i < path.size(); ++i)
            {
                travelled += (path[i].position() - path[i - 1].position()).norm();
                if (travelled >= spacing)
                {
                    poses.push_back(path[i]);
                    travelled = 0.0;
                }
            }
            poses.push_back(path.back());
            return poses;
        }

        void drawPath(const Painter &p, const std::vector<Pose2> &path, const Footprint &footprint)
        {
            cairo_new_path(p.cr);
            for (const Pose2 &pose : footprintPoses(path, p.options.footprintSpacing))
                traceFootprint(p, footprint, pose);
            stroke(p, p.options.palette.footprint, p.options.outlineWidth, false);

            cairo_new_path(p.cr);
            std::vector<Point> points;
            points.reserve(path.size());
            for (const Pose2 &pose : path)
                points.push_back(pose.position());
            tracePoints(p, points, false);
            cairo_set_line_join(p.cr, CAIRO_LINE_JOIN_ROUND);
            stroke(p, p.options.palette.path, p.options.pathWidth, false);
        }

        /** \brief An arrow from the pose's position along its heading, \e length pixels long. */
        void drawHeading(const Painter &p, const Pose2 &pose, double length, const RenderColour &colour)
        {
            const Point from = p.frame.toImage(pose.position());
            const Point dir(std::cos(pose.yaw), -std::sin(pose.yaw));  // image y points down
            const Point tip = from + length * dir;
            const Point side(-dir.y(), dir.x());
            const double head = 0.4 * length;
            cairo_new_path(p.cr);
            cairo_move_to(p.cr, from.x(), from.y());
            cairo_line_to(p.cr, tip.x(), tip.y());
            cairo_move_to(p.cr, tip.x() - head * dir.x() + 0.6 * head * side.x(),
                          tip.y() - head * dir.y() + 0.6 * head * side.y());
            cairo_line_to(p.cr, tip.x(), tip.y());
            cairo_line_to(p.cr, tip.x() - head * dir.x() - 0.6 * head * side.x(),
                          tip.y() - head * dir.y() - 0.6 * head * side.y());
            cairo_set_line_cap(p.cr, CAIRO_LINE_CAP_ROUND);
            stroke(p, colour, 2.0 * p.options.outlineWidth, false);
            cairo_set_line_cap(p.cr, CAIRO_LINE_CAP_BUTT);
        }

        void drawStartGoal(const Painter &p, const Scenario &s)
        {
            const RenderPalette &c = p.options.palette;
            const double r = p.options.markerRadius;
            RenderColour startFill = c.start;
            startFill.a *= 0.35;
            cairo_new_path(p.cr);
            traceFootprint(p, s.robot.footprint, s.start);
            fillStroke(p.cr, startFill, c.start, 2.0 * p.options.outlineWidth);
            drawHeading(p, s.start, 2.5 * r, c.outline);
            drawMarker(p, Marker::Disc, s.start.position(), 0.6 * r, c.start);

            cairo_new_path(p.cr);
            traceCircle(p, s.goal, p.frame.toPixels(s.goalTolerance));
            stroke(p, c.goal, 2.0 * p.options.outlineWidth, true);
            drawMarker(p, Marker::Star, s.goal, 1.3 * r, c.goal);
        }

        bool limitedView(const Scenario &s)
        {
            return s.sensor.fovDeg < 360.0;
        }

        /** \brief Outline what the sensor of the robot at \e pose covers: the range circle about the sensor, or with
            a limited field of view the sector it spans. */
        void drawFieldOfView(const Painter &p, const Scenario &s, const Pose2 &pose)
        {
            const Pose2 sensor = pose.compose(s.sensor.offset);
            clipToWorld(p);
            cairo_new_path(p.cr);
            if (!limitedView(s))
                traceCircle(p, sensor.position(), p.frame.toPixels(s.sensor.range));
            else
            {
                const double half = 0.5 * s.sensor.fovDeg * M_PI / 180.0;
                std::vector<Point> outline{sensor.position()};
                for (int k = 0; k <= fovArcSteps; ++k)
                    outline.push_back(sensor.position() +
                                      s.sensor.range * unitVector(sensor.yaw - half + 2.0 * half * k / fovArcSteps));
                tracePoints(p, outline, true);
            }
            stroke(p, p.options.palette.sensorRange, p.options.outlineWidth, true);
            cairo_restore(p.cr);
        }

        void drawRobot(const Painter &p, const Scenario &s, const Pose2 &pose)
        {
            const RenderPalette &c = p.options.palette;
            drawFieldOfView(p, s, pose);
            cairo_new_path(p.cr);
            traceFootprint(p, s.robot.footprint, pose);
            fillStroke(p.cr, c.robot, c.footprint, 2.0 * p.options.outlineWidth);
            drawHeading(p, pose, 2.0 * p.options.markerRadius, c.outline);
        }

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
            drawPath(p, scene.path, s.robot.footprint);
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
