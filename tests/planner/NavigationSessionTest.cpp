// NavigationSession: FRTree driving a simulated robot through the session API on a simulated clock in lockstep with
// the planner (deterministic), checked against the true world; cancel and stale data stop the command at once.
#include <gtest/gtest.h>

#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "ompl_frtree/planner/NavigationSession.h"
#include "ompl_frtree/world/CollisionChecker.h"
#include "ompl_frtree/world/GroundTruth.h"
#include "ompl_frtree/world/LidarSensor.h"
#include "ompl_frtree/world/Scenario.h"
#include "ompl_frtree/world/SimulatedRobot.h"

using namespace ompl_frtree;

namespace
{
    constexpr double kStep = 0.02;      // s: the simulated robot's step, odometry every step
    constexpr int kStepsPerScan = 5;    // scans at 10 Hz
    constexpr double kMaxTime = 150.0;  // s of simulated time

    /** A robot that does not drive its commands exactly: each applied lagSteps steps late, at slip times its
        speed (wheel slip). */
    struct Disturbance
    {
        std::size_t lagSteps{0};
        double slip{1.0};
    };

    /** A scenario's true world, robot and lidar fed into a session, one simulated step at a time. */
    struct SimulatedDrive
    {
        explicit SimulatedDrive(const std::string &file, const NavigationSessionParams &params = {})
            : scenario(loadScenario(FRTREE_SOURCE_DIR "/scenarios/" + file)),
              world(std::make_shared<World>(scenario.world)),
              lidar(world, scenario.sensor, 1),
              robot(scenario.robot, scenario.start),
              session(scenario.robot, params)
        {
            session.planner().setSensorRange(scenario.sensor.range);
            session.planner().setGoalTolerance(scenario.goalTolerance);
            feedOdometry();
            feedScan();
            driven.push_back(robot.pose());
        }

        void feedOdometry()
        {
            const BodyVelocity &v = robot.velocity();
            session.feedOdometry(time, robot.pose(), Eigen::Vector3d(v.vx, v.vy, v.wz));
        }
        void feedScan() { session.feedScan(time, lidar.scan(robot.pose()), scenario.sensor.offset); }

        /** One step: the planner gets to where it waits for the clock, the robot drives the command for kStep. */
        Eigen::Vector3d step(bool withOdometry = true)
        {
            session.waitForPlanner();
            const Eigen::Vector3d command = session.command();
            inFlight.push_back(command);
            Eigen::Vector3d applied = Eigen::Vector3d::Zero();
            if (inFlight.size() > disturbance.lagSteps)
            {
                applied = disturbance.slip * inFlight.front();
                inFlight.pop_front();
            }
            robot.command({applied.x(), applied.y(), applied.z()});
            robot.step(kStep);
            time += kStep;
            driven.push_back(robot.pose());
            // The scan first: the first feed of a step wakes the planner, which reads the scan and never the
            // odometry, so what it sees does not depend on the threads' timing.
            if (++steps % kStepsPerScan == 0)
                feedScan();
            if (withOdometry)
                feedOdometry();
            session.advanceClock(time);
            return command;
        }

        /** Steps until the navigation ends or the time runs out. */
        void driveToEnd()
        {
            while (session.status() == NavigationStatus::Navigating && time < kMaxTime)
                step();
        }

        /** Steps until the command moves the robot (false if the navigation ends first). */
        bool driveUntilMoving()
        {
            while (session.status() == NavigationStatus::Navigating && time < kMaxTime)
                if (step().head<2>().norm() > 0.1)
                    return true;
            return false;
        }

        Scenario scenario;
        std::shared_ptr<World> world;
        LidarSensor lidar;
        SimulatedRobot robot;
        NavigationSession session;
        Disturbance disturbance;
        std::deque<Eigen::Vector3d> inFlight;  // commands sent, not yet applied
        double time{0.0};
        long steps{0};
        std::vector<Pose2> driven;
    };

    /** How far the robot came from its planner's (simulated) path: the largest distance of a driven position to the
        nearest planned one (m). */
    double farthestFromPlannedPath(SimulatedDrive &drive)
    {
        double farthest = 0.0;
        const std::vector<Pose2> &planned = drive.session.planner().getExecutedPath();
        for (const Pose2 &p : drive.driven)
        {
            double nearest = INFINITY;
            for (const Pose2 &q : planned)
                nearest = std::min(nearest, (p.position() - q.position()).squaredNorm());
            farthest = std::max(farthest, std::sqrt(nearest));
        }
        return farthest;
    }

    /** The five shipped scenarios driven by a disturbed robot: each reaches its goal, touches nothing and keeps within
        maxOff of its planner's path. */
    void expectDisturbedDrivesNearTheirPlans(const NavigationSessionParams &params, const Disturbance &disturbance,
                                             double maxOff)
    {
        for (const char *file :
             {"forest_sparse.yaml", "forest_moderate.yaml", "forest_dense.yaml", "maze.yaml", "jackal_forest.yaml"})
        {
            SimulatedDrive drive(file, params);
            drive.disturbance = disturbance;
            drive.session.setGoal(drive.scenario.goal);
            drive.driveToEnd();
            EXPECT_EQ(drive.session.status(), NavigationStatus::Succeeded) << file << ": " << drive.session.reason();
            const CollisionChecker checker(*drive.world, drive.scenario.robot.footprint);
            EXPECT_TRUE(checkPath(checker, drive.driven).collisionFree) << file;
            EXPECT_LT(farthestFromPlannedPath(drive), maxOff) << file;
        }
    }

    void expectReachedCollisionFree(const std::string &file, bool driveOn = false)
    {
        SimulatedDrive drive(file);
        if (driveOn)
        {
            // The robot drives on while planning, within acceleration limits the simulated robot shares.
            for (const auto &[name, value] : {std::pair<const char *, const char *>{"drive_on", "1"},
                                              {"max_acceleration", "1.0"},
                                              {"max_yaw_acceleration", "2.0"}})
                ASSERT_TRUE(drive.session.planner().params().setParam(name, value)) << name;
            SimulatedRobotParams limits;
            limits.maxAcceleration = 1.0;
            limits.maxYawAcceleration = 2.0;
            drive.robot = SimulatedRobot(drive.scenario.robot, drive.scenario.start, limits);
        }
        drive.session.setGoal(drive.scenario.goal);
        ASSERT_EQ(drive.session.status(), NavigationStatus::Navigating) << drive.session.reason();
        drive.driveToEnd();
        EXPECT_EQ(drive.session.status(), NavigationStatus::Succeeded) << drive.session.reason();
        EXPECT_LE((drive.robot.pose().position() - drive.scenario.goal).norm(), drive.scenario.goalTolerance + 0.05);
        EXPECT_FALSE(drive.session.plan().empty());
        EXPECT_FALSE(drive.session.freeRegions().empty());
        EXPECT_GT(drive.session.tree().size(), 1u);
        const CollisionChecker checker(*drive.world, drive.scenario.robot.footprint);
        const PathCheck check = checkPath(checker, drive.driven);
        EXPECT_TRUE(check.collisionFree) << "first collision at " << drive.driven[check.firstCollision].x << ", "
                                         << drive.driven[check.firstCollision].y;
        EXPECT_TRUE(drive.session.command().isZero());
        // The robot drove the planner's path: the planner's own (simulated) drive is as long.
        const double planned = pathLength(drive.session.planner().getExecutedPath());
        EXPECT_NEAR(check.length, planned, 0.05 * planned);
        std::cout << file << ": driven " << check.length << " m in " << drive.time << " s, planned " << planned
                  << " m in " << drive.session.planner().getStats().travelTime << " s" << std::endl;
    }
}  // namespace

TEST(NavigationSession, ReachesTheSparseForestGoalCollisionFree)
{
    expectReachedCollisionFree("forest_sparse.yaml");
}

TEST(NavigationSession, ReachesTheMazeGoalCollisionFree)
{
    expectReachedCollisionFree("maze.yaml");
}

TEST(NavigationSession, ReachesTheJackalForestGoalWithAnOffset270DegreeLidar)
{
    expectReachedCollisionFree("jackal_forest.yaml");
}

TEST(NavigationSession, ReachesTheSparseForestGoalDrivingOnWithAccelerationLimits)
{
    expectReachedCollisionFree("forest_sparse.yaml", true);
}

TEST(NavigationSession, ACentimetreOfSafetyMarginCoversATenthOfASecondCommandLag)
{
    // A robot that applies each command 0.1 s late, at full speed or at 90 or 80% of it, tracks its plan some
    // centimetres off. Measured over these 15 drives: FRTree's default safety_margin (3 mm) lets 3 of them touch
    // an obstacle, 1 cm none, 2 cm one (the Jackal forest at 80%: a margin is no bound on a tracking error); with
    // 0.2 s of lag 2 cm still lets 2 of 15 touch (docs/ros.md).
    for (const char *file :
         {"forest_sparse.yaml", "forest_moderate.yaml", "forest_dense.yaml", "maze.yaml", "jackal_forest.yaml"})
        for (const double slip : {1.0, 0.9, 0.8})
        {
            const std::string what =
                std::string(file) + " at " + std::to_string(static_cast<int>(100 * slip)) + "% of the commanded speed";
            SimulatedDrive drive(file);
            drive.disturbance = {5, slip};
            ASSERT_TRUE(drive.session.planner().params().setParam("safety_margin", "0.01"));
            drive.session.setGoal(drive.scenario.goal);
            drive.driveToEnd();
            EXPECT_EQ(drive.session.status(), NavigationStatus::Succeeded) << what << ": " << drive.session.reason();
            const CollisionChecker checker(*drive.world, drive.scenario.robot.footprint);
            const PathCheck check = checkPath(checker, drive.driven);
            EXPECT_TRUE(check.collisionFree) << what << ": first collision at " << drive.driven[check.firstCollision].x
                                             << ", " << drive.driven[check.firstCollision].y;
        }
}

TEST(NavigationSession, ACommandLatencyAsLongAsTheRobotsLagKeepsItOnItsPlan)
{
    // A robot that applies each command 0.2 s late: with commandLatency 0.2 the plan is followed that far ahead,
    // and the robot stays within 2.5 cm of its planner's path at the default safety margin (measured: at most 2.1
    // cm). Without it, it strays up to 10 cm and 3 of these 5 drives touch an obstacle.
    NavigationSessionParams params;
    params.commandLatency = 0.2;
    expectDisturbedDrivesNearTheirPlans(params, {10, 1.0}, 0.025);
}

TEST(NavigationSession, HoldingThePlansClockKeepsARobotSlowerThanItsCommandsOnItsPlan)
{
    // A robot that reaches only 80% of the commanded speed (and yaw rate) falls behind a plan that does not wait:
    // measured on these 5 drives, 3.5 to 24 cm off its planner's path, and the Jackal touches an obstacle. With
    // holdDistance 1 cm the plan's clock stands still while the robot is behind it: within 1.0 cm, no touch.
    NavigationSessionParams params;
    params.holdDistance = 0.01;
    expectDisturbedDrivesNearTheirPlans(params, {0, 0.8}, 0.02);
}

TEST(NavigationSession, ARobotHeldBehindItsPlanLongerThanTheHoldTimeoutAborts)
{
    // A robot that does not move at all (stuck, or its motors off) would hold the plan for ever.
    NavigationSessionParams params;
    params.holdDistance = 0.01;
    params.holdTimeout = 2.0;
    SimulatedDrive drive("forest_sparse.yaml", params);
    drive.disturbance.slip = 0.0;
    drive.session.setGoal(drive.scenario.goal);
    drive.driveToEnd();
    EXPECT_EQ(drive.session.status(), NavigationStatus::Aborted);
    EXPECT_EQ(drive.session.reason(), "the robot has been behind its plan for 2.0 s (holdTimeout 2.0 s)");
    EXPECT_LT(drive.time, 3.0);  // simulated: held from the first command on
    EXPECT_TRUE(drive.session.command().isZero());
}

TEST(NavigationSession, CancelStopsTheCommandAtOnceAndEndsTheNavigation)
{
    SimulatedDrive drive("forest_sparse.yaml");
    drive.session.setGoal(drive.scenario.goal);
    ASSERT_TRUE(drive.driveUntilMoving());
    drive.session.cancel();
    EXPECT_TRUE(drive.session.command().isZero());
    EXPECT_EQ(drive.session.status(), NavigationStatus::Canceled);
    EXPECT_FALSE(drive.session.waitForPlanner());  // solve() has returned
    EXPECT_EQ(drive.session.status(), NavigationStatus::Canceled);
    EXPECT_TRUE(drive.step().isZero());
}

TEST(NavigationSession, StaleOdometryGivesAZeroCommandAndAbortsWithTheReason)
{
    SimulatedDrive drive("forest_sparse.yaml");
    drive.session.setGoal(drive.scenario.goal);
    ASSERT_TRUE(drive.driveUntilMoving());
    // Scans go on, odometry stops: the command stays until the timeout, then is zero.
    const double lastOdometry = drive.time;
    while (drive.time - lastOdometry <= 0.5 - 1e-9)
    {
        drive.step(false);
        if (drive.time - lastOdometry < 0.5 - 1e-9)
        {
            EXPECT_EQ(drive.session.status(), NavigationStatus::Navigating) << drive.time - lastOdometry;
        }
    }
    drive.step(false);
    EXPECT_TRUE(drive.session.command().isZero());
    EXPECT_EQ(drive.session.status(), NavigationStatus::Aborted);
    EXPECT_NE(drive.session.reason().find("stale odometry"), std::string::npos) << drive.session.reason();
    EXPECT_FALSE(drive.session.waitForPlanner());
}

TEST(NavigationSession, StaleScansAbortLikewise)
{
    SimulatedDrive drive("forest_sparse.yaml");
    drive.session.setGoal(drive.scenario.goal);
    ASSERT_TRUE(drive.driveUntilMoving());
    for (int i = 0; i < 40; ++i)  // odometry only, through advanceClock-free feeding
    {
        drive.session.waitForPlanner();
        drive.time += kStep;
        drive.robot.step(kStep);
        drive.feedOdometry();
    }
    EXPECT_TRUE(drive.session.command().isZero());
    EXPECT_EQ(drive.session.status(), NavigationStatus::Aborted);
    EXPECT_NE(drive.session.reason().find("stale scan"), std::string::npos) << drive.session.reason();
}

TEST(NavigationSession, GoalWithoutDataWaitsForItUpToTheTimeoutThenAborts)
{
    NavigationSession session(RobotDescription{});
    EXPECT_EQ(session.status(), NavigationStatus::Idle);
    session.setGoal(Eigen::Vector2d(1.0, 0.0));
    session.advanceClock(0.0);
    EXPECT_EQ(session.status(), NavigationStatus::Navigating);
    EXPECT_TRUE(session.command().isZero());
    session.advanceClock(0.5);
    EXPECT_EQ(session.status(), NavigationStatus::Navigating);
    session.advanceClock(0.52);
    EXPECT_EQ(session.status(), NavigationStatus::Aborted);
    EXPECT_EQ(session.reason(), "no odometry received");
    session.feedOdometry(1.0, Pose2(), Eigen::Vector3d::Zero());
    session.setGoal(Eigen::Vector2d(1.0, 0.0));
    session.feedOdometry(1.5, Pose2(), Eigen::Vector3d::Zero());
    EXPECT_EQ(session.status(), NavigationStatus::Navigating);
    session.feedOdometry(1.52, Pose2(), Eigen::Vector3d::Zero());
    EXPECT_EQ(session.status(), NavigationStatus::Aborted);
    EXPECT_EQ(session.reason(), "no scan received");
    EXPECT_TRUE(session.command().isZero());
    EXPECT_THROW(session.setGoal(Eigen::Vector2d(NAN, 0.0)), std::invalid_argument);
}

TEST(NavigationSession, GoalStartsWhenTheDataArrivesWithinTheTimeout)
{
    SimulatedDrive drive("forest_sparse.yaml");
    NavigationSession &session = drive.session;
    session.setGoal(drive.scenario.goal);  // data at t = 0: it starts at once
    ASSERT_TRUE(session.waitForPlanner());
    NavigationSession late(drive.scenario.robot);
    late.planner().setSensorRange(drive.scenario.sensor.range);
    late.advanceClock(0.0);
    late.setGoal(drive.scenario.goal);
    late.feedOdometry(0.2, drive.robot.pose(), Eigen::Vector3d::Zero());
    EXPECT_FALSE(late.waitForPlanner());  // no scan yet: the planner has not started
    late.feedScan(0.4, drive.lidar.scan(drive.robot.pose()), drive.scenario.sensor.offset);
    EXPECT_EQ(late.status(), NavigationStatus::Navigating) << late.reason();
    EXPECT_TRUE(late.waitForPlanner());  // started: it waits for the clock
}

TEST(NavigationSession, BadParametersAreRefusedByName)
{
    const auto message = [](const NavigationSessionParams &params)
    {
        try
        {
            NavigationSession session(RobotDescription{}, params);
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what());
        }
        return std::string();
    };
    NavigationSessionParams p;
    p.dataTimeout = 0.0;
    EXPECT_NE(message(p).find("dataTimeout"), std::string::npos);
    p = {};
    p.boundsMargin = -1.0;
    EXPECT_NE(message(p).find("boundsMargin"), std::string::npos);
    p = {};
    p.positionGain = NAN;
    EXPECT_NE(message(p).find("positionGain"), std::string::npos);
    p = {};
    p.commandLatency = -0.1;
    EXPECT_NE(message(p).find("commandLatency"), std::string::npos);
    p = {};
    p.holdDistance = INFINITY;
    EXPECT_NE(message(p).find("holdDistance must be finite and non-negative"), std::string::npos);
    p = {};
    p.holdTimeout = -1.0;
    EXPECT_NE(message(p).find("holdTimeout must be finite and non-negative"), std::string::npos);
}
