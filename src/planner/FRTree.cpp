#include "ompl_frtree/planner/FRTree.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "FRTreeImpl.h"
#include "ompl_frtree/adapter/StatePose.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace ompl_frtree
{
    double median(std::vector<double> values)
    {
        if (values.empty())
            return 0.0;
        const std::size_t mid = values.size() / 2;
        std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid), values.end());
        double m = values[mid];
        if (values.size() % 2 == 0)
            m = 0.5 * (m + *std::max_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(mid)));
        return m;
    }

    namespace
    {
        /** \brief A numeric parameter's range: what declareParam declares ("low:step:high") is exactly what its
            setter accepts (low and high included). The ends of every range are navigated by a test. */
        struct ParamRange
        {
            const char *name;
            double low, step, high;
        };

        // TreeParams::boundarySpacing per DecompositionParams::margin (their defaults 0.03 / 0.02): below 2, with
        // room for the rounding of the filled-in points.
        constexpr double kBoundarySpacingPerMargin = 1.5;

        // The clearances' defaults (DecompositionParams' own margin is 0.02, OptimizerParams' 0.005, TreeParams'
        // share 0): 0.8 cm in all from what was seen, below the 1 cm the dense forests' yardstick passes, and the
        // scans' hits pulled in by half the gap between beams at their range, so a corner a far scan missed between
        // two beams stays out of the regions (docs/benchmarks.md, "The low clearance as the default").
        constexpr double kDefaultRegionMargin = 0.005;
        constexpr double kDefaultSafetyMargin = 0.003;
        constexpr double kDefaultBeamGapClearance = 0.5;

        constexpr ParamRange kParamRanges[] = {
            {"sensor_range", 0.5, 0.5, 100.0},      {"theta0", 0.1, 0.1, 3.14},
            {"direction_bias", 0.0, 0.01, 0.5},     {"min_direction_angle", 0.0, 0.05, 1.5},
            {"backward_angle", 0.1, 0.1, 3.14},     {"max_speed", 0.1, 0.1, 5.0},
            {"max_yaw_rate", 0.1, 0.1, 6.0},        {"knots", 5, 1, 60},
            {"goal_tolerance", 0.01, 0.01, 10.0},   {"safety_margin", 0.0, 0.001, 0.2},
            {"sampled_directions", 0, 1, 360},      {"branch_switch_cost", 0.0, 0.1, 10.0},
            {"cost_to_go_weight", 1.0, 0.1, 10.0},  {"max_replans", 1, 1, 5000},
            {"max_acceleration", 0.0, 0.05, 20.0},  {"max_yaw_acceleration", 0.0, 0.05, 30.0},
            {"planning_latency", 0.0, 0.01, 2.0},   {"region_margin", 0.005, 0.001, 0.1},
            {"start_clearance", 0.0, 0.005, 0.1},   {"tight_way_cost", 0.0, 0.5, 10.0},
            {"beam_gap_clearance", 0.0, 0.05, 2.0}, {"cost_to_go_resolution", 0.02, 0.01, 1.0},
            {"sequence_length", 1.0, 0.1, 5.0},     {"guide_pinch_cost", 0.0, 0.5, 20.0},
            {"recheck_distance", 0.02, 0.01, 2.0},  {"reopen_gain", 0.0, 0.5, 50.0}};

        const ParamRange &paramRange(const std::string &name)
        {
            for (const ParamRange &range : kParamRanges)
                if (name == range.name)
                    return range;
            throw ompl::Exception("FRTree", "no declared range for parameter " + name);
        }

        std::string formatNumber(double value)
        {
            std::ostringstream out;
            out << std::setprecision(15) << value;
            return out.str();
        }

        /** \brief The range string of \e name for declareParam. */
        std::string declaredRange(const std::string &name)
        {
            const ParamRange &r = paramRange(name);
            return formatNumber(r.low) + ":" + formatNumber(r.step) + ":" + formatNumber(r.high);
        }

        /** \brief Throws ompl::Exception naming the parameter unless \e value is in its declared range. */
        void requireInRange(double value, const std::string &name)
        {
            const ParamRange &r = paramRange(name);
            if (!(value >= r.low && value <= r.high))
                throw ompl::Exception("FRTree", "parameter " + name + " must be in [" + formatNumber(r.low) + ", " +
                                                    formatNumber(r.high) + "] (got " + formatNumber(value) + ")");
        }
    }  // namespace

    FRTree::FRTree(const ob::SpaceInformationPtr &si) : ob::Planner(si, "FRTree"), impl_(std::make_unique<Impl>())
    {
        specs_.approximateSolutions = true;
        specs_.directed = true;
        specs_.canReportIntermediateSolutions = false;

        declareParam<double>("sensor_range", this, &FRTree::setSensorRange, &FRTree::getSensorRange,
                             declaredRange("sensor_range"));
        declareParam<double>("theta0", this, &FRTree::setTheta0, &FRTree::getTheta0, declaredRange("theta0"));
        declareParam<double>("direction_bias", this, &FRTree::setDirectionBias, &FRTree::getDirectionBias,
                             declaredRange("direction_bias"));
        declareParam<double>("min_direction_angle", this, &FRTree::setMinDirectionAngle, &FRTree::getMinDirectionAngle,
                             declaredRange("min_direction_angle"));
        declareParam<double>("backward_angle", this, &FRTree::setBackwardAngle, &FRTree::getBackwardAngle,
                             declaredRange("backward_angle"));
        declareParam<double>("max_speed", this, &FRTree::setMaxSpeed, &FRTree::getMaxSpeed, declaredRange("max_speed"));
        declareParam<double>("max_yaw_rate", this, &FRTree::setMaxYawRate, &FRTree::getMaxYawRate,
                             declaredRange("max_yaw_rate"));
        declareParam<double>("max_acceleration", this, &FRTree::setMaxAcceleration, &FRTree::getMaxAcceleration,
                             declaredRange("max_acceleration"));
        declareParam<double>("max_yaw_acceleration", this, &FRTree::setMaxYawAcceleration,
                             &FRTree::getMaxYawAcceleration, declaredRange("max_yaw_acceleration"));
        declareParam<double>("planning_latency", this, &FRTree::setPlanningLatency, &FRTree::getPlanningLatency,
                             declaredRange("planning_latency"));
        declareParam<double>("recheck_distance", this, &FRTree::setRecheckDistance, &FRTree::getRecheckDistance,
                             declaredRange("recheck_distance"));
        declareParam<double>("start_clearance", this, &FRTree::setStartClearance, &FRTree::getStartClearance,
                             declaredRange("start_clearance"));
        declareParam<bool>("drive_on", this, &FRTree::setDriveOn, &FRTree::getDriveOn, "0,1");
        declareParam<unsigned int>("knots", this, &FRTree::setKnots, &FRTree::getKnots, declaredRange("knots"));
        declareParam<double>("goal_tolerance", this, &FRTree::setGoalTolerance, &FRTree::getGoalTolerance,
                             declaredRange("goal_tolerance"));
        declareParam<double>("safety_margin", this, &FRTree::setSafetyMargin, &FRTree::getSafetyMargin,
                             declaredRange("safety_margin"));
        declareParam<double>("region_margin", this, &FRTree::setRegionMargin, &FRTree::getRegionMargin,
                             declaredRange("region_margin"));
        declareParam<double>("beam_gap_clearance", this, &FRTree::setBeamGapClearance, &FRTree::getBeamGapClearance,
                             declaredRange("beam_gap_clearance"));
        declareParam<bool>("pivoting_reference", this, &FRTree::setPivotingReference, &FRTree::getPivotingReference,
                           "0,1");
        declareParam<bool>("hand_over_repair", this, &FRTree::setHandOverRepair, &FRTree::getHandOverRepair, "0,1");
        declareParam<bool>("direction_aware_regions", this, &FRTree::setDirectionAwareRegions,
                           &FRTree::getDirectionAwareRegions, "0,1");
        declareParam<bool>("hand_overs_along_edges", this, &FRTree::setHandOversAlongEdges,
                           &FRTree::getHandOversAlongEdges, "0,1");
        declareParam<bool>("bridge_along_the_way", this, &FRTree::setBridgeAlongTheWay, &FRTree::getBridgeAlongTheWay,
                           "0,1");
        declareParam<bool>("guide_direction", this, &FRTree::setGuideDirection, &FRTree::getGuideDirection, "0,1");
        declareParam<unsigned int>("sampled_directions", this, &FRTree::setSampledDirections,
                                   &FRTree::getSampledDirections, declaredRange("sampled_directions"));
        declareParam<std::string>("goal_selection", this, &FRTree::setGoalSelection, &FRTree::getGoalSelection,
                                  "global,hybrid,paper");
        declareParam<double>("branch_switch_cost", this, &FRTree::setBranchSwitchCost, &FRTree::getBranchSwitchCost,
                             declaredRange("branch_switch_cost"));
        declareParam<double>("cost_to_go_weight", this, &FRTree::setCostToGoWeight, &FRTree::getCostToGoWeight,
                             declaredRange("cost_to_go_weight"));
        declareParam<double>("sequence_length", this, &FRTree::setSequenceLength, &FRTree::getSequenceLength,
                             declaredRange("sequence_length"));
        declareParam<double>("tight_way_cost", this, &FRTree::setTightWayCost, &FRTree::getTightWayCost,
                             declaredRange("tight_way_cost"));
        declareParam<double>("guide_pinch_cost", this, &FRTree::setGuidePinchCost, &FRTree::getGuidePinchCost,
                             declaredRange("guide_pinch_cost"));
        declareParam<bool>("close_narrow_gaps", this, &FRTree::setCloseNarrowGaps, &FRTree::getCloseNarrowGaps, "0,1");
        declareParam<double>("reopen_gain", this, &FRTree::setReopenGain, &FRTree::getReopenGain,
                             declaredRange("reopen_gain"));
        declareParam<double>("cost_to_go_resolution", this, &FRTree::setCostToGoResolution,
                             &FRTree::getCostToGoResolution, declaredRange("cost_to_go_resolution"));
        declareParam<unsigned int>("max_replans", this, &FRTree::setMaxReplans, &FRTree::getMaxReplans,
                                   declaredRange("max_replans"));

        setRegionMargin(kDefaultRegionMargin);
        setSafetyMargin(kDefaultSafetyMargin);
        setBeamGapClearance(kDefaultBeamGapClearance);

        addPlannerProgressProperty("replans INTEGER", [this] { return std::to_string(progressReplans_.load()); });
        addPlannerProgressProperty("tree nodes INTEGER", [this] { return std::to_string(progressNodes_.load()); });
    }

    FRTree::~FRTree()
    {
        freeDataStates();
    }

    void FRTree::setExecutionObserver(ExecutionObserver observer)
    {
        impl_->observer = std::move(observer);
    }

    // ---------------------------------------------------------------------------------------------- parameters

    void FRTree::setRobot(const RobotDescription &robot)
    {
        impl_->robot = robot;
    }
    const RobotDescription &FRTree::getRobot() const
    {
        return impl_->robot;
    }

    namespace
    {
        const std::pair<const char *, GoalSelectionMode> kGoalSelectionModes[] = {{"global", GoalSelectionMode::Global},
                                                                                  {"hybrid", GoalSelectionMode::Hybrid},
                                                                                  {"paper", GoalSelectionMode::Paper}};
    }  // namespace

    void FRTree::setSensorRange(double range)
    {
        requireInRange(range, "sensor_range");
        impl_->sensorRange = range;
    }
    double FRTree::getSensorRange() const
    {
        return impl_->sensorRange;
    }
    void FRTree::setTheta0(double theta0)
    {
        requireInRange(theta0, "theta0");
        impl_->directionParams.theta0 = theta0;
    }
    double FRTree::getTheta0() const
    {
        return impl_->directionParams.theta0;
    }
    void FRTree::setDirectionBias(double alpha)
    {
        requireInRange(alpha, "direction_bias");
        impl_->directionParams.bias = alpha;
    }
    double FRTree::getDirectionBias() const
    {
        return impl_->directionParams.bias;
    }
    void FRTree::setMinDirectionAngle(double angle)
    {
        requireInRange(angle, "min_direction_angle");
        impl_->directionParams.minAngle = angle;
    }
    double FRTree::getMinDirectionAngle() const
    {
        return impl_->directionParams.minAngle;
    }
    void FRTree::setBackwardAngle(double angle)
    {
        requireInRange(angle, "backward_angle");
        impl_->treeParams.backwardAngle = angle;
    }
    double FRTree::getBackwardAngle() const
    {
        return impl_->treeParams.backwardAngle;
    }
    void FRTree::setMaxSpeed(double speed)
    {
        requireInRange(speed, "max_speed");
        impl_->robot.maxSpeed = speed;
    }
    double FRTree::getMaxSpeed() const
    {
        return impl_->robot.maxSpeed;
    }
    void FRTree::setMaxYawRate(double rate)
    {
        requireInRange(rate, "max_yaw_rate");
        impl_->robot.maxYawRate = rate;
    }
    double FRTree::getMaxYawRate() const
    {
        return impl_->robot.maxYawRate;
    }
    void FRTree::setMaxAcceleration(double acceleration)
    {
        requireInRange(acceleration, "max_acceleration");
        impl_->robot.maxAcceleration = acceleration;
    }
    double FRTree::getMaxAcceleration() const
    {
        return impl_->robot.maxAcceleration;
    }
    void FRTree::setMaxYawAcceleration(double acceleration)
    {
        requireInRange(acceleration, "max_yaw_acceleration");
        impl_->robot.maxYawAcceleration = acceleration;
    }
    double FRTree::getMaxYawAcceleration() const
    {
        return impl_->robot.maxYawAcceleration;
    }
    void FRTree::setPlanningLatency(double latency)
    {
        requireInRange(latency, "planning_latency");
        impl_->planningLatency = latency;
    }
    double FRTree::getPlanningLatency() const
    {
        return impl_->planningLatency;
    }
    void FRTree::setStartClearance(double clearance)
    {
        requireInRange(clearance, "start_clearance");
        impl_->ownPlaceClearance = clearance;
    }
    double FRTree::getStartClearance() const
    {
        return impl_->ownPlaceClearance;
    }
    void FRTree::setDriveOn(bool driveOn)
    {
        impl_->driveOn = driveOn;
    }
    bool FRTree::getDriveOn() const
    {
        return impl_->driveOn;
    }
    void FRTree::setKnots(unsigned int knots)
    {
        requireInRange(knots, "knots");
        impl_->optimizerParams.maxSteps = static_cast<int>(knots);
        impl_->optimizerParams.minSteps = std::min(impl_->optimizerParams.minSteps, static_cast<int>(knots));
    }
    unsigned int FRTree::getKnots() const
    {
        return static_cast<unsigned int>(impl_->optimizerParams.maxSteps);
    }
    void FRTree::setGoalTolerance(double tolerance)
    {
        requireInRange(tolerance, "goal_tolerance");
        impl_->goalTolerance = tolerance;
    }
    double FRTree::getGoalTolerance() const
    {
        return impl_->goalTolerance;
    }
    void FRTree::setSafetyMargin(double margin)
    {
        requireInRange(margin, "safety_margin");
        impl_->optimizerParams.margin = margin;
    }
    double FRTree::getSafetyMargin() const
    {
        return impl_->optimizerParams.margin;
    }
    void FRTree::setRegionMargin(double margin)
    {
        requireInRange(margin, "region_margin");
        impl_->sequenceParams.decomposition.margin = margin;
        // Boundary points closer than twice the margin: no region keeping the margin from each can pass between
        // two of them, so every region stays inside what the scans saw free (visibleBoundaryPoints).
        impl_->treeParams.boundarySpacing = kBoundarySpacingPerMargin * margin;
    }
    double FRTree::getRegionMargin() const
    {
        return impl_->sequenceParams.decomposition.margin;
    }
    void FRTree::setBeamGapClearance(double share)
    {
        requireInRange(share, "beam_gap_clearance");
        impl_->treeParams.beamGapShare = share;
    }
    double FRTree::getBeamGapClearance() const
    {
        return impl_->treeParams.beamGapShare;
    }
    void FRTree::setPivotingReference(bool pivot)
    {
        impl_->optimizerParams.pivotRetry = pivot;
    }
    bool FRTree::getPivotingReference() const
    {
        return impl_->optimizerParams.pivotRetry;
    }
    void FRTree::setHandOverRepair(bool repair)
    {
        impl_->handOverRepair = repair;
    }
    bool FRTree::getHandOverRepair() const
    {
        return impl_->handOverRepair;
    }
    void FRTree::setDirectionAwareRegions(bool aware)
    {
        impl_->directionAwareRegions = aware;
    }
    bool FRTree::getDirectionAwareRegions() const
    {
        return impl_->directionAwareRegions;
    }
    void FRTree::setHandOversAlongEdges(bool alongEdges)
    {
        impl_->corridorParams.placementAlongEdges = alongEdges;
    }
    bool FRTree::getHandOversAlongEdges() const
    {
        return impl_->corridorParams.placementAlongEdges;
    }
    void FRTree::setBridgeAlongTheWay(bool alongTheWay)
    {
        impl_->corridorParams.bridgeAlongTheWay = alongTheWay;
    }
    bool FRTree::getBridgeAlongTheWay() const
    {
        return impl_->corridorParams.bridgeAlongTheWay;
    }
    void FRTree::setGuideDirection(bool guide)
    {
        impl_->guideDirection = guide;
    }
    bool FRTree::getGuideDirection() const
    {
        return impl_->guideDirection;
    }
    void FRTree::setSampledDirections(unsigned int count)
    {
        requireInRange(count, "sampled_directions");
        impl_->directionParams.sampledDirections = count;
    }
    unsigned int FRTree::getSampledDirections() const
    {
        return impl_->directionParams.sampledDirections;
    }
    void FRTree::setGoalSelection(const std::string &mode)
    {
        for (const auto &[name, value] : kGoalSelectionModes)
            if (mode == name)
            {
                impl_->goalSelection = value;
                return;
            }
        throw ompl::Exception("FRTree",
                              "parameter goal_selection must be 'global', 'hybrid' or 'paper', got '" + mode + "'");
    }
    std::string FRTree::getGoalSelection() const
    {
        for (const auto &[name, value] : kGoalSelectionModes)
            if (impl_->goalSelection == value)
                return name;
        return "global";
    }
    GoalSelectionMode FRTree::getGoalSelectionMode() const
    {
        return impl_->goalSelection;
    }
    void FRTree::setBranchSwitchCost(double cost)
    {
        requireInRange(cost, "branch_switch_cost");
        impl_->branchSwitchCost = cost;
    }
    double FRTree::getBranchSwitchCost() const
    {
        return impl_->branchSwitchCost;
    }
    void FRTree::setCostToGoWeight(double weight)
    {
        requireInRange(weight, "cost_to_go_weight");
        impl_->costToGoWeight = weight;
    }
    double FRTree::getCostToGoWeight() const
    {
        return impl_->costToGoWeight;
    }
    void FRTree::setSequenceLength(double length)
    {
        requireInRange(length, "sequence_length");
        impl_->sequenceParams.maxLength = length;
    }
    double FRTree::getSequenceLength() const
    {
        return impl_->sequenceParams.maxLength;
    }
    void FRTree::setTightWayCost(double cost)
    {
        requireInRange(cost, "tight_way_cost");
        impl_->costToGoTightCost = cost;
    }
    double FRTree::getTightWayCost() const
    {
        return impl_->costToGoTightCost;
    }
    void FRTree::setRecheckDistance(double distance)
    {
        requireInRange(distance, "recheck_distance");
        impl_->recheckDistance = distance;
    }
    double FRTree::getRecheckDistance() const
    {
        return impl_->recheckDistance;
    }
    void FRTree::setGuidePinchCost(double cost)
    {
        requireInRange(cost, "guide_pinch_cost");
        impl_->guidePinchCost = cost;
    }
    double FRTree::getGuidePinchCost() const
    {
        return impl_->guidePinchCost;
    }
    void FRTree::setCloseNarrowGaps(bool close)
    {
        impl_->closeNarrowGaps = close;
    }
    bool FRTree::getCloseNarrowGaps() const
    {
        return impl_->closeNarrowGaps;
    }
    void FRTree::setReopenGain(double gain)
    {
        requireInRange(gain, "reopen_gain");
        impl_->reopenGain = gain;
    }
    double FRTree::getReopenGain() const
    {
        return impl_->reopenGain;
    }
    void FRTree::setCostToGoResolution(double resolution)
    {
        requireInRange(resolution, "cost_to_go_resolution");
        impl_->costToGoResolution = resolution;
    }
    double FRTree::getCostToGoResolution() const
    {
        return impl_->costToGoResolution;
    }
    void FRTree::setMaxReplans(unsigned int replans)
    {
        requireInRange(replans, "max_replans");
        impl_->maxReplans = replans;
    }
    unsigned int FRTree::getMaxReplans() const
    {
        return impl_->maxReplans;
    }

    const std::vector<Pose2> &FRTree::getExecutedPath() const
    {
        return impl_->path;
    }
    const FreeRegionTree &FRTree::getTree() const
    {
        if (!impl_->tree)
            throw ompl::Exception("FRTree", "no tree: solve() has not run");
        return *impl_->tree;
    }
    const std::vector<TimedState> &FRTree::getTimedPath() const
    {
        return impl_->timedPath;
    }
    const std::vector<ExecutedPlan> &FRTree::getExecutedPlans() const
    {
        return impl_->plans;
    }
    const std::vector<ReplanRecord> &FRTree::getReplanHistory() const
    {
        return impl_->history;
    }
    const NavigationStats &FRTree::getStats() const
    {
        return impl_->stats;
    }

    void FRTree::clear()
    {
        Planner::clear();
        freeDataStates();
        impl_->tree.reset();
        impl_->path.clear();
        impl_->timedPath.clear();
        impl_->plans.clear();
        impl_->motion.reset();
        impl_->planReady = false;
        impl_->history.clear();
        impl_->anchors.clear();
        impl_->passages.clear();
        impl_->handOverFailedAt.clear();
        impl_->looks.clear();
        impl_->recentScans.clear();
        impl_->seenArea.reset();
        impl_->graph.reset();
        impl_->field.reset();
        impl_->passageEnd.clear();
        impl_->driveFailures.clear();
        impl_->stats = NavigationStats();
        impl_->velocity.setZero();
        progressReplans_ = 0;
        progressNodes_ = 0;
    }

    void FRTree::setup()
    {
        Planner::setup();
        if (!std::dynamic_pointer_cast<ob::SE2StateSpace>(si_->getStateSpace()))
        {
            OMPL_ERROR("%s: the state space must be an ompl::base::SE2StateSpace", getName().c_str());
            setup_ = false;
        }
    }

    ob::PlannerStatus FRTree::solve(const ob::PlannerTerminationCondition &ptc)
    {
        if (!std::dynamic_pointer_cast<ob::SE2StateSpace>(si_->getStateSpace()))
        {
            OMPL_ERROR("%s: the state space must be an ompl::base::SE2StateSpace", getName().c_str());
            return ob::PlannerStatus::ABORT;
        }
        if (!sensor_)
        {
            OMPL_ERROR("%s: no sensor: call setSensor() before solve()", getName().c_str());
            return ob::PlannerStatus::ABORT;
        }
        try
        {
            checkValidity();
        }
        catch (const ompl::Exception &e)
        {
            OMPL_ERROR("%s: %s", getName().c_str(), e.what());
            return ob::PlannerStatus::INVALID_START;
        }
        wrapProblemYaws(*pdef_);  // a start facing +pi (or 7 rad) is valid, not outside OMPL's SO(2) bounds
        const ob::State *startState = pis_.nextStart();
        if (!startState)
        {
            OMPL_ERROR("%s: no valid start state", getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        auto goalRegion = std::dynamic_pointer_cast<ob::GoalSampleableRegion>(pdef_->getGoal());
        if (!goalRegion || !goalRegion->canSample())
        {
            OMPL_ERROR("%s: the goal must have a position (a GoalSampleableRegion such as GoalState)",
                       getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        ob::State *goalState = si_->allocState();
        goalRegion->sampleGoal(goalState);
        const Pose2 goalPose = stateToPose(goalState);
        poseToState(goalPose, goalState);  // only the position bounds matter: the goal's heading is any heading
        const bool goalInBounds = si_->satisfiesBounds(goalState);
        si_->freeState(goalState);
        if (!goalInBounds || !goalPose.isFinite())
        {
            OMPL_ERROR("%s: the goal (%g, %g) is outside the state space bounds", getName().c_str(), goalPose.x,
                       goalPose.y);
            return ob::PlannerStatus::INVALID_GOAL;
        }

        clear();
        sensor_->reset();
        const Pose2 start = stateToPose(startState);
        const Eigen::Vector2d goal = goalPose.position();
        Impl::Outcome outcome;
        try
        {
            const ob::RealVectorBounds &b = si_->getStateSpace()->as<ob::SE2StateSpace>()->getBounds();
            const Box2 bounds(Eigen::Vector2d(b.low[0], b.low[1]), Eigen::Vector2d(b.high[0], b.high[1]));
            // The observer's stop ends the navigation as the termination condition does.
            impl_->observerStopped = false;
            const ob::PlannerTerminationCondition stop([this, &ptc] { return ptc() || impl_->observerStopped.load(); });
            outcome = impl_->navigate(*sensor_, start, goal, bounds, stop, progressReplans_, progressNodes_);
        }
        catch (const std::exception &e)
        {
            OMPL_ERROR("%s: %s", getName().c_str(), e.what());
            return ob::PlannerStatus::CRASH;
        }
        NavigationStats &stats = impl_->stats;
        stats.travelTime = impl_->timedPath.back().time;
        stats.stoppedTime = measureMotion(impl_->timedPath).stoppedTime;
        stats.reached = outcome == Impl::Outcome::Reached;
        stats.exhausted = outcome == Impl::Outcome::Exhausted;
        stats.treeNodes = static_cast<int>(impl_->tree->size());
        stats.deadNodes =
            static_cast<int>(std::count_if(impl_->tree->nodes().begin(), impl_->tree->nodes().end(),
                                           [](const TreeNode &n) { return n.status == NodeStatus::Dead; }));
        progressNodes_ = stats.treeNodes;

        if (stats.exhausted)
            OMPL_INFORM("%s: the goal is unreachable from what was seen (tree exhausted after %d replans)",
                        getName().c_str(), stats.replans);
        auto path = std::make_shared<og::PathGeometric>(si_);
        appendPoses(impl_->path, *path);
        const double distance = (impl_->pose.position() - goal).norm();
        pdef_->addSolutionPath(path, !stats.reached, stats.reached ? 0.0 : distance, getName());
        OMPL_INFORM("%s: %s after %d replans, %zu tree nodes", getName().c_str(),
                    stats.reached ? "reached the goal" : "stopped before the goal", stats.replans, impl_->tree->size());
        return stats.reached ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::APPROXIMATE_SOLUTION;
    }

    void FRTree::getPlannerData(ob::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        const NavigationStats &stats = impl_->stats;
        data.properties["replans INTEGER"] = std::to_string(stats.replans);
        data.properties["tree nodes INTEGER"] = std::to_string(stats.treeNodes);
        data.properties["dead nodes INTEGER"] = std::to_string(stats.deadNodes);
        data.properties["optimization failures INTEGER"] = std::to_string(stats.optimizationFailures);
        data.properties["tree construction time REAL"] = std::to_string(median(stats.treeConstructionMs));
        data.properties["goal selection time REAL"] = std::to_string(median(stats.goalSelectionMs));
        data.properties["trajectory optimization time REAL"] = std::to_string(median(stats.trajectoryOptimizationMs));
        data.properties["replanning cycle time REAL"] = std::to_string(median(stats.cycleMs));
        double scanMs = 0.0;
        for (double t : stats.scanMs)
            scanMs += t;
        data.properties["scan time REAL"] = std::to_string(scanMs / 1000.0);  // s, all scans of the navigation
        data.properties["travel time REAL"] = std::to_string(stats.travelTime);
        data.properties["stopped time REAL"] = std::to_string(stats.stoppedTime);
        data.properties["emergency stops INTEGER"] = std::to_string(stats.emergencyStops);
        data.properties["unseen refusals INTEGER"] = std::to_string(stats.unseenRefusals);
        data.properties["obstacle refusals INTEGER"] = std::to_string(stats.obstacleRefusals);
        data.properties["retreats INTEGER"] = std::to_string(stats.retreats);
        data.properties["expansions again INTEGER"] = std::to_string(stats.expansionsAgain);
        if (!impl_->tree)
            return;
        // Vertices: the replan points of the nodes that were kept (tag = NodeStatus); edges: tree edges.
        // PlannerData keeps pointers to the states, so the planner owns them until the next clear().
        std::vector<unsigned int> index(impl_->tree->size(), ob::PlannerData::INVALID_INDEX);
        for (const TreeNode &n : impl_->tree->nodes())
        {
            if (n.status == NodeStatus::Pruned)
                continue;
            ob::State *s = si_->allocState();
            impl_->dataStates.push_back(s);
            poseToState(Pose2(n.replanPoint, n.isRoot() ? 0.0 : n.direction.angle), s);
            ob::PlannerDataVertex vertex(s, static_cast<int>(n.status));
            index[n.id] = n.isRoot() ? data.addStartVertex(vertex) : data.addVertex(vertex);
            if (!n.isRoot() && index[n.parent] != ob::PlannerData::INVALID_INDEX)
                data.addEdge(index[n.parent], index[n.id], ob::PlannerDataEdge(), ob::Cost(n.edgeLength));
        }
    }

    void FRTree::freeDataStates()
    {
        for (ob::State *s : impl_->dataStates)
            si_->freeState(s);
        impl_->dataStates.clear();
    }
}  // namespace ompl_frtree
