// OptimisticGridNavigator: the idealised navigator that does not know the map (unknown space free, replanning after
// every scan), the yardstick of what not knowing the map costs.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "ompl_frtree/baselines/ObstacleClearance.h"
#include "ompl_frtree/baselines/OptimisticGridNavigator.h"
#include "ompl_frtree/world/ForestGenerator.h"

using namespace ompl_frtree;

namespace
{
    const Footprint kBox = Footprint::box(0.6, 0.4);

    LidarParams lidar(double range)
    {
        LidarParams p;
        p.range = range;
        return p;
    }

    // A 12 x 6 m field with a wall across x in [5.9, 6.1] from y = 0 up to y = top.
    World wallUpTo(double top)
    {
        World w(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(12, 6)));
        w.addObstacle(BoxObstacle{{6.0, top / 2}, {0.2, top}, 0.0});
        return w;
    }

    std::string errorOf(const std::function<void()> &f)
    {
        try
        {
            f();
        }
        catch (const std::invalid_argument &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(OptimisticGridNavigator, DrivesTheOptimumWhereNothingIsInTheWay)
{
    const World world(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 4)));
    const OptimisticGridNavigator navigator(world, kBox, lidar(5.0));
    EXPECT_DOUBLE_EQ(navigator.radius(), 0.21);  // half the 0.4 m width plus the 1 cm clearance
    const OptimisticGridRun run = navigator.navigate({1.0, 2.0}, {5.0, 2.0}, 0.1);
    ASSERT_TRUE(run.passable);
    ASSERT_TRUE(run.reached);
    EXPECT_NEAR(run.optimum, 3.9, 0.03);  // to the goal disc's edge, to within a cell
    EXPECT_NEAR(run.driven, run.optimum, 1e-9);
    EXPECT_EQ(run.violations, 0);
    EXPECT_LE((run.path.back() - Eigen::Vector2d(5.0, 2.0)).norm(), 0.1);
}

TEST(OptimisticGridNavigator, PaysForTheWallItCouldNotSeeAround)
{
    // The wall from the floor up to 4.5 m hides its end from the start: the navigator heads for the goal, learns
    // the wall and turns up to its end; the known-map optimum aims at the end from the start.
    const World world = wallUpTo(4.5);
    const OptimisticGridNavigator navigator(world, kBox, lidar(3.0));
    const OptimisticGridRun run = navigator.navigate({1.0, 2.0}, {11.0, 2.0}, 0.3);
    ASSERT_TRUE(run.passable);
    ASSERT_TRUE(run.reached);
    EXPECT_EQ(run.violations, 0);
    EXPECT_GT(run.driven, 1.05 * run.optimum);
    // Over the wall's end with the disc's clearance, on both counts.
    const double over = std::hypot(5.0, 4.5 + 0.21 - 2.0);
    EXPECT_GT(run.optimum, 2.0 * over - 0.3 - 0.05);
    const ObstacleClearance clearance(world);
    for (const Eigen::Vector2d &p : run.path)
        ASSERT_GE(clearance.at(p), navigator.radius() - 1e-9) << "at (" << p.x() << ", " << p.y() << ")";
    // Seeing the whole field (a range past its diagonal), it drives the optimum.
    const OptimisticGridRun seeing =
        OptimisticGridNavigator(world, kBox, lidar(20.0)).navigate({1.0, 2.0}, {11.0, 2.0}, 0.3);
    EXPECT_NEAR(seeing.driven, seeing.optimum, 1e-9);
    EXPECT_DOUBLE_EQ(seeing.optimum, run.optimum);
}

TEST(OptimisticGridNavigator, AWallAcrossTheFieldIsImpassable)
{
    // The wall's end leaves 0.4 m to the bounds: narrower than the disc.
    const OptimisticGridRun run =
        OptimisticGridNavigator(wallUpTo(5.6), kBox, lidar(5.0)).navigate({1.0, 2.0}, {11.0, 2.0}, 0.3);
    EXPECT_FALSE(run.passable);
    EXPECT_FALSE(run.reached);
    EXPECT_EQ(run.scans, 0);
}

TEST(OptimisticGridNavigator, ReachesSeededForestsAtAboutTheOptimum)
{
    // The forest of FRTree's dense benchmark at 1.0 / m^2 (15 x 5 m, the 0.6 x 0.4 m robot, 5 m lidar): not knowing
    // the map costs this navigator little there (docs/benchmarks.md, "The price of an unknown world").
    ForestParams params;
    params.density = 1.0;
    params.length = 15.0;
    params.width = 5.0;
    int reached = 0;
    for (unsigned int seed = 1; seed <= 3; ++seed)
    {
        params.seed = seed;
        const Scenario forest = generateForest(params);
        const OptimisticGridNavigator navigator(forest.world, forest.robot.footprint, forest.sensor);
        const OptimisticGridRun run = navigator.navigate(forest.start.position(), forest.goal, forest.goalTolerance);
        if (!run.passable)
            continue;
        ++reached;
        ASSERT_TRUE(run.reached) << "seed " << seed;
        EXPECT_EQ(run.violations, 0) << "seed " << seed;
        EXPECT_GE(run.driven, run.optimum - 1e-9) << "seed " << seed;
        EXPECT_LT(run.driven, 1.2 * run.optimum) << "seed " << seed;
    }
    EXPECT_GE(reached, 2);
}

TEST(OptimisticGridNavigator, RefusesBadInputNamingIt)
{
    const World world(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 4)));
    OptimisticGridParams params;
    params.resolution = 0.0;
    EXPECT_EQ(errorOf([&] { OptimisticGridNavigator(world, kBox, lidar(5.0), params); }),
              "OptimisticGridParams: resolution must be positive and finite (got 0)");
    params = OptimisticGridParams();
    params.resolution = 1e-4;
    EXPECT_EQ(errorOf([&] { OptimisticGridNavigator(world, kBox, lidar(5.0), params); }),
              "OptimisticGridNavigator: the grid would have 2400000000 cells (at most 2e7); choose a coarser "
              "resolution");
    World mapped = world;
    OccupancyGrid grid;
    grid.width = grid.height = 4;
    grid.occupied.assign(16, false);
    mapped.setGrid(grid);
    EXPECT_EQ(errorOf([&] { OptimisticGridNavigator(mapped, kBox, lidar(5.0)); }),
              "OptimisticGridNavigator: worlds with an occupancy grid are not supported");
    const OptimisticGridNavigator navigator(world, kBox, lidar(5.0));
    EXPECT_EQ(errorOf(
                  [&] {
                      navigator.navigate({7.0, 2.0}, {5.0, 2.0}, 0.3);
                  }),
              "OptimisticGridNavigator::navigate: the start is outside the bounds");
    EXPECT_EQ(errorOf(
                  [&] {
                      navigator.navigate({1.0, 2.0}, {5.0, NAN}, 0.3);
                  }),
              "OptimisticGridNavigator::navigate: the goal is outside the bounds");
    EXPECT_EQ(errorOf(
                  [&] {
                      navigator.navigate({1.0, 2.0}, {5.0, 2.0}, 0.0);
                  }),
              "OptimisticGridNavigator::navigate: the tolerance must be positive and finite");
}
