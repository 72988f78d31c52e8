// Geometry: convex polygons and footprints, each operation checked against an independent computation.
#include <gtest/gtest.h>

#include <fcl/fcl.h>

#include <cmath>
#include <limits>
#include <random>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Segment.h"
#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/geometry/Scan.h"

using namespace ompl_frtree;
using Eigen::Vector2d;

namespace
{
    const Box2 kBigBox(Vector2d(-100, -100), Vector2d(100, 100));

    // A random convex polygon: the hull of random points in a disc around a random centre.
    ConvexPolygon randomPolygon(std::mt19937_64 &rng)
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        const Vector2d c(3.0 * u(rng), 3.0 * u(rng));
        std::vector<Vector2d> pts;
        for (int i = 0; i < 12; ++i)
            pts.push_back(c + Vector2d(u(rng), 0.6 * u(rng)));
        return ConvexPolygon::fromPoints(pts);
    }

    // Independent point-in-polygon test: winding of the vertex polygon (ray crossing).
    bool insideByCrossing(const std::vector<Vector2d> &v, const Vector2d &p)
    {
        bool in = false;
        for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
            if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
                p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())
                in = !in;
        return in;
    }

    std::shared_ptr<fcl::Convexd> toFcl(const ConvexPolygon &poly, double z0, double z1)
    {
        auto verts = std::make_shared<std::vector<fcl::Vector3d>>();
        const auto &v = poly.vertices();
        const int n = static_cast<int>(v.size());
        for (const auto &p : v)
            verts->emplace_back(p.x(), p.y(), z0);
        for (const auto &p : v)
            verts->emplace_back(p.x(), p.y(), z1);
        auto faces = std::make_shared<std::vector<int>>();
        faces->push_back(n);  // bottom
        for (int i = n - 1; i >= 0; --i)
            faces->push_back(i);
        faces->push_back(n);  // top
        for (int i = 0; i < n; ++i)
            faces->push_back(n + i);
        for (int i = 0; i < n; ++i)
        {
            const int j = (i + 1) % n;
            faces->insert(faces->end(), {4, i, j, n + j, n + i});
        }
        return std::make_shared<fcl::Convexd>(verts, n + 2, faces, true);
    }
}  // namespace

TEST(Geometry, HullVerticesAreCounterClockwiseAndRowsAreUnitNonRedundant)
{
    const auto square = ConvexPolygon::fromPoints({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}, {1, 1}});
    ASSERT_EQ(square.vertices().size(), 4u);
    EXPECT_EQ(square.halfPlanes().size(), 4u);
    for (const auto &h : square.halfPlanes())
        EXPECT_NEAR(h.normal.norm(), 1.0, 1e-12);
    for (std::size_t i = 0; i < 4; ++i)
    {
        const Vector2d a = square.vertices()[i], b = square.vertices()[(i + 1) % 4], c = square.vertices()[(i + 2) % 4];
        EXPECT_GT((b - a).x() * (c - b).y() - (b - a).y() * (c - b).x(), 0.0);
    }
    // Redundant half-planes disappear.
    const auto clipped = ConvexPolygon::fromHalfPlanes(
        {{{1, 0}, 1.0}, {{1, 0}, 2.0}, {{2, 0}, 2.0}, {{-1, 0}, 0.0}, {{0, 1}, 1.0}, {{0, -1}, 0.0}, {{1, 1}, 5.0}},
        kBigBox);
    EXPECT_EQ(clipped.halfPlanes().size(), 4u);
    EXPECT_NEAR(clipped.area(), 1.0, 1e-12);
    EXPECT_EQ(clipped.A().rows(), 4);
    EXPECT_EQ(clipped.b().size(), 4);
}

TEST(Geometry, PosesAreEqualOnlyWhenEveryComponentIs)
{
    const Pose2 p(1.0, 2.0, 0.5);
    EXPECT_TRUE(p == Pose2(1.0, 2.0, 0.5));
    EXPECT_FALSE(p != Pose2(1.0, 2.0, 0.5));
    // The smallest difference in any component counts (a drive of 1e-200 m is still a move).
    EXPECT_TRUE(p != Pose2(1.0 + 1e-15, 2.0, 0.5));
    EXPECT_TRUE(Pose2(1e-200, 0.0, 0.0) != Pose2());
    EXPECT_TRUE(p != Pose2(1.0, 2.0, 0.5 + 2.0 * M_PI));  // the same heading, not the same pose value
}

TEST(Geometry, AreaAndCentroidMatchMonteCarlo)
{
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 20; ++trial)
    {
        const auto poly = randomPolygon(rng);
        ASSERT_FALSE(poly.isEmpty());
        const Box2 box = poly.boundingBox();
        std::uniform_real_distribution<double> ux(box.min().x(), box.max().x()), uy(box.min().y(), box.max().y());
        const int samples = 40000;
        int inside = 0;
        Vector2d sum(0, 0);
        for (int i = 0; i < samples; ++i)
        {
            const Vector2d p(ux(rng), uy(rng));
            if (insideByCrossing(poly.vertices(), p))
            {
                ++inside;
                sum += p;
            }
        }
        const double mcArea = box.volume() * inside / samples;
        EXPECT_NEAR(poly.area(), mcArea, 0.03 * box.volume());
        EXPECT_NEAR((poly.centroid() - sum / inside).norm(), 0.0, 0.03 * box.diagonal().norm());
    }
}

TEST(Geometry, ContainmentAgreesWithCrossingTest)
{
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    for (int trial = 0; trial < 50; ++trial)
    {
        const auto poly = randomPolygon(rng);
        for (int i = 0; i < 200; ++i)
        {
            const Vector2d p(u(rng), u(rng));
            if (std::abs(poly.slack(p)) < 1e-9)
                continue;
            EXPECT_EQ(poly.contains(p), insideByCrossing(poly.vertices(), p));
        }
    }
}

TEST(Geometry, ContainmentToleranceAndStrictness)
{
    const auto square = ConvexPolygon::fromBox(Box2(Vector2d(0, 0), Vector2d(1, 1)));
    EXPECT_TRUE(square.contains({1.0, 0.5}));
    EXPECT_FALSE(square.containsStrictly({1.0, 0.5}));
    EXPECT_FALSE(square.contains({1.001, 0.5}));
    EXPECT_TRUE(square.contains({1.001, 0.5}, 0.002));
    EXPECT_NEAR(square.slack({0.25, 0.5}), 0.25, 1e-12);
    EXPECT_NEAR(square.slack({-1.0, 0.5}), -1.0, 1e-12);
}

TEST(Geometry, ChebyshevRadiusMatchesBruteForce)
{
    std::mt19937_64 rng(3);
    for (int trial = 0; trial < 20; ++trial)
    {
        const auto poly = randomPolygon(rng);
        const auto ball = poly.chebyshevBall();
        EXPECT_NEAR(poly.slack(ball.center), ball.radius, 1e-9);
        // Brute force over a fine grid: no point has more clearance than the LP optimum.
        const Box2 box = poly.boundingBox();
        double best = 0.0;
        const int n = 300;
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j)
            {
                const Vector2d p = box.min() + Vector2d(box.sizes().x() * i / n, box.sizes().y() * j / n);
                best = std::max(best, poly.slack(p));
            }
        EXPECT_GE(ball.radius, best - 1e-9);
        EXPECT_LE(ball.radius, best + 0.01 * box.diagonal().norm());
    }
    const auto strip = ConvexPolygon::fromBox(Box2(Vector2d(0, 0), Vector2d(10, 2)));
    EXPECT_NEAR(strip.chebyshevBall().radius, 1.0, 1e-12);
}

TEST(Geometry, IntersectionIsTheCommonSet)
{
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    for (int trial = 0; trial < 40; ++trial)
    {
        const auto a = randomPolygon(rng), b = randomPolygon(rng);
        const auto c = a.intersection(b);
        for (int i = 0; i < 300; ++i)
        {
            const Vector2d p(u(rng), u(rng));
            const double s = std::min(a.slack(p), b.slack(p));
            if (std::abs(s) < 1e-7)
                continue;
            EXPECT_EQ(c.contains(p), s > 0.0);
        }
        EXPECT_EQ(a.overlaps(b), !c.isEmpty());
    }
    const auto left = ConvexPolygon::fromBox(Box2(Vector2d(0, 0), Vector2d(1, 1)));
    const auto right = ConvexPolygon::fromBox(Box2(Vector2d(1, 0), Vector2d(2, 1)));
    EXPECT_TRUE(left.intersection(right).isEmpty());  // touching along an edge: no interior
    EXPECT_FALSE(left.overlaps(right));
}

TEST(Geometry, FootprintContainmentAgreesWithFcl)
{
    // A footprint inside a region iff it does not touch the region's complement; check with FCL against the
    // four slabs just outside each edge.
    std::mt19937_64 rng(13);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const Footprint fp = Footprint::box(0.6, 0.4);
    const auto region = ConvexPolygon::fromPoints({{-1, -1}, {2, -0.8}, {2.5, 1.2}, {0.3, 1.8}, {-1.2, 0.9}});
    auto robot = toFcl(fp.polygon(), -0.5, 0.5);
    int agreed = 0;
    for (int i = 0; i < 500; ++i)
    {
        const Pose2 pose(0.6 + 1.5 * u(rng), 0.4 + 1.2 * u(rng), M_PI * u(rng));
        const double s = region.footprintSlack(fp, pose);
        if (std::abs(s) < 1e-6)
            continue;
        bool outside = false;
        for (const auto &h : region.halfPlanes())
        {
            // The complement half-plane, as a big box beyond the edge line.
            const Vector2d c = h.normal * (h.offset + 50.0);
            auto slab = toFcl(ConvexPolygon::fromOrientedBox(c, {100.0, 200.0}, std::atan2(h.normal.y(), h.normal.x())),
                              -0.5, 0.5);
            fcl::Transform3d tf = fcl::Transform3d::Identity();
            tf.translation() << pose.x, pose.y, 0.0;
            tf.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
            fcl::CollisionObjectd robotObj(robot, tf), slabObj(slab, fcl::Transform3d::Identity());
            fcl::CollisionRequestd req;
            fcl::CollisionResultd res;
            fcl::collide(&robotObj, &slabObj, req, res);
            outside = outside || res.isCollision();
        }
        EXPECT_EQ(s > 0.0, !outside) << "pose " << pose.x << " " << pose.y << " " << pose.yaw;
        ++agreed;
    }
    EXPECT_GT(agreed, 400);
}

TEST(Geometry, FootprintMeasures)
{
    const Footprint box = Footprint::box(0.6, 0.4);
    EXPECT_NEAR(box.area(), 0.24, 1e-12);
    EXPECT_NEAR(box.minimumWidth(), 0.4, 1e-12);
    EXPECT_NEAR(box.circumscribedRadius(), std::hypot(0.3, 0.2), 1e-12);
    const Footprint tri({{0, 0}, {1, 0}, {0, 1}});  // min width = altitude onto the hypotenuse
    EXPECT_NEAR(tri.minimumWidth(), std::sqrt(0.5), 1e-12);
    // The origin's chord bound: the box's width; 0 with the origin at a corner; off centre, twice its nearest edge,
    // and no chord through the origin is shorter.
    EXPECT_NEAR(box.originChordBound(), 0.4, 1e-12);
    EXPECT_DOUBLE_EQ(tri.originChordBound(), 0.0);
    const Footprint offCentre({{-0.1, -0.2}, {0.5, -0.2}, {0.5, 0.2}, {-0.1, 0.2}});
    EXPECT_NEAR(offCentre.originChordBound(), 0.2, 1e-12);
    for (double angle = 0.0; angle < M_PI; angle += M_PI / 90.0)
    {
        const Vector2d u(std::cos(angle), std::sin(angle));
        const auto reach = [&](const Vector2d &d)
        {
            double t = 0.0;
            while (offCentre.polygon().contains(t * d, 0.0))
                t += 1e-4;
            return t;
        };
        EXPECT_GE(reach(u) + reach(-u), offCentre.originChordBound() - 2e-4) << angle;
    }
    const auto at = box.verticesAt(Pose2(1.0, 2.0, M_PI / 2));
    ASSERT_EQ(at.size(), 4u);
    for (const auto &v : at)
    {
        EXPECT_NEAR(std::abs(v.x() - 1.0), 0.2, 1e-12);
        EXPECT_NEAR(std::abs(v.y() - 2.0), 0.3, 1e-12);
    }
    EXPECT_NEAR(box.polygonAt(Pose2(5, 5, 0.3)).area(), 0.24, 1e-12);
}

TEST(Geometry, FootprintRejectsBadShapes)
{
    std::string why;
    EXPECT_FALSE(Footprint::isValidShape({{0, 0}, {1, 0}, {0.2, 0.2}, {0, 1}}, &why));
    EXPECT_EQ(why, "footprint is not convex");
    EXPECT_FALSE(Footprint::isValidShape({{0, 0}, {1, 0}, {2, 0}}, &why));
    EXPECT_EQ(why, "footprint is degenerate (zero area)");
    EXPECT_FALSE(Footprint::isValidShape({{0, 0}, {1, 0}}, &why));
    EXPECT_EQ(why, "a footprint needs at least 3 vertices");
    EXPECT_FALSE(Footprint::isValidShape({{0, 0}, {1, 0}, {0, std::nan("")}}, &why));
    EXPECT_EQ(why, "footprint vertices must be finite numbers");
    EXPECT_THROW(Footprint::box(-1.0, 0.4), std::invalid_argument);
    // A shape too small for the planner's tolerances is refused with the threshold in the message.
    const std::string tooSmall = "footprint is too small: area below 1e-06 m^2";
    EXPECT_EQ(Footprint::kMinimumArea, 1e-6);
    EXPECT_FALSE(Footprint::isValidShape({{0, 0}, {1e-9, 0}, {1e-9, 1e-9}, {0, 1e-9}}, &why));
    EXPECT_EQ(why, tooSmall);
    try
    {
        Footprint::box(1e-9, 1e-9);
        ADD_FAILURE() << "a 1 nm box accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()), tooSmall);
    }
    // Also a box with a side below the distance at which corners are one vertex (its shape would be degenerate).
    try
    {
        Footprint::box(1e-13, 0.4);
        ADD_FAILURE() << "a 1e-13 m wide box accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_EQ(std::string(e.what()), tooSmall);
    }
    EXPECT_THROW(Footprint({{0, 0}, {1e-4, 0}, {0, 1e-4}}), std::invalid_argument);
    EXPECT_NO_THROW(Footprint::box(0.01, 0.01));
    EXPECT_TRUE(Footprint::isValidShape({{0, 0}, {0, 1}, {1, 1}, {1, 0}}));  // clockwise is fine
}

TEST(Geometry, DegenerateInputGivesEmptyNotGarbage)
{
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(ConvexPolygon::fromPoints({}).isEmpty());
    EXPECT_TRUE(ConvexPolygon::fromPoints({{1, 1}, {1, 1}, {1, 1}, {1, 1}}).isEmpty());
    EXPECT_TRUE(ConvexPolygon::fromPoints({{0, 0}, {1, 1}, {2, 2}, {3, 3}}).isEmpty());
    EXPECT_TRUE(ConvexPolygon::fromPoints({{0, 0}, {1, 0}, {nan, 1}}).isEmpty());
    // Contradictory and parallel half-planes.
    EXPECT_TRUE(ConvexPolygon::fromHalfPlanes({{{1, 0}, 0.0}, {{-1, 0}, -1.0}}, kBigBox).isEmpty());
    EXPECT_TRUE(ConvexPolygon::fromHalfPlanes({{{1, 0}, 0.0}, {{-1, 0}, 0.0}}, kBigBox).isEmpty());
    EXPECT_TRUE(ConvexPolygon::fromHalfPlanes({{{0, 0}, -1.0}}, kBigBox).isEmpty());
    EXPECT_FALSE(ConvexPolygon::fromHalfPlanes({{{0, 0}, 1.0}}, kBigBox).isEmpty());
    EXPECT_TRUE(ConvexPolygon::fromHalfPlanes({{{nan, 0}, 1.0}}, kBigBox).isEmpty());
    // Unbounded input is bounded by the explicit box.
    const auto half = ConvexPolygon::fromHalfPlanes({{{1, 0}, 0.0}}, kBigBox);
    EXPECT_NEAR(half.area(), 200.0 * 100.0, 1e-6);
    const ConvexPolygon empty;
    EXPECT_EQ(empty.area(), 0.0);
    EXPECT_FALSE(empty.contains({0, 0}));
    EXPECT_EQ(empty.chebyshevBall().radius, 0.0);
    EXPECT_TRUE(empty.intersection(half).isEmpty());
    EXPECT_FALSE(half.contains({nan, 0.0}));
    EXPECT_TRUE(ConvexPolygon::fromOrientedBox({0, 0}, {0.0, 1.0}, 0.0).isEmpty());
}

TEST(Geometry, TransformAndAngles)
{
    const auto box = ConvexPolygon::fromOrientedBox({1, 1}, {2, 1}, M_PI / 2);
    const auto bb = box.boundingBox();
    EXPECT_NEAR(bb.sizes().x(), 1.0, 1e-12);
    EXPECT_NEAR(bb.sizes().y(), 2.0, 1e-12);
    EXPECT_NEAR(std::cos(wrapAngle(3 * M_PI)), -1.0, 1e-12);
    EXPECT_NEAR(angleDifference(-3.0, 3.0), 2 * M_PI - 6.0, 1e-12);
    const Pose2 a(0, 0, 3.0), b(1, 0, -3.0);
    EXPECT_NEAR(a.interpolate(b, 0.5).yaw, wrapAngle(3.0 + (2 * M_PI - 6.0) / 2), 1e-12);
    const Pose2 p(1, 2, 0.7);
    EXPECT_NEAR((p.inverseTransform(p.transform({0.3, -0.4})) - Vector2d(0.3, -0.4)).norm(), 0.0, 1e-12);
}

TEST(Geometry, WrapAngleGivesOmplsSo2Range)
{
    // OMPL's SO2StateSpace holds [-pi, pi): +pi itself is out of its bounds (a start "not valid", an assertion in
    // SO2StateSpace::distance), so every angle the project makes lands in that half-open range.
    EXPECT_EQ(wrapAngle(M_PI), -M_PI);
    EXPECT_EQ(wrapAngle(-M_PI), -M_PI);
    EXPECT_EQ(wrapAngle(M_PI - 1e-15), M_PI - 1e-15);
    EXPECT_EQ(wrapAngle(-M_PI + 1e-15), -M_PI + 1e-15);
    EXPECT_EQ(wrapAngle(0.0), 0.0);
    EXPECT_EQ(angleDifference(M_PI, 0.0), -M_PI);  // a half turn is -pi too
    for (double a : {M_PI, -M_PI, M_PI - 1e-15, -M_PI + 1e-15, 2.0 * M_PI, -3.0 * M_PI, 7.0, -7.0, 3 * M_PI, 1e6, -1e6,
                     1e-300, std::nextafter(M_PI, 4.0), std::nextafter(-M_PI, -4.0)})
    {
        const double w = wrapAngle(a);
        EXPECT_GE(w, -M_PI) << a;
        EXPECT_LT(w, M_PI) << a;
        EXPECT_NEAR(std::cos(w), std::cos(a), 1e-9) << a;
        EXPECT_NEAR(std::sin(w), std::sin(a), 1e-9) << a;
        EXPECT_EQ(wrapAngle(w), w) << a;  // idempotent
    }
    EXPECT_TRUE(std::isnan(wrapAngle(std::nan(""))));
}

TEST(Geometry, ScanFromPointsSortsByAngleAndDropsFarPoints)
{
    const Pose2 pose(1.0, 1.0, M_PI / 2);
    const Scan scan = Scan::fromPoints(pose, {{1, 3}, {3, 1}, {-1, 1}, {1, 10}}, 5.0);
    ASSERT_EQ(scan.size(), 3u);
    for (std::size_t i = 1; i < scan.size(); ++i)
        EXPECT_LT(scan.angles[i - 1], scan.angles[i]);
    EXPECT_NEAR(scan.angles[0], -M_PI / 2, 1e-12);  // (3, 1) is to the robot's right
    for (std::size_t i = 0; i < scan.size(); ++i)
        EXPECT_NEAR(scan.ranges[i], 2.0, 1e-12);
    EXPECT_NEAR((scan.endpoint(0) - Vector2d(3, 1)).norm(), 0.0, 1e-12);
    EXPECT_EQ(scan.hitPoints().size(), 3u);
}

TEST(Geometry, BestFootprintPlacementFindsTheFittingHeading)
{
    const Footprint fp = Footprint::box(0.6, 0.4);
    // A 0.5 x 2 m slot: the box fits only lengthwise (heading along y), with 0.05 m to spare on each side.
    const auto slot = ConvexPolygon::fromBox(Box2(Vector2d(0, 0), Vector2d(0.5, 2.0)));
    const auto placement = slot.bestFootprintPlacement(fp, 36);
    EXPECT_NEAR(placement.slack, 0.05, 1e-9);
    EXPECT_NEAR(std::abs(std::cos(placement.pose.yaw)), 0.0, 1e-9);
    EXPECT_NEAR(slot.footprintSlack(fp, placement.pose), placement.slack, 1e-9);
    // A 0.35 m slot is narrower than the minimum width: no heading fits.
    const auto narrow = ConvexPolygon::fromBox(Box2(Vector2d(0, 0), Vector2d(0.35, 2.0)));
    EXPECT_LT(narrow.bestFootprintPlacement(fp, 72).slack, 0.0);
    EXPECT_LT(ConvexPolygon().bestFootprintPlacement(fp).slack, 0.0);
}

TEST(Geometry, BestFootprintPlacementSkipsOnlyHeadingsThatCannotWin)
{
    // The search skips a heading when half the polygon's extent left after the turned footprint's, along some
    // row, is no more than the best slack so far. Solving every heading instead must give the very same placement
    // on random polygons, including ones a box fits only barely and at few headings.
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> radius(0.25, 0.9), stretch(0.4, 1.0), turn(-M_PI, M_PI);
    const Footprint fp = Footprint::box(0.6, 0.4);
    int fitted = 0;
    for (int trial = 0; trial < 300; ++trial)
    {
        std::vector<Vector2d> points;
        const double r = radius(rng), sy = stretch(rng), yaw = turn(rng);
        for (int k = 0; k < 9; ++k)
        {
            const double a = turn(rng);
            const Vector2d p(r * std::cos(a), r * sy * std::sin(a));
            points.push_back(
                Vector2d(std::cos(yaw) * p.x() - std::sin(yaw) * p.y(), std::sin(yaw) * p.x() + std::cos(yaw) * p.y()));
        }
        const ConvexPolygon polygon = ConvexPolygon::fromPoints(points);
        const std::vector<double> more = polygon.edgeHeadings();
        FootprintPlacement solved;
        for (std::size_t k = 0; k < 36 + more.size(); ++k)
        {
            const double heading = k < 36 ? -M_PI + 2.0 * M_PI * static_cast<double>(k) / 36 : more[k - 36];
            const ConvexPolygon feasible =
                ConvexPolygon::fromHalfPlanes(polygon.footprintPositionRows(fp, heading), polygon.boundingBox());
            if (feasible.isEmpty())
                continue;
            const ChebyshevBall ball = feasible.chebyshevBall();
            if (ball.radius > solved.slack)
                solved = {Pose2(ball.center, heading), ball.radius};
        }
        const FootprintPlacement best = polygon.bestFootprintPlacement(fp, 36, more);
        ASSERT_EQ(best.slack, solved.slack) << "trial " << trial;
        if (solved.slack > -std::numeric_limits<double>::infinity())
        {
            ++fitted;
            EXPECT_EQ(best.pose.yaw, solved.pose.yaw) << "trial " << trial;
            EXPECT_EQ(best.pose.position(), solved.pose.position()) << "trial " << trial;
        }
    }
    EXPECT_GT(fitted, 100);  // the box fits in many of them, so the skip was exercised where it matters
    EXPECT_LT(fitted, 300);
}

TEST(Geometry, NearestPointsOnSegmentsAndPolygons)
{
    // Segment: interior projection, clamped ends, a degenerate segment.
    const Vector2d a(0, 0), b(2, 0);
    EXPECT_DOUBLE_EQ(nearestSegmentParameter(Vector2d(0.5, 1), a, b), 0.25);
    EXPECT_DOUBLE_EQ(nearestSegmentParameter(Vector2d(-1, 1), a, b), 0.0);
    EXPECT_DOUBLE_EQ(nearestSegmentParameter(Vector2d(5, -1), a, b), 1.0);
    EXPECT_DOUBLE_EQ(nearestSegmentParameter(Vector2d(5, -1), a, a), 0.0);
    EXPECT_TRUE(nearestPointOnSegment(Vector2d(0.5, 1), a, b).isApprox(Vector2d(0.5, 0)));
    EXPECT_DOUBLE_EQ(pointSegmentDistance(Vector2d(5, 4), a, b), 5.0);
    // Polygon: a point inside is its own nearest point; outside, the nearest boundary point (edge or vertex).
    const auto square = ConvexPolygon::fromBox(Box2(Vector2d(0, 0), Vector2d(1, 1)));
    EXPECT_TRUE(square.nearestPoint(Vector2d(0.3, 0.6)).isApprox(Vector2d(0.3, 0.6)));
    EXPECT_TRUE(square.nearestPoint(Vector2d(2, 0.5)).isApprox(Vector2d(1, 0.5)));
    EXPECT_TRUE(square.nearestPoint(Vector2d(2, 3)).isApprox(Vector2d(1, 1)));
    EXPECT_TRUE(square.nearestPoint(Vector2d(0.4, -2)).isApprox(Vector2d(0.4, 0)));
    try
    {
        ConvexPolygon().nearestPoint(Vector2d(0, 0));
        ADD_FAILURE() << "no exception for an empty polygon";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "ConvexPolygon::nearestPoint: the polygon is empty");
    }
}

TEST(Geometry, InflatedPolygonMovesEveryEdgeOutKeepingCornersSharp)
{
    const ConvexPolygon square = ConvexPolygon::fromBox(Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)));
    const ConvexPolygon grown = square.inflated(0.1);
    ASSERT_EQ(grown.vertices().size(), 4u);
    for (const Eigen::Vector2d &v : grown.vertices())
        EXPECT_NEAR((v - Eigen::Vector2d(0.5, 0.5)).cwiseAbs().maxCoeff(), 0.6, 1e-9) << v.transpose();
    EXPECT_NEAR(grown.area(), 1.44, 1e-9);
    // Every point within the distance is inside; a point beyond it, outside.
    EXPECT_TRUE(grown.contains(Eigen::Vector2d(0.5, -0.1 + 1e-9)));
    EXPECT_FALSE(grown.contains(Eigen::Vector2d(0.5, -0.11)));
    EXPECT_TRUE(grown.contains(Eigen::Vector2d(-0.06, -0.06)));  // beyond the corner, within 0.1 of it
    // A thin triangle's sharp corner moves far out, and still the polygon holds it.
    const ConvexPolygon thin = ConvexPolygon::fromPoints({{0, 0}, {10, 0}, {10, 0.2}});
    EXPECT_GE(thin.inflated(0.05).slack(Eigen::Vector2d(-0.04, 0.0)), 0.0);
    EXPECT_TRUE(ConvexPolygon().inflated(0.1).isEmpty());
}
