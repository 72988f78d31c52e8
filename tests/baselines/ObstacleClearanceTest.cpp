// ObstacleClearance: the distance from a point to the nearest obstacle or wall of a known world.
#include <gtest/gtest.h>

#include "ompl_frtree/baselines/ObstacleClearance.h"
#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/world/World.h"

using namespace ompl_frtree;

TEST(ObstacleClearance, DistancesToCirclesBoxesAndWalls)
{
    World w(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10)));
    w.addObstacle(CircleObstacle{{2.0, 2.0}, 0.5});
    w.addObstacle(BoxObstacle{{7.0, 7.0}, {2.0, 1.0}, 0.0});  // x in [6, 8], y in [6.5, 7.5]
    const ObstacleClearance c(w);
    EXPECT_NEAR(c.at({3.5, 2.0}), 1.0, 1e-12);  // circle
    EXPECT_NEAR(c.at({7.0, 8.5}), 1.0, 1e-12);  // box face
    EXPECT_NEAR(c.at({8.3, 7.9}), 0.5, 1e-12);  // box corner (8, 7.5)
    EXPECT_NEAR(c.at({9.5, 5.0}), 0.5, 1e-12);  // wall
    EXPECT_DOUBLE_EQ(c.at({7.0, 7.0}), 0.0);    // inside the box
    EXPECT_DOUBLE_EQ(c.at({-1.0, 5.0}), 0.0);   // outside the bounds
    EXPECT_TRUE(c.enabled());
    EXPECT_NEAR(ObstacleClearance::inscribedRadius(Footprint::box(0.6, 0.4)), 0.2, 1e-12);
}
