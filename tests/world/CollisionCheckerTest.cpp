// CollisionChecker: chosen poses touching, 1 mm apart and 1 mm penetrating against every obstacle kind, the walls
// and grid cells; motions across thin walls; agreement with an independent 2D computation on random poses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "ompl_frtree/world/CollisionChecker.h"

#include "../support/GridWorld.h"

using namespace ompl_frtree;
using Eigen::Vector2d;

namespace
{
    constexpr double kMm = 1e-3;
    const Box2 kBounds(Vector2d(0, 0), Vector2d(10, 5));
    const Footprint kRobot = Footprint::box(0.6, 0.4);
    // The robot at (5, 2.5) facing +x: its front face is the line x = 5.3.
    const Pose2 kPose(5.0, 2.5, 0.0);
    constexpr double kFront = 5.3;

    World worldWith(const Obstacle &o)
    {
        World w(kBounds);
        w.addObstacle(o);
        return w;
    }

    // A circle whose nearest point is `gap` ahead of the robot's front face.
    Obstacle circleAhead(double gap, double radius = 0.2)
    {
        return CircleObstacle{{kFront + gap + radius, 2.5}, radius};
    }

    // A square rotated 45 degrees, pointing a corner at the front face from `gap` away.
    Obstacle diamondAhead(double gap, double side = 0.4)
    {
        const double halfDiagonal = side / std::sqrt(2.0);
        return BoxObstacle{{kFront + gap + halfDiagonal, 2.6}, {side, side}, M_PI / 4.0};
    }

    // A triangle pointing a vertex at the front face from `gap` away.
    Obstacle triangleAhead(double gap)
    {
        const double x = kFront + gap;
        return PolygonObstacle{ConvexPolygon::fromPoints({{x, 2.5}, {x + 1.0, 2.0}, {x + 1.0, 3.0}})};
    }

    double segmentDistance(const Vector2d &p, const Vector2d &s, const Vector2d &e)
    {
        const double t = std::clamp((p - s).dot(e - s) / (e - s).squaredNorm(), 0.0, 1.0);
        return (s + t * (e - s) - p).norm();
    }

    bool insideConvex(const Vector2d &p, const std::vector<Vector2d> &poly)
    {
        for (std::size_t i = 0; i < poly.size(); ++i)
        {
            const Vector2d e = poly[(i + 1) % poly.size()] - poly[i], q = p - poly[i];
            if (e.x() * q.y() - e.y() * q.x() < 0.0)
                return false;
        }
        return true;
    }

    // Independent signed distance from a point to a convex polygon (CCW vertices).
    double pointDistance(const Vector2d &p, const std::vector<Vector2d> &poly)
    {
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < poly.size(); ++i)
            best = std::min(best, segmentDistance(p, poly[i], poly[(i + 1) % poly.size()]));
        return insideConvex(p, poly) ? -best : best;
    }

    // Independent signed distance between two convex polygons (CCW vertices): vertex-to-edge distances when they
    // are disjoint; some negative number when they overlap (only its sign is trusted).
    double independentDistance(const std::vector<Vector2d> &a, const std::vector<Vector2d> &b)
    {
        double best = std::numeric_limits<double>::infinity();
        bool overlap = false;
        for (int pass = 0; pass < 2; ++pass)
        {
            const auto &p = pass == 0 ? a : b;
            const auto &q = pass == 0 ? b : a;
            for (const auto &v : p)
            {
                overlap = overlap || insideConvex(v, q);
                best = std::min(best, std::abs(pointDistance(v, q)));
            }
        }
        // Edges crossing with no vertex inside (a cross shape) also overlap.
        for (std::size_t i = 0; i < a.size() && !overlap; ++i)
            for (std::size_t j = 0; j < b.size() && !overlap; ++j)
            {
                const Vector2d p = a[i], r = a[(i + 1) % a.size()] - p, q = b[j], s = b[(j + 1) % b.size()] - q;
                const double d = r.x() * s.y() - r.y() * s.x();
                if (std::abs(d) < 1e-15)
                    continue;
                const Vector2d qp = q - p;
                const double t = (qp.x() * s.y() - qp.y() * s.x()) / d, u = (qp.x() * r.y() - qp.y() * r.x()) / d;
                overlap = t > 0 && t < 1 && u > 0 && u < 1;
            }
        return overlap ? -best : best;
    }

    // Runs the touching / 1 mm apart / 1 mm penetrating triple for an obstacle family `make(gap)`.
    template <typename Make>
    void expectContactTriple(Make make, const Footprint &robot = kRobot, double depthTolerance = 2e-4)
    {
        const Pose2 pose = kPose;
        {
            const World w = worldWith(make(0.0));
            EXPECT_TRUE(CollisionChecker(w, robot).inCollision(pose)) << "touching must collide";
        }
        {
            const World w = worldWith(make(kMm));
            const CollisionChecker c(w, robot);
            EXPECT_FALSE(c.inCollision(pose)) << "1 mm apart must be free";
            EXPECT_NEAR(c.signedDistance(pose), kMm, 1e-6);
        }
        {
            const World w = worldWith(make(-kMm));
            const CollisionChecker c(w, robot);
            EXPECT_TRUE(c.inCollision(pose)) << "1 mm penetrating must collide";
            EXPECT_LT(c.signedDistance(pose), 0.0);
            EXPECT_NEAR(c.signedDistance(pose), -kMm, depthTolerance);
        }
    }
}  // namespace

TEST(CollisionChecker, CircleTouchingApartPenetrating)
{
    expectContactTriple([](double gap) { return circleAhead(gap); });
}

TEST(CollisionChecker, RotatedBoxTouchingApartPenetrating)
{
    expectContactTriple([](double gap) { return diamondAhead(gap); });
}

TEST(CollisionChecker, PolygonTouchingApartPenetrating)
{
    expectContactTriple([](double gap) { return triangleAhead(gap); });
}

TEST(CollisionChecker, NonRectangularFootprintUsesConvexPrism)
{
    // A regular hexagon with a vertex at (0.3, 0): the same contact distances hold at that vertex.
    std::vector<Vector2d> hexagon;
    for (int i = 0; i < 6; ++i)
        hexagon.push_back(0.3 * Vector2d(std::cos(i * M_PI / 3.0), std::sin(i * M_PI / 3.0)));
    const Footprint robot(hexagon);
    expectContactTriple([](double gap) { return circleAhead(gap); }, robot);
    // Vertex against vertex: the penetration depth is at most the 1 mm overlap along x.
    expectContactTriple([](double gap) { return triangleAhead(gap); }, robot, 1e-3);
}

TEST(CollisionChecker, WallsTouchingApartPenetrating)
{
    const World w(kBounds);
    const CollisionChecker c(w, kRobot);
    // Left wall x = 0: the rear face is at x - 0.3.
    EXPECT_TRUE(c.inCollision({0.3, 2.5, 0.0}));
    EXPECT_FALSE(c.inCollision({0.3 + kMm, 2.5, 0.0}));
    EXPECT_TRUE(c.inCollision({0.3 - kMm, 2.5, 0.0}));
    EXPECT_NEAR(c.signedDistance({0.3 + kMm, 2.5, 0.0}), kMm, 1e-9);
    EXPECT_NEAR(c.signedDistance({0.3 - kMm, 2.5, 0.0}), -kMm, 1e-9);
    // Top wall y = 5 with the robot turned 90 degrees: its front face is at y + 0.3.
    EXPECT_TRUE(c.inCollision({5.0, 4.7, M_PI / 2.0}));
    EXPECT_FALSE(c.inCollision({5.0, 4.7 - kMm, M_PI / 2.0}));
    EXPECT_TRUE(c.inCollision({5.0, 4.7 + kMm, M_PI / 2.0}));
    // Entirely outside the bounds.
    EXPECT_TRUE(c.inCollision({-3.0, 2.5, 0.0}));
}

TEST(CollisionChecker, RotatedFootprintCorner)
{
    // The robot turned by 30 degrees; a circle sits on the extension of its diagonal, beyond the front-left corner.
    const double yaw = M_PI / 6.0, r = 0.15;
    const Pose2 pose(5.0, 2.5, yaw);
    const Vector2d corner = pose.transform({0.3, 0.2});
    const Vector2d outward = (corner - pose.position()).normalized();
    for (double gap : {0.0, kMm, -kMm})
    {
        const World w = worldWith(CircleObstacle{corner + (r + gap) * outward, r});
        const CollisionChecker c(w, kRobot);
        EXPECT_EQ(c.inCollision(pose), gap <= 0.0) << "gap " << gap;
        if (gap > 0.0)
        {
            EXPECT_NEAR(c.signedDistance(pose), gap, 1e-6);
        }
    }
}

TEST(CollisionChecker, GridCellsTouchingApartPenetrating)
{
    // One occupied cell [6.0, 6.1] x [2.5, 2.6] of a 0.1 m grid.
    OccupancyGrid grid = ompl_frtree::testing::freeGrid(0.1, 100, 50);
    ompl_frtree::testing::occupy(grid, 25, 60);
    const World w = ompl_frtree::testing::gridWorld(kBounds, grid);
    const CollisionChecker c(w, kRobot);
    EXPECT_TRUE(c.inCollision({5.7, 2.55, 0.0}));
    EXPECT_FALSE(c.inCollision({5.7 - kMm, 2.55, 0.0}));
    EXPECT_TRUE(c.inCollision({5.7 + kMm, 2.55, 0.0}));
    EXPECT_NEAR(c.signedDistance({5.7 - kMm, 2.55, 0.0}), kMm, 1e-9);
    EXPECT_NEAR(c.signedDistance({5.7 + kMm, 2.55, 0.0}), -kMm, 1e-9);
    // Far from the cell the clearance is the nearest wall's (the bottom wall at 0.8 m from y = 1.0 - 0.2).
    EXPECT_NEAR(c.signedDistance({2.0, 1.0, 0.0}), 0.8, 1e-9);
    // The front-left corner of a rotated footprint approaching the cell's lower-left corner along the diagonal.
    const double yaw = M_PI / 4.0 - 0.3;
    auto cornerAt = [&](double offset)
    { return Pose2(Vector2d(6.0 + offset, 2.5 + offset) - Eigen::Rotation2Dd(yaw) * Vector2d(0.3, 0.2), yaw); };
    EXPECT_FALSE(c.inCollision(cornerAt(-kMm)));
    EXPECT_NEAR(c.signedDistance(cornerAt(-kMm)), std::sqrt(2.0) * kMm, 1e-9);
    EXPECT_TRUE(c.inCollision(cornerAt(kMm)));
}

TEST(CollisionChecker, MotionAcrossOneCentimetreWallIsInvalid)
{
    World w(kBounds);
    w.addObstacle(BoxObstacle{{5.0, 2.5}, {0.01, 5.0}, 0.0});  // a 1 cm wall across the whole world
    const CollisionChecker c(w, kRobot);
    const Pose2 left(3.0, 2.5, 0.0), right(7.0, 2.5, 0.0);
    ASSERT_FALSE(c.inCollision(left));
    ASSERT_FALSE(c.inCollision(right));
    EXPECT_FALSE(c.motionValid(left, right));
    EXPECT_FALSE(c.motionValid(right, left));
    EXPECT_FALSE(c.motionValid(left, right, 0.009));  // any resolution below the wall's thickness catches it
    EXPECT_TRUE(c.motionValid(left, {4.6, 2.5, 0.5}));
}

TEST(CollisionChecker, MotionRotationUsesShortestAngle)
{
    // Near the bottom wall the footprint's corners (0.361 m from the centre) dip below y = 0 when the robot is
    // turned about 56 degrees, but not at yaw near 0 or pi.
    const World w(kBounds);
    const CollisionChecker c(w, kRobot);
    const Pose2 a(2.0, 0.33, 3.0), b(2.0, 0.33, -3.0);
    ASSERT_FALSE(c.inCollision(a));
    ASSERT_FALSE(c.inCollision(b));
    EXPECT_TRUE(c.motionValid(a, b)) << "the short way round stays near yaw = pi";
    EXPECT_FALSE(c.motionValid({2.0, 0.33, 0.0}, {2.0, 0.33, M_PI / 2.0})) << "the corner sweeps through the wall";
}

TEST(CollisionChecker, AgreesWithIndependentGeometryOnRandomPoses)
{
    World w(kBounds);
    w.addObstacle(CircleObstacle{{3.0, 2.0}, 0.4});
    w.addObstacle(BoxObstacle{{6.0, 3.0}, {1.0, 0.3}, 0.7});
    w.addObstacle(PolygonObstacle{ConvexPolygon::fromPoints({{7.5, 1.0}, {8.5, 1.2}, {8.0, 2.2}, {7.4, 1.8}})});
    const CollisionChecker c(w, kRobot);
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> ux(0.0, 10.0), uy(0.0, 5.0), uyaw(-M_PI, M_PI);
    int checked = 0, collisions = 0;
    for (int i = 0; i < 3000; ++i)
    {
        const Pose2 pose(ux(rng), uy(rng), uyaw(rng));
        const auto fp = kRobot.verticesAt(pose);
        double truth = std::numeric_limits<double>::infinity();
        for (const auto &v : fp)
            truth = std::min({truth, v.x(), 10.0 - v.x(), v.y(), 5.0 - v.y()});
        // Circle: distance from its centre to the footprint polygon, minus the radius.
        truth = std::min(truth, pointDistance({3.0, 2.0}, fp) - 0.4);
        for (std::size_t k = 1; k < 3; ++k)
            truth = std::min(truth, independentDistance(fp, obstaclePolygon(w.obstacles()[k]).vertices()));
        if (std::abs(truth) < 1e-4)
            continue;  // too close to call for the independent computation
        ++checked;
        collisions += truth < 0.0;
        EXPECT_EQ(c.inCollision(pose), truth < 0.0) << pose.x << " " << pose.y << " " << pose.yaw;
        if (truth > 0.0)
        {
            EXPECT_NEAR(c.signedDistance(pose), truth, 1e-5);
        }
        else
        {
            EXPECT_LT(c.signedDistance(pose), 0.0);
        }
    }
    EXPECT_GT(checked, 2900);
    EXPECT_GT(collisions, 100);
    EXPECT_LT(collisions, checked - 100);
}

TEST(CollisionChecker, ConcurrentQueriesMatchSerial)
{
    World w(kBounds);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> ux(0.5, 9.5), uy(0.5, 4.5), uyaw(-M_PI, M_PI);
    for (int i = 0; i < 30; ++i)
        w.addObstacle(CircleObstacle{{ux(rng), uy(rng)}, 0.15});
    const CollisionChecker c(w, kRobot);
    std::vector<Pose2> poses;
    for (int i = 0; i < 2000; ++i)
        poses.emplace_back(ux(rng), uy(rng), uyaw(rng));
    std::vector<char> serial(poses.size()), parallel(poses.size());
    std::vector<double> serialDistance(poses.size()), parallelDistance(poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i)
    {
        serial[i] = c.inCollision(poses[i]);
        serialDistance[i] = c.signedDistance(poses[i]);
    }
    std::vector<std::thread> threads;
    for (std::size_t t = 0; t < 4; ++t)
        threads.emplace_back(
            [&, t]
            {
                for (std::size_t i = t; i < poses.size(); i += 4)
                {
                    parallel[i] = c.inCollision(poses[i]);
                    parallelDistance[i] = c.signedDistance(poses[i]);
                }
            });
    for (auto &th : threads)
        th.join();
    EXPECT_EQ(serial, parallel);
    EXPECT_EQ(serialDistance, parallelDistance);
}

TEST(CollisionChecker, BadInputIsRejected)
{
    const World w(kBounds);
    const CollisionChecker c(w, kRobot);
    EXPECT_TRUE(c.inCollision({NAN, 2.0, 0.0}));
    EXPECT_EQ(c.signedDistance({NAN, 2.0, 0.0}), -std::numeric_limits<double>::infinity());
    EXPECT_FALSE(c.motionValid({2.0, 2.0, 0.0}, {INFINITY, 2.0, 0.0}));
    EXPECT_THROW(c.motionValid({2.0, 2.0, 0.0}, {3.0, 2.0, 0.0}, 0.0), std::invalid_argument);
    EXPECT_THROW(c.motionValid({2.0, 2.0, 0.0}, {3.0, 2.0, 0.0}, 1e-12), std::invalid_argument);
    World bad(kBounds);
    bad.addObstacle(CircleObstacle{{1.0, 1.0}, 0.0});
    EXPECT_THROW(CollisionChecker(bad, kRobot), std::invalid_argument);
}
