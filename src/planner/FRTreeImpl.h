// FRTree::Impl: what FRTree tunes and what one navigation accumulates, and the replanning loop (private to the
// planner layer; FRTree.cpp holds the OMPL interface, FRTreeImpl.cpp the loop).
#ifndef OMPL_FRTREE_SRC_PLANNER_FRTREE_IMPL_
#define OMPL_FRTREE_SRC_PLANNER_FRTREE_IMPL_

#include <ompl/base/PlannerTerminationCondition.h>

#include <atomic>
#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "ompl_frtree/decomposition/LineSegmentDecomposition.h"
#include "ompl_frtree/decomposition/SeenFreeArea.h"
#include "ompl_frtree/optimization/CorridorOptimizer.h"
#include "ompl_frtree/planner/CorridorBuilder.h"
#include "ompl_frtree/planner/FRTree.h"
#include "ompl_frtree/tree/CostToGoField.h"
#include "ompl_frtree/tree/DynamicTreeUpdate.h"
#include "ompl_frtree/tree/FreeRegionTree.h"
#include "ompl_frtree/tree/IntermediateGoalSelection.h"
#include "ompl_frtree/tree/RegionGraph.h"

namespace ompl_frtree
{
    namespace frtree_detail
    {
        using Clock = std::chrono::steady_clock;

        inline double msSince(Clock::time_point t0)
        {
            return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
        }

        /** \brief Points sorted by x: the ones a footprint can hold lie in the strip of its reach about the pose,
            found by binary search (a scan's points against every pose of a trajectory). */
        class PointsByX
        {
        public:
            explicit PointsByX(std::vector<Eigen::Vector2d> points);
            /** \brief Whether the footprint at pose, grown by margin, holds one of the points. */
            bool meets(const Footprint &footprint, const Pose2 &pose, double margin) const;

        private:
            std::vector<Eigen::Vector2d> points_;
        };
    }  // namespace frtree_detail

    /** \brief Everything FRTree tunes and everything one navigation accumulates. */
    struct FRTree::Impl
    {
        RobotDescription robot;
        FeaturePointParams featureParams;
        DirectionParams directionParams;
        RegionSequenceParams sequenceParams;
        TreeParams treeParams;
        OptimizerParams optimizerParams;
        double sensorRange{5.0};
        double goalTolerance{0.3};
        unsigned int maxReplans{400};
        /** \brief The corridor step: windows of the corridor, bridging regions, hand-over placements. */
        CorridorParams corridorParams;
        /** \brief Simulated time a plan takes from its start to taking over (s): planning_latency. */
        double planningLatency{0.02};
        /** \brief drive_on: the robot drives on while the next plan is made (else it ends each trajectory at rest). */
        bool driveOn{false};
        /** \brief Q_B reaches back until Q_A ∩ Q_B holds the footprint (FRTree::setHandOverRepair). */
        bool handOverRepair{false};
        /** \brief Regions narrower than the footprint are turned (FRTree::setDirectionAwareRegions). */
        bool directionAwareRegions{true};
        /** \brief A drive's trajectory is followed until the robot is this close to its end (m, the paper's
            replanning trigger), and the next plan starts there while the robot drives on. */
        double replanDistance{0.15};
        /** \brief While driving, rescan every this many metres and stop if the rest of the motion meets a point. */
        double recheckDistance{0.5};
        /** \brief The robot's own place reaches this far beyond its footprint (m), so that a region around it can
            hold it with the margins though the sensor does not see all of it: at the start by assumption
            (start_clearance), later only where earlier scans saw it free (ownPlaceAt). */
        double ownPlaceClearance{FRTree::kDefaultStartClearance};
        /** \brief A place to turn in must hold the disc the footprint sweeps, with this clearance beyond the
            optimizer's margin (m). */
        double turnClearance{0.01};
        /** \brief Places to turn in are searched this far (m) from the robot, in steps of lookStep (m). */
        double lookReach{1.0};
        double lookStep{0.1};
        /** \brief With a limited field of view, regions are bounded by what this many scans saw together: the
            latest and the ones before it (while driving the robot rescans every recheckDistance). */
        std::size_t unitedScans{4};
        /** \brief The intermediate-goal choice (Algorithm 2 as published, or the global choice). */
        GoalSelectionMode goalSelection{GoalSelectionMode::Global};
        /** \brief Global choice: extra cost of leaving the current node's subtree (m). */
        double branchSwitchCost{3.0};
        /** \brief Global choice: weight of the cost-to-go against the drive. */
        double costToGoWeight{2.0};
        /** \brief Global choice: cell size of the cost-to-go grid over the seen obstacles (m). */
        double costToGoResolution{0.05};
        /** \brief Global choice: ways nearer a seen point than the footprint's circumscribed radius (the room to
            turn in) cost up to this many times more per metre (CostToGoParams::room, tightCost). */
        double costToGoTightCost{2.0};
        /** \brief Global choice: the way of least cost-to-go from each expanded node's place is one more
            interesting direction (DirectionRule::Guide, ExpansionView::guideWay). */
        bool guideDirection{true};
        /** \brief Global choice: when the guide's child fails a test of the footprint, each step through its way's
            pinch costs this many times more in the cost-to-go, and the guide tries the field's next way
            (avoidPinch; 0: neither). */
        double guidePinchCost{4.0};
        /** \brief Global choice: the cost-to-go closes the gaps between two seen points too narrow for the
            footprint (CostToGoParams::closedGap; FRTree::setCloseNarrowGaps). */
        bool closeNarrowGaps{true};
        /** \brief Global choice: a child pruned by a heuristic (backward, merged with a sibling) is tested again,
            once, as soon as its estimate (the straight way there plus the weighted cost-to-go) is this much below
            the chosen node's cost, not only when the tree is exhausted (reopenPromising; m, 0: never). */
        double reopenGain{15.0};

        // One navigation.
        std::unique_ptr<FreeRegionTree> tree;
        std::vector<Pose2> path;
        std::vector<TimedState> timedPath;  // the same poses with times and commands
        std::vector<ExecutedPlan> plans;
        // The trajectory the robot is following (none: at rest), densely with times from its knot 0, the next dense
        // state to drive to and the clock time of its knot 0.
        struct Motion
        {
            Trajectory trajectory;
            std::vector<TimedState> dense;
            std::size_t next{1};
            double start{0.0};
        };
        std::optional<Motion> motion;
        Eigen::Vector2d goalPosition{0.0, 0.0};  // of this navigation
        bool planReady{false};  // a plan's latency has run (startPlan) and no trajectory has taken over since
        double sinceScan{0.0};  // m driven since the last rescan of the current motion
        std::vector<ReplanRecord> history;
        NavigationStats stats;
        std::vector<ConvexPolygon> anchors;  // per node: the region the robot stood in when it expanded the node
        // Per node: its Q_A and Q_B with the bridging regions their hand-overs needed, from the parent's anchor on
        // (found with the scan the regions were built from, which saw that place best).
        std::vector<std::vector<ConvexPolygon>> passages;
        /** \brief Per node, the hand-over of its passage that could not be bridged (buildPassage), or none. */
        static constexpr std::size_t kNoHandOverFailed = static_cast<std::size_t>(-1);
        std::vector<std::size_t> handOverFailedAt;
        // Global choice: every free region seen so far joined at its hand-overs, the cost-to-go over the seen
        // obstacles, and per node the graph region its passage ends in (NO_REGION until the node is in the graph).
        std::unique_ptr<RegionGraph> graph;
        std::unique_ptr<CostToGoField> field;
        std::vector<RegionId> passageEnd;
        RegionId lastRobotArea{RegionGraph::NO_REGION};
        Pose2 searchedFrom{NAN, NAN, NAN};  // where the robot stood at the graph's last search (never equal at first)
        std::vector<int> driveFailures;     // per node: drives to it that failed
        // The global choice's way out of a spot every drive fails from: the corridor of the last drive that moved
        // the robot (its regions up to where the robot stopped), where that drive started, and the node it started
        // from. The robot came that way, so its footprint fits all along it. Chosen nodes whose drive failed at
        // once from where the robot stands wait (visited, unreached) until it has moved.
        struct DrivenWay
        {
            std::vector<CorridorRegion> corridor;
            Pose2 from;
            NodeId node{FreeRegionTree::NO_NODE};
            bool back{false};  // this way was driven back already: the robot stands where it started
        };
        std::optional<DrivenWay> drivenWay;
        std::vector<CorridorRegion> drivenCorridor;  // the last drive's corridor up to its last executed window
        std::vector<NodeId> failedHere;
        // The tree exhausted, a node whose children were pruned as too tight for the footprint is expanded once more
        // where it was (expandAgain): these are done, and this one is next when the robot is there.
        std::vector<bool> expandedAgain;
        // Per node: tested again by reopenPromising (each node once), and the reason it had been pruned for if it
        // was reopened there (None otherwise), which it gets back if its drives fail.
        std::vector<bool> reconsidered;
        std::vector<PruneReason> reopenedEarly;
        NodeId expandAgainAt{FreeRegionTree::NO_NODE};
        static constexpr int kDriveTries = 2;          // failed drives to one node before it is dead
        static constexpr std::size_t kStuckAfter = 3;  // nodes failed at once from one spot before retreating

        // Per node, looking around with a limited field of view: the bearings (one-degree sectors) seen from the
        // node's place, and where the robot turns there (a spot whose region holds its whole turning disc).
        struct NodeLook
        {
            std::vector<bool> seen;
            std::optional<Eigen::Vector2d> spot;
            std::vector<ConvexPolygon> spotPath;  // from the anchor (excluded) to the region holding the turning disc
            bool noSpot{false};                   // searched, none found: the robot cannot look around here
            bool pending{false};                  // expanded with views still to come: not yet settled (dead or alive)
            bool revisited{false};  // the robot came back once to look around here (the tree was exhausted)
        };
        std::vector<NodeLook> looks;
        // The latest scans taken anywhere (cycle, look, or recheck while driving), newest first, each with the
        // robot's own place then: a limited field of view is helped out by what the scans before saw.
        struct SeenPlace
        {
            Scan scan;
            ConvexPolygon place;
        };
        std::deque<SeenPlace> recentScans;
        // Every limited-view scan of this navigation with the robot's place then: no plan leaves it.
        std::optional<SeenFreeArea> seenArea;
        // The regions from the expanding node's anchor to where this view is taken (empty for the first view).
        std::vector<ConvexPolygon> viewApproach;

        Eigen::Vector3d velocity{0.0, 0.0, 0.0};
        Pose2 pose;
        FRTree::ExecutionObserver observer;
        std::atomic<bool> observerStopped{false};             // the observer returned false: this solve ends
        mutable std::vector<ompl::base::State *> dataStates;  // states handed out by getPlannerData()

        /** \brief Why a navigation ended. */
        enum class Outcome
        {
            Reached,
            Exhausted,
            Stopped,  // ptc fired or the replanning guard ran out
        };

        /** \brief How a drive ended. */
        enum class DriveOutcome
        {
            Arrived,
            Failed,
            Braked  // failed while the robot was under way: it braked to rest along its trajectory, no one to blame
        };

        Outcome navigate(Sensor &sensor, const Pose2 &start, const Eigen::Vector2d &goal, const Box2 &bounds,
                         const ompl::base::PlannerTerminationCondition &ptc, std::atomic<int> &replans,
                         std::atomic<int> &nodes);

    private:
        struct Modules
        {
            DynamicTreeUpdate update;
            IntermediateGoalSelection selection;
            CorridorOptimizer optimizer;
            CorridorOptimizer patientOptimizer;  // more knots and time: the second try after a failed solve
            DynamicTreeUpdate lastResortUpdate;  // only the drive's tests, no backward angle (expandAgain)
        };

        Scan limitRange(Scan scan) const;
        ConvexPolygon robotRegion(const std::vector<Eigen::Vector2d> &points, const ConvexPolygon &fallback) const;
        CorridorView corridorView() const;
        bool buildPassage(NodeId child);
        std::vector<CorridorRegion> graphCorridor(NodeId target) const;
        void startGlobalChoice(const Box2 &bounds);
        void updateGlobalChoice(const ConvexPolygon &robotArea, NodeId current);
        /** \brief This scan's ExpansionView::guideWay: the cost-to-go field's way from the robot, one scan range
            long (none unless guideDirection and the global choice). */
        std::vector<Eigen::Vector2d> guideWay() const;
        /** \brief The expansion's view of this scan: the guide's way, kept in \e way, and its next way: when its
            child fails a test of the footprint, the field's way once the pinch costs more (avoidPinch). */
        ExpansionView expansionView(std::vector<Eigen::Vector2d> &way, const Eigen::Vector2d &goal);
        /** \brief When \e failed, the guide's child along \e way, failed \e reason, a test of the footprint other
            than the hand-over out of the robot's own region, and the way's tightest point within the child's reach
            has less room than half the footprint's minimum width plus 5 cm (a gap under the width plus 10 cm), that
            pinch costs more in the field (guidePinchCost) and the field is updated towards \e goal; false when
            nothing changed. */
        bool avoidPinch(const TreeNode &failed, PruneReason reason, const std::vector<Eigen::Vector2d> &way,
                        const Eigen::Vector2d &goal);
        /** \brief The point of least room (CostToGoField::room) along the first \e length of \e way; none for a way
            of fewer than two points. */
        std::optional<Eigen::Vector2d> tightestPoint(const std::vector<Eigen::Vector2d> &way, double length) const;
        void addRobotArea(const ConvexPolygon &robotArea, NodeId current);
        void searchFromRobot(const ConvexPolygon &robotArea, NodeId current);
        GoalSelectionResult selectGoal(const Modules &m, NodeId current, const Eigen::Vector2d &goal);
        DriveOutcome drive(Modules &m, Sensor &sensor, std::vector<CorridorRegion> corridor,
                           const Eigen::Vector2d &target, ReplanRecord &record, ConvexPolygon &robotRegionOut,
                           NodeId &lastNode);
        bool retreat(Modules &m, Sensor &sensor, ReplanRecord &record, ConvexPolygon &robotArea, NodeId &current);
        void driveFailed(NodeId node, bool moved);
        bool returnToExpand(Modules &m, Sensor &sensor, NodeId &current, ReplanRecord &record,
                            ConvexPolygon &robotArea);
        std::vector<std::pair<double, NodeId>> tightPlaces() const;
        bool reopenPromising(const Modules &m, double chosenCost);
        void expandAgain(Modules &m, NodeId node, const Eigen::Vector2d &goal);
        void reopenFailedHere();
        /** \brief True iff \e region holds the robot's footprint where it stands, with the optimizer's margin. */
        bool holdsRobot(const ConvexPolygon &region) const
        {
            return region.containsFootprint(robot.footprint, pose, -optimizerParams.margin);
        }
        std::vector<Eigen::Vector2d> boundary;  // this cycle's visible boundary points
        Scan scan;                              // this cycle's scan
        bool fullView{true};                    // the scan covers the full circle
        // The corridor step with this navigation's footprint, margin and decomposition (made by navigate()).
        std::unique_ptr<CorridorBuilder> builder;

        // Scanning, and looking around with a limited field of view (FRTreeLookAround.cpp).
        Scan scanAt(Sensor &sensor, const Pose2 &at);
        std::vector<Eigen::Vector2d> visibleBoundary();
        ConvexPolygon ownPlace() const;
        ConvexPolygon ownPlaceAt(const Pose2 &at) const;
        ConvexPolygon ownPlaceRegion(const LineSegmentDecomposition &decomposition,
                                     const std::vector<Eigen::Vector2d> &points) const;
        double sensorCentre() const;
        bool inView(double bearing, double inset) const;
        void markSeen(NodeId node);
        bool atNodePlace(NodeId node) const;
        std::optional<double> nextLookHeading(NodeId node, std::optional<double> bearing) const;
        bool findSpot(NodeId node);
        bool turnAndLook(Modules &m, Sensor &sensor, NodeId node, double sensorHeading, const Eigen::Vector2d &goal,
                         ReplanRecord &record, ConvexPolygon &robotArea);
        void lookAround(Modules &m, Sensor &sensor, NodeId node, const Eigen::Vector2d &goal, ReplanRecord &record,
                        ConvexPolygon &robotArea);
        bool returnToLook(Modules &m, Sensor &sensor, NodeId &current, ReplanRecord &record, ConvexPolygon &robotArea);
        bool driveBackTo(Modules &m, Sensor &sensor, NodeId current, NodeId node, ReplanRecord &record,
                         ConvexPolygon &robotArea);
        bool faceTarget(Modules &m, Sensor &sensor, NodeId node, const Eigen::Vector2d &target,
                        const Eigen::Vector2d &goal, ReplanRecord &record, ConvexPolygon &robotArea);
        double bearingFromSensor(const Eigen::Vector2d &p) const;
        bool seenFree(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const;
        void refuseUnsafe(OptimizationResult &result);
        // Execution in time (FRTreeMotion.cpp).
        double clock() const;
        void appendState(const Pose2 &at, double time, const Eigen::Vector3d &command);
        bool follow(Sensor &sensor, double until, double &scanMs);
        void startPlan(Sensor &sensor);
        void brakeToRest(Sensor &sensor);
        // Where the robot aims at the goal through the chosen node's regions: the goal itself where a region holds
        // it, else the place nearest it, within the goal tolerance, where a region holds the robot; none if neither.
        std::optional<Eigen::Vector2d> goalTarget(const TreeNode &chosen, const Eigen::Vector2d &goal) const;
        // Cuts the corridor after the first region that holds the robot at the goal, or adds the chosen node's Q_C.
        void endAtGoal(std::vector<CorridorRegion> &corridor, const TreeNode &chosen,
                       const Eigen::Vector2d &goal) const;
        bool execute(Sensor &sensor, const Trajectory &trajectory, double &scanMs, bool driveOn);
        std::size_t cutKnot(const Trajectory &trajectory) const;
        std::size_t holdingRegion(const std::vector<CorridorRegion> &corridor, std::size_t from, std::size_t to) const;
        void record(ReplanRecord &r) const;
        OptimizerParams patientParams() const;
    };
}  // namespace ompl_frtree

#endif
