// GroundTruth: the dense exact-footprint check of a driven path, and its length.
#include <gtest/gtest.h>

#include "ompl_frtree/world/GroundTruth.h"

using namespace ompl_frtree;
using Eigen::Vector2d;

namespace
{
    // A 1 cm wall across a 10 x 5 m world at x = 5.
    World wallWorld()
    {
        World w(Box2(Vector2d(0, 0), Vector2d(10, 5)));
        w.addObstacle(BoxObstacle{{5.0, 2.5}, {0.01, 5.0}, 0.0});
        return w;
    }
}  // namespace

TEST(GroundTruth, MotionThroughAThinWallCollidesAtTheGivenResolution)
{
    const World w = wallWorld();
    const CollisionChecker c(w, Footprint::box(0.6, 0.4));
    const std::vector<Pose2> path{{3.0, 2.5, 0.0}, {7.0, 2.5, 0.0}};  // both ends free, the motion is not
    const PathCheck fine = checkPath(c, path);
    EXPECT_FALSE(fine.collisionFree);
    EXPECT_EQ(fine.firstCollision, 1u);
    EXPECT_DOUBLE_EQ(fine.length, 4.0);
    EXPECT_DOUBLE_EQ(fine.maxStep, 4.0);
    // Checked only every 5 m of travel the motion's end poses alone are seen: the resolution is honoured.
    EXPECT_TRUE(checkPath(c, path, 5.0).collisionFree);
    EXPECT_FALSE(checkPath(c, path, 0.009).collisionFree);
}

TEST(GroundTruth, CollidingStartIsTheFirstCollision)
{
    const World w = wallWorld();
    const CollisionChecker c(w, Footprint::box(0.6, 0.4));
    const PathCheck check = checkPath(c, {{5.0, 2.5, 0.0}, {7.0, 2.5, 0.0}});
    EXPECT_FALSE(check.collisionFree);
    EXPECT_EQ(check.firstCollision, 0u);
}
