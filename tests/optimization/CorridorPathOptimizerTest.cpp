// CorridorPathOptimizer: RRTstar paths in seeded forests become no longer, smoother and still collision free
// with the exact footprint; a given corridor with a RegionContainmentValidityChecker; the path is left unchanged
// when the post-processor cannot verify a result. Also the obstacle boundary sampling it builds regions from.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/RandomNumbers.h>

#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/optimization/CorridorPathOptimizer.h"
#include "ompl_frtree/optimization/ObstacleSampling.h"
#include "ompl_frtree/optimization/RegionContainmentValidityChecker.h"
#include "ompl_frtree/world/CollisionChecker.h"
#include "ompl_frtree/world/GroundTruth.h"

using namespace ompl_frtree;
using Eigen::Vector2d;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    const Footprint kRobot = Footprint::box(0.6, 0.4);

    /** \brief Exact footprint collision checking against a World (FCL). */
    class FclValidityChecker : public ob::StateValidityChecker
    {
    public:
        FclValidityChecker(const ob::SpaceInformationPtr &si, const World &world)
            : ob::StateValidityChecker(si), checker_(world, kRobot)
        {
        }
        bool isValid(const ob::State *state) const override { return !checker_.inCollision(stateToPose(state)); }

    private:
        CollisionChecker checker_;
    };

    ob::SpaceInformationPtr se2Space(const Box2 &bounds)
    {
        return std::make_shared<ob::SpaceInformation>(makeSE2StateSpace(bounds));
    }

    ob::ScopedState<ob::SE2StateSpace> stateAt(const ob::SpaceInformationPtr &si, const Pose2 &pose)
    {
        return poseScopedState(si->getStateSpace(), pose);
    }

    std::vector<Pose2> posesOf(const og::PathGeometric &path)
    {
        return pathPoses(path);
    }

    // A 7 x 3 m forest of seeded random trunks, kept clear of the start and goal areas.
    std::shared_ptr<World> forest(std::uint64_t seed, const Pose2 &start, const Pose2 &goal)
    {
        auto world = std::make_shared<World>(Box2(Vector2d(0, 0), Vector2d(7, 3)));
        std::mt19937_64 rng(seed);
        std::uniform_real_distribution<double> x(0.0, 7.0), y(0.0, 3.0), r(0.1, 0.22);
        int placed = 0;
        while (placed < 9)
        {
            const CircleObstacle c{{x(rng), y(rng)}, r(rng)};
            if ((c.center - start.position()).norm() < 0.9 || (c.center - goal.position()).norm() < 0.9)
                continue;
            world->addObstacle(c);
            ++placed;
        }
        return world;
    }

    void expectDense(const std::vector<Pose2> &poses, const PathOptimizerParams &params)
    {
        for (std::size_t i = 1; i < poses.size(); ++i)
        {
            ASSERT_LE((poses[i].position() - poses[i - 1].position()).norm(), params.optimizer.denseStep + 1e-9);
            ASSERT_LE(std::abs(angleDifference(poses[i].yaw, poses[i - 1].yaw)), params.optimizer.denseYawStep + 1e-9);
        }
    }

    ConvexPolygon box(double x0, double y0, double x1, double y1)
    {
        return ConvexPolygon::fromBox(Box2(Vector2d(x0, y0), Vector2d(x1, y1)));
    }
}  // namespace

// Forests where the first versions of the post-processor failed (a pose within the decomposition's margin of a
// trunk, a result a few centimetres longer) and a few ordinary ones.
class CorridorPathOptimizerForest : public ::testing::TestWithParam<std::uint64_t>
{
};

INSTANTIATE_TEST_SUITE_P(CorridorPathOptimizer, CorridorPathOptimizerForest, ::testing::Values(2, 5, 11, 13, 17, 18));

TEST_P(CorridorPathOptimizerForest, RrtStarPathBecomesNoLongerAndSmoother)
{
    // Deterministic when each case runs in its own process, as under ctest (OMPL's seed is process-wide).
    ompl::RNG::setSeed(42);
    const Pose2 start(0.5, 1.5, 0.0), goal(6.5, 1.5, 0.0);
    const std::shared_ptr<World> world = forest(GetParam(), start, goal);
    const ob::SpaceInformationPtr si = se2Space(world->bounds());
    si->setStateValidityChecker(std::make_shared<FclValidityChecker>(si, *world));
    si->setStateValidityCheckingResolution(0.001);
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(stateAt(si, start), stateAt(si, goal), 0.05);
    auto planner = std::make_shared<og::RRTstar>(si);
    planner->setProblemDefinition(pdef);
    planner->setup();
    // A fixed number of iterations (the condition is evaluated once per iteration), so the path does not depend
    // on the machine's speed.
    int iterations = 0;
    ASSERT_EQ(planner->solve(ob::PlannerTerminationCondition([&iterations] { return ++iterations > 1500; })),
              ob::PlannerStatus::EXACT_SOLUTION);
    og::PathGeometric path = *pdef->getSolutionPath()->as<og::PathGeometric>();
    const std::vector<Pose2> original = posesOf(path);

    PathOptimizerParams params;
    CorridorPathOptimizer optimizer(si, kRobot, RobotModel::Omnidirectional, 1.0, 1.5, params);
    optimizer.setWorld(world);
    const bool accepted = optimizer.optimize(path, ob::plannerNonTerminatingCondition());
    const PathOptimizationStats &stats = optimizer.lastStats();
    ASSERT_TRUE(accepted) << stats.message;
    EXPECT_TRUE(stats.accepted);
    EXPECT_EQ(stats.message, "optimized");
    EXPECT_GE(stats.regions, 2);
    const std::vector<Pose2> optimized = posesOf(path);
    // The same end states, exactly.
    EXPECT_EQ(optimized.front().x, original.front().x);
    EXPECT_EQ(optimized.back().x, original.back().x);
    EXPECT_EQ(optimized.back().yaw, original.back().yaw);
    // No longer, smoother, dense, and collision free with the exact footprint. (Not necessarily less rotation:
    // RRTstar's SE(2) metric keeps the heading almost constant while the optimizer turns the body with the path.)
    const PathQuality before = PathQuality::measure(original), after = PathQuality::measure(optimized);
    EXPECT_LE(after.length, before.length);
    EXPECT_LT(after.bendingEnergy, before.bendingEnergy);
    EXPECT_NEAR(after.length, stats.after.length, 1e-9);
    EXPECT_NEAR(before.length, stats.before.length, 1e-9);
    expectDense(optimized, params);
    const CollisionChecker checker(*world, kRobot);
    const PathCheck check = checkPath(checker, optimized);
    EXPECT_TRUE(check.collisionFree) << "collision at state " << check.firstCollision;
    EXPECT_TRUE(path.check());
}

TEST(CorridorPathOptimizer, GivenCorridorWithContainmentChecker)
{
    // The L corridor of the optimizer tests; the SpaceInformation checks states against the corridor itself.
    const std::vector<ConvexPolygon> corridor{
        box(0.0, 0.0, 2.0, 0.6),
        ConvexPolygon::fromHalfPlanes({HalfPlane{Vector2d(-1, 1), -0.8}}, Box2(Vector2d(0.8, 0.0), Vector2d(2.0, 1.2))),
        box(1.4, 0.0, 2.0, 2.0)};
    const ob::SpaceInformationPtr si = se2Space(Box2(Vector2d(0, 0), Vector2d(2, 2)));
    si->setStateValidityChecker(std::make_shared<RegionContainmentValidityChecker>(si, kRobot, corridor));
    si->setup();
    // A crude path: along the arm, turn on the spot where the corner region allows it, up the other arm.
    og::PathGeometric path(si, stateAt(si, Pose2(0.4, 0.3, 0.0)).get());
    path.append(stateAt(si, Pose2(1.65, 0.3, 0.0)).get());
    path.append(stateAt(si, Pose2(1.7, 0.35, M_PI / 2)).get());
    path.append(stateAt(si, Pose2(1.7, 1.6, M_PI / 2)).get());
    // Turning on the spot is the shortest in position, so do not ask for a shorter path here.
    PathOptimizerParams params;
    params.requireNoLonger = false;
    CorridorPathOptimizer optimizer(si, kRobot, RobotModel::Omnidirectional, 1.0, 1.5, params);
    ASSERT_TRUE(optimizer.optimize(path, corridor, ob::plannerNonTerminatingCondition()))
        << optimizer.lastStats().message;
    const std::vector<Pose2> optimized = posesOf(path);
    expectDense(optimized, params);
    EXPECT_LT(optimizer.lastStats().after.bendingEnergy, optimizer.lastStats().before.bendingEnergy);
    for (const Pose2 &pose : optimized)
    {
        bool inside = false;
        for (const ConvexPolygon &region : corridor)
            inside = inside || region.containsFootprint(kRobot, pose, 0.0);
        ASSERT_TRUE(inside);
    }
    EXPECT_NEAR(optimized.back().y, 1.6, 1e-12);
}

TEST(CorridorPathOptimizer, LeavesThePathUnchangedWhenItCannotVerify)
{
    const std::vector<ConvexPolygon> corridor{box(0, 0, 3, 1)};
    const ob::SpaceInformationPtr si = se2Space(Box2(Vector2d(0, 0), Vector2d(3, 1)));
    si->setStateValidityChecker(std::make_shared<RegionContainmentValidityChecker>(si, kRobot, corridor));
    si->setup();
    og::PathGeometric path(si, stateAt(si, Pose2(0.5, 0.5, 0.0)).get());
    path.append(stateAt(si, Pose2(2.5, 0.5, 0.0)).get());
    CorridorPathOptimizer optimizer(si, kRobot, RobotModel::Omnidirectional, 1.0, 1.5);

    // Terminated before it starts.
    EXPECT_FALSE(optimizer.optimize(path, corridor, ob::PlannerTerminationCondition([] { return true; })));
    EXPECT_EQ(optimizer.lastStats().message, "terminated before the end of the path");
    EXPECT_EQ(path.getStateCount(), 2u);
    // No world to build regions from.
    EXPECT_FALSE(optimizer.optimize(path, ob::plannerNonTerminatingCondition()));
    EXPECT_EQ(optimizer.lastStats().message, "no world is set (setWorld) to build the corridor from");
    // The goal outside the corridor.
    og::PathGeometric outside(si, stateAt(si, Pose2(0.5, 0.5, 0.0)).get());
    outside.append(stateAt(si, Pose2(2.9, 0.5, 0.0)).get());
    EXPECT_FALSE(optimizer.optimize(outside, corridor, ob::plannerNonTerminatingCondition()));
    EXPECT_EQ(optimizer.lastStats().message, "regions 0 to 0: goal footprint is outside corridor region 0");
    EXPECT_EQ(outside.getStateCount(), 2u);
    EXPECT_EQ(posesOf(outside).back().x, 2.9);
    EXPECT_EQ(posesOf(path).back().x, 2.5);
}

TEST(CorridorPathOptimizer, QualityMeasures)
{
    // A right-angle corner measured at 5 cm: (pi/2)^2 / 0.05; a quarter circle of radius 1 has curvature 1 over
    // length pi/2, so its bending energy tends to pi/2.
    const PathQuality corner = PathQuality::measure({Pose2(0, 0, 0), Pose2(1, 0, 0), Pose2(1, 1, M_PI / 2)}, 0.05);
    EXPECT_NEAR(corner.length, 2.0, 1e-12);
    EXPECT_NEAR(corner.rotation, M_PI / 2, 1e-12);
    EXPECT_NEAR(corner.bendingEnergy, (M_PI / 2) * (M_PI / 2) / 0.05, 1e-9);
    std::vector<Pose2> arc;
    for (int i = 0; i <= 1000; ++i)
    {
        const double a = M_PI / 2 * i / 1000.0;
        arc.emplace_back(std::sin(a), 1.0 - std::cos(a), a);
    }
    const PathQuality smooth = PathQuality::measure(arc, 0.05);
    EXPECT_NEAR(smooth.length, M_PI / 2, 1e-5);
    EXPECT_NEAR(smooth.bendingEnergy, M_PI / 2, 0.05);
}

TEST(CorridorPathOptimizer, ObstacleBoundarySamples)
{
    World world(Box2(Vector2d(0, 0), Vector2d(2, 1)));
    world.addObstacle(CircleObstacle{{1.0, 0.5}, 0.2});
    world.addObstacle(BoxObstacle{{0.4, 0.5}, {0.2, 0.2}, 0.3});
    const std::vector<Vector2d> points = sampleObstacleBoundaries(world, 0.02);
    const ConvexPolygon square = obstaclePolygon(world.obstacles()[1]);
    int onCircle = 0, onBox = 0, onWalls = 0;
    for (const Vector2d &p : points)
    {
        if (std::abs((p - Vector2d(1.0, 0.5)).norm() - 0.2) < 1e-12)
            ++onCircle;
        else if (std::abs(square.slack(p)) < 1e-12)
            ++onBox;
        else if (std::min({p.x(), 2 - p.x(), p.y(), 1 - p.y()}) < 1e-12)
            ++onWalls;
    }
    EXPECT_EQ(onCircle + onBox + onWalls, static_cast<int>(points.size()));
    EXPECT_EQ(onCircle, static_cast<int>(std::ceil(2 * M_PI * 0.2 / 0.02)));
    EXPECT_GE(onWalls, static_cast<int>(6.0 / 0.02));
    EXPECT_GE(onBox, 40);
    // No gap along any boundary is wider than the spacing: the nearest other sample is within 0.02.
    for (std::size_t i = 0; i < points.size(); ++i)
    {
        double nearest = INFINITY;
        for (std::size_t j = 0; j < points.size(); ++j)
            if (j != i && (points[j] - points[i]).norm() > 1e-12)
                nearest = std::min(nearest, (points[j] - points[i]).norm());
        ASSERT_LE(nearest, 0.02 + 1e-12);
    }
    // A region of interest keeps only the points inside it.
    const Box2 roi(Vector2d(0.7, 0.2), Vector2d(1.3, 0.8));
    for (const Vector2d &p : sampleObstacleBoundaries(world, 0.02, roi))
        EXPECT_TRUE(roi.contains(p));
    EXPECT_EQ(sampleObstacleBoundaries(world, 0.02, roi).size(), static_cast<std::size_t>(onCircle));
    EXPECT_THROW(sampleObstacleBoundaries(world, 0.0), std::invalid_argument);
}
