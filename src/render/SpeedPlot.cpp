#include "ompl_frtree/render/SpeedPlot.h"

#include <cairo.h>

#include <algorithm>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace ompl_frtree
{
    namespace
    {
        constexpr int kWidth = 900, kPanelHeight = 220, kLeft = 70, kRight = 20, kTop = 30, kGap = 50;

        /** \brief One panel: a step line of value(segment) over time, the limit dashed, axis labels. */
        template <typename Value>
        void panel(cairo_t *cr, const std::vector<MotionSegment> &segments, double top, double endTime, double limit,
                   const std::string &label, Value value)
        {
            const double height = kPanelHeight, width = kWidth - kLeft - kRight;
            double high = limit;
            for (const MotionSegment &m : segments)
                high = std::max(high, value(m));
            high *= 1.1;
            auto x = [&](double t) { return kLeft + width * t / endTime; };
            auto y = [&](double v) { return top + height * (1.0 - v / high); };
            cairo_set_source_rgb(cr, 0.0, 0.0, 0.0);
            cairo_set_line_width(cr, 1.0);
            cairo_rectangle(cr, kLeft, top, width, height);
            cairo_stroke(cr);
            std::ostringstream text;
            text << label << " (limit " << limit << ", time 0-" << endTime << " s)";
            cairo_move_to(cr, kLeft, top - 8);
            cairo_show_text(cr, text.str().c_str());
            const double dash = 6.0;
            cairo_set_dash(cr, &dash, 1, 0.0);
            cairo_set_source_rgb(cr, 0.8, 0.1, 0.1);
            cairo_move_to(cr, kLeft, y(limit));
            cairo_line_to(cr, kLeft + width, y(limit));
            cairo_stroke(cr);
            cairo_set_dash(cr, nullptr, 0, 0.0);
            cairo_set_source_rgb(cr, 0.1, 0.3, 0.8);
            cairo_set_line_width(cr, 1.5);
            for (const MotionSegment &m : segments)
            {
                cairo_move_to(cr, x(m.start), y(value(m)));
                cairo_line_to(cr, x(m.start + m.duration), y(value(m)));
            }
            cairo_stroke(cr);
        }
    }  // namespace

    void renderSpeedPlot(const std::vector<TimedState> &path, double maxSpeed, double maxAcceleration,
                         const std::string &png)
    {
        if (path.size() < 2 || !(path.back().time > path.front().time))
            throw std::invalid_argument("renderSpeedPlot: the path needs two states at different times");
        if (!(maxSpeed > 0.0) || !(maxAcceleration > 0.0))
            throw std::invalid_argument("renderSpeedPlot: the limits must be positive");
        const std::vector<MotionSegment> segments = motionSegments(path);
        const int height = kTop + 2 * kPanelHeight + kGap + 30;
        std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
            cairo_image_surface_create(CAIRO_FORMAT_RGB24, kWidth, height), &cairo_surface_destroy);
        std::unique_ptr<cairo_t, decltype(&cairo_destroy)> cr(cairo_create(surface.get()), &cairo_destroy);
        cairo_set_source_rgb(cr.get(), 1.0, 1.0, 1.0);
        cairo_paint(cr.get());
        cairo_set_font_size(cr.get(), 13.0);
        const double end = path.back().time;
        panel(cr.get(), segments, kTop, end, maxSpeed, "speed (m/s)",
              [](const MotionSegment &m) { return m.body.norm(); });
        panel(cr.get(), segments, kTop + kPanelHeight + kGap, end, maxAcceleration,
              "acceleration (m/s^2) at each command change", [](const MotionSegment &m) { return m.acceleration; });
        if (cairo_surface_write_to_png(surface.get(), png.c_str()) != CAIRO_STATUS_SUCCESS)
            throw std::runtime_error("cannot write " + png);
    }
}  // namespace ompl_frtree
