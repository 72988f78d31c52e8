// The private parts of the renderer shared by its files (src/render/Render*.cpp, Renderer.cpp): the layout
// constants, the Painter every drawing function takes, and the drawing functions one file uses from another.
#ifndef OMPL_FRTREE_SRC_RENDER_RENDER_DETAIL_
#define OMPL_FRTREE_SRC_RENDER_RENDER_DETAIL_

#include <cairo.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ompl_frtree/render/ImageFrame.h"
#include "ompl_frtree/render/RenderOptions.h"
#include "ompl_frtree/render/RenderScene.h"
#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    namespace render_detail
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
        /** \brief Inner to outer radius of the star marker. */
        constexpr double starInnerRatio = 0.45;
        /** \brief Straight pieces of the arc of a limited field of view. */
        constexpr int fovArcSteps = 64;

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

        // RenderPrimitives.cpp: the drawing primitives: colours, paths, markers and text on a Painter.

        void setColour(cairo_t *cr, const RenderColour &c);

        void moveTo(const Painter &p, const Point &world);

        void lineTo(const Painter &p, const Point &world);

        /** \brief Append a polyline (or, when \e closed, a polygon) of world points to the current path. */
        void tracePoints(const Painter &p, const std::vector<Point> &points, bool closed);

        /** \brief Append a circle of world centre \e centre and radius \e radius pixels. */
        void traceCircle(const Painter &p, const Point &centre, double radius);

        /** \brief Fill the current path with \e fill, then stroke it with \e stroke at \e width (0: no stroke). */
        void fillStroke(cairo_t *cr, const RenderColour &fill, const RenderColour &stroke, double width);

        /** \brief Stroke the current path, dashed or solid. */
        void stroke(const Painter &p, const RenderColour &colour, double width, bool dashed);

        /** \brief An intermediate goal: a hollow diamond, so the marker of the node beneath stays visible. */
        void drawGoalRing(const Painter &p, const Point &q, double radius, const RenderColour &colour);

        /** \brief A marker of \e radius pixels centred at image point \e q. */
        void drawMarkerAt(const Painter &p, Marker marker, const Point &q, double radius, const RenderColour &colour);

        void drawMarker(const Painter &p, Marker marker, const Point &world, double radius, const RenderColour &colour);

        void showText(const Painter &p, const Point &baseline, const std::string &text, double size);

        double textWidth(cairo_t *cr, const std::string &text, double size);

        const RenderColour &statusColour(const RenderPalette &palette, RenderNodeStatus status);

        Marker statusMarker(RenderNodeStatus status);

        // RenderWorld.cpp: the world: its floor, bounds, obstacles and grid, and the scans.

        /** \brief Restrict drawing to the world (scans, grids and the sensor range may reach beyond it);
            undone by cairo_restore. */
        void clipToWorld(const Painter &p);

        void drawFloor(const Painter &p);

        void drawBounds(const Painter &p);

        void drawObstacles(const Painter &p, const World &world);

        void drawRays(const Painter &p, const std::vector<RenderScan> &scans);

        void drawScanPoints(const Painter &p, const std::vector<RenderScan> &scans);

        /** \brief How the edge to a node of \e status is stroked: open and visited solid, dead dashed, pruned thin
            and dashed. */
        struct EdgeStyle
        {
            RenderColour colour;
            double width;
            bool dashed;
        };

        // RenderTree.cpp: the free regions and the tree: translucent regions, the tree's edges and nodes by status.

        void drawRegions(const Painter &p, const std::vector<ConvexPolygon> &regions, const RenderColour &fill,
                         const RenderColour &outline);

        EdgeStyle edgeStyle(const RenderOptions &o, RenderNodeStatus status);

        double nodeRadius(const RenderOptions &o, RenderNodeStatus status);

        void drawTreeEdges(const Painter &p, const std::vector<RenderNode> &nodes);

        /** \brief Node markers, drawn above the trajectory: visited replan points lie on it. */
        void drawTreeNodes(const Painter &p, const std::vector<RenderNode> &nodes);

        // RenderTrajectory.cpp: the trajectory and the robot: the driven path with footprints, headings, start, goal
        // and robot.

        /** \brief The driven path with footprints; coloured by \e speeds (one per step, see RenderScene) if any. */
        void drawPath(const Painter &p, const std::vector<Pose2> &path, const std::vector<double> &speeds,
                      const RobotDescription &robot);
        /** \brief The colour of \e speed on the path's scale: blue at rest through green and yellow to red at
            \e maxSpeed and above. */
        RenderColour speedColour(double speed, double maxSpeed);

        void drawStartGoal(const Painter &p, const Scenario &s);

        /** \brief True iff the scenario's sensor sees less than the full circle. */
        bool limitedView(const Scenario &s);

        /** \brief Outline what the sensor of the robot at \e pose covers: the range circle about the sensor, or
            with a limited field of view the sector it spans. */
        void drawFieldOfView(const Painter &p, const Scenario &s, const Pose2 &pose);

        void drawRobot(const Painter &p, const Scenario &s, const Pose2 &pose);

        // RenderLegend.cpp: the annotations: scale bar, title and legend.

        void drawScaleBar(const Painter &p);

        std::string titleOf(const RenderScene &scene);

        void drawTitle(const Painter &p, const std::string &title);

        /** \brief Width and height of the legend: its rows, a gap, the notes; measured with a scratch surface,
            since the image's size depends on it. */
        Point legendSize(const RenderScene &scene, const RenderOptions &o);

        void drawLegend(const Painter &p, const RenderScene &scene);
    }  // namespace render_detail
}  // namespace ompl_frtree

#endif
