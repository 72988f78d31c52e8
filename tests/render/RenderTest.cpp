#include <gtest/gtest.h>

#include <cairo.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../support/ExceptionMessage.h"
#include "ompl_frtree/render/Renderer.h"
#include "ompl_frtree/render/SceneFromRun.h"
#include "ompl_frtree/render/SpeedPlot.h"

using namespace ompl_frtree;
using ompl_frtree::testing::messageOf;
using Point = Eigen::Vector2d;

namespace
{
    /** \brief A 10 x 6 m world with one obstacle of every kind, a path around them, regions and nodes of every
        status placed away from the path (so their pixels are not painted over). */
    struct TestScene
    {
        Scenario scenario;
        RenderScene scene;
        std::vector<Point> waypoints{{1.0, 1.0}, {4.5, 2.3}, {7.6, 2.8}, {9.0, 5.0}};

        TestScene()
        {
            scenario.name = "render test";
            scenario.world = World(Box2(Point(0.0, 0.0), Point(10.0, 6.0)));
            scenario.world.addObstacle(CircleObstacle{{3.0, 4.0}, 0.6});
            scenario.world.addObstacle(BoxObstacle{{6.0, 1.2}, {1.2, 0.6}, 0.5});
            scenario.world.addObstacle(
                PolygonObstacle{ConvexPolygon::fromPoints({{7.5, 4.0}, {8.5, 4.2}, {7.8, 5.2}})});
            OccupancyGrid grid;
            grid.resolution = 0.25;
            grid.origin = {0.25, 4.5};
            grid.width = 4;
            grid.height = 3;
            grid.occupied = {true, true, false, false, true, true, false, false, false, false, false, true};
            scenario.world.setGrid(grid);
            scenario.start = Pose2(1.0, 1.0, 0.3);
            scenario.goal = {9.0, 5.0};
            scenario.goalTolerance = 0.4;

            scene.scenario = &scenario;
            for (std::size_t k = 0; k + 1 < waypoints.size(); ++k)
            {
                const Point a = waypoints[k], b = waypoints[k + 1];
                const double yaw = std::atan2((b - a).y(), (b - a).x());
                const int steps = static_cast<int>(std::ceil((b - a).norm() / 0.02));
                for (int i = 0; i < steps; ++i)
                    scene.path.push_back(Pose2(a + (b - a) * (double(i) / steps), yaw));
            }
            scene.path.push_back(Pose2(waypoints.back(), M_PI / 2));
            scene.regions = {ConvexPolygon::fromBox(Box2(Point(0.5, 0.3), Point(4.8, 3.0))),
                             ConvexPolygon::fromOrientedBox({6.0, 2.6}, {3.5, 1.2}, 0.15)};
            scene.corridor = {ConvexPolygon::fromOrientedBox({8.4, 3.8}, {1.0, 2.6}, 0.0)};
            scene.nodes = {
                node({1.0, 1.0}, -1, RenderNodeStatus::Visited), node({2.0, 2.8}, 0, RenderNodeStatus::Visited),
                node({5.2, 4.6}, 1, RenderNodeStatus::Dead),     node({8.8, 1.2}, 1, RenderNodeStatus::Open),
                node({1.5, 3.4}, 1, RenderNodeStatus::Open),     node({3.5, 0.15}, 1, RenderNodeStatus::Pruned)};
            scene.nodes[3].edge = {{2.0, 2.8}, {6.0, 0.4}, {8.8, 1.2}};
            RenderScan scan;
            scan.origin = waypoints[1];
            for (int i = 0; i < 90; ++i)
                scan.points.push_back(waypoints[1] + 2.5 * unitVector(i * 2.0 * M_PI / 90));
            scene.scans = {scan};
            scene.intermediateGoals = {waypoints[1], waypoints[2]};
            scene.robot = Pose2(waypoints[2], 0.2);
            scene.notes = {"replans: 3", "path length: 9.7 m"};
        }

        static RenderNode node(const Point &p, int parent, RenderNodeStatus status)
        {
            RenderNode n;
            n.point = p;
            n.parent = parent;
            n.status = status;
            return n;
        }
    };

    /** \brief A fresh empty directory for one test's files. */
    std::filesystem::path tempDir(const std::string &name)
    {
        const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("frtree_render_" + name);
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        return dir;
    }

    struct SurfaceDeleter
    {
        void operator()(cairo_surface_t *s) const { cairo_surface_destroy(s); }
    };

    /** \brief A decoded PNG, for pixel checks (alpha ignored: the background is opaque). */
    class Image
    {
    public:
        explicit Image(const std::string &file) : surface_(cairo_image_surface_create_from_png(file.c_str()))
        {
            if (cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS)
                throw std::runtime_error("cannot decode " + file);
            cairo_surface_flush(surface_.get());
        }
        int width() const { return cairo_image_surface_get_width(surface_.get()); }
        int height() const { return cairo_image_surface_get_height(surface_.get()); }
        std::uint32_t pixel(int x, int y) const
        {
            const unsigned char *row =
                cairo_image_surface_get_data(surface_.get()) + y * cairo_image_surface_get_stride(surface_.get());
            return reinterpret_cast<const std::uint32_t *>(row)[x] & 0xffffffu;
        }
        /** \brief True iff the pixel at \e q (rounded) is within \e tol (0-255 per channel) of opaque \e c. */
        bool near(const Point &q, const RenderColour &c, int tol = 3) const
        {
            const std::uint32_t v = pixel(static_cast<int>(std::floor(q.x())), static_cast<int>(std::floor(q.y())));
            const int channels[] = {int((v >> 16) & 255), int((v >> 8) & 255), int(v & 255)};
            const double want[] = {c.r, c.g, c.b};
            for (int i = 0; i < 3; ++i)
                if (std::abs(channels[i] - static_cast<int>(std::lround(255 * want[i]))) > tol)
                    return false;
            return true;
        }
        /** \brief True iff some pixel within \e radius pixels of \e q is near \e c. */
        bool nearby(const Point &q, const RenderColour &c, int radius) const
        {
            for (int dx = -radius; dx <= radius; ++dx)
                for (int dy = -radius; dy <= radius; ++dy)
                    if (near(q + Point(dx, dy), c))
                        return true;
            return false;
        }
        std::size_t distinctColours() const
        {
            std::set<std::uint32_t> colours;
            for (int y = 0; y < height(); ++y)
                for (int x = 0; x < width(); ++x)
                    colours.insert(pixel(x, y));
            return colours.size();
        }

    private:
        std::unique_ptr<cairo_surface_t, SurfaceDeleter> surface_;
    };

    std::string readFile(const std::filesystem::path &file)
    {
        std::ifstream in(file);
        std::stringstream ss;
        ss << in.rdbuf();
        return ss.str();
    }

    /** \brief Minimal XML well-formedness: every tag closes in order, one root, nothing but space after it.
        Returns the error, or "" when well-formed. */
    std::string xmlError(const std::string &xml)
    {
        std::vector<std::string> open;
        bool rootSeen = false;
        std::size_t i = 0;
        while ((i = xml.find('<', i)) != std::string::npos)
        {
            if (xml.compare(i, 4, "<!--") == 0 || xml.compare(i, 2, "<?") == 0 || xml.compare(i, 2, "<!") == 0)
            {
                const std::size_t end = xml.find('>', i);
                if (end == std::string::npos)
                    return "unterminated declaration";
                i = end + 1;
                continue;
            }
            const std::size_t end = xml.find('>', i);
            if (end == std::string::npos)
                return "unterminated tag";
            const std::string tag = xml.substr(i + 1, end - i - 1);
            i = end + 1;
            if (tag.empty())
                return "empty tag";
            if (tag[0] == '/')
            {
                if (open.empty() || open.back() != tag.substr(1))
                    return "unexpected </" + tag.substr(1) + ">";
                open.pop_back();
                continue;
            }
            if (open.empty() && rootSeen)
                return "second root element";
            rootSeen = true;
            if (tag.back() != '/')
                open.push_back(tag.substr(0, tag.find_first_of(" \t\n/")));
        }
        if (!open.empty())
            return "unclosed <" + open.back() + ">";
        return rootSeen ? "" : "no root element";
    }

    std::size_t count(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (std::size_t i = text.find(what); i != std::string::npos; i = text.find(what, i + 1))
            ++n;
        return n;
    }

    /** \brief Cairo's SVG colour notation, e.g. "rgb(10%,65%,20%)" for RenderColour{0.1, 0.65, 0.2}. */
    std::string svgColour(const RenderColour &c)
    {
        std::ostringstream os;
        os << "rgb(" << 100 * c.r << "%," << 100 * c.g << "%," << 100 * c.b << "%)";
        return os.str();
    }
}  // namespace

TEST(Render, FrameMapsWorldToImageWithYUp)
{
    RenderOptions options;
    options.pixelsPerMetre = 50.0;
    const ImageFrame frame(Box2(Point(-2.0, 1.0), Point(8.0, 5.0)), options);
    EXPECT_DOUBLE_EQ(frame.pixelsPerMetre(), 50.0);
    const Point topLeft = frame.toImage({-2.0, 5.0});
    const Point bottomRight = frame.toImage({8.0, 1.0});
    EXPECT_TRUE(topLeft.isApprox(frame.map().min()));
    EXPECT_NEAR((bottomRight - topLeft).x(), 500.0, 1e-9);
    EXPECT_NEAR((bottomRight - topLeft).y(), 200.0, 1e-9);  // world y up = image y down
    EXPECT_TRUE(frame.toWorld(frame.toImage({3.3, 2.1})).isApprox(Point(3.3, 2.1)));
    EXPECT_GE(frame.width(), 500 + 2 * options.margin + options.legendWidth);
    EXPECT_GE(frame.height(), 200 + 2 * options.margin);
    EXPECT_GE(frame.legendOrigin().x(), frame.map().max().x());
    EXPECT_GE(frame.scaleBarOrigin().y(), frame.map().max().y());
}

TEST(Render, AutomaticScaleFitsTheLongerSide)
{
    RenderOptions options;
    options.autoMapSide = 800;
    const ImageFrame frame(Box2(Point(0.0, 0.0), Point(20.0, 50.0)), options);
    EXPECT_DOUBLE_EQ(frame.pixelsPerMetre(), 16.0);
    EXPECT_NEAR(frame.map().sizes().y(), 800.0, 1e-9);
}

TEST(Render, FrameReducesScaleToMaxImageSide)
{
    RenderOptions options;
    options.pixelsPerMetre = 100.0;
    options.maxImageSide = 1000;
    const ImageFrame frame(Box2(Point(0.0, 0.0), Point(50.0, 20.0)), options);
    EXPECT_DOUBLE_EQ(frame.pixelsPerMetre(), 20.0);
    EXPECT_NEAR(frame.map().sizes().x(), 1000.0, 1e-9);
}

TEST(Render, LegendAndImageGrowToFitTheirText)
{
    const TestScene t;
    const ImageFrame plain = imageFrame(t.scene);
    RenderScene longNote = t.scene;
    longNote.notes.push_back(std::string(120, 'm'));
    EXPECT_GT(imageFrame(longNote).width(), plain.width() + 300);
    RenderScene longTitle = t.scene;
    longTitle.title = std::string(150, 'm');
    EXPECT_GT(imageFrame(longTitle).width(), plain.width() + 300);
    RenderScene manyNotes = t.scene;
    manyNotes.notes.assign(60, "note");
    EXPECT_GT(imageFrame(manyNotes).height(), plain.height() + 500);
}

TEST(Render, PngDecodesAndShowsEveryElement)
{
    const TestScene t;
    const RenderOptions options;
    const std::filesystem::path file = tempDir("png") / "run.png";
    renderPng(t.scene, file.string(), options);
    const Image image(file.string());
    const ImageFrame frame = imageFrame(t.scene, options);
    ASSERT_EQ(image.width(), frame.width());
    ASSERT_EQ(image.height(), frame.height());
    EXPECT_GT(image.distinctColours(), 200u);

    const RenderPalette &c = options.palette;
    const auto at = [&](const Point &world) { return frame.toImage(world); };
    // Obstacles of every kind (centres), an occupied grid cell, and not a free one.
    EXPECT_TRUE(image.near(at({3.0, 4.0}), c.obstacle));
    EXPECT_TRUE(image.near(at({6.0, 1.2}), c.obstacle));
    EXPECT_TRUE(image.near(at({7.95, 4.45}), c.obstacle));
    EXPECT_TRUE(image.near(at({0.375, 4.625}), c.obstacle));
    EXPECT_TRUE(image.near(at({1.125, 5.125}), c.obstacle));
    EXPECT_FALSE(image.near(at({0.875, 4.625}), c.obstacle));
    EXPECT_TRUE(image.near(at({0.5, 5.5}), c.worldFloor));
    // The path, away from the markers drawn over it.
    int pathSamples = 0;
    for (std::size_t i = 0; i < t.scene.path.size(); i += 10)
    {
        const Point q = t.scene.path[i].position();
        if ((q - t.waypoints.front()).norm() < 0.6 || (q - t.waypoints[1]).norm() < 0.4 ||
            (q - t.waypoints[2]).norm() < 0.9 || (q - t.waypoints.back()).norm() < 0.6)
            continue;
        EXPECT_TRUE(image.nearby(at(q), c.path, 1)) << "path pixel missing at " << q.transpose();
        ++pathSamples;
    }
    EXPECT_GT(pathSamples, 20);
    // Nodes: the marker centre has the status colour.
    for (std::size_t i = 1; i + 1 < t.scene.nodes.size(); ++i)
    {
        const RenderNode &n = t.scene.nodes[i];
        const RenderColour &want = n.status == RenderNodeStatus::Open   ? c.open
                                   : n.status == RenderNodeStatus::Dead ? c.dead
                                                                        : c.visited;
        EXPECT_TRUE(image.near(at(n.point), want)) << "node " << i;
    }
    // Pruned nodes are hidden by default.
    EXPECT_TRUE(image.near(at(t.scene.nodes.back().point), c.worldFloor));
    // The bent edge of node 3 passes through its middle vertex.
    EXPECT_TRUE(image.nearby(at({6.0, 0.4}), c.open, 1));
    // The goal star's centre.
    EXPECT_TRUE(image.near(at(t.scenario.goal), c.goal));
}

TEST(Render, PrunedNodesAreDrawnOnRequest)
{
    const TestScene t;
    RenderOptions options;
    options.drawPruned = true;
    const std::filesystem::path file = tempDir("pruned") / "pruned.png";
    renderPng(t.scene, file.string(), options);
    const Image image(file.string());
    const RenderColour &p = options.palette.pruned, &f = options.palette.worldFloor;
    const RenderColour blended{p.a * p.r + (1 - p.a) * f.r, p.a * p.g + (1 - p.a) * f.g, p.a * p.b + (1 - p.a) * f.b};
    EXPECT_TRUE(image.near(imageFrame(t.scene, options).toImage(t.scene.nodes.back().point), blended));
}

TEST(Render, SvgIsWellFormedWithTheSameLayout)
{
    const TestScene t;
    const RenderOptions options;
    const std::filesystem::path file = tempDir("svg") / "run.svg";
    renderSvg(t.scene, file.string(), options);
    const std::string svg = readFile(file);
    EXPECT_EQ(xmlError(svg), "");
    const ImageFrame frame = imageFrame(t.scene, options);
    EXPECT_NE(svg.find("<svg"), std::string::npos);
    EXPECT_NE(svg.find("width=\"" + std::to_string(frame.width()) + "px\""), std::string::npos);
    EXPECT_NE(svg.find("height=\"" + std::to_string(frame.height()) + "px\""), std::string::npos);
    // Every region, node marker and footprint is its own path element.
    EXPECT_GT(count(svg, "<path"), t.scene.regions.size() + t.scene.nodes.size() + 10);
    const RenderPalette &c = options.palette;
    for (const RenderColour &colour : {c.obstacle, c.open, c.visited, c.dead, c.path, c.intermediateGoal, c.goal})
        EXPECT_NE(svg.find(svgColour(colour)), std::string::npos) << svgColour(colour);
}

TEST(Render, OmittedElementsAreNotDrawn)
{
    TestScene t;
    t.scene.path.clear();
    t.scene.nodes.clear();
    t.scenario.world = World(t.scenario.world.bounds());
    const RenderOptions options;
    const std::filesystem::path file = tempDir("omitted") / "empty.png";
    renderPng(t.scene, file.string(), options);
    const Image image(file.string());
    const ImageFrame frame = imageFrame(t.scene, options);
    EXPECT_FALSE(image.near(frame.toImage({3.0, 4.0}), options.palette.obstacle));
    EXPECT_FALSE(image.nearby(frame.toImage(0.5 * (t.waypoints[1] + t.waypoints[2])), options.palette.path, 1));
    EXPECT_FALSE(image.near(frame.toImage({5.2, 4.6}), options.palette.dead));
}

TEST(Render, FramesAreOnePicturePerScene)
{
    const TestScene t;
    std::vector<RenderScene> scenes(3, t.scene);
    scenes[1].title = "replan 2";
    const std::filesystem::path dir = tempDir("frames") / "sub";
    const std::vector<std::string> files = renderFrames(scenes, dir.string(), RenderOptions(), "svg");
    ASSERT_EQ(files.size(), 3u);
    EXPECT_EQ(files[0], (dir / "frame_000.svg").string());
    EXPECT_EQ(files[2], (dir / "frame_002.svg").string());
    for (const std::string &f : files)
        EXPECT_EQ(xmlError(readFile(f)), "") << f;
}

TEST(Render, RenderFileChoosesTheFormatByExtension)
{
    const TestScene t;
    const std::filesystem::path dir = tempDir("ext");
    renderFile(t.scene, (dir / "a.PNG").string());
    renderFile(t.scene, (dir / "b.svg").string());
    EXPECT_NO_THROW(Image((dir / "a.PNG").string()));
    EXPECT_EQ(readFile(dir / "b.svg").rfind("<?xml", 0), 0u);
    const std::string jpg = (dir / "c.jpg").string();
    EXPECT_EQ(messageOf([&] { renderFile(t.scene, jpg); }),
              "cannot render " + jpg + ": the extension must be .png or .svg");
}

TEST(Render, ErrorsNameTheFileOrField)
{
    TestScene t;
    const std::string missing = "/nonexistent-frtree-dir/run.png";
    EXPECT_EQ(messageOf([&] { renderPng(t.scene, missing); }), "cannot write " + missing);
    EXPECT_EQ(messageOf([&] { renderSvg(t.scene, "/nonexistent-frtree-dir/run.svg"); }),
              "cannot write /nonexistent-frtree-dir/run.svg");
    const std::filesystem::path blocker = tempDir("errors") / "file";
    std::ofstream(blocker) << "x";
    EXPECT_EQ(messageOf([&] { renderFrames({t.scene}, blocker.string()); })
                  .rfind("cannot create directory " + blocker.string(), 0),
              0u);

    RenderScene noScenario = t.scene;
    noScenario.scenario = nullptr;
    EXPECT_EQ(messageOf([&] { imageFrame(noScenario); }), "RenderScene::scenario is null");
    RenderScene badParent = t.scene;
    badParent.nodes[2].parent = 9;
    EXPECT_EQ(messageOf([&] { imageFrame(badParent); }),
              "RenderScene::nodes[2].parent = 9 is not -1 or another node's index");
    RenderScene nanPath = t.scene;
    nanPath.path[4].x = std::nan("");
    EXPECT_EQ(messageOf([&] { imageFrame(nanPath); }), "RenderScene::path[4] is not finite");
    RenderScene shortSpeeds = t.scene;
    shortSpeeds.pathSpeeds.assign(3, 0.5);
    EXPECT_EQ(messageOf([&] { imageFrame(shortSpeeds); }), "RenderScene::pathSpeeds has 3 values for a path of " +
                                                               std::to_string(t.scene.path.size()) +
                                                               " poses (one per step wanted)");
    RenderOptions badScale;
    badScale.pixelsPerMetre = -1.0;
    EXPECT_EQ(messageOf([&] { imageFrame(t.scene, badScale); }),
              "RenderOptions::pixelsPerMetre must be non-negative (0: automatic) (got -1)");
    EXPECT_EQ(messageOf([&] { ImageFrame(Box2(), RenderOptions()); }),
              "RenderScene: the world bounds are empty or not finite");
    OccupancyGrid grid = *t.scenario.world.grid();
    grid.occupied.pop_back();
    t.scenario.world.setGrid(grid);
    EXPECT_EQ(messageOf([&] { imageFrame(t.scene); }), "world grid: occupied must hold width*height cells");
}

TEST(Render, ALimitedFieldOfViewIsDrawnAsItsSector)
{
    // An empty 10 x 6 m world, the robot at (5, 3) heading +x with a 2 m sensor mounted 0.2 m ahead: with 360
    // degrees the range circle is drawn about the sensor; with 90 degrees only the sector it spans.
    auto draw = [](double fov)
    {
        Scenario s;
        s.name = "fov";
        s.world = World(Box2(Point(0.0, 0.0), Point(10.0, 6.0)));
        s.start = Pose2(1.0, 1.0, 0.0);
        s.goal = {9.0, 5.0};
        s.sensor.range = 2.0;
        s.sensor.fovDeg = fov;
        s.sensor.offset = Pose2(0.2, 0.0, 0.0);
        RenderScene scene;
        scene.scenario = &s;
        scene.robot = Pose2(5.0, 3.0, 0.0);
        RenderOptions options;
        options.pixelsPerMetre = 50.0;
        const std::filesystem::path file = tempDir("fov") / ("fov" + std::to_string(int(fov)) + ".png");
        renderPng(scene, file.string(), options);
        return std::make_pair(Image(file.string()), imageFrame(scene, options));
    };
    const RenderColour floor = RenderOptions().palette.worldFloor;
    // True iff some pixel within 1 pixel of the world point differs from the floor.
    auto drawnAt = [&floor](const std::pair<Image, ImageFrame> &picture, const Point &world)
    {
        const Point q = picture.second.toImage(world);
        for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy)
                if (!picture.first.near(q + Point(dx, dy), floor, 1))
                    return true;
        return false;
    };
    const auto full = draw(360.0), sector = draw(90.0);
    const Point sensor(5.2, 3.0);
    const Point behind = sensor + Point(-2.0, 0.0), ahead = sensor + Point(2.0, 0.0);
    const Point edge = sensor + 1.0 * unitVector(M_PI / 4);  // half way along the sector's left edge
    EXPECT_TRUE(drawnAt(full, behind));
    EXPECT_TRUE(drawnAt(full, ahead));
    EXPECT_FALSE(drawnAt(full, edge));
    EXPECT_FALSE(drawnAt(sector, behind));
    EXPECT_TRUE(drawnAt(sector, ahead));
    EXPECT_TRUE(drawnAt(sector, edge));
}

TEST(Render, SpeedPlotIsWrittenAndRefusesBadInput)
{
    // Speed and acceleration over time of a timed path: a PNG of the fixed size, blue lines on white.
    const std::vector<TimedState> path{{Pose2(0, 0, 0), 0.0}, {Pose2(0.5, 0, 0), 1.0}, {Pose2(1.5, 0, 0), 2.0}};
    const std::filesystem::path file = tempDir("speed") / "speed.png";
    renderSpeedPlot(path, 1.0, 0.5, file.string());
    std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> image(
        cairo_image_surface_create_from_png(file.c_str()), &cairo_surface_destroy);
    ASSERT_EQ(cairo_surface_status(image.get()), CAIRO_STATUS_SUCCESS);
    EXPECT_EQ(cairo_image_surface_get_width(image.get()), 900);
    EXPECT_THROW(renderSpeedPlot({path[0]}, 1.0, 0.5, file.string()), std::invalid_argument);
    EXPECT_THROW(renderSpeedPlot(path, 0.0, 0.5, file.string()), std::invalid_argument);
    EXPECT_THROW(renderSpeedPlot(path, 1.0, 0.5, "/nonexistent/dir/speed.png"), std::runtime_error);
}

TEST(Render, PathIsColouredBySpeed)
{
    // The first leg of the path at rest is blue, the last at the maximum speed red; the speeds of a timed path are
    // those of its steps between distinct poses (a wait adds none).
    TestScene t;
    const RenderOptions options;
    const std::size_t firstLeg = t.scene.path.size() / 3;
    for (std::size_t i = 0; i + 1 < t.scene.path.size(); ++i)
        t.scene.pathSpeeds.push_back(i < firstLeg ? 0.0 : 2.0 * t.scenario.robot.maxSpeed);
    const std::filesystem::path file = tempDir("speed_path") / "run.png";
    renderPng(t.scene, file.string(), options);
    const Image image(file.string());
    const ImageFrame frame = imageFrame(t.scene, options);
    const RenderColour blue{0.1, 0.2, 0.9}, red{0.9, 0.1, 0.1};
    const Point slow = t.scene.path[firstLeg / 2].position(), fast = Point(8.3, 3.9);  // on the last leg
    EXPECT_TRUE(image.nearby(frame.toImage(slow), blue, 1)) << slow.transpose();
    EXPECT_FALSE(image.nearby(frame.toImage(slow), options.palette.path, 1));
    EXPECT_TRUE(image.nearby(frame.toImage(fast), red, 1)) << fast.transpose();

    const std::vector<TimedState> timed{{Pose2(0, 0, 0), 0.0},
                                        {Pose2(0, 0, 0), 0.5},
                                        {Pose2(0.5, 0, 0), 1.5},
                                        {Pose2(0.5, 0, 0.3), 2.0},
                                        {Pose2(1.5, 0, 0.3), 2.5}};
    EXPECT_EQ(speedsAlong(timed), (std::vector<double>{0.5, 0.0, 2.0}));
}
