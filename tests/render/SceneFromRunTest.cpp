#include <gtest/gtest.h>

#include <cairo.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

#include <filesystem>
#include <memory>

#include "ompl_frtree/render/NavigationPictures.h"
#include "ompl_frtree/render/Renderer.h"
#include "ompl_frtree/render/SceneFromRun.h"
#include "ompl_frtree/tree/FreeRegionTree.h"

#include "../support/NavigationFixture.h"

namespace ob = ompl::base;
using namespace ompl_frtree;
using namespace ompl_frtree::testing;
using Point = Eigen::Vector2d;

namespace
{
    /** \brief FRTree solved once on a small world: a wall with a gap between start and goal. */
    struct SolvedRun
    {
        Scenario scenario;
        std::shared_ptr<FRTree> planner;

        SolvedRun()
        {
            scenario.name = "render run";
            scenario.world = World(Box2(Point(0.0, 0.0), Point(10.0, 6.0)));
            scenario.world.addObstacle(BoxObstacle{{5.0, 1.5}, {0.3, 3.0}, 0.0});
            scenario.world.addObstacle(CircleObstacle{{7.0, 4.2}, 0.4});
            scenario.start = Pose2(1.0, 1.5, 0.0);
            scenario.goal = {9.0, 1.5};
            scenario.goalTolerance = 0.4;
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

            auto space = std::make_shared<ob::SE2StateSpace>();
            ob::RealVectorBounds bounds(2);
            bounds.setLow(0.0);
            bounds.setHigh(0, 10.0);
            bounds.setHigh(1, 6.0);
            space->setBounds(bounds);
            auto si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker([](const ob::State *) { return true; });  // FRTree only checks the start
            si->setup();
            planner = setUpScenarioPlanner(si, scenario, std::make_shared<const World>(scenario.world),
                                      scenarioProblem(si, scenario));
            planner->ob::Planner::solve(60.0);
        }
    };

    const SolvedRun &run()
    {
        static const SolvedRun solved;
        return solved;
    }

    std::filesystem::path tempDir(const std::string &name)
    {
        const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("frtree_scene_" + name);
        std::filesystem::remove_all(dir);
        std::filesystem::create_directories(dir);
        return dir;
    }

    bool decodes(const std::filesystem::path &png, int width, int height)
    {
        cairo_surface_t *s = cairo_image_surface_create_from_png(png.c_str());
        const bool ok = cairo_surface_status(s) == CAIRO_STATUS_SUCCESS && cairo_image_surface_get_width(s) == width &&
                        cairo_image_surface_get_height(s) == height;
        cairo_surface_destroy(s);
        return ok;
    }
}  // namespace

TEST(Render, WholeRunSceneHoldsTheFinalTreeAndPath)
{
    const SolvedRun &r = run();
    const FRTree &planner = *r.planner;
    ASSERT_FALSE(planner.getReplanHistory().empty());
    const RenderScene scene = sceneFromRun(r.scenario, planner);
    EXPECT_EQ(scene.scenario, &r.scenario);
    EXPECT_EQ(scene.path.size(), planner.getExecutedPath().size());
    ASSERT_EQ(scene.nodes.size(), planner.getTree().size());
    for (std::size_t i = 0; i < scene.nodes.size(); ++i)
    {
        const TreeNode &n = planner.getTree().node(i);
        EXPECT_TRUE(scene.nodes[i].point.isApprox(n.replanPoint));
        EXPECT_EQ(scene.nodes[i].parent, n.isRoot() ? -1 : static_cast<int>(n.parent));
        EXPECT_EQ(scene.nodes[i].status == RenderNodeStatus::Dead, n.status == NodeStatus::Dead);
        EXPECT_EQ(scene.nodes[i].status == RenderNodeStatus::Visited, n.status == NodeStatus::Visited);
    }
    EXPECT_EQ(scene.scans.size(), planner.getReplanHistory().size());
    EXPECT_FALSE(scene.regions.empty());
    EXPECT_FALSE(scene.intermediateGoals.empty());
    EXPECT_FALSE(scene.robot.has_value());
    // A beam that hit the wall is a dot; one that reached the range limit only a ray.
    const RenderScan &first = scene.scans.front();
    ASSERT_FALSE(first.points.empty());
    ASSERT_FALSE(first.misses.empty());
    for (const Point &q : first.points)
        EXPECT_LT((q - first.origin).norm(), r.scenario.sensor.range);
}

TEST(Render, FrameShowsTheRunAsItWasAtThatReplanning)
{
    const SolvedRun &r = run();
    const std::vector<ReplanRecord> &history = r.planner->getReplanHistory();
    const std::vector<RenderScene> frames = framesFromRun(r.scenario, *r.planner);
    ASSERT_EQ(frames.size(), history.size());
    for (std::size_t k = 0; k < frames.size(); ++k)
    {
        EXPECT_EQ(frames[k].nodes.size(), history[k].treeSize) << k;
        EXPECT_EQ(frames[k].path.size(), history[k].pathEnd) << k;
        EXPECT_EQ(frames[k].scans.size(), 1u);
        ASSERT_TRUE(frames[k].robot.has_value());
        EXPECT_TRUE(frames[k].robot->position().isApprox(history[k].pose.position()));
        // RenderNodeStatus lists the tree's statuses in NodeStatus order.
        for (std::size_t i = 0; i < frames[k].nodes.size(); ++i)
            EXPECT_EQ(static_cast<int>(frames[k].nodes[i].status), history[k].nodeStatus[i]) << k << " " << i;
    }
    EXPECT_THROW(sceneFromRun(r.scenario, *r.planner, history.size()), std::out_of_range);
}

TEST(Render, NavigationPicturesAreWritten)
{
    const SolvedRun &r = run();
    const std::filesystem::path dir = tempDir("pictures");
    writeNavigationPictures(r.scenario, *r.planner, (dir / "run.png").string(), (dir / "run.svg").string(),
                            (dir / "frames").string());
    const ImageFrame frame = imageFrame(sceneFromRun(r.scenario, *r.planner));
    EXPECT_TRUE(decodes(dir / "run.png", frame.width(), frame.height()));
    EXPECT_GT(std::filesystem::file_size(dir / "run.svg"), 1000u);
    std::size_t frames = 0;
    for (const auto &entry : std::filesystem::directory_iterator(dir / "frames"))
        frames += entry.path().extension() == ".png";
    EXPECT_EQ(frames, r.planner->getReplanHistory().size());
    const ImageFrame first = imageFrame(sceneFromRun(r.scenario, *r.planner, 0));
    EXPECT_TRUE(decodes(dir / "frames" / "frame_000.png", first.width(), first.height()));
}
