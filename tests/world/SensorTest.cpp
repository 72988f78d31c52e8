// Sensor: the simulated lidar as the planner sees it, mounted on the robot, and the recorder of what it saw.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <stdexcept>

#include "ompl_frtree/world/LidarSensor.h"
#include "ompl_frtree/world/RecordingSensor.h"

using namespace ompl_frtree;

TEST(Sensor, LidarScansFromItsMountingPose)
{
    // A lidar 0.3 m ahead of the robot's centre, turned 90 degrees left; a circle 2 m to the robot's left of it.
    World world(Box2(Eigen::Vector2d(-10, -10), Eigen::Vector2d(10, 10)));
    world.addObstacle(CircleObstacle{Eigen::Vector2d(0.3, 2.0), 0.5});
    LidarParams params;
    params.fovDeg = 90.0;
    params.beams = 91;  // beam 45 looks straight along the lidar's heading
    params.offset = Pose2(0.3, 0.0, M_PI / 2);
    LidarSensor sensor(std::make_shared<const World>(world), params);
    EXPECT_DOUBLE_EQ(sensor.mounting().x, 0.3);
    EXPECT_DOUBLE_EQ(sensor.mounting().yaw, M_PI / 2);

    const Scan scan = sensor.scan(Pose2(0.0, 0.0, 0.0));
    EXPECT_NEAR(scan.pose.x, 0.3, 1e-12);
    EXPECT_NEAR(scan.pose.y, 0.0, 1e-12);
    EXPECT_NEAR(scan.pose.yaw, M_PI / 2, 1e-12);
    ASSERT_EQ(scan.ranges.size(), 91u);
    EXPECT_NEAR(scan.ranges[45], 1.5, 1e-9);  // from (0.3, 0) up to the circle's near side at y = 1.5

    // The same robot turned round: the lidar is at (-0.3, 0) looking down (-y), away from the circle.
    const Scan turned = sensor.scan(Pose2(0.0, 0.0, M_PI));
    EXPECT_NEAR(turned.pose.x, -0.3, 1e-12);
    EXPECT_NEAR(turned.pose.y, 0.0, 1e-12);
    EXPECT_NEAR(std::cos(turned.pose.yaw), 0.0, 1e-12);
    EXPECT_NEAR(std::sin(turned.pose.yaw), -1.0, 1e-12);
    EXPECT_FALSE(turned.hit(45)) << "the wall at y = -10 is beyond the 5 m range";
}

TEST(Sensor, RecordingSensorKeepsEveryScanWithTheRobotPose)
{
    // The lidar 0.3 m ahead: each record holds the robot's pose (what scan() was given) and the scan as returned,
    // whose pose is the sensor's; reset() forgets them.
    World world(Box2(Eigen::Vector2d(-10, -10), Eigen::Vector2d(10, 10)));
    LidarParams params;
    params.offset = Pose2(0.3, 0.0, 0.0);
    auto lidar = std::make_shared<LidarSensor>(std::make_shared<const World>(world), params);
    RecordingSensor recorder(lidar);
    EXPECT_DOUBLE_EQ(recorder.mounting().x, 0.3);
    EXPECT_DOUBLE_EQ(recorder.range(), lidar->range());
    const Scan first = recorder.scan(Pose2(1.0, 2.0, 0.0));
    recorder.scan(Pose2(-1.0, 0.0, M_PI / 2));
    ASSERT_EQ(recorder.records().size(), 2u);
    EXPECT_DOUBLE_EQ(recorder.records()[0].pose.x, 1.0);
    EXPECT_NEAR(recorder.records()[0].scan.pose.x, 1.3, 1e-12);
    EXPECT_EQ(recorder.records()[0].scan.ranges, first.ranges);
    EXPECT_NEAR(recorder.records()[1].scan.pose.y, 0.3, 1e-12);
    recorder.reset();
    EXPECT_TRUE(recorder.records().empty());
    EXPECT_THROW(RecordingSensor(nullptr), std::invalid_argument);
}
