// CostToGoField: the obstacle-aware cost-to-go of the global intermediate-goal choice.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "../support/ExceptionMessage.h"
#include "ompl_frtree/tree/CostToGoField.h"

using namespace ompl_frtree;
using ompl_frtree::testing::messageOf;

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

TEST(CostToGoField, ClosesTheGapsNarrowerThanTheClosedGapAndNoOther)
{
    // A seen wall across the box with a gap at its centre, at various angles, FRTree's cells and inflation for the
    // 0.6 x 0.4 m box: the inflation leaves a 0.38 m gap open (so the estimate stays optimistic for any shape), the
    // closed gap of 0.406 m (the box's width with the margins) closes it, at every angle, and leaves 0.42 m open.
    CostToGoParams params;
    params.resolution = 0.05;
    params.inflation = 0.2 - 0.75 * 0.05;
    const Eigen::Vector2d centre(5.0, 3.0);
    for (double angle = 0.0; angle < M_PI; angle += M_PI / 12.0)
        for (const double gap : {0.38, 0.42})
            for (const double closedGap : {0.0, 0.406})
            {
                const Eigen::Vector2d along(std::cos(angle), std::sin(angle)), normal(-along.y(), along.x());
                params.closedGap = closedGap;
                CostToGoField field(kBounds, params);
                field.addObstaclePoints(wall(centre - 12.0 * along, centre - 0.5 * gap * along));
                field.addObstaclePoints(wall(centre + 0.5 * gap * along, centre + 12.0 * along));
                field.update(centre + 1.5 * normal);
                const double through = field.costToGo(centre - 1.5 * normal);
                if (gap < closedGap)
                    EXPECT_TRUE(std::isinf(through)) << "wall at " << angle << ", gap " << gap;
                else
                    EXPECT_LT(through, 3.6) << "wall at " << angle << ", gap " << gap << ", closed " << closedGap;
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

TEST(CostToGoField, TightGapsCostMoreAndTheWayTakesTheRoomierGap)
{
    // A wall across x = 5 with a 0.44 m gap straight ahead (y 1.78 to 2.22) and a 1.6 m one beside it (y 2.4 to
    // 4): from (2, 2) to (8, 2) the tight gap is the shortest way (6 m, the roomy one about 6.6 m on the grid).
    // Costed for room (0.36 m, ten times at the inflation's edge) the roomy gap is cheaper.
    const auto build = [](double tightCost)
    {
        CostToGoParams params;
        params.room = 0.36;
        params.tightCost = tightCost;
        CostToGoField field(kBounds, params);
        field.addObstaclePoints(wall({5.0, 0.0}, {5.0, 1.78}));
        field.addObstaclePoints(wall({5.0, 2.22}, {5.0, 2.4}));
        field.addObstaclePoints(wall({5.0, 4.0}, {5.0, 6.0}));
        field.update({8.0, 2.0});
        return field;
    };
    const CostToGoField plain = build(0.0), roomy = build(10.0);
    EXPECT_NEAR(plain.costToGo({2.0, 2.0}), 6.0, 0.15);
    EXPECT_GT(roomy.costToGo({2.0, 2.0}), 6.5);
    EXPECT_NEAR(roomy.costToGo({7.0, 5.0}), plain.costToGo({7.0, 5.0}), 1e-9);  // no point near: no extra
    const auto highest = [](const std::vector<Eigen::Vector2d> &way)
    {
        double y = -1.0;
        for (const Eigen::Vector2d &p : way)
            y = std::max(y, p.y());
        return y;
    };
    EXPECT_LT(highest(plain.wayFrom({2.0, 2.0}, 20.0)), 2.2);
    EXPECT_GT(highest(roomy.wayFrom({2.0, 2.0}, 20.0)), 2.6);
    CostToGoParams bad;
    bad.room = -1.0;
    EXPECT_EQ(messageOf([&] { CostToGoField field(kBounds, bad); }),
              "CostToGoParams: room must be finite and >= 0 (got -1)");
}

TEST(CostToGoField, APassageCostSendsTheWayThroughTheOtherGapAndIsCapped)
{
    // The walls of TightGapsCostMoreAndTheWayTakesTheRoomierGap, without the costs for room: the way takes the
    // 0.44 m gap at y = 2 (6 m). A passage cost there (4 more times the length of the two 0.1 m cells within
    // 0.15 m of its middle: 0.8 m more) makes the 1.6 m gap (about 6.6 m) the cheaper way.
    CostToGoParams params;
    params.room = 0.36;
    const auto build = [&](bool roomyGap)
    {
        CostToGoField field(kBounds, params);
        field.addObstaclePoints(wall({5.0, 0.0}, {5.0, 1.78}));
        field.addObstaclePoints(wall({5.0, 2.22}, {5.0, roomyGap ? 2.4 : 6.0}));
        if (roomyGap)
            field.addObstaclePoints(wall({5.0, 4.0}, {5.0, 6.0}));
        field.update({8.0, 2.0});
        return field;
    };
    const auto highest = [](const std::vector<Eigen::Vector2d> &way)
    {
        double y = -1.0;
        for (const Eigen::Vector2d &p : way)
            y = std::max(y, p.y());
        return y;
    };
    CostToGoField field = build(true);
    EXPECT_NEAR(field.room({5.0, 2.0}), std::hypot(0.05, 0.17), 1e-6);  // its cell's centre to the nearest point
    EXPECT_TRUE(std::isinf(field.room({2.0, 2.0})));                    // nothing seen within the room kept
    EXPECT_NEAR(field.costToGo({2.0, 2.0}), 6.0, 0.15);
    EXPECT_LT(highest(field.wayFrom({2.0, 2.0}, 20.0)), 2.2);
    field.addPassageCost({5.0, 2.0}, 0.15, 4.0, 12.0);
    field.update({8.0, 2.0});
    EXPECT_GT(field.costToGo({2.0, 2.0}), 6.4);
    EXPECT_LT(field.costToGo({2.0, 2.0}), 7.0);
    // Straightened, the way still keeps out of the pinch (a straight line through it has the room of the wall's
    // end at y = 2.4).
    EXPECT_GT(highest(field.wayFrom({2.0, 2.0}, 20.0)), 2.5);

    // With the tight gap the only way, the costs add up to the most, then no further: the gap stays a way.
    CostToGoField only = build(false);
    const double free = only.costToGo({2.0, 2.0});
    std::vector<double> costs;
    for (int k = 0; k < 4; ++k)
    {
        only.addPassageCost({5.0, 2.0}, 0.15, 4.0, 12.0);
        only.update({8.0, 2.0});
        costs.push_back(only.costToGo({2.0, 2.0}) - free);
    }
    EXPECT_NEAR(costs[0], 0.8, 1e-9);
    EXPECT_NEAR(costs[2], 3.0 * costs[0], 0.05);
    EXPECT_DOUBLE_EQ(costs[3], costs[2]);
    EXPECT_EQ(messageOf(
                  [&] {
                      only.addPassageCost({5.0, 2.0}, -0.1, 4.0, 12.0);
                  }),
              "CostToGoField::addPassageCost: radius must be finite and >= 0 (got -0.1)");
    EXPECT_EQ(messageOf(
                  [&] {
                      only.addPassageCost({5.0, 2.0}, 0.15, NAN, 12.0);
                  }),
              "CostToGoField::addPassageCost: extra must be finite and >= 0 (got nan)");
}

TEST(CostToGoField, TheWayRunsDownTheFieldAroundSeenWalls)
{
    CostToGoField open(kBounds);
    open.update({9.0, 3.0});
    const auto straight = open.wayFrom({1.0, 3.0}, 20.0);
    ASSERT_EQ(straight.size(), 2u);
    EXPECT_EQ(straight.front(), Eigen::Vector2d(1.0, 3.0));
    EXPECT_LT((straight.back() - Eigen::Vector2d(9.0, 3.0)).norm(), 0.15);
    const auto cut = open.wayFrom({1.0, 3.0}, 3.0);
    EXPECT_NEAR((cut.back() - cut.front()).norm(), 3.0, 0.15);

    // The wall of GoesAroundASeenWall: the way leads up and over its top.
    CostToGoField field(kBounds);
    field.addObstaclePoints(wall({5.0, 0.0}, {5.0, 5.0}));
    field.update({6.0, 1.0});
    const auto way = field.wayFrom({4.0, 1.0}, 20.0);
    ASSERT_GE(way.size(), 3u);
    double length = 0.0, highest = 0.0;
    for (std::size_t k = 1; k < way.size(); ++k)
    {
        EXPECT_TRUE(field.lineFree(way[k - 1], way[k])) << "leg " << k;
        length += (way[k] - way[k - 1]).norm();
        highest = std::max(highest, way[k].y());
    }
    EXPECT_GT(highest, 5.0);
    EXPECT_NEAR(length, field.costToGo({4.0, 1.0}), 0.6);  // shorter by the grid's zigzag, straightened
    EXPECT_FALSE(field.lineFree({4.0, 1.0}, {6.0, 1.0}));
    EXPECT_TRUE(CostToGoField(kBounds).wayFrom({1.0, 1.0}, 5.0).empty());  // no goal yet: no way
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
    CostToGoParams negativeGap;
    negativeGap.closedGap = -0.1;
    EXPECT_EQ(messageOf([&] { CostToGoField field(kBounds, negativeGap); }),
              "CostToGoParams: closedGap must be finite and >= 0 (got -0.1)");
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
