#include "ompl_frtree/baselines/RecedingHorizonPlanner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "ompl_frtree/baselines/FootprintMotionValidator.h"
#include "ompl_frtree/baselines/PositionGoal.h"
#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/geometry/Validation.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_frtree
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        // Neighbouring hits closer than this fraction of the robot's minimum width are joined into a surface.
        constexpr double kSurfaceGapFraction = 0.75;
        // Spacing of the points added along a joined surface (m).
        constexpr double kSurfaceSpacing = 0.01;
        // Cell and cap of the seen points' distance field (m): the inner planner strides over proven-free space.
        constexpr double kFieldCell = 0.05;
        constexpr double kFieldCap = 0.75;

        double secondsSince(Clock::time_point start)
        {
            return std::chrono::duration<double>(Clock::now() - start).count();
        }

        void validate(const RecedingHorizonParams &p)
        {
            requirePositive(p.innerTime, "RecedingHorizonPlanner: innerTime");
            requireNonNegative(p.horizon, "RecedingHorizonPlanner: horizon");
            requireNonNegative(p.margin, "RecedingHorizonPlanner: margin");
            if (p.maxInnerTimeFactor < 1)
                throw std::invalid_argument("RecedingHorizonPlanner: maxInnerTimeFactor must be at least 1");
            if (p.maxFailures < 1)
                throw std::invalid_argument("RecedingHorizonPlanner: maxFailures must be at least 1");
            requirePositive(p.motionResolution, "RecedingHorizonPlanner: motionResolution");
            requirePositive(p.pathStep, "RecedingHorizonPlanner: pathStep");
            requirePositive(p.pathYawStep, "RecedingHorizonPlanner: pathYawStep");
            requireNonNegative(p.minProgress, "RecedingHorizonPlanner: minProgress");
            requireNonNegative(p.surfaceGap, "RecedingHorizonPlanner: surfaceGap");
            requirePositive(p.pointCellSize, "RecedingHorizonPlanner: pointCellSize");
            requirePositive(p.freeCellSize, "RecedingHorizonPlanner: freeCellSize");
            requireNonNegative(p.freeHitClearance, "RecedingHorizonPlanner: freeHitClearance");
            requirePositive(p.freeSampleSpacing, "RecedingHorizonPlanner: freeSampleSpacing");
        }

        ob::PlannerPtr makeInner(const ob::PlannerAllocator &alloc, const ob::SpaceInformationPtr &si)
        {
            if (!alloc)
                throw std::invalid_argument("RecedingHorizonPlanner: the inner planner allocator is empty");
            ob::PlannerPtr planner = alloc(si);
            if (!planner)
                throw std::invalid_argument("RecedingHorizonPlanner: the inner planner allocator returned null");
            return planner;
        }

        /** \brief Distance from the footprint's vertices at \e pose to the walls of \e bounds (negative outside). */
        double wallClearance(const Footprint &footprint, const Pose2 &pose, const Box2 &bounds)
        {
            double best = std::numeric_limits<double>::infinity();
            for (const Eigen::Vector2d &v : footprint.verticesAt(pose))
                best = std::min({best, v.x() - bounds.min().x(), bounds.max().x() - v.x(), v.y() - bounds.min().y(),
                                 bounds.max().y() - v.y()});
            return best;
        }

        // The inner planner's own copy of an SE(2) space: setting up a SpaceInformation sets up its state space,
        // which re-registers the space's projections and frees the old ones while the outer SpaceInformation's
        // parameters still point at them (a use after free when a benchmark prints the outer settings).
        ob::StateSpacePtr innerSpace(const ob::StateSpacePtr &space)
        {
            const auto *se2 = dynamic_cast<const ob::SE2StateSpace *>(space.get());
            if (se2 == nullptr)
                return space;
            auto copy = std::make_shared<ob::SE2StateSpace>();
            copy->setBounds(se2->getBounds());
            copy->setLongestValidSegmentFraction(se2->getLongestValidSegmentFraction());
            return copy;
        }
    }  // namespace

    RecedingHorizonPlanner::RecedingHorizonPlanner(const ob::SpaceInformationPtr &si, const ob::PlannerAllocator &inner)
        : ob::Planner(si, "RecedingHorizon"),
          innerSi_(std::make_shared<ob::SpaceInformation>(innerSpace(si->getStateSpace()))),
          seen_(std::make_shared<SeenObstacleMap>(params_.pointCellSize))
    {
        inner_ = makeInner(inner, innerSi_);
        setName("RecedingHorizon" + inner_->getName());
        specs_.approximateSolutions = true;
        specs_.optimizingPaths = false;
        specs_.directed = true;
        declareParams();
        params().include(inner_->params(), "inner");
        addPlannerProgressProperty("cycles INTEGER", [this] { return std::to_string(progressCycles_.load()); });
    }

    RecedingHorizonPlanner::~RecedingHorizonPlanner() = default;

    void RecedingHorizonPlanner::declareParams()
    {
        declareParam<double>("inner_time", this, &RecedingHorizonPlanner::setInnerTime,
                             &RecedingHorizonPlanner::getInnerTime, "0.05:0.05:10.0");
        declareParam<unsigned int>("inner_iterations", this, &RecedingHorizonPlanner::setInnerIterations,
                                   &RecedingHorizonPlanner::getInnerIterations, "0:100:100000");
        declareParam<double>("horizon", this, &RecedingHorizonPlanner::setHorizon, &RecedingHorizonPlanner::getHorizon,
                             "0.0:0.1:10.0");
        declareParam<double>("margin", this, &RecedingHorizonPlanner::setMargin, &RecedingHorizonPlanner::getMargin,
                             "0.0:0.01:0.5");
        declareParam<unsigned int>("max_failures", this, &RecedingHorizonPlanner::setMaxFailures,
                                   &RecedingHorizonPlanner::getMaxFailures, "1:1:100");
        declareParam<bool>("stay_in_seen_free", this, &RecedingHorizonPlanner::setStayInSeenFree,
                           &RecedingHorizonPlanner::getStayInSeenFree, "0,1");
    }

    void RecedingHorizonPlanner::setFootprint(const Footprint &footprint)
    {
        footprint_ = footprint;
        setup_ = false;
    }

    void RecedingHorizonPlanner::setParams(const RecedingHorizonParams &params)
    {
        validate(params);
        const bool cellChanged = params.pointCellSize != params_.pointCellSize;
        params_ = params;
        if (cellChanged)
            seen_ = std::make_shared<SeenObstacleMap>(params_.pointCellSize);
        setup_ = false;
    }

    void RecedingHorizonPlanner::setStayInSeenFree(bool stay)
    {
        params_.stayInSeenFree = stay;
    }

    void RecedingHorizonPlanner::setup()
    {
        ob::Planner::setup();
        const auto *space = si_->getStateSpace()->as<ob::SE2StateSpace>();
        const ob::RealVectorBounds &b = space->getBounds();
        bounds_ = Box2(Eigen::Vector2d(b.low[0], b.low[1]), Eigen::Vector2d(b.high[0], b.high[1]));
        seen_->enableDistanceField(bounds_, kFieldCell, kFieldCap);
        innerChecker_ =
            std::make_shared<SeenObstacleValidityChecker>(innerSi_, seen_, footprint_, bounds_, params_.margin);
        if (innerSi_->getStateSpace() != si_->getStateSpace())
            innerSi_->getStateSpace()->as<ob::SE2StateSpace>()->setBounds(b);
        innerSi_->setStateValidityChecker(innerChecker_);
        innerSi_->setMotionValidator(
            std::make_shared<FootprintMotionValidator>(innerSi_, footprint_, params_.motionResolution));
        innerSi_->setup();
        free_ = std::make_unique<SeenFreeSpace>(bounds_, params_.freeCellSize);
        freeSamples_ = SeenFreeSpace::footprintSamples(footprint_, params_.freeSampleSpacing);
        innerPdef_ = std::make_shared<ob::ProblemDefinition>(innerSi_);
        innerPdef_->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(innerSi_));
        inner_->setProblemDefinition(innerPdef_);
    }

    void RecedingHorizonPlanner::clear()
    {
        ob::Planner::clear();
        inner_->clear();
        seen_->clear();
        if (free_)
            free_->clear();
        executed_.clear();
        cycleStarts_.clear();
        driven_.reset();
        stats_ = RecedingHorizonStats();
        progressCycles_ = 0;
    }

    bool RecedingHorizonPlanner::prepareInner()
    {
        const ob::GoalPtr &goal = pdef_->getGoal();
        ob::GoalPtr innerGoal;
        if (const auto *pg = dynamic_cast<const PositionGoal *>(goal.get()))
            innerGoal = std::make_shared<PositionGoal>(innerSi_, pg->position(), pg->getThreshold());
        else if (auto *gs = dynamic_cast<ob::GoalSampleableRegion *>(goal.get()))
        {
            auto copy = std::make_shared<ob::GoalState>(innerSi_);
            ob::State *sample = si_->allocState();
            gs->sampleGoal(sample);
            poseToState(stateToPose(sample), sample);  // the inner planner measures SO(2) distances to it
            copy->setState(sample);
            si_->freeState(sample);
            copy->setThreshold(gs->getThreshold());
            innerGoal = copy;
        }
        else
            return false;
        innerPdef_->setGoal(innerGoal);
        inner_->setProblemDefinition(innerPdef_);
        if (!inner_->isSetup())
            inner_->setup();
        return true;
    }

    bool RecedingHorizonPlanner::goalSatisfied(const Pose2 &pose, double *distance) const
    {
        ob::State *state = si_->allocState();
        poseToState(pose, state);
        double d = 0.0;
        const bool satisfied = pdef_->getGoal()->isSatisfied(state, &d);
        si_->freeState(state);
        if (distance != nullptr)
            *distance = d;
        return satisfied;
    }

    double RecedingHorizonPlanner::clearanceAt(const Pose2 &pose) const
    {
        return std::min(seen_->footprintClearance(footprint_, pose, params_.margin),
                        wallClearance(footprint_, pose, bounds_));
    }

    double RecedingHorizonPlanner::marginAt(const Pose2 &pose) const
    {
        const double clearance = clearanceAt(pose);
        // Keep the start valid for the inner planner when a later scan shows a point nearer than the margin.
        return clearance >= params_.margin ? params_.margin : std::max(0.0, 0.5 * clearance);
    }

    void RecedingHorizonPlanner::scanAt(const Pose2 &pose)
    {
        const auto start = Clock::now();
        const Scan scan = sensor_->scan(pose);
        const double gap =
            params_.surfaceGap > 0.0 ? params_.surfaceGap : kSurfaceGapFraction * footprint_.minimumWidth();
        seen_->addPoints(SeenObstacleMap::surfacePoints(scan, gap, kSurfaceSpacing));
        free_->addScan(scan, params_.freeHitClearance);
        stats_.scanSeconds += secondsSince(start);
    }

    std::vector<Pose2> RecedingHorizonPlanner::planFrom(const Pose2 &pose, double factor,
                                                        const ob::PlannerTerminationCondition &ptc)
    {
        innerChecker_->setMargin(marginAt(pose));
        inner_->clear();
        innerPdef_->clearStartStates();
        innerPdef_->clearSolutionPaths();
        ob::State *start = innerSi_->allocState();
        poseToState(pose, start);
        innerPdef_->addStartState(start);
        innerSi_->freeState(start);

        const auto t0 = Clock::now();
        ob::PlannerTerminationCondition budget = ob::timedPlannerTerminationCondition(params_.innerTime * factor);
        if (params_.innerIterations > 0)
        {
            // Counted evaluations of the condition, not a clock: the same query gets the same budget under load.
            auto left = std::make_shared<double>(params_.innerIterations * factor);
            budget = ob::PlannerTerminationCondition([left] { return (*left -= 1.0) < 0.0; });
        }
        const ob::PlannerStatus status = inner_->solve(ob::plannerOrTerminationCondition(ptc, budget));
        stats_.innerSeconds += secondsSince(t0);
        ++stats_.replans;
        if (status != ob::PlannerStatus::EXACT_SOLUTION || !innerPdef_->hasExactSolution())
            return {};
        const auto path = std::static_pointer_cast<og::PathGeometric>(innerPdef_->getSolutionPath());
        return pathPoses(*path);
    }

    double RecedingHorizonPlanner::drive(const std::vector<Pose2> &plan)
    {
        const double horizon = params_.horizon > 0.0 ? params_.horizon : 0.5 * sensor_->range();
        std::vector<Pose2> waypoints = plan;
        waypoints.front() = executed_.back();  // the inner start is this pose; keep it bit-identical
        const std::vector<Pose2> dense = densify(waypoints, params_.pathStep, params_.pathYawStep);
        double driven = 0.0;
        double clearance = clearanceAt(executed_.back());
        for (std::size_t i = 1; i < dense.size(); ++i)
        {
            const Pose2 &next = dense[i];
            // Never closer than the margin to what was seen; inside it (a later scan showed a point nearer), only
            // moves that do not get closer still.
            const double c = clearanceAt(next);
            if (!innerChecker_->isValidPose(next) || (c < params_.margin && c < clearance))
            {
                OMPL_DEBUG("%s: stopped %.2f m along: a seen obstacle ahead", getName().c_str(), driven);
                break;
            }
            clearance = c;
            if (params_.stayInSeenFree && !free_->containsAll(freeSamples_, next))
            {
                OMPL_DEBUG("%s: stopped %.2f m along: unseen space ahead", getName().c_str(), driven);
                break;  // rescan first
            }
            driven += (next.position() - executed_.back().position()).norm();
            executed_.push_back(next);
            if (goalSatisfied(next) || driven >= horizon)
                break;
        }
        return driven;
    }

    double RecedingHorizonPlanner::escape()
    {
        const SeenObstacleMap::Nearest nearest =
            seen_->nearestToFootprint(footprint_, executed_.back(), params_.margin);
        if (!nearest.point)
            return 0.0;
        // Straight away from the nearest seen point, heading kept, while that gains clearance.
        const Eigen::Vector2d away = executed_.back().position() - *nearest.point;
        if (away.norm() < 1e-9)
            return 0.0;
        const Eigen::Vector2d step = params_.pathStep * away.normalized();
        double clearance = clearanceAt(executed_.back()), moved = 0.0;
        while (clearance < params_.margin && moved < 2.0 * params_.margin)
        {
            const Pose2 next(executed_.back().position() + step, executed_.back().yaw);
            const double c = clearanceAt(next);
            if (c <= clearance || (params_.stayInSeenFree && !free_->containsAll(freeSamples_, next)))
                break;
            executed_.push_back(next);
            clearance = c;
            moved += step.norm();
        }
        OMPL_DEBUG("%s: escaped %.3f m from a seen point %.3f m away", getName().c_str(), moved, nearest.clearance);
        return moved;
    }

    ob::PlannerStatus RecedingHorizonPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        if (!sensor_)
        {
            OMPL_ERROR("%s: no sensor set", getName().c_str());
            return ob::PlannerStatus::ABORT;
        }
        wrapProblemYaws(*pdef_);  // a start facing +pi (or 7 rad) is valid, not outside OMPL's SO(2) bounds
        const ob::State *start = pis_.nextStart();
        if (start == nullptr)
            return ob::PlannerStatus::INVALID_START;
        if (!prepareInner())
        {
            OMPL_ERROR("%s: the goal must be a GoalSampleableRegion", getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        executed_.assign(1, stateToPose(start));
        cycleStarts_.clear();
        stats_ = RecedingHorizonStats();
        unsigned int failures = 0;
        while (!ptc && !goalSatisfied(executed_.back()) && failures < params_.maxFailures)
        {
            cycleStarts_.push_back(executed_.size() - 1);
            progressCycles_ = ++stats_.cycles;
            scanAt(executed_.back());
            if (clearanceAt(executed_.back()) < params_.margin)
                escape();  // a scan showed a point inside the margin: back off before planning
            // After a failed cycle the inner planner gets twice the budget (up to maxInnerTimeFactor times).
            const double factor = std::min(std::pow(2.0, failures), static_cast<double>(params_.maxInnerTimeFactor));
            const std::vector<Pose2> plan = planFrom(executed_.back(), factor, ptc);
            const double driven = plan.size() >= 2 ? drive(plan) : 0.0;
            OMPL_DEBUG("%s: cycle %d at (%.2f, %.2f, %.2f): %s, drove %.2f m, margin %.3f", getName().c_str(),
                       stats_.cycles, executed_[cycleStarts_.back()].x, executed_[cycleStarts_.back()].y,
                       executed_[cycleStarts_.back()].yaw, plan.empty() ? "no inner solution" : "planned", driven,
                       innerChecker_->getMargin());
            failures = driven >= params_.minProgress ? 0 : failures + 1;
            stats_.failures += driven >= params_.minProgress ? 0 : 1;
        }
        stats_.seenPoints = seen_->size();

        double distance = 0.0;
        stats_.reached = goalSatisfied(executed_.back(), &distance);
        driven_ = std::make_shared<og::PathGeometric>(si_);
        appendPoses(executed_, *driven_);
        pdef_->addSolutionPath(driven_, !stats_.reached, stats_.reached ? 0.0 : distance, getName());
        OMPL_INFORM("%s: %s after %d cycles (%d replans, %d failures), %zu seen points", getName().c_str(),
                    stats_.reached ? "reached the goal" : "stopped", stats_.cycles, stats_.replans, stats_.failures,
                    stats_.seenPoints);
        return stats_.reached ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::APPROXIMATE_SOLUTION;
    }

    void RecedingHorizonPlanner::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        // The graph is the driven trajectory sampled at the cycle starts (where the robot rescanned); the states
        // belong to the driven path, which this planner keeps alive.
        for (std::size_t i = 0; driven_ && i < cycleStarts_.size(); ++i)
        {
            data.addVertex(ob::PlannerDataVertex(driven_->getState(cycleStarts_[i])));
            if (i > 0)
                data.addEdge(i - 1, i);
        }
        data.properties["cycles INTEGER"] = std::to_string(stats_.cycles);
        data.properties["replans INTEGER"] = std::to_string(stats_.replans);
        data.properties["replan failures INTEGER"] = std::to_string(stats_.failures);
        data.properties["scan time REAL"] = std::to_string(stats_.scanSeconds);
        data.properties["inner planning time REAL"] = std::to_string(stats_.innerSeconds);
        data.properties["seen points INTEGER"] = std::to_string(stats_.seenPoints);
    }
}  // namespace ompl_frtree
