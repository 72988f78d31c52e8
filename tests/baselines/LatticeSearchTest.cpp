// LatticeSearch: the benchmark's reference paths (shortest known-map paths for the exact footprint) and its
// feasibility verdicts.
#include <gtest/gtest.h>

#include "ompl_frtree/baselines/LatticeSearch.h"
#include "ompl_frtree/world/GroundTruth.h"
#include "ompl_frtree/world/Scenario.h"

using namespace ompl_frtree;

namespace
{
    const Footprint kBox = Footprint::box(0.6, 0.4);

    // A wall across x in [2.9, 3.1] of a 6 m x 4 m field with one opening y in [2 - gap/2, 2 + gap/2].
    World wallWithGap(double gap)
    {
        World w(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 4)));
        const double lo = 2.0 - gap / 2, hi = 2.0 + gap / 2;
        w.addObstacle(BoxObstacle{{3.0, lo / 2}, {0.2, lo}, 0.0});
        w.addObstacle(BoxObstacle{{3.0, (hi + 4.0) / 2}, {0.2, 4.0 - hi}, 0.0});
        return w;
    }
}  // namespace

TEST(LatticeSearch, StraightLineInFreeSpace)
{
    const World world(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 4)));
    const CollisionChecker checker(world, kBox);
    const LatticePath path = LatticeSearch(checker).search({1.0, 2.0, 0.0}, {5.0, 2.0}, 0.1);
    ASSERT_TRUE(path.found);
    // Stops at the first lattice position within 0.1 m of the goal: x = 4.9.
    EXPECT_NEAR(path.length, 3.9, 1e-9);
    EXPECT_NEAR(path.poses.front().x, 1.0, 1e-12);
    EXPECT_LE((path.poses.back().position() - Eigen::Vector2d(5.0, 2.0)).norm(), 0.1 + 1e-9);
}

TEST(LatticeSearch, FindsTheOpeningTheRobotFitsAndProvesTheNarrowerOneClosed)
{
    // 0.46 m through a 0.2 m thick wall: the 0.4 m wide robot passes only within about 5 degrees of heading 0, which
    // the lattice has (headings are world-aligned) although the start faces 0.2 rad off.
    const World open = wallWithGap(0.46);
    const CollisionChecker openChecker(open, kBox);
    const LatticePath through = LatticeSearch(openChecker).search({1.0, 2.0, 0.2}, {5.0, 2.0}, 0.3);
    ASSERT_TRUE(through.found);
    EXPECT_DOUBLE_EQ(through.poses[0].yaw, 0.2);              // the exact start, then the turn onto the
    EXPECT_DOUBLE_EQ(through.poses[1].yaw, 2.0 * M_PI / 32);  // nearest lattice heading
    for (const Pose2 &p : through.poses)
    {
        if (std::abs(p.x - 3.0) < 0.05)
        {
            EXPECT_NEAR(p.yaw, 0.0, 1e-12) << "in the opening at x = " << p.x;
        }
    }
    const PathCheck check = checkPath(openChecker, through.poses);
    EXPECT_TRUE(check.collisionFree) << "first collision at " << check.firstCollision;
    EXPECT_LT(through.length, 4.0);

    // 0.36 m: narrower than the robot in every heading; the lattice is exhausted.
    const World closed = wallWithGap(0.36);
    const CollisionChecker closedChecker(closed, kBox);
    LatticeParams coarse;
    coarse.resolution = 0.1;  // keeps the exhaustive search short
    coarse.headings = 16;
    const LatticePath none = LatticeSearch(closedChecker, coarse).search({1.0, 2.0, 0.0}, {5.0, 2.0}, 0.3);
    EXPECT_FALSE(none.found);
    EXPECT_GT(none.expansions, 1000u);
}

TEST(LatticeSearch, DetoursAroundAnObstacleOnTheDirectLine)
{
    World w(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 4)));
    w.addObstacle(CircleObstacle{{3.0, 2.0}, 0.5});
    const CollisionChecker checker(w, kBox);
    const LatticePath path = LatticeSearch(checker).search({1.0, 2.0, 0.0}, {5.0, 2.0}, 0.1);
    ASSERT_TRUE(path.found);
    EXPECT_TRUE(checkPath(checker, path.poses).collisionFree);
    // Longer than the straight 3.9 m, shorter than going around with a wide berth.
    EXPECT_GT(path.length, 3.95);
    EXPECT_LT(path.length, 4.8);
}

TEST(LatticeSearch, StartInCollisionOrBadParametersAreReported)
{
    World w(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(6, 4)));
    w.addObstacle(CircleObstacle{{1.0, 2.0}, 0.5});
    const CollisionChecker checker(w, kBox);
    EXPECT_FALSE(LatticeSearch(checker).search({1.0, 2.0, 0.0}, {5.0, 2.0}, 0.1).found);
    EXPECT_THROW(LatticeSearch(checker).search({7.0, 2.0, 0.0}, {5.0, 2.0}, 0.1), std::invalid_argument);
    LatticeParams bad;
    bad.headings = 2;
    EXPECT_THROW(LatticeSearch(checker, bad), std::invalid_argument);
    LatticeParams huge;
    huge.maxNodes = 1000;
    EXPECT_THROW(LatticeSearch(checker, huge).search({3.0, 1.0, 0.0}, {5.0, 2.0}, 0.1), std::invalid_argument);
}

TEST(LatticeSearch, FindsPathsInGridWorlds)
{
    // The office map: the clearance field does not cover grids, so every pose gets the exact test.
    const Scenario office = loadScenario(FRTREE_SOURCE_DIR "/scenarios/office.yaml");
    const CollisionChecker checker(office.world, office.robot.footprint);
    const LatticePath path = LatticeSearch(checker).search(office.start, office.goal, office.goalTolerance);
    ASSERT_TRUE(path.found);
    EXPECT_TRUE(checkPath(checker, path.poses).collisionFree);
    EXPECT_GT(path.length, (office.goal - office.start.position()).norm());
    // A wall of grid cells across the whole map closes it.
    OccupancyGrid grid = *office.world.grid();  // the office has no other obstacles
    World walled(office.world.bounds());
    const int col = static_cast<int>((0.5 * (office.start.x + office.goal.x()) - grid.origin.x()) / grid.resolution);
    for (int row = 0; row < grid.height; ++row)
        grid.occupied[static_cast<std::size_t>(row) * grid.width + col] = true;
    walled.setGrid(grid);
    const CollisionChecker closed(walled, office.robot.footprint);
    EXPECT_FALSE(LatticeSearch(closed).search(office.start, office.goal, office.goalTolerance).found);
}
