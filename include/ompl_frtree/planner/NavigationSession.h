#ifndef OMPL_FRTREE_PLANNER_NAVIGATION_SESSION_
#define OMPL_FRTREE_PLANNER_NAVIGATION_SESSION_

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Robot.h"
#include "ompl_frtree/geometry/Scan.h"
#include "ompl_frtree/planner/FRTree.h"
#include "ompl_frtree/tree/FreeRegionTree.h"

namespace ompl_frtree
{
    /** \brief Where a NavigationSession is. */
    enum class NavigationStatus
    {
        Idle,        ///< no goal yet
        Navigating,  ///< driving to the goal
        Succeeded,   ///< the goal was reached
        Aborted,     ///< ended without reaching the goal: NavigationSession::reason() says why
        Canceled     ///< cancel() or a new goal ended it
    };

    /** \brief A short name of \e status ("idle", "navigating", "succeeded", "aborted", "canceled"). */
    const char *toString(NavigationStatus status);

    /** \brief Settings of a NavigationSession. */
    struct NavigationSessionParams
    {
        /** \brief A scan or odometry older than this (s of the fed clock) aborts the navigation: the command is zero
            at once, never a drive on old data. */
        double dataTimeout{0.5};
        /** \brief The planner's bounds (its cost-to-go grid) are the box around the start and the goal grown by this
            (m): the world is unknown, the robot stays inside them. */
        double boundsMargin{10.0};
        /** \brief Feedback gain on the position error from the plan (1/s; 0: the plan's commands alone). */
        double positionGain{1.0};
        /** \brief Feedback gain on the heading error from the plan (1/s). */
        double yawGain{1.0};
        /** \brief The robot acts on a command this long after command() gives it (s, default 0; drivers, bus,
            motor controllers): the planner's drive runs this far ahead of the clock, so each command is the plan's
            for the time it takes effect, and the feedback compares the odometry with the plan at its own time. The
            navigation ends (and the command is zero) this long before the plan's end, when the robot still has
            those commands to act on: set it to a latency the robot does not have, and the robot stops short. */
        double commandLatency{0.0};
        /** \brief The plan's clock stands still while the robot is more than this behind its plan, along the
            plan's motion (m; 0: never): a robot slower than its commands (wheel slip, a weak battery, a speed
            limit below max_speed) then drives the plan at its own pace instead of falling behind it. */
        double holdDistance{0.0};
        /** \brief A robot held behind its plan (holdDistance) for longer than this without a break aborts the
            navigation (s; it may be stuck): the command is zero. */
        double holdTimeout{10.0};
    };

    /** \brief FRTree driving a real (or simulated) robot, without middleware: feed it scans and odometry with their
        times, set a goal, and read the velocity command, the status, the plan, the free regions and the tree at any
        time from any thread. A ROS node is a thin adapter over it.

        The navigation is FRTree's own loop (solve()) on a worker thread. Its scans are the latest one fed. The
        execution observer (FRTree::setExecutionObserver) paces its simulated clock to the fed clock: each driven
        state waits until the fed time reaches it (less NavigationSessionParams::commandLatency), then its command
        is the feed-forward part of command(), with a feedback on the odometry's deviation from the planned pose.
        When the planner takes longer than its planning_latency with the robot at rest, the robot waits longer; with
        NavigationSessionParams::holdDistance the plan also waits for a robot that falls behind it. All
        poses are in one frame, the odometry's. The clock is the largest time fed (feedScan, feedOdometry,
        advanceClock). */
    class NavigationSession
    {
    public:
        /** \brief A session for \e robot (throws std::invalid_argument naming the bad parameter). */
        NavigationSession(const RobotDescription &robot, const NavigationSessionParams &params = {});
        /** \brief Cancels any navigation and waits for the worker to end. */
        ~NavigationSession();
        NavigationSession(const NavigationSession &) = delete;
        NavigationSession &operator=(const NavigationSession &) = delete;

        /** \brief The planner, to set its parameters (params()) before setGoal(); not while navigating. */
        FRTree &planner() { return *planner_; }

        /** \brief A scan taken at \e time; its Scan::pose is the sensor's pose in the odometry frame then, and
            \e mounting the sensor's pose on the robot (body frame). */
        void feedScan(double time, const Scan &scan, const Pose2 &mounting);
        /** \brief The robot's pose (odometry frame) and body velocity (vx, vy, yaw rate) at \e time. The velocity is
            not used yet: the feedback is on the pose, and each plan starts from the planner's own command. */
        void feedOdometry(double time, const Pose2 &pose, const Eigen::Vector3d &velocity);
        /** \brief Advance the clock without data (a timer): stale data is noticed even when nothing arrives. */
        void advanceClock(double time);

        /** \brief Navigate to \e goal (odometry frame) from the latest odometry pose, ending any navigation under
            way (it becomes Canceled). Without a fresh scan and odometry it waits for them (Navigating, a zero
            command) up to NavigationSessionParams::dataTimeout of the clock, then is Aborted with the reason. Throws
            std::invalid_argument for a goal that is not finite. */
        void setGoal(const Eigen::Vector2d &goal);
        /** \brief End the navigation under way: the command is zero at once, the status Canceled. */
        void cancel();

        /** \brief The body-frame velocity command (vx, vy, yaw rate) at the clock's time: zero unless navigating
            with fresh data. */
        Eigen::Vector3d command();
        /** \brief The status. */
        NavigationStatus status() const;
        /** \brief Why the last navigation was aborted (empty otherwise). */
        std::string reason() const;
        /** \brief The latest plan (the optimized trajectory's poses; empty before the first). */
        std::vector<Pose2> plan() const;
        /** \brief The free regions of the tree's nodes that were not pruned (Q_A, Q_B, Q_C of each). */
        std::vector<ConvexPolygon> freeRegions() const;
        /** \brief The tree's nodes as of the latest state driven. */
        std::vector<TreeNode> tree() const;
        /** \brief The goal of the latest setGoal(). */
        Eigen::Vector2d goal() const;

        /** \brief Wait until the planner needs the clock to advance (it waits for a state's time) or the
            navigation has ended; false in the second case. For a simulated clock in lockstep with the planner
            (tests, replays): the planner's computing then takes no fed time beyond its planning_latency. */
        bool waitForPlanner();

    private:
        class LatestScan;

        bool onState(const TimedState &state);
        void run();
        void startIfReadyLocked();
        void stopWorker();
        void advanceLocked(double time);
        void holdLocked(double time);  // the plan waits while the robot is behind it, up to holdTimeout
        bool behindLocked() const;     // the robot is more than holdDistance behind its plan
        void abortLocked(const std::string &reason);
        std::string staleLocked() const;
        void snapshotLocked();
        Eigen::Vector3d trackLocked() const;
        Pose2 plannedPoseLocked(double time) const;

        NavigationSessionParams params_;
        std::shared_ptr<FRTree> planner_;
        ompl::base::SpaceInformationPtr si_;
        std::thread worker_;

        mutable std::mutex mutex_;
        std::condition_variable changed_;
        // Fed data and the clock.
        double now_{-INFINITY};
        double odomTime_{-INFINITY}, scanTime_{-INFINITY};
        Pose2 odomPose_;
        Scan scan_;
        Pose2 mounting_;
        // The navigation.
        NavigationStatus status_{NavigationStatus::Idle};
        std::string reason_;
        Eigen::Vector2d goal_{0.0, 0.0};
        bool stop_{false};          // the worker is to end (cancel, abort)
        bool running_{false};       // the worker is in solve()
        bool awaitingData_{false};  // a goal waits for fresh data (since goalTime_) to start
        double goalTime_{-INFINITY};
        bool waiting_{false};  // the worker waits for the clock to reach waitUntil_
        double waitUntil_{0.0};
        // Planner time t is fed time anchor_ + t; the state driven last, the one being driven and its command
        // (commandLatency ahead of the clock), and the states driven since the odometry's time before that.
        double anchor_{0.0};
        double heldSince_{INFINITY};  // when the current hold began (infinite: not held)
        TimedState from_, to_;
        std::deque<TimedState> driven_;
        // What the readers see, copied on the worker thread when the planner's records grow.
        std::vector<Pose2> plan_;
        std::vector<TreeNode> tree_;
        std::size_t plansSeen_{0}, historySeen_{0};
    };
}  // namespace ompl_frtree

#endif
