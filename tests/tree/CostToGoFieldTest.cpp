// CostToGoField: the obstacle-aware cost-to-go of the global intermediate-goal choice.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ompl_frtree/tree/CostToGoField.h"

using namespace ompl_frtree;

namespace
{
    const Box2 kBounds(Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(10.0, 6.0));

    // Points every 2 cm along the segment a-b: a seen wall.
    std::vector<Eigen::Vector2d> wall(const Eigen::Vector2d &a, const Eigen::Vector2d &b)
    {
        std::vector<Eigen::Vector2d> points;
        const int n = static_cast<int>(std::ceil((b - a).norm() / 0.02));
        for (int k = 0; k <= n; ++k)
            points.push_back(a + (b - a) * (static_cast<double>(k) / n));
        return points;
    }
}  // namespace

TEST(CostToGoField, WithoutObstaclesItIsTheStraightLineWithinTheGridError)
{
    CostToGoField field(kBounds);
    const Eigen::Vector2d goal(9.0, 3.0);
    field.update(goal);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> x(0.0, 10.0), y(0.0, 6.0);
    for (int k = 0; k < 200; ++k)
    {
        const Eigen::Vector2d p(x(rng), y(rng));
        const double straight = (p - goal).norm();
        const double estimate = field.costToGo(p);
        // 8-connected paths are at most 8% longer than the straight line (1 / cos 22.5 deg), plus the cell error.
        EXPECT_GE(estimate, straight - 0.15) << p.transpose();
        EXPECT_LE(estimate, 1.0824 * straight + 0.3) << p.transpose();
    }
}

TEST(CostToGoField, GoesAroundASeenWall)
{
    // A wall from y = 0 to y = 5 at x = 5 leaves a 1 m opening at the top: from (4, 1) to the goal (6, 1) the way
    // leads up and over, about 2 * sqrt(1 + 4.6^2) = 9.4 m instead of 2 m.
    CostToGoField field(kBounds);
    field.addObstaclePoints(wall({5.0, 0.0}, {5.0, 5.0}));
    field.update({6.0, 1.0});
    EXPECT_TRUE(field.blocked({5.0, 2.0}));
    EXPECT_FALSE(field.blocked({5.0, 5.6}));
    const double around = field.costToGo({4.0, 1.0});
    EXPECT_GT(around, 9.0);
    EXPECT_LT(around, 10.5);
}

TEST(CostToGoField, KeepsEveryGapARobotCanPassOpen)
{
    // Two seen walls with a gap of 0.42 m at various angles: a 0.4 m wide robot passes, so must the estimate
    // (inflation 0.125 m at 0.1 m cells, as FRTree sets it for that robot).
    CostToGoParams params;
    params.resolution = 0.1;
    params.inflation = 0.125;
    for (double angle = 0.0; angle < M_PI; angle += M_PI / 12.0)
    {
        CostToGoField field(kBounds, params);
        const Eigen::Vector2d centre(5.0, 3.0);
        const Eigen::Vector2d along(std::cos(angle), std::sin(angle));
        // The wall runs along 'along', across the whole box, with the gap at the centre.
        field.addObstaclePoints(wall(centre - 12.0 * along, centre - 0.21 * along));
        field.addObstaclePoints(wall(centre + 0.21 * along, centre + 12.0 * along));
        const Eigen::Vector2d normal(-along.y(), along.x());
        field.update(centre + 1.5 * normal);
        EXPECT_LT(field.costToGo(centre - 1.5 * normal), 3.6) << "wall at " << angle;
    }
}

TEST(CostToGoField, IsInfiniteWhereSeenObstaclesEncloseThePointOrOutsideTheBounds)
{
    CostToGoField field(kBounds);
    for (const auto &[a, b] : std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>{
             {{1, 1}, {3, 1}}, {{3, 1}, {3, 3}}, {{3, 3}, {1, 3}}, {{1, 3}, {1, 1}}})
        field.addObstaclePoints(wall(a, b));
    field.update({8.0, 3.0});
    EXPECT_TRUE(std::isinf(field.costToGo({2.0, 2.0})));
    EXPECT_TRUE(std::isinf(field.costToGo({11.0, 2.0})));
    EXPECT_FALSE(std::isinf(field.costToGo({5.0, 2.0})));
}

TEST(CostToGoField, RejectsBadParametersAndBoundsNamingThem)
{
    CostToGoParams bad;
    bad.resolution = 0.0;
    EXPECT_THROW(
        {
            try
            {
                CostToGoField field(kBounds, bad);
            }
            catch (const std::invalid_argument &e)
            {
                EXPECT_STREQ(e.what(), "CostToGoParams: resolution must be positive and finite (got 0)");
                throw;
            }
        },
        std::invalid_argument);
    EXPECT_THROW(CostToGoField(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(0, 5))), std::invalid_argument);
}

TEST(CostToGoField, CoarsensHugeWorldsToItsCellBudget)
{
    CostToGoParams params;
    params.maxCells = 10000;
    CostToGoField field(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(1000, 1000)), params);
    EXPECT_GE(field.resolution(), 10.0);
    field.update({500.0, 500.0});
    EXPECT_NEAR(field.costToGo({500.0, 100.0}), 400.0, 2.0 * field.resolution());
}
