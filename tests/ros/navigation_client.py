#!/usr/bin/python3
"""The client of RosNavigation.* (tests/ros/run_navigation_test.sh): on SCENARIO, a goal sent on
move_base_simple/goal and canceled through the move_base action stops the robot within 0.5 s of sim time; then the
scenario's goal, sent in the map frame through the move_base action, gives feedback and is preempted by the same
goal sent again, which is SUCCEEDED with the robot within the goal
tolerance; a goal in an unknown frame is ABORTED with the reason; no collision message was true. Every wait is bounded; exit 0 when all checks pass, 1 otherwise."""
import math
import sys
import time

import actionlib
import rosgraph
import rospy
import yaml
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseActionFeedback, MoveBaseActionResult, MoveBaseGoal
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool

WAIT = 30.0  # wall-clock seconds a short wait may take
NAVIGATION_WAIT = 200.0  # wall-clock seconds the whole navigation may take


def check(ok, what):
    if not ok:
        raise AssertionError(what)
    print("ok: " + what, flush=True)


def wait_until(condition, what, timeout=WAIT):
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline or rospy.is_shutdown():
            raise AssertionError("timed out waiting for " + (what() if callable(what) else what))
        time.sleep(0.01)


def speed(odom):
    v = odom.twist.twist
    return math.hypot(v.linear.x, v.linear.y) + abs(v.angular.z) * 0.3


class Client:
    def __init__(self):
        self.odoms = []  # (stamp, Odometry)
        self.collided = False
        rospy.Subscriber("odom", Odometry, lambda m: self.odoms.append((m.header.stamp.to_sec(), m)))
        rospy.Subscriber("collision", Bool, self.on_collision)
        self.results = []  # every move_base result's status
        rospy.Subscriber("move_base/result", MoveBaseActionResult, lambda m: self.results.append(m.status))
        self.feedback = []  # every move_base feedback's base position
        rospy.Subscriber("move_base/feedback", MoveBaseActionFeedback,
                         lambda m: self.feedback.append(m.feedback.base_position))
        self.simple_goal = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
        self.action = actionlib.SimpleActionClient("move_base", MoveBaseAction)

    def on_collision(self, msg):
        self.collided = self.collided or msg.data

    def goal_pose(self, x, y, frame="map"):
        p = PoseStamped()
        p.header.frame_id = frame
        p.header.stamp = rospy.Time(0)
        p.pose.position.x, p.pose.position.y = x, y
        p.pose.orientation.w = 1.0
        return p

    def cancel_stops(self, goal):
        """A goal on move_base_simple/goal, canceled once the robot moves: at rest within 0.5 s of sim time."""
        start, results = len(self.odoms), len(self.results)

        def moving():
            for status in self.results[results:]:
                if status.status == GoalStatus.ABORTED:
                    raise AssertionError("the goal ended before the robot moved: state %d, '%s'" % (status.status, status.text))
            return any(speed(o) > 0.1 for _, o in self.odoms[start:])

        self.simple_goal.publish(self.goal_pose(*goal))
        wait_until(moving, "the robot to move", NAVIGATION_WAIT)
        self.action.cancel_all_goals()
        canceled = self.odoms[-1][0]  # the sim time of the cancel, by the odometry stamps the check uses
        wait_until(lambda: self.odoms[-1][0] > canceled + 1.0,
                   lambda: "1 s of odometry after the cancel at %.2f s (the last at %.2f s)" % (canceled, self.odoms[-1][0]))
        after = [(t, o) for t, o in self.odoms if t >= canceled + 0.5]
        check(all(speed(o) < 1e-3 for _, o in after),
              "at rest from 0.5 s of sim time after the cancel (max speed %.4f)" % max(speed(o) for _, o in after))

    def unknown_frame_aborts(self):
        """A goal in a frame tf does not know is ABORTED with the reason."""
        target = MoveBaseGoal()
        target.target_pose = self.goal_pose(1.0, 1.0, frame="nowhere")
        self.action.send_goal(target)
        wait_until(lambda: self.action.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE), "the goal to end")
        text = self.action.get_goal_status_text()
        check(self.action.get_state() == GoalStatus.ABORTED and "cannot transform the goal from frame 'nowhere'" in text,
              "a goal in an unknown frame is ABORTED: '%s'" % text)

    def navigate(self, goal, tolerance):
        """The goal through the action: a first one, under way with feedback, is preempted by a second (the same
        goal), which is SUCCEEDED."""
        target = MoveBaseGoal()
        target.target_pose = self.goal_pose(*goal)
        feedback, results = len(self.feedback), len(self.results)
        self.action.send_goal(target)
        wait_until(lambda: len(self.feedback) > feedback + 5, "feedback of the first goal", NAVIGATION_WAIT)
        latest = self.feedback[-1]
        p = self.odoms[-1][1].pose.pose.position
        check(latest.header.frame_id == "odom" and
              math.hypot(latest.pose.position.x - p.x, latest.pose.position.y - p.y) < 0.5,
              "feedback gives the robot's pose in odom (%.2f, %.2f)" % (latest.pose.position.x, latest.pose.position.y))
        first = self.action.gh.comm_state_machine.action_goal.goal_id.id
        self.action.send_goal(target)
        def preempted():
            return any(s.goal_id.id == first and s.status == GoalStatus.PREEMPTED for s in self.results[results:])

        wait_until(preempted, "the first goal to be PREEMPTED")
        check(preempted(), "a second goal preempts the first (PREEMPTED)")
        wait_until(lambda: self.action.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE),
                   "the navigation to end", NAVIGATION_WAIT)
        state = self.action.get_state()
        check(state == GoalStatus.SUCCEEDED,
              "the move_base action SUCCEEDED (state %d, '%s')" % (state, self.action.get_goal_status_text()))
        p = self.odoms[-1][1].pose.pose.position
        distance = math.hypot(p.x - goal[0], p.y - goal[1])
        check(distance <= tolerance + 0.05, "the robot is %.3f m from the goal (tolerance %.2f)" % (distance, tolerance))


def main(scenario_file):
    with open(scenario_file) as f:
        scenario = yaml.safe_load(f)
    goal = scenario["goal"][:2]
    tolerance = scenario.get("goal_tolerance", 0.3)
    # On the simulator's clock like the nodes (goal stamps are compared with the node's): /use_sim_time before init.
    master = rosgraph.Master("/navigation_client")

    def sim_time_set():
        try:
            return master.getParam("/use_sim_time")
        except rosgraph.MasterError:
            return False

    wait_until(sim_time_set, "/use_sim_time")
    rospy.init_node("navigation_client")
    client = Client()
    check(client.action.wait_for_server(rospy.Duration(WAIT)), "the move_base action server is up")
    wait_until(lambda: client.odoms, "odometry")
    # The navigation node's subscriptions come up with it: a goal long before its first odometry and scan is aborted.

    def subscribed():
        subscribers = dict(master.getSystemState()[1])
        return all("/frtree_navigation" in subscribers.get(t, []) for t in ("/scan", "/odom"))

    wait_until(subscribed, "frtree_navigation to subscribe to scan and odom")
    since = client.odoms[-1][0]
    wait_until(lambda: client.odoms[-1][0] > since + 1.0, "1 s of sim time")
    client.cancel_stops(goal)
    client.navigate(goal, tolerance)
    client.unknown_frame_aborts()
    check(not client.collided, "no collision message was true")


if __name__ == "__main__":
    try:
        main(sys.argv[1])
    except AssertionError as e:
        print("FAILED: %s" % e, flush=True)
        sys.exit(1)
