#!/usr/bin/python3
"""The client of RosSim.DrivesAndReportsCollision (tests/ros/run_sim_test.sh): checks frtree_sim_node on SCENARIO
(tests/ros/sim_test.yaml) through its topics. Every wait is bounded; exit 0 when all checks pass, 1 otherwise."""
import math
import sys
import time

import rosgraph
import rospy
import yaml
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import LaserScan
from std_msgs.msg import Bool
from tf2_msgs.msg import TFMessage

WAIT = 30.0  # wall-clock seconds any one wait may take before the test fails


def check(ok, what):
    if not ok:
        raise AssertionError(what)
    print("ok: " + what)


def yaw_of(q):
    return 2.0 * math.atan2(q.z, q.w)


def wait_until(condition, what, timeout=WAIT):
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline or rospy.is_shutdown():
            raise AssertionError("timed out waiting for " + what)
        time.sleep(0.01)


class Client:
    def __init__(self):
        self.odoms = []  # (stamp, Odometry), in arrival order
        self.collisions = []  # every collision value, in arrival order
        self.tf_children = set()
        self.cmd = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        rospy.Subscriber("odom", Odometry, lambda m: self.odoms.append((m.header.stamp.to_sec(), m)))
        rospy.Subscriber("collision", Bool, lambda m: self.collisions.append(m.data))
        rospy.Subscriber("tf", TFMessage, lambda m: self.tf_children.update(t.child_frame_id for t in m.transforms))
        self.last_stamp = None

    def drive(self, vx, vy, wz, seconds):
        """Publishes the command at 20 Hz of sim time for \e seconds of sim time; returns the odoms meanwhile."""
        twist = Twist()
        twist.linear.x, twist.linear.y, twist.angular.z = vx, vy, wz
        start = len(self.odoms)
        end = rospy.get_time() + seconds
        deadline = time.monotonic() + WAIT
        while rospy.get_time() < end:
            self.cmd.publish(twist)
            self.last_stamp = rospy.get_time()
            rospy.sleep(0.05)
            if time.monotonic() > deadline:
                raise AssertionError("sim time does not advance")
        return self.odoms[start:]

    def at_rest(self):
        """Stops the robot and waits until it stands still; returns its pose and the collision value there (odom
        and collision are two topics, so a value is matched with a pose only where neither changes)."""
        self.cmd.publish(Twist())
        wait_until(lambda: len(self.odoms) > 10 and all(
            m.twist.twist == Twist() and m.pose.pose == self.odoms[-1][1].pose.pose for _, m in self.odoms[-10:]),
                   "the robot to stand still")
        count = len(self.collisions)
        wait_until(lambda: len(self.collisions) > count + 5, "collision while standing still")
        return self.odoms[-1][1].pose.pose, self.collisions[-1]


def steady(odoms, field, value):
    """The odoms whose twist component \e field equals \e value (the command in effect)."""
    return [(t, m) for t, m in odoms if abs(field(m.twist.twist) - value) < 1e-9]


def main(scenario_file):
    with open(scenario_file) as f:
        scenario = yaml.safe_load(f)
    sensor = scenario["sensor"]
    offset = sensor["offset"]
    start = scenario["start"]
    wait_until(lambda: rosgraph.Master("/sim_client").hasParam("/use_sim_time"), "/use_sim_time (the launch)")
    rospy.init_node("sim_client")
    c = Client()
    wait_until(lambda: len(c.odoms) > 0, "odom")

    _, first = c.odoms[0]
    check(first.header.frame_id == "odom" and first.child_frame_id == "base_link", "odom is odom -> base_link")
    p = first.pose.pose
    check(abs(p.position.x - start[0]) < 1e-9 and abs(p.position.y - start[1]) < 1e-9
          and abs(yaw_of(p.orientation) - start[2]) < 1e-9, "odom starts at the scenario's start")

    scan = rospy.wait_for_message("scan", LaserScan, timeout=WAIT)
    half = math.radians(sensor["fov_deg"]) / 2.0
    check(len(scan.ranges) == sensor["beams"], "scan has the scenario's %d beams" % sensor["beams"])
    check(scan.header.frame_id == "base_scan", "scan is in base_scan")
    check(abs(scan.angle_min + half) < 1e-5 and abs(scan.angle_max - half) < 1e-5, "scan spans the field of view")
    check(abs(scan.range_max - sensor["range"]) < 1e-6, "scan range_max is the sensor's range")
    # The beam straight ahead of the lidar (at start + offset, turned by the offset's yaw) meets the wall's face.
    wall = scenario["obstacles"][0]["box"]
    face = wall["center"][0] - wall["size"][0] / 2.0
    ahead = (face - start[0] - offset[0]) / math.cos(offset[2])
    middle = scan.ranges[len(scan.ranges) // 2]
    check(abs(middle - ahead) < 1e-4, "the middle beam reads the wall %.4f m ahead (got %.4f)" % (ahead, middle))

    static = rospy.wait_for_message("tf_static", TFMessage, timeout=WAIT)
    mount = [t.transform for t in static.transforms if t.header.frame_id == "base_link"
             and t.child_frame_id == "base_scan"]
    check(len(mount) == 1, "tf_static has base_link -> base_scan")
    m = mount[0]
    check(abs(m.translation.x - offset[0]) < 1e-9 and abs(m.translation.y - offset[1]) < 1e-9
          and abs(yaw_of(m.rotation) - offset[2]) < 1e-9, "base_scan sits at the scenario's sensor.offset")
    wait_until(lambda: "base_link" in c.tf_children, "tf odom -> base_link")
    check(True, "tf has odom -> base_link")

    # Forward at 0.5 m/s: the speed ramps up at max_acceleration (2 m/s^2, the launch's); then, between two odoms
    # with the command in effect, the robot moves exactly 0.5 m/s x dt.
    odoms = c.drive(0.5, 0.0, 0.0, 1.0)
    ramp = [(t, m.twist.twist.linear.x) for t, m in odoms]
    check(all(v2 - v1 <= 2.0 * (t2 - t1) + 1e-9 for (t1, v1), (t2, v2) in zip(ramp, ramp[1:]))
          and any(0.0 < v < 0.5 for _, v in ramp), "the speed ramps up at max_acceleration")
    moving = steady(odoms, lambda t: t.linear.x, 0.5)
    check(len(moving) >= 10, "the robot drives the commanded 0.5 m/s")
    (t1, a), (t2, b) = moving[0], moving[-1]
    dx = b.pose.pose.position.x - a.pose.pose.position.x
    check(abs(dx - 0.5 * (t2 - t1)) < 1e-6 and abs(b.pose.pose.position.y - a.pose.pose.position.y) < 1e-9,
          "odom moved 0.5 m/s x %.2f s along x" % (t2 - t1))

    # Too fast: the speed is clamped to the robot's max_speed.
    fast = steady(c.drive(3.0, 0.0, 0.0, 0.5), lambda t: t.linear.x, scenario["robot"]["max_speed"])
    check(len(fast) >= 5, "a 3 m/s command is clamped to max_speed")

    # A turn: the yaw follows the commanded rate.
    turning = steady(c.drive(0.0, 0.0, 0.5, 1.0), lambda t: t.angular.z, 0.5)
    check(len(turning) >= 10, "the robot turns at the commanded 0.5 rad/s")
    (t1, a), (t2, b) = turning[0], turning[-1]
    dyaw = yaw_of(b.pose.pose.orientation) - yaw_of(a.pose.pose.orientation)
    check(abs(dyaw - 0.5 * (t2 - t1)) < 1e-6, "odom turned 0.5 rad/s x %.2f s" % (t2 - t1))

    # No command for cmd_vel_timeout (0.5 s of sim time): the robot stops.
    last = c.last_stamp
    wait_until(lambda: rospy.get_time() > last + 1.0, "1 s of sim time")
    after = [(t, m) for t, m in c.odoms if t > last]
    stopped = [t for t, m in after if m.twist.twist.angular.z == 0.0]
    check(bool(stopped) and 0.45 <= stopped[0] - last <= 1.0,
          "a stale cmd_vel stops the robot %.2f s after the last command" % ((stopped or [math.inf])[0] - last))
    check(c.odoms[-1][1].pose.pose == c.odoms[-2][1].pose.pose, "the stopped robot stays put")

    # Into the wall until collision turns true, then back off until it turns false: standing still just inside and
    # just outside the wall's face (within the few millimetres the robot moves while it stops), collision says
    # which: the exact footprint, not an inflated one.
    length, width = scenario["robot"]["box"]["length"], scenario["robot"]["box"]["width"]

    def front(pose):  # the largest x of the footprint
        y = yaw_of(pose.orientation)
        return pose.position.x + abs(math.cos(y)) * length / 2 + abs(math.sin(y)) * width / 2

    check(not any(c.collisions), "no collision before driving into the wall")
    yaw = yaw_of(c.odoms[-1][1].pose.pose.orientation)

    def drive_until(done, speed):  # along the world's x axis
        deadline = rospy.get_time() + 20.0
        while not done() and rospy.get_time() < deadline:
            c.drive(speed * math.cos(yaw), -speed * math.sin(yaw), 0.0, 0.05)

    drive_until(lambda: front(c.odoms[-1][1].pose.pose) > face - 0.3, 0.5)
    # Slowly near the face, so that the robot stops within millimetres of where collision changed.
    for speed, value, near in ((0.2, True, (0.0, 0.1)), (-0.05, False, (-0.02, 0.0))):
        drive_until(lambda: c.collisions[-1] == value, speed)
        pose, collision = c.at_rest()
        inside = front(pose) - face
        check(collision == value and near[0] <= inside < near[1],
              "standing %.4f m %s the wall's face, collision is %s" % (abs(inside), "inside" if value else "outside",
                                                                      value))
    c.cmd.publish(Twist())
    print("passed")


if __name__ == "__main__":
    try:
        main(sys.argv[1])
    except (AssertionError, rospy.ROSException) as e:
        print("FAILED: %s" % e)
        sys.exit(1)
