// CorridorOptimizer and CorridorNlp: exact derivatives against finite differences (both robot models), corridors
// that need the whole footprint (an L-shaped 0.6 m corridor with a body turn, a gap narrower than the robot's
// length), reported failures (too narrow, no room to turn) and bad input with its exact message.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/optimization/CorridorNlp.h"
#include "ompl_frtree/optimization/CorridorOptimizer.h"
#include "ompl_frtree/optimization/CorridorReference.h"
#include "ompl_frtree/optimization/TrajectoryControlPath.h"
#include "ompl_frtree/world/CollisionChecker.h"
#include "ompl_frtree/world/GroundTruth.h"

using namespace ompl_frtree;
using Eigen::Vector2d;

namespace
{
    const Footprint kRobot = Footprint::box(0.6, 0.4);
    constexpr double kMaxSpeed = 1.0;
    constexpr double kMaxYawRate = 1.5;

    ConvexPolygon box(double x0, double y0, double x1, double y1)
    {
        return ConvexPolygon::fromBox(Box2(Vector2d(x0, y0), Vector2d(x1, y1)));
    }

    // ---------------------------------------------------------------------------------------------------------
    // Finite-difference checks of CorridorNlp.

    CorridorNlpSetup randomSetup(RobotModel model, bool withGoal, std::mt19937_64 &rng)
    {
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        CorridorNlpSetup setup;
        setup.model = model;
        setup.footprintVertices = kRobot.vertices();
        setup.steps = 6;
        setup.dt = 0.3;
        setup.start = Pose2(0.1, -0.2, 0.3);
        setup.startVelocity = {0.2, -0.1, 0.4};
        setup.target = {2.0, 1.0};
        if (withGoal)
            setup.goal = Pose2(1.5, 0.5, 1.0);
        setup.margin = 0.02;
        setup.maxAcceleration = 0.8;  // the acceleration rows' derivatives too
        setup.maxYawAcceleration = 1.5;
        for (int k = 0; k <= setup.steps; ++k)
            for (int j = 0; j < 3; ++j)
            {
                const HalfPlane row{Vector2d(unit(rng), unit(rng)).normalized(), 1.0 + unit(rng)};
                for (int v = 0; v < 4; ++v)
                    setup.containment.push_back({k, row, v});
            }
        return setup;
    }

    Eigen::VectorXd randomPoint(const CorridorNlp &nlp, std::mt19937_64 &rng)
    {
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        Eigen::VectorXd z(nlp.numVariables());
        for (int i = 0; i < z.size(); ++i)
            z[i] = unit(rng);
        return z;
    }

    Eigen::MatrixXd denseJacobian(const CorridorNlp &nlp, const Eigen::VectorXd &z)
    {
        std::vector<double> values(nlp.jacobianRows().size());
        nlp.jacobianValues(z.data(), values.data());
        Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(nlp.numConstraints(), nlp.numVariables());
        for (std::size_t e = 0; e < values.size(); ++e)
            jac(nlp.jacobianRows()[e], nlp.jacobianCols()[e]) += values[e];
        return jac;
    }

    Eigen::VectorXd lagrangianGradient(const CorridorNlp &nlp, const Eigen::VectorXd &z, double sigma,
                                       const Eigen::VectorXd &lambda)
    {
        Eigen::VectorXd grad(nlp.numVariables());
        nlp.gradient(z.data(), grad.data());
        return sigma * grad + denseJacobian(nlp, z).transpose() * lambda;
    }

    void checkDerivatives(RobotModel model, bool withGoal)
    {
        std::mt19937_64 rng(7);
        const CorridorNlp nlp(randomSetup(model, withGoal, rng));
        const int n = nlp.numVariables(), m = nlp.numConstraints();
        ASSERT_GT(nlp.numContainmentConstraints(), 0);
        const double h = 1e-6;
        for (int trial = 0; trial < 3; ++trial)
        {
            const Eigen::VectorXd z = randomPoint(nlp, rng);
            Eigen::VectorXd lambda(m);
            for (int i = 0; i < m; ++i)
                lambda[i] = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
            const double sigma = 0.7;

            Eigen::VectorXd grad(n);
            nlp.gradient(z.data(), grad.data());
            const Eigen::MatrixXd jac = denseJacobian(nlp, z);
            Eigen::MatrixXd hess = Eigen::MatrixXd::Zero(n, n);
            std::vector<double> hv(nlp.hessianRows().size());
            nlp.hessianValues(z.data(), sigma, lambda.data(), hv.data());
            for (std::size_t e = 0; e < hv.size(); ++e)
            {
                const int i = nlp.hessianRows()[e], j = nlp.hessianCols()[e];
                ASSERT_GE(i, j) << "Hessian entries must be in the lower triangle";
                hess(i, j) += hv[e];
                if (i != j)
                    hess(j, i) += hv[e];
            }
            for (int i = 0; i < n; ++i)
            {
                Eigen::VectorXd plus = z, minus = z;
                plus[i] += h;
                minus[i] -= h;
                const double fd = (nlp.objective(plus.data()) - nlp.objective(minus.data())) / (2 * h);
                EXPECT_NEAR(grad[i], fd, 1e-5 * (1 + std::abs(fd))) << "gradient, variable " << i;
                Eigen::VectorXd gp(m), gm(m);
                nlp.constraints(plus.data(), gp.data());
                nlp.constraints(minus.data(), gm.data());
                const Eigen::VectorXd jacFd = (gp - gm) / (2 * h);
                EXPECT_LT((jac.col(i) - jacFd).cwiseAbs().maxCoeff(), 1e-6) << "Jacobian, variable " << i;
                const Eigen::VectorXd hessFd =
                    (lagrangianGradient(nlp, plus, sigma, lambda) - lagrangianGradient(nlp, minus, sigma, lambda)) /
                    (2 * h);
                EXPECT_LT((hess.col(i) - hessFd).cwiseAbs().maxCoeff(), 1e-5) << "Hessian, variable " << i;
            }
        }
    }

    // ---------------------------------------------------------------------------------------------------------
    // Corridors and their worlds.

    // An L: the arm y in [0, 0.6] along x in [0, 2], then up x in [1.4, 2] to y = 2. The world's bounds are the
    // outer walls, one box fills the inside of the L.
    World lWorld()
    {
        World world(Box2(Vector2d(0, 0), Vector2d(2.0, 2.0)));
        world.addObstacle(BoxObstacle{{0.7, 1.3}, {1.4, 1.4}, 0.0});
        return world;
    }

    // Both arms and the corner region {x - y >= 0.8} (inside the L: y > 0.6 forces x > 1.4), where the robot
    // has room to turn: a 0.6 x 0.4 box cannot turn inside either 0.6 m arm.
    std::vector<ConvexPolygon> lCorridor(bool withCorner)
    {
        std::vector<ConvexPolygon> corridor{box(0.0, 0.0, 2.0, 0.6)};
        if (withCorner)
            corridor.push_back(ConvexPolygon::fromHalfPlanes({HalfPlane{Vector2d(-1, 1), -0.8}},
                                                             Box2(Vector2d(0.8, 0.0), Vector2d(2.0, 1.2))));
        corridor.push_back(box(1.4, 0.0, 2.0, 2.0));
        return corridor;
    }

    // A wall at x in [1.8, 2.2] across y in [-1, 1] with a gap |y| < gap / 2.
    World gapWorld(double gap)
    {
        World world(Box2(Vector2d(0, -1), Vector2d(4, 1)));
        const double half = 0.5 * gap, length = 1.0 - half;
        world.addObstacle(BoxObstacle{{2.0, half + 0.5 * length}, {0.4, length}, 0.0});
        world.addObstacle(BoxObstacle{{2.0, -half - 0.5 * length}, {0.4, length}, 0.0});
        return world;
    }

    std::vector<ConvexPolygon> gapCorridor(double gap)
    {
        return {box(0.0, -1.0, 1.8, 1.0), box(1.0, -0.5 * gap, 3.0, 0.5 * gap), box(2.2, -1.0, 4.0, 1.0)};
    }

    // Every dense pose has the whole footprint inside some region of the corridor (checked independently of the
    // optimizer's own dense check).
    void expectInsideCorridor(const Trajectory &trajectory, const std::vector<ConvexPolygon> &corridor,
                              const Footprint &footprint = kRobot)
    {
        const std::vector<Pose2> dense = trajectory.densify(0.01, M_PI / 180.0);
        ASSERT_GT(dense.size(), trajectory.knots.size());
        for (std::size_t i = 0; i < dense.size(); ++i)
        {
            bool inside = false;
            for (const ConvexPolygon &region : corridor)
                inside = inside || region.containsFootprint(footprint, dense[i], 0.0);
            ASSERT_TRUE(inside) << "dense pose " << i << " (" << dense[i].x << ", " << dense[i].y << ", "
                                << dense[i].yaw << ") leaves the corridor";
        }
        for (std::size_t i = 1; i < dense.size(); ++i)
        {
            ASSERT_LE((dense[i].position() - dense[i - 1].position()).norm(), 0.01 + 1e-12);
            ASSERT_LE(std::abs(angleDifference(dense[i].yaw, dense[i - 1].yaw)), M_PI / 180.0 + 1e-12);
        }
    }

    void expectCollisionFree(const Trajectory &trajectory, const World &world)
    {
        const CollisionChecker checker(world, kRobot);
        const PathCheck check = checkPath(checker, trajectory.densify());
        EXPECT_TRUE(check.collisionFree) << "first collision at dense pose " << check.firstCollision;
    }

    CorridorProblem problem(const Pose2 &start, std::vector<ConvexPolygon> corridor, const Vector2d &target)
    {
        CorridorProblem p;
        p.start = start;
        p.corridor = std::move(corridor);
        p.target = target;
        return p;
    }
}  // namespace

TEST(Optimization, DerivativesOmnidirectional)
{
    checkDerivatives(RobotModel::Omnidirectional, false);
}

TEST(Optimization, DerivativesUnicycle)
{
    checkDerivatives(RobotModel::Unicycle, false);
}

TEST(Optimization, DerivativesWithFixedGoal)
{
    checkDerivatives(RobotModel::Omnidirectional, true);
    checkDerivatives(RobotModel::Unicycle, true);
}

TEST(Optimization, DynamicsAreTheMidpointScheme)
{
    // Knots produced by integrating controls with the documented scheme satisfy the dynamics constraints, and
    // inverseDynamics recovers the controls.
    for (RobotModel model : {RobotModel::Omnidirectional, RobotModel::Unicycle})
    {
        std::mt19937_64 rng(3);
        CorridorNlpSetup setup = randomSetup(model, false, rng);
        const CorridorNlp nlp(setup);
        std::vector<Pose2> knots{setup.start};
        std::vector<Eigen::Vector3d> controls;
        for (int k = 0; k < setup.steps; ++k)
        {
            const Eigen::Vector3d u(0.3 + 0.05 * k, model == RobotModel::Omnidirectional ? -0.2 : 0.0, 0.5 - 0.1 * k);
            const double phi = knots.back().yaw + 0.5 * setup.dt * u.z();
            const Vector2d velocity = Eigen::Rotation2Dd(phi) * Vector2d(u.x(), u.y());
            knots.emplace_back(knots.back().position() + setup.dt * velocity, knots.back().yaw + setup.dt * u.z());
            controls.push_back(u);
        }
        const std::vector<double> z = nlp.pack(knots, controls);
        std::vector<double> g(nlp.numConstraints());
        nlp.constraints(z.data(), g.data());
        for (int i = 0; i < 3 * setup.steps; ++i)
            EXPECT_NEAR(g[i], 0.0, 1e-12);
        const std::vector<Eigen::Vector3d> recovered = nlp.inverseDynamics(knots);
        for (int k = 0; k < setup.steps; ++k)
            EXPECT_LT((recovered[k] - controls[k]).norm(), 1e-9);
    }
}

TEST(Optimization, LCorridorTurnsTheBody)
{
    for (RobotModel model : {RobotModel::Omnidirectional, RobotModel::Unicycle})
    {
        CorridorOptimizer optimizer(kRobot, model, kMaxSpeed, kMaxYawRate);
        const std::vector<ConvexPolygon> corridor = lCorridor(true);
        const OptimizationResult result = optimizer.solve(problem(Pose2(0.4, 0.3, 0.0), corridor, {1.7, 1.7}));
        ASSERT_TRUE(result.success) << result.message;
        EXPECT_EQ(result.message, "solved");
        EXPECT_GE(result.minSlack, 0.0);
        expectInsideCorridor(result.trajectory, corridor);
        expectCollisionFree(result.trajectory, lWorld());
        // It reached up the vertical arm, where only a nearly vertical body fits (within 22.6 degrees).
        const Pose2 &last = result.trajectory.knots.back();
        EXPECT_GT(last.y, 1.2);
        EXPECT_GT(std::abs(std::sin(last.yaw)), std::cos(22.7 * M_PI / 180.0));
        // The start is fixed.
        EXPECT_EQ(result.trajectory.knots.front().x, 0.4);
        EXPECT_EQ(result.trajectory.knots.front().yaw, 0.0);
    }
}

TEST(Optimization, AccelerationLimitsHoldFromTheStartVelocityToRest)
{
    // Every control differs from the one before by at most the limit times dt, the first from the start velocity,
    // and the last is small enough to stop from in one more step (u_N = 0), for both models; without the limits
    // the same problem starts with a jump from the start velocity.
    constexpr double kAcceleration = 0.4, kYawAcceleration = 0.8, kTolerance = 1e-6;
    for (RobotModel model : {RobotModel::Omnidirectional, RobotModel::Unicycle})
    {
        RobotDescription robot;
        robot.footprint = kRobot;
        robot.model = model;
        robot.maxSpeed = kMaxSpeed;
        robot.maxYawRate = kMaxYawRate;
        robot.maxAcceleration = kAcceleration;
        robot.maxYawAcceleration = kYawAcceleration;
        // The omnidirectional robot round the L, the unicycle through the gap (its L needs a three-point turn).
        const bool omni = model == RobotModel::Omnidirectional;
        const std::vector<ConvexPolygon> corridor = omni ? lCorridor(true) : gapCorridor(0.8);
        CorridorProblem p = omni ? problem(Pose2(0.4, 0.3, 0.0), corridor, {1.7, 1.7})
                                 : problem(Pose2(0.5, 0.2, 0.0), corridor, {3.5, 0.0});
        p.startVelocity = {0.4, 0.0, 0.2};  // under way, turning
        CorridorOptimizer limited(robot);
        const OptimizationResult result = limited.solve(p);
        ASSERT_TRUE(result.success) << result.message;
        const Trajectory &t = result.trajectory;
        std::vector<Eigen::Vector3d> controls{p.startVelocity};
        controls.insert(controls.end(), t.controls.begin(), t.controls.end());
        controls.emplace_back(Eigen::Vector3d::Zero());
        for (std::size_t k = 1; k < controls.size(); ++k)
        {
            const Eigen::Vector3d du = controls[k] - controls[k - 1];
            EXPECT_LE(du.head<2>().norm(), kAcceleration * t.dt + kTolerance) << "step " << k;
            EXPECT_LE(std::abs(du.z()), kYawAcceleration * t.dt + kTolerance) << "step " << k;
        }
        expectInsideCorridor(t, corridor);
        CorridorOptimizer unlimited(kRobot, model, kMaxSpeed, kMaxYawRate);
        const OptimizationResult free = unlimited.solve(p);
        ASSERT_TRUE(free.success) << free.message;
        const Trajectory &u = free.trajectory;
        EXPECT_GT(std::max((u.controls.front() - p.startVelocity).head<2>().norm(), u.controls.back().head<2>().norm()),
                  kAcceleration * u.dt);
    }
}

TEST(Optimization, TrajectoryIsSampledWithTimesAndCommands)
{
    // A controller's view: the pose and the command at any time, states every period ending at rest.
    Trajectory t;
    t.dt = 0.5;
    t.knots = {Pose2(0, 0, 0), Pose2(0.25, 0, 0), Pose2(0.5, 0, 0.5)};
    t.controls = {{0.5, 0, 0}, {0.5, 0, 1.0}};
    t.regions.resize(3);
    EXPECT_EQ(t.velocityAt(0.25), Eigen::Vector3d(0.5, 0, 0));
    EXPECT_EQ(t.velocityAt(0.75), Eigen::Vector3d(0.5, 0, 1.0));
    EXPECT_EQ(t.velocityAt(1.0), Eigen::Vector3d::Zero());
    const TimedState mid = t.stateAt(0.75);
    EXPECT_DOUBLE_EQ(mid.pose.x, 0.375);
    EXPECT_DOUBLE_EQ(mid.pose.yaw, 0.25);
    const std::vector<TimedState> states = t.sample(0.3);
    ASSERT_EQ(states.size(), 5u);  // 0, 0.3, 0.6, 0.9, 1.0
    EXPECT_DOUBLE_EQ(states[2].time, 0.6);
    EXPECT_DOUBLE_EQ(states.back().time, 1.0);
    EXPECT_EQ(states.back().velocity, Eigen::Vector3d::Zero());
    const std::vector<TimedState> dense = t.densifyTimed(0.05, 0.1);
    EXPECT_DOUBLE_EQ(dense.back().time, 1.0);
    EXPECT_EQ(dense.size(), t.densify(0.05, 0.1).size());
}

TEST(Optimization, TrajectoryIsAnOmplControlPath)
{
    // For a controller in OMPL's terms: the knots as SE(2) states, each command as a control held for dt, the
    // unicycle's (v, yaw rate) and the omnidirectional (vx, vy, yaw rate); propagating each command for dt with
    // the space's propagator gives the next knot; a mismatched control space is refused.
    const auto space = makeSE2StateSpace(Box2(Vector2d(-5, -5), Vector2d(5, 5)));
    for (RobotModel model : {RobotModel::Omnidirectional, RobotModel::Unicycle})
    {
        const bool omni = model == RobotModel::Omnidirectional;
        Trajectory t;  // integrated with the trajectories' own scheme
        t.dt = 0.4;
        t.knots = {Pose2(0.1, -0.2, 0.3)};
        for (int k = 0; k < 5; ++k)
        {
            const Eigen::Vector3d u(0.3 + 0.05 * k, omni ? -0.2 : 0.0, 0.5 - 0.2 * k);
            const Vector2d v = Eigen::Rotation2Dd(t.knots.back().yaw + 0.5 * t.dt * u.z()) * Vector2d(u.x(), u.y());
            t.knots.emplace_back(t.knots.back().position() + t.dt * v, t.knots.back().yaw + t.dt * u.z());
            t.controls.push_back(u);
        }
        RobotDescription robot;
        robot.model = model;
        const auto si = makeCommandSpaceInformation(space, robot, t.dt);
        si->setup();
        ompl::control::PathControl path = toControlPath(t, si);
        ASSERT_EQ(path.getStateCount(), 6u);
        ASSERT_EQ(path.getControlCount(), 5u);
        EXPECT_DOUBLE_EQ(path.length(), 2.0);  // a control path's length is its duration
        const auto *u4 = path.getControl(4)->as<ompl::control::RealVectorControlSpace::ControlType>();
        EXPECT_DOUBLE_EQ(u4->values[0], 0.5);
        EXPECT_DOUBLE_EQ(u4->values[omni ? 2 : 1], -0.3);
        if (omni)
        {
            EXPECT_DOUBLE_EQ(u4->values[1], -0.2);
        }
        ompl::base::State *next = si->allocState();
        for (std::size_t k = 0; k + 1 < t.knots.size(); ++k)
        {
            si->propagate(path.getState(k), path.getControl(k), 1, next);  // one step of dt
            const Pose2 p = stateToPose(next);
            EXPECT_LT((p.position() - t.knots[k + 1].position()).norm(), 1e-12) << "knot " << k + 1;
            EXPECT_LT(std::abs(angleDifference(p.yaw, t.knots[k + 1].yaw)), 1e-12) << "knot " << k + 1;
        }
        si->freeState(next);
    }
    auto oneDim = std::make_shared<ompl::control::SpaceInformation>(
        space, std::make_shared<ompl::control::RealVectorControlSpace>(space, 1));
    Trajectory t;
    t.dt = 0.5;
    t.knots = {Pose2(0, 0, 0), Pose2(0.25, 0, 0)};
    t.controls = {{0.5, 0, 0}};
    try
    {
        toControlPath(t, oneDim);
        FAIL() << "a one-dimensional control space was accepted";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(),
                     "toControlPath: the control space must be a RealVectorControlSpace of (v, yaw rate) or "
                     "(vx, vy, yaw rate), see makeCommandSpaceInformation");
    }
}

TEST(Optimization, MeasureMotionFindsSpeedsAndCommandChanges)
{
    // 1 s at rest, 1 s at 0.5 m/s along x (sampled in two steps), then 1 s at 0.2 m/s along y while facing x:
    // the change from 0.5 along x to 0.2 along y is |(-0.5, 0.2)| over the 1 s the commands are held.
    std::vector<TimedState> path{{Pose2(0, 0, 0), 0.0},
                                 {Pose2(0, 0, 0), 1.0},
                                 {Pose2(0.25, 0, 0), 1.5},
                                 {Pose2(0.5, 0, 0), 2.0},
                                 {Pose2(0.5, 0.2, 0), 3.0}};
    const MotionFigures f = measureMotion(path);
    EXPECT_NEAR(f.maxSpeed, 0.5, 1e-12);
    EXPECT_NEAR(f.maxAcceleration, std::hypot(0.5, 0.2), 1e-12);
    EXPECT_NEAR(f.stoppedTime, 1.0, 1e-12);
    EXPECT_NEAR(f.maxYawRate, 0.0, 1e-12);
}

TEST(Optimization, LCorridorWithoutRoomToTurnFails)
{
    // Without the corner region the hand-over knot must fit the 0.6 m corner square, which the 0.6 x 0.4 box
    // (diagonal 0.72 m) cannot at any heading once the margin is added.
    CorridorOptimizer optimizer(kRobot, RobotModel::Omnidirectional, kMaxSpeed, kMaxYawRate);
    const OptimizationResult result = optimizer.solve(problem(Pose2(0.4, 0.3, 0.0), lCorridor(false), {1.7, 1.7}));
    EXPECT_FALSE(result.success);
    EXPECT_TRUE(result.trajectory.empty());
    EXPECT_FALSE(result.message.empty());
}

TEST(Optimization, StopRequestEndsTheSolve)
{
    // A stop request that fires at once ends the solve at Ipopt's first iteration; one that never fires changes
    // nothing; one that fires after three requests ends it within the iterations asked so far.
    CorridorOptimizer optimizer(kRobot, RobotModel::Omnidirectional, kMaxSpeed, kMaxYawRate);
    const CorridorProblem p = problem(Pose2(0.4, 0.3, 0.0), lCorridor(true), {1.7, 1.7});
    const OptimizationResult free = optimizer.solve(p);
    ASSERT_TRUE(free.success) << free.message;
    ASSERT_GT(free.iterations, 3);

    optimizer.setStopRequest([] { return true; });
    OptimizationResult stopped = optimizer.solve(p);
    EXPECT_FALSE(stopped.success);
    EXPECT_EQ(stopped.message, "stopped");
    EXPECT_TRUE(stopped.trajectory.empty());
    EXPECT_LE(stopped.iterations, 0);

    int asked = 0;
    optimizer.setStopRequest([&asked] { return ++asked > 3; });
    stopped = optimizer.solve(p);
    EXPECT_EQ(stopped.message, "stopped");
    EXPECT_EQ(asked, 4);
    EXPECT_LT(stopped.iterations, free.iterations);

    optimizer.setStopRequest([] { return false; });
    const OptimizationResult again = optimizer.solve(p);
    EXPECT_TRUE(again.success) << again.message;
    EXPECT_EQ(again.iterations, free.iterations);
    optimizer.setStopRequest(nullptr);
    EXPECT_EQ(optimizer.solve(p).iterations, free.iterations);
}

TEST(Optimization, GapNarrowerThanLengthPassesWithSuitableHeading)
{
    const double gap = 0.5;
    for (RobotModel model : {RobotModel::Omnidirectional, RobotModel::Unicycle})
    {
        CorridorOptimizer optimizer(kRobot, model, kMaxSpeed, kMaxYawRate);
        // The robot starts sideways: its 0.6 m length across the 0.5 m gap.
        const OptimizationResult result =
            optimizer.solve(problem(Pose2(0.6, 0.0, M_PI / 2), gapCorridor(gap), {3.5, 0.0}));
        ASSERT_TRUE(result.success) << result.message;
        expectInsideCorridor(result.trajectory, gapCorridor(gap));
        expectCollisionFree(result.trajectory, gapWorld(gap));
        EXPECT_GT(result.trajectory.knots.back().x, 2.6);
        bool passed = false;
        for (const Pose2 &pose : result.trajectory.densify())
            if (std::abs(pose.x - 2.0) < 0.2)
            {
                passed = true;
                // Across y the body spans 0.6 |sin| + 0.4 |cos|, which is below 0.5 only when nearly aligned.
                EXPECT_LT(0.6 * std::abs(std::sin(pose.yaw)) + 0.4 * std::abs(std::cos(pose.yaw)), gap);
            }
        EXPECT_TRUE(passed);
    }
}

TEST(Optimization, CorridorNarrowerThanRobotFails)
{
    CorridorOptimizer optimizer(kRobot, RobotModel::Omnidirectional, kMaxSpeed, kMaxYawRate);
    const OptimizationResult result = optimizer.solve(problem(Pose2(0.6, 0.0, 0.0), gapCorridor(0.35), {3.5, 0.0}));
    EXPECT_FALSE(result.success);
    EXPECT_TRUE(result.trajectory.empty());
    EXPECT_EQ(result.message,
              "corridor region 1 is narrower (0.350 m) than the robot's minimum width plus margins (0.410 m)");
}

TEST(Optimization, BadInputIsReported)
{
    CorridorOptimizer optimizer(kRobot, RobotModel::Omnidirectional, kMaxSpeed, kMaxYawRate);
    const Pose2 start(0.6, 0.0, 0.0);
    auto message = [&](const CorridorProblem &p)
    {
        const OptimizationResult r = optimizer.solve(p);
        EXPECT_FALSE(r.success);
        EXPECT_TRUE(r.trajectory.empty());
        return r.message;
    };
    EXPECT_EQ(message(problem(start, {}, {3.5, 0.0})), "corridor is empty");
    EXPECT_EQ(message(problem(start, {box(0, -1, 1.8, 1), box(2.2, -1, 4, 1)}, {3.5, 0.0})),
              "corridor regions 0 and 1 do not overlap");
    EXPECT_EQ(message(problem(Pose2(1.75, 0.0, 0.0), gapCorridor(0.5), {3.5, 0.0})),
              "start footprint is outside corridor region 0");
    EXPECT_EQ(message(problem(start, {box(0, -1, 1.8, 1), ConvexPolygon()}, {3.5, 0.0})), "corridor region 1 is empty");
    const double nan = std::nan("");
    EXPECT_EQ(message(problem(Pose2(nan, 0.0, 0.0), gapCorridor(0.5), {3.5, 0.0})), "start pose is not finite");
    EXPECT_EQ(message(problem(Pose2(0.6, 0.0, nan), gapCorridor(0.5), {3.5, 0.0})), "start pose is not finite");
    EXPECT_EQ(message(problem(start, gapCorridor(0.5), {nan, 0.0})), "target is not finite");
    CorridorProblem p = problem(start, gapCorridor(0.5), {3.5, 0.0});
    p.startVelocity.z() = nan;
    EXPECT_EQ(message(p), "start velocity is not finite");
    p = problem(start, gapCorridor(0.5), {3.5, 0.0});
    p.goal = Pose2(3.5, nan, 0.0);
    EXPECT_EQ(message(p), "goal pose is not finite");
    p.goal = Pose2(2.0, 0.7, 0.0);
    EXPECT_EQ(message(p), "goal footprint is outside corridor region 2");
    EXPECT_EQ(message(problem(start, {box(0, -1, 1.8, 1), box(1, nan, 3, 0.25)}, {3.5, 0.0})),
              "corridor region 1 is empty");
    Trajectory badWarm;
    badWarm.knots = {start, Pose2(nan, 0, 0)};
    badWarm.dt = 0.1;
    EXPECT_EQ(optimizer.solve(problem(start, gapCorridor(0.5), {3.5, 0.0}), &badWarm).message,
              "warm start trajectory is not finite");
}

TEST(Optimization, InvalidParametersThrow)
{
    EXPECT_THROW(CorridorOptimizer(kRobot, RobotModel::Unicycle, 0.0, 1.0), std::invalid_argument);
    EXPECT_THROW(CorridorOptimizer(kRobot, RobotModel::Unicycle, 1.0, std::nan("")), std::invalid_argument);
    OptimizerParams params;
    params.maxSteps = 2;
    try
    {
        CorridorOptimizer(kRobot, RobotModel::Unicycle, 1.0, 1.0, params);
        FAIL() << "expected std::invalid_argument";
    }
    catch (const std::invalid_argument &e)
    {
        EXPECT_STREQ(e.what(), "CorridorOptimizer: OptimizerParams::maxSteps must be at least minSteps");
    }
}

TEST(Optimization, FixedGoalIsReachedExactly)
{
    for (RobotModel model : {RobotModel::Omnidirectional, RobotModel::Unicycle})
    {
        CorridorOptimizer optimizer(kRobot, model, kMaxSpeed, kMaxYawRate);
        CorridorProblem p = problem(Pose2(0.4, 0.3, 0.0), lCorridor(true), {1.7, 1.7});
        p.goal = Pose2(1.7, 1.6, M_PI / 2);
        const OptimizationResult result = optimizer.solve(p);
        ASSERT_TRUE(result.success) << result.message;
        const Pose2 &last = result.trajectory.knots.back();
        EXPECT_NEAR(last.x, 1.7, 1e-9);
        EXPECT_NEAR(last.y, 1.6, 1e-9);
        EXPECT_NEAR(angleDifference(last.yaw, M_PI / 2), 0.0, 1e-9);
        expectInsideCorridor(result.trajectory, p.corridor);
    }
}

TEST(Optimization, WarmStartFromShiftedSolution)
{
    CorridorOptimizer optimizer(kRobot, RobotModel::Unicycle, kMaxSpeed, kMaxYawRate);
    const std::vector<ConvexPolygon> corridor = lCorridor(true);
    const OptimizationResult cold = optimizer.solve(problem(Pose2(0.4, 0.3, 0.0), corridor, {1.7, 1.7}));
    ASSERT_TRUE(cold.success) << cold.message;
    // Replan from the third knot of the previous solution, warm-started from it.
    CorridorProblem next = problem(cold.trajectory.knots[2], corridor, {1.7, 1.7});
    next.startVelocity = cold.trajectory.controls[2];
    const OptimizationResult warm = optimizer.solve(next, &cold.trajectory);
    ASSERT_TRUE(warm.success) << warm.message;
    expectInsideCorridor(warm.trajectory, corridor);
    EXPECT_GT(warm.trajectory.knots.back().y, 1.2);
}

TEST(Optimization, DenseCheckCatchesTheSweepBetweenKnots)
{
    // Both knots fit the 1 x 0.62 m box (at 0 and at 90 degrees), but half-way, at 45 degrees, the body spans
    // 0.71 m across it: only the dense check sees that the motion leaves the box.
    const std::vector<ConvexPolygon> corridor{box(0.0, 0.0, 1.0, 0.62)};
    Trajectory turn;
    turn.knots = {Pose2(0.5, 0.31, 0.0), Pose2(0.5, 0.31, M_PI / 2)};
    turn.regions = {{0, 0}, {0, 0}};
    turn.dt = 1.0;
    for (const Pose2 &knot : turn.knots)
        EXPECT_GE(corridor[0].footprintSlack(kRobot, knot), 0.01 - 1e-12);
    const CorridorCheck swept = checkInCorridor(turn, corridor, kRobot);
    EXPECT_FALSE(swept.inside);
    EXPECT_LT(swept.minSlack, -0.03);
    EXPECT_EQ(swept.worstInterval, 0);
    // A translation ends 0.05 m from either end of the box; the bound loses half a dense step (at most 5 mm).
    Trajectory slide = turn;
    slide.knots = {Pose2(0.35, 0.31, 0.0), Pose2(0.65, 0.31, 0.0)};
    const CorridorCheck straight = checkInCorridor(slide, corridor, kRobot);
    EXPECT_TRUE(straight.inside);
    EXPECT_GE(straight.minSlack, 0.05 - 0.005 - 1e-12);
    EXPECT_LT(straight.minSlack, 0.05);
    // Region indices outside the corridor fail the check.
    slide.regions = {{0, 0}, {0, 1}};
    EXPECT_FALSE(checkInCorridor(slide, corridor, kRobot).inside);
    // densify keeps both knots and the step bounds.
    const std::vector<Pose2> dense = turn.densify(0.01, M_PI / 180.0);
    EXPECT_EQ(dense.size(), 91u);
    EXPECT_EQ(dense.front().yaw, 0.0);
    EXPECT_NEAR(dense.back().yaw, M_PI / 2, 1e-12);
}

TEST(Optimization, UnicycleAtRestAlongARegionSideDrivesOffIt)
{
    // A Jackal-sized unicycle at rest with its right side 3-4 mm from region 0's bottom edge, nearer than the 5 mm
    // margin (where a tracking error or a tight region can leave it): it can only turn off the edge while it drives,
    // swinging its rear corner towards the edge, so the row keeps its start slack less OptimizerParams::startRoom.
    // Without that every one of these fails in Ipopt (restoration failed); at 2 mm it still fails (the dense check).
    const Footprint jackal = Footprint::box(0.508, 0.43);
    const std::vector<ConvexPolygon> corridor{box(0, 0, 1.5, 1), box(0.8, 0, 3, 1)};
    for (double slack : {0.003, 0.0035, 0.004})
        for (const Vector2d &target : {Vector2d(2.5, 0.6), Vector2d(2.5, 0.215 + slack)})
        {
            CorridorOptimizer optimizer(jackal, RobotModel::Unicycle, 1.0, 2.0);
            const CorridorProblem p = problem(Pose2(0.4, 0.215 + slack, 0.0), corridor, target);
            ASSERT_NEAR(corridor[0].footprintSlack(jackal, p.start), slack, 1e-12);
            const OptimizationResult result = optimizer.solve(p);
            ASSERT_TRUE(result.success) << "slack " << slack << ": " << result.message;
            EXPECT_GE(result.minSlack, 0.0);
            expectInsideCorridor(result.trajectory, corridor, jackal);
            EXPECT_GT(result.trajectory.knots.back().x, 1.5) << "slack " << slack;
        }
}

TEST(Optimization, UnicycleBacksOutOfASpotTooTightToTurnRoundIn)
{
    // A Jackal-sized unicycle in a 0.45 m wide slot (1 cm either side), the way on lying behind it: it cannot turn
    // round there, so the forward reference (turn round, then drive) fails and the reversing one backs out.
    const Footprint jackal = Footprint::box(0.508, 0.43);
    const std::vector<ConvexPolygon> corridor{box(0.4, 0.0, 1.6, 0.45), box(-1.0, 0.0, 1.1, 0.45)};
    const CorridorProblem p = problem(Pose2(1.2, 0.225, 0.0), corridor, {-0.6, 0.225});
    CorridorOptimizer optimizer(jackal, RobotModel::Unicycle, 1.0, 2.0);
    const OptimizationResult result = optimizer.solve(p);
    ASSERT_TRUE(result.success) << result.message;
    expectInsideCorridor(result.trajectory, corridor, jackal);
    EXPECT_LT(result.trajectory.knots.back().x, 0.4);
    for (const Pose2 &knot : result.trajectory.knots)
        EXPECT_LT(std::abs(angleDifference(knot.yaw, 0.0)), 0.2);
    for (const Eigen::Vector3d &u : result.trajectory.controls)
        EXPECT_LE(u.x(), 1e-9);  // backwards all the way

    OptimizerParams forwardOnly;
    forwardOnly.allowReverse = false;
    CorridorOptimizer forward(jackal, RobotModel::Unicycle, 1.0, 2.0, forwardOnly);
    EXPECT_FALSE(forward.solve(p).success);
}

namespace
{
    // A window FRTree drove into in forest 1.0 seed 30 (density 1.0, seed 30, printed at full precision): the robot
    // at 1.03 rad under way, the three regions ahead between trunks. The turning reference swings the body across
    // the regions' edges and Ipopt ends in a local infeasibility ("restoration failed"), although the body can turn
    // in the first two regions (Chebyshev radii 0.43 and 0.47 m against its 0.36 m circumscribed radius).
    CorridorProblem forestWindow()
    {
        // Each region's vertices, x and y in turn.
        const std::vector<std::vector<double>> regions{
            {10.118457819693509, 4.8864058519042315, 9.2975272720160849, 4.260382601861747, 9.8052182356053716,
             3.9532570476051632, 10.567996229089342, 3.9176633647005246, 10.653542603010548, 4.1861739202405639,
             10.751570715726317, 4.5034068169669652},
            {10.336407447756578, 3.7981310630715086, 10.941642485662852, 4.5765406828201831, 10.765458802902668,
             4.9877977844036119, 10.340301566167287, 4.9900221136887559, 9.9767839808862728, 4.9868087573542166,
             9.7488908059041535, 4.4420028377666378, 9.9441682888715768, 3.9861759961912782, 10.060237721221053,
             3.92982909720152},
            {11.225747123443222, 4.9762778571207269, 10.741904647390784, 4.9900400679880494, 10.220089321557779,
             4.9881305634886308, 10.239943892696669, 4.2058595466407578, 10.793693584235497, 4.3211529560969995,
             11.23959846708774, 4.4305342799008001}};
        std::vector<ConvexPolygon> corridor;
        for (const std::vector<double> &xy : regions)
        {
            std::vector<Vector2d> vertices;
            for (std::size_t k = 0; k + 1 < xy.size(); k += 2)
                vertices.emplace_back(xy[k], xy[k + 1]);
            corridor.push_back(ConvexPolygon::fromPoints(vertices));
        }
        CorridorProblem p = problem(Pose2(10.026631245224545, 4.3806350600471973, 1.0267480875298027),
                                    std::move(corridor), {10.702127724301272, 4.6468455409971643});
        p.startVelocity = Eigen::Vector3d(0.35647602151794056, -0.1829352883327402, -0.030408056686525714);
        return p;
    }

    // Every knot of the pivoting reference of \e p keeps the clearance in each region it is assigned to.
    void expectPivotingReferenceInside(const CorridorProblem &p, double clearance)
    {
        ReferenceOptions options;
        options.pivot = true;
        options.pivotClearance = clearance;
        const CorridorReference reference(p, kRobot, options);
        ASSERT_TRUE(reference.constructed());
        const int steps = 40;
        const std::vector<int> handOvers =
            reference.handOverKnots(reference.segmentDurations(0.5, 0.75), steps, p.goal.has_value());
        const std::vector<RegionAssignment> assignment = CorridorReference::assignment(handOvers, steps);
        const std::vector<Pose2> knots = reference.knots(handOvers, steps);
        for (int k = 1; k <= steps; ++k)
            for (int r = assignment[k].first; r <= assignment[k].last; ++r)
                EXPECT_GE(p.corridor[r].footprintSlack(kRobot, knots[k]), clearance - 1e-9)
                    << "knot " << k << " (" << knots[k].x << ", " << knots[k].y << ", " << knots[k].yaw << ") region "
                    << r;
    }
}  // namespace

TEST(Optimization, OmnidirectionalStartsAgainFromAReferenceThatTurnsWhereItFits)
{
    // The window of forest 1.0 seed 30 is solved with pivotRetry (from the pivoting reference, after the turning
    // one fails) and stays in its corridor; without it the solve fails, and FRTree (pivoting_reference 0) gives
    // that node up and drives 19.5 m instead of 15.7.
    OptimizerParams params;
    params.margin = 0.005;
    const CorridorProblem p = forestWindow();
    EXPECT_FALSE(
        CorridorOptimizer(kRobot, RobotModel::Omnidirectional, kMaxSpeed, kMaxYawRate, params).solve(p).success);
    params.pivotRetry = true;
    CorridorOptimizer optimizer(kRobot, RobotModel::Omnidirectional, kMaxSpeed, kMaxYawRate, params);
    const OptimizationResult result = optimizer.solve(p);
    ASSERT_TRUE(result.success) << result.message;
    expectInsideCorridor(result.trajectory, p.corridor);
    EXPECT_LT((result.trajectory.knots.back().position() - p.target).norm(), 0.2);
}

TEST(Optimization, PivotingReferenceLiesInTheCorridorOrIsNotBuilt)
{
    // By construction every knot keeps the clearance in its regions: in the forest window, and from a 1 m square
    // room up a 0.45 m slot (hand-over 0.65 m tall), where the body lies across the slot at the start and can turn
    // the quarter only near the room's centre (not at the start, 0.25 m off the floor, nor at the hand-over, 0.325 m
    // below the ceiling, both nearer than its 0.36 m reach); with a fixed goal too. Where the footprint fits no
    // hand-over (a 0.3 m wide corridor for the 0.4 m wide body) there is no such reference.
    expectPivotingReferenceInside(forestWindow(), 0.005);
    CorridorProblem slot =
        problem(Pose2(0.35, 0.25, 0.0), {box(0.0, 0.0, 1.0, 1.0), box(0.275, 0.35, 0.725, 2.0)}, {0.5, 1.8});
    expectPivotingReferenceInside(slot, 0.005);
    slot.goal = Pose2(0.5, 1.5, M_PI / 2.0);
    expectPivotingReferenceInside(slot, 0.005);
    ReferenceOptions options;
    options.pivot = true;
    options.pivotClearance = 0.005;
    const CorridorReference turning(slot, kRobot, options);
    ASSERT_EQ(turning.points().size(), 3u);
    EXPECT_NEAR(turning.anchorYaws()[1], M_PI / 2.0, 0.1);  // up the slot
    const CorridorProblem narrow =
        problem(Pose2(0.4, 0.0, 0.0), {box(0.0, -0.5, 1.0, 0.5), box(0.8, -0.15, 2.0, 0.15)}, {1.8, 0.0});
    EXPECT_FALSE(CorridorReference(narrow, kRobot, options).constructed());
}
