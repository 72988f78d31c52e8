#include "ompl_frtree/planner/NavigationSession.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include "ompl_frtree/adapter/StatePose.h"

namespace ompl_frtree
{
    namespace ob = ompl::base;

    const char *toString(NavigationStatus status)
    {
        switch (status)
        {
            case NavigationStatus::Idle:
                return "idle";
            case NavigationStatus::Navigating:
                return "navigating";
            case NavigationStatus::Succeeded:
                return "succeeded";
            case NavigationStatus::Aborted:
                return "aborted";
            case NavigationStatus::Canceled:
                return "canceled";
        }
        return "unknown";
    }

    /** \brief The planner's sensor: the latest scan fed, wherever the planner thinks the robot is (the scan has
        its own pose). */
    class NavigationSession::LatestScan : public Sensor
    {
    public:
        explicit LatestScan(NavigationSession &session) : session_(session) {}

        Scan scan(const Pose2 & /*pose*/) override
        {
            std::lock_guard<std::mutex> lock(session_.mutex_);
            return session_.scan_;
        }
        Pose2 mounting() const override
        {
            std::lock_guard<std::mutex> lock(session_.mutex_);
            return session_.mounting_;
        }
        double range() const override
        {
            std::lock_guard<std::mutex> lock(session_.mutex_);
            return session_.scan_.maxRange;
        }

    private:
        NavigationSession &session_;
    };

    namespace
    {
        void requireFiniteNonNegative(double value, const char *name)
        {
            if (!std::isfinite(value) || value < 0.0)
                throw std::invalid_argument(std::string("NavigationSession: ") + name +
                                            " must be finite and non-negative, got " + std::to_string(value));
        }
    }  // namespace

    NavigationSession::NavigationSession(const RobotDescription &robot, const NavigationSessionParams &params)
        : params_(params)
    {
        requireFiniteNonNegative(params.dataTimeout, "dataTimeout");
        if (params.dataTimeout == 0.0)
            throw std::invalid_argument("NavigationSession: dataTimeout must be positive, got 0");
        requireFiniteNonNegative(params.boundsMargin, "boundsMargin");
        requireFiniteNonNegative(params.positionGain, "positionGain");
        requireFiniteNonNegative(params.yawGain, "yawGain");
        requireFiniteNonNegative(params.commandLatency, "commandLatency");
        requireFiniteNonNegative(params.holdDistance, "holdDistance");
        requireFiniteNonNegative(params.holdTimeout, "holdTimeout");
        si_ = std::make_shared<ob::SpaceInformation>(
            makeSE2StateSpace(Box2(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1))));
        // The world is unknown: the planner checks only the start with it, and the scans say what is free.
        si_->setStateValidityChecker([](const ob::State *) { return true; });
        si_->setup();
        planner_ = std::make_shared<FRTree>(si_);
        planner_->setRobot(robot);
        planner_->setSensor(std::make_shared<LatestScan>(*this));
        planner_->setExecutionObserver([this](const TimedState &state) { return onState(state); });
    }

    NavigationSession::~NavigationSession()
    {
        stopWorker();
    }

    void NavigationSession::feedScan(double time, const Scan &scan, const Pose2 &mounting)
    {
        std::lock_guard<std::mutex> lock(mutex_);
        scan_ = scan;
        mounting_ = mounting;
        scanTime_ = std::max(scanTime_, time);
        advanceLocked(time);
    }

    void NavigationSession::feedOdometry(double time, const Pose2 &pose, const Eigen::Vector3d &velocity)
    {
        (void)velocity;  // the feedback is on the pose; the plan gives the velocity
        std::lock_guard<std::mutex> lock(mutex_);
        odomPose_ = pose;
        odomTime_ = std::max(odomTime_, time);
        advanceLocked(time);
    }

    bool NavigationSession::behindLocked() const
    {
        // Behind along the plan's motion, or behind its turn by as much at the footprint's farthest point.
        if (params_.holdDistance <= 0.0)
            return false;
        const Pose2 ref = plannedPoseLocked(odomTime_ - anchor_);
        const Eigen::Vector2d along = Eigen::Rotation2Dd(ref.yaw).toRotationMatrix() * to_.velocity.head<2>();
        const double reach = planner_->getRobot().footprint.circumscribedRadius();
        return (!along.isZero() &&
                (ref.position() - odomPose_.position()).dot(along.normalized()) > params_.holdDistance) ||
               (to_.velocity.z() != 0.0 &&
                angleDifference(ref.yaw, odomPose_.yaw) * std::copysign(reach, to_.velocity.z()) >
                    params_.holdDistance);
    }

    void NavigationSession::advanceClock(double time)
    {
        std::lock_guard<std::mutex> lock(mutex_);
        advanceLocked(time);
    }

    void NavigationSession::holdLocked(double time)
    {
        // A robot behind its plan has the time the clock moves on to catch up: the plan waits that long. Decided
        // before the clock moves, so a planner waiting for it sees the same clock whichever feed comes first.
        if (!(time > now_))
            return;
        if (!std::isfinite(now_) || !running_ || stop_ || !behindLocked())
        {
            heldSince_ = INFINITY;
            return;
        }
        anchor_ += time - now_;
        waitUntil_ += time - now_;
        heldSince_ = std::min(heldSince_, now_);
        if (time - heldSince_ > params_.holdTimeout)
        {
            std::ostringstream out;
            out << std::fixed << std::setprecision(1) << "the robot has been behind its plan for " << time - heldSince_
                << " s (holdTimeout " << params_.holdTimeout << " s)";
            abortLocked(out.str());
        }
    }

    void NavigationSession::advanceLocked(double time)
    {
        holdLocked(time);
        now_ = std::max(now_, time);
        if (awaitingData_)
            startIfReadyLocked();
        else if (status_ == NavigationStatus::Navigating)
        {
            const std::string stale = staleLocked();
            if (!stale.empty())
                abortLocked(stale);
        }
        changed_.notify_all();
    }

    std::string NavigationSession::staleLocked() const
    {
        const auto check = [this](double time, const char *what) -> std::string
        {
            if (now_ - time <= params_.dataTimeout)
                return "";
            std::ostringstream out;
            if (std::isfinite(time))
                out << "stale " << what << ": none for " << now_ - time << " s (timeout " << params_.dataTimeout
                    << " s)";
            else
                out << "no " << what << " received";
            return out.str();
        };
        const std::string odom = check(odomTime_, "odometry");
        return odom.empty() ? check(scanTime_, "scan") : odom;
    }

    void NavigationSession::abortLocked(const std::string &reason)
    {
        status_ = NavigationStatus::Aborted;
        reason_ = reason;
        stop_ = true;
        changed_.notify_all();
    }

    void NavigationSession::setGoal(const Eigen::Vector2d &goal)
    {
        if (!goal.allFinite())
            throw std::invalid_argument("NavigationSession: the goal must be finite");
        stopWorker();
        std::lock_guard<std::mutex> lock(mutex_);
        goal_ = goal;
        reason_.clear();
        plan_.clear();
        tree_.clear();
        plansSeen_ = historySeen_ = 0;
        status_ = NavigationStatus::Navigating;
        stop_ = false;
        awaitingData_ = true;
        goalTime_ = now_;
        startIfReadyLocked();
    }

    void NavigationSession::startIfReadyLocked()
    {
        // A goal waits up to dataTimeout for fresh data (a node's subscriptions may still be coming up).
        const std::string stale = staleLocked();
        if (!stale.empty())
        {
            if (!std::isfinite(goalTime_))
                goalTime_ = now_;  // the first clock after the goal
            if (std::isfinite(goalTime_) && now_ - goalTime_ > params_.dataTimeout)
            {
                awaitingData_ = false;
                abortLocked(stale);
            }
            return;
        }
        awaitingData_ = false;
        Box2 bounds(odomPose_.position());
        bounds.extend(goal_);
        const double margin = params_.boundsMargin + planner_->getGoalTolerance();
        ob::RealVectorBounds b(2);
        for (int i = 0; i < 2; ++i)
        {
            b.low[i] = bounds.min()[i] - margin;
            b.high[i] = bounds.max()[i] + margin;
        }
        si_->getStateSpace()->as<ob::SE2StateSpace>()->setBounds(b);
        auto pdef = std::make_shared<ob::ProblemDefinition>(si_);
        pdef->setStartAndGoalStates(poseScopedState(si_->getStateSpace(), odomPose_),
                                    poseScopedState(si_->getStateSpace(), Pose2(goal_, 0.0)),
                                    planner_->getGoalTolerance());
        planner_->setProblemDefinition(pdef);
        if (!planner_->isSetup())
            planner_->setup();
        anchor_ = now_;
        heldSince_ = INFINITY;
        from_ = to_ = TimedState{odomPose_, 0.0, Eigen::Vector3d::Zero()};
        driven_.assign(1, from_);
        running_ = true;
        worker_ = std::thread([this] { run(); });
    }

    void NavigationSession::cancel()
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (status_ != NavigationStatus::Navigating)
            return;
        status_ = NavigationStatus::Canceled;
        stop_ = true;
        awaitingData_ = false;
        changed_.notify_all();
    }

    void NavigationSession::stopWorker()
    {
        cancel();
        if (worker_.joinable())
            worker_.join();
    }

    void NavigationSession::run()
    {
        const ob::PlannerStatus result = planner_->solve(ob::PlannerTerminationCondition(
            [this]
            {
                std::lock_guard<std::mutex> lock(mutex_);
                return stop_;
            }));
        std::lock_guard<std::mutex> lock(mutex_);
        snapshotLocked();
        if (status_ == NavigationStatus::Navigating)
        {
            if (result == ob::PlannerStatus::EXACT_SOLUTION)
                status_ = NavigationStatus::Succeeded;
            else
                abortLocked(planner_->getStats().exhausted
                                ? "the goal is unreachable from what was seen (the tree is exhausted)"
                                : std::string("the planner stopped: ") + result.asString());
        }
        running_ = false;
        changed_.notify_all();
    }

    bool NavigationSession::onState(const TimedState &state)
    {
        std::unique_lock<std::mutex> lock(mutex_);
        snapshotLocked();
        // At rest a planner slower than its planning_latency only makes the robot wait longer: the plan's times
        // move on by the delay (moving, the feedback takes up a delay). The drive runs commandLatency ahead.
        const double ahead = now_ + params_.commandLatency;
        if (to_.velocity.isZero() && ahead > anchor_ + to_.time)
            anchor_ = ahead - to_.time;
        waitUntil_ = anchor_ + to_.time - params_.commandLatency;
        waiting_ = true;
        changed_.notify_all();
        changed_.wait(lock, [&] { return stop_ || now_ >= waitUntil_; });
        waiting_ = false;
        if (stop_)
            return false;
        from_ = to_;
        to_ = state;
        driven_.push_back(state);
        // Keep the states from the one before the odometry's time on, for the feedback's reference.
        while (driven_.size() > 2 && driven_[1].time <= odomTime_ - anchor_)
            driven_.pop_front();
        return true;
    }

    void NavigationSession::snapshotLocked()
    {
        // On the worker thread, between the planner's steps: its records are consistent here.
        const auto &plans = planner_->getExecutedPlans();
        const auto &history = planner_->getReplanHistory();
        if (plans.size() == plansSeen_ && history.size() == historySeen_)
            return;
        plansSeen_ = plans.size();
        historySeen_ = history.size();
        if (!plans.empty())
            plan_ = plans.back().trajectory.knots;
        tree_ = planner_->getTree().nodes();
    }

    Eigen::Vector3d NavigationSession::command()
    {
        std::lock_guard<std::mutex> lock(mutex_);
        advanceLocked(now_);
        if (status_ != NavigationStatus::Navigating || awaitingData_)
            return Eigen::Vector3d::Zero();
        return trackLocked();
    }

    Eigen::Vector3d NavigationSession::trackLocked() const
    {
        // The plan's command where the robot will act on it, turned into the robot's body frame, plus a feedback
        // on the deviation from the planned pose at the odometry's time.
        const Pose2 ref = plannedPoseLocked(odomTime_ - anchor_);
        const Eigen::Vector2d error = odomPose_.inverseTransform(ref.position());
        const double yawError = angleDifference(ref.yaw, odomPose_.yaw);
        const Eigen::Vector2d feedForward = Eigen::Rotation2Dd(yawError).toRotationMatrix() * to_.velocity.head<2>();
        const RobotDescription &robot = planner_->getRobot();
        Eigen::Vector3d command;
        if (robot.model == RobotModel::Unicycle)
        {
            // Kanayama's tracking law, with the heading term also at rest (turning in place).
            const double v = to_.velocity.x();
            command << v * std::cos(yawError) + params_.positionGain * error.x(), 0.0,
                to_.velocity.z() + v * params_.positionGain * error.y() + params_.yawGain * std::sin(yawError);
        }
        else
        {
            command.head<2>() = feedForward + params_.positionGain * error;
            command.z() = to_.velocity.z() + params_.yawGain * yawError;
        }
        const double speed = command.head<2>().norm();
        if (speed > robot.maxSpeed)
            command.head<2>() *= robot.maxSpeed / speed;
        command.z() = std::clamp(command.z(), -robot.maxYawRate, robot.maxYawRate);
        return command;
    }

    Pose2 NavigationSession::plannedPoseLocked(double time) const
    {
        // Between the two driven states about planner time `time` (the first or last outside them).
        std::size_t k = 1;
        while (k + 1 < driven_.size() && driven_[k].time < time)
            ++k;
        const TimedState &a = driven_[k - 1], &b = driven_[std::min(k, driven_.size() - 1)];
        const double span = b.time - a.time;
        const double t = span > 0.0 ? std::clamp((time - a.time) / span, 0.0, 1.0) : 1.0;
        return a.pose.interpolate(b.pose, t);
    }

    NavigationStatus NavigationSession::status() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return status_;
    }

    std::string NavigationSession::reason() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return reason_;
    }

    std::vector<Pose2> NavigationSession::plan() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return plan_;
    }

    std::vector<ConvexPolygon> NavigationSession::freeRegions() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        std::vector<ConvexPolygon> regions;
        for (const TreeNode &node : tree_)
            if (!node.isRoot() && node.status != NodeStatus::Pruned)
                regions.insert(regions.end(), node.sequence.regions.begin(), node.sequence.regions.end());
        return regions;
    }

    std::vector<TreeNode> NavigationSession::tree() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return tree_;
    }

    Eigen::Vector2d NavigationSession::goal() const
    {
        std::lock_guard<std::mutex> lock(mutex_);
        return goal_;
    }

    bool NavigationSession::waitForPlanner()
    {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [this] { return !running_ || (!stop_ && waiting_ && now_ < waitUntil_); });
        return running_;
    }
}  // namespace ompl_frtree
