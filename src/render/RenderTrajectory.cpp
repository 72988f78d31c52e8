// The renderer's drawing of the trajectory and the robot: the driven path with footprints, headings, start, goal and
// robot (see Renderer.cpp for the scene and the files).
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

        RenderColour speedColour(double speed, double maxSpeed)
        {
            // Piecewise linear through blue, cyan, green, yellow, red.
            static const RenderColour stops[] = {
                {0.1, 0.2, 0.9}, {0.0, 0.7, 0.9}, {0.1, 0.7, 0.2}, {0.95, 0.8, 0.0}, {0.9, 0.1, 0.1}};
            const double s = 4.0 * std::clamp(maxSpeed > 0.0 ? speed / maxSpeed : 1.0, 0.0, 1.0);
            const int i = std::min(3, static_cast<int>(s));
            const double f = s - i;
            const RenderColour &a = stops[i], &b = stops[i + 1];
            return {a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), 1.0};
        }

        void drawPath(const Painter &p, const std::vector<Pose2> &path, const std::vector<double> &speeds,
                      const RobotDescription &robot)
        {
            cairo_new_path(p.cr);
            for (const Pose2 &pose : footprintPoses(path, p.options.footprintSpacing))
                traceFootprint(p, robot.footprint, pose);
            stroke(p, p.options.palette.footprint, p.options.outlineWidth, false);

            cairo_set_line_join(p.cr, CAIRO_LINE_JOIN_ROUND);
            cairo_set_line_cap(p.cr, CAIRO_LINE_CAP_ROUND);
            if (speeds.empty())
            {
                cairo_new_path(p.cr);
                std::vector<Point> points;
                points.reserve(path.size());
                for (const Pose2 &pose : path)
                    points.push_back(pose.position());
                tracePoints(p, points, false);
                stroke(p, p.options.palette.path, p.options.pathWidth, false);
                return;
            }
            // Runs of steps in the same of 32 speed bands are one polyline (small SVGs, joined lines).
            auto band = [&](std::size_t i)
            { return std::lround(32.0 * std::clamp(speeds[i] / robot.maxSpeed, 0.0, 1.0)); };
            for (std::size_t i = 0; i < speeds.size();)
            {
                std::size_t end = i + 1;
                while (end < speeds.size() && band(end) == band(i))
                    ++end;
                std::vector<Point> points;
                for (std::size_t k = i; k <= end; ++k)
                    points.push_back(path[k].position());
                cairo_new_path(p.cr);
                tracePoints(p, points, false);
                stroke(p, speedColour(band(i) / 32.0 * robot.maxSpeed, robot.maxSpeed), p.options.pathWidth, false);
                i = end;
            }
            cairo_set_line_cap(p.cr, CAIRO_LINE_CAP_BUTT);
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
    }  // namespace render_detail
}  // namespace ompl_frtree
