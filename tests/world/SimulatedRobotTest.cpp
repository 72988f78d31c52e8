// SimulatedRobot: the simulator's robot integrates commands exactly, within its speed, yaw-rate and acceleration
// limits and its motion model, and brakes to a stop when the commands go stale.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "ompl_frtree/world/SimulatedRobot.h"

using namespace ompl_frtree;

namespace
{
    void steps(SimulatedRobot &robot, int n, double dt = 0.01)
    {
        for (int i = 0; i < n; ++i)
            robot.step(dt);
    }
}  // namespace

TEST(SimulatedRobot, DrivesTheCommandedBodyVelocity)
{
    SimulatedRobot robot(RobotDescription{}, Pose2(1.0, 2.0, M_PI / 2));
    robot.command({0.5, 0.2, 0.0});
    steps(robot, 40);                                     // 0.4 s
    EXPECT_NEAR(robot.pose().x, 1.0 - 0.2 * 0.4, 1e-12);  // body y (left) is world -x when facing +y
    EXPECT_NEAR(robot.pose().y, 2.0 + 0.5 * 0.4, 1e-12);
    EXPECT_NEAR(robot.time(), 0.4, 1e-12);
}

TEST(SimulatedRobot, ATurningRobotDrivesTheExactArc)
{
    SimulatedRobotParams params;
    params.commandTimeout = 10.0;  // the steps are longer than the default 0.5 s
    SimulatedRobot robot(RobotDescription{}, Pose2(), params);
    robot.command({0.5, 0.0, 0.5});  // a circle of radius 1 m
    steps(robot, 2, M_PI);           // two quarter circles in large steps: still on the circle
    EXPECT_NEAR(robot.pose().x, 0.0, 1e-12);
    EXPECT_NEAR(robot.pose().y, 2.0, 1e-12);
    EXPECT_NEAR(robot.pose().yaw, -M_PI, 1e-12);  // wrapped to [-pi, pi)
}

TEST(SimulatedRobot, CommandsAreClampedToTheLimitsAndTheModel)
{
    RobotDescription omni;
    omni.maxSpeed = 1.0;
    omni.maxYawRate = 1.5;
    SimulatedRobot a(omni, Pose2());
    a.command({3.0, 4.0, -9.0});
    EXPECT_NEAR(a.commanded().vx, 0.6, 1e-12);  // the direction kept, the speed cut to 1 m/s
    EXPECT_NEAR(a.commanded().vy, 0.8, 1e-12);
    EXPECT_EQ(a.commanded().wz, -1.5);
    RobotDescription unicycle = omni;
    unicycle.model = RobotModel::Unicycle;
    SimulatedRobot b(unicycle, Pose2());
    b.command({-2.0, 0.5, 0.1});
    EXPECT_EQ(b.commanded().vx, -1.0);
    EXPECT_EQ(b.commanded().vy, 0.0);  // a unicycle cannot move sideways
    b.command({std::nan(""), 0.0, 0.0});
    EXPECT_EQ(b.commanded().vx, 0.0);  // a non-finite command is a stop
    EXPECT_EQ(b.commanded().wz, 0.0);
}

TEST(SimulatedRobot, AccelerationLimitsRampTheVelocity)
{
    SimulatedRobotParams params;
    params.maxAcceleration = 0.5;
    params.maxYawAcceleration = 1.0;
    SimulatedRobot robot(RobotDescription{}, Pose2(), params);
    robot.command({1.0, 0.0, 1.0});
    steps(robot, 10);  // 0.1 s
    EXPECT_NEAR(robot.velocity().vx, 0.05, 1e-12);
    EXPECT_NEAR(robot.velocity().wz, 0.1, 1e-12);
    robot.command({1.0, 0.0, 1.0});
    steps(robot, 40);
    EXPECT_NEAR(robot.velocity().vx, 0.25, 1e-12);
    EXPECT_NEAR(robot.velocity().wz, 0.5, 1e-12);
}

TEST(SimulatedRobot, AStaleCommandStopsTheRobot)
{
    SimulatedRobot robot(RobotDescription{}, Pose2());
    EXPECT_TRUE(robot.commandStale());
    robot.command({0.5, 0.0, 0.0});
    steps(robot, 49);  // 0.49 s: not yet stale
    EXPECT_FALSE(robot.commandStale());
    EXPECT_EQ(robot.velocity().vx, 0.5);
    steps(robot, 2);  // 0.51 s
    EXPECT_TRUE(robot.commandStale());
    EXPECT_EQ(robot.velocity().vx, 0.0);
    const Pose2 stopped = robot.pose();
    steps(robot, 10);
    EXPECT_EQ(robot.pose().x, stopped.x);
}

TEST(SimulatedRobot, BadArgumentsAreRefused)
{
    SimulatedRobotParams params;
    params.commandTimeout = 0.0;
    EXPECT_THROW(SimulatedRobot(RobotDescription{}, Pose2(), params), std::invalid_argument);
    EXPECT_THROW(SimulatedRobot(RobotDescription{}, Pose2(std::nan(""), 0.0, 0.0)), std::invalid_argument);
    SimulatedRobot robot(RobotDescription{}, Pose2());
    EXPECT_THROW(robot.step(0.0), std::invalid_argument);
}

TEST(SimulatedRobot, ParametersFollowTheRobotDescription)
{
    // By default no acceleration limit (the robot description has none) and a 0.5 s command timeout.
    const SimulatedRobotParams params;
    EXPECT_EQ(params.commandTimeout, 0.5);
    EXPECT_GT(params.maxAcceleration, 0.0);
    EXPECT_GT(params.maxYawAcceleration, 0.0);
    EXPECT_EQ(params.maxAcceleration, std::numeric_limits<double>::infinity());
    EXPECT_EQ(params.maxYawAcceleration, std::numeric_limits<double>::infinity());
}
