#ifndef OMPL_FRTREE_PLANNER_FRTREE_
#define OMPL_FRTREE_PLANNER_FRTREE_

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/geometry/Robot.h"
#include "ompl_frtree/optimization/Trajectory.h"
#include "ompl_frtree/world/Sensor.h"

namespace ompl_frtree
{
    class FreeRegionTree;

    /** \brief A scan taken after turning to look around: for logs, pictures and tests. */
    struct LookRecord
    {
        Pose2 pose;                               ///< robot pose when the scan was taken
        Pose2 sensorPose;                         ///< the sensor's pose then (Scan::pose)
        std::vector<Eigen::Vector2d> scanPoints;  ///< end points of the scan's beams (world frame)
    };

    /** \brief What happened at one replanning: for logs, pictures and tests. */
    struct ReplanRecord
    {
        Pose2 pose;                               ///< robot pose when the scan was taken
        Pose2 sensorPose;                         ///< the sensor's pose then (Scan::pose)
        std::vector<Eigen::Vector2d> scanPoints;  ///< end points of the scan's beams (world frame)
        /** \brief The further scans of this cycle, each after turning to look (a limited field of view), in
            order. */
        std::vector<LookRecord> looks;
        std::vector<ConvexPolygon> corridor;     ///< the corridor the trajectory was optimized in
        Eigen::Vector2d intermediateGoal{0, 0};  ///< replan point of the chosen node
        int chosenNode{-1};                      ///< id of the chosen node (-1: none)
        std::size_t treeSize{0};                 ///< number of tree nodes after this replanning
        std::vector<int> nodeStatus;             ///< status of every node after this replanning (tree order)
        std::size_t pathEnd{0};                  ///< index in the executed path where this cycle's motion ends
        bool optimizationSucceeded{false};       ///< false: the node was found impassable and marked dead
    };

    /** \brief Per-run figures (module times are per replanning cycle, in milliseconds). */
    struct NavigationStats
    {
        int replans{0};               ///< replanning cycles
        int treeNodes{0};             ///< nodes in the tree at the end (pruned ones included)
        int deadNodes{0};             ///< nodes marked dead (dead ends, or corridors the robot cannot traverse)
        int optimizationFailures{0};  ///< chosen nodes whose corridor could not be driven
        int looks{0};                 ///< turns made to look around (a limited field of view) and scans after them
        std::vector<double> treeConstructionMs;        ///< Algorithm 1 (features, directions, regions, pruning)
        std::vector<double> goalSelectionMs;           ///< Algorithm 2
        std::vector<double> trajectoryOptimizationMs;  ///< Eq. (1) with Ipopt, including the dense check
        std::vector<double> cycleMs;                   ///< the three above together, per cycle
        std::vector<double> scanMs;                    ///< sensor time (not planning time)
        bool reached{false};                           ///< the goal position was reached within the goal tolerance
        bool exhausted{false};   ///< the tree ran out of candidates: goal unreachable from what was seen
        double travelTime{0.0};  ///< simulated time from the start to the end of the driven path (s)
        /** \brief Of it, time the robot stood still (s): waiting for a plan, or at the end of a trajectory
            (MotionFigures::stoppedTime of the timed path). */
        double stoppedTime{0.0};
        /** \brief Stops at once because the rest of a trajectory met a newly seen point (these may exceed the
            deceleration limit; the safety check comes first). */
        int emergencyStops{0};
        /** \brief Plans refused because the footprint would have left what the scans saw free (a limited field
            of view only: see SeenFreeArea); each counts as a failed optimization of its corridor. */
        int unseenRefusals{0};
        /** \brief Plans refused because the footprint would have touched a point a recent scan returned (a
            region made before it was seen held it); each counts as a failed optimization of its corridor. */
        int obstacleRefusals{0};
        /** \brief Drives back the way the robot came, after every drive from where it stood failed at once (the
            global choice; see FRTree::Impl::retreat). */
        int retreats{0};
        /** \brief Nodes expanded once more with the tree exhausted, where children had been pruned as too tight
            for the footprint (the global choice; see FRTree::Impl::returnToExpand). */
        int expansionsAgain{0};
    };

    /** \brief A plan the robot drove: when it took over (simulated s), the robot's command then (the
        trajectory's start velocity) and the trajectory (knot 0 is where the robot was at that time). */
    struct ExecutedPlan
    {
        double time{0.0};                              ///< s
        Eigen::Vector3d startVelocity{0.0, 0.0, 0.0};  ///< body frame
        Trajectory trajectory;                         ///< as optimized
    };

    /** \brief How FRTree chooses the next intermediate goal. */
    enum class GoalSelectionMode
    {
        Paper,   ///< Algorithm 2: among the nodes below the current one, backtracking up the tree when none is left
        Global,  ///< over every open node: drive through the seen free regions + cost-to-go around seen obstacles
        Hybrid   ///< Algorithm 2's candidates and backtracking, ranked and driven to as the global choice does
    };

    /** \brief Median of \e values (0 when empty). */
    double median(std::vector<double> values);

    /** \brief FRTree (Li, Song et al., 2024): navigation in an unknown environment with a tree of free regions.
        From the start pose the robot scans with its Sensor, grows the tree (Algorithm 1), picks an intermediate
        goal with backtracking (Algorithm 2), optimizes a trajectory that keeps its whole footprint inside the
        corridor of free regions (Eq. 1), drives it, and repeats until the goal is within tolerance. The solution
        path is the trajectory the robot drove, densely (<= 1 cm, <= 1 degree between states).

        Works on ompl::base::SE2StateSpace problems whose goal has a position (a GoalSampleableRegion such as
        GoalState). The world is unknown to the planner: the StateValidityChecker of the SpaceInformation is used
        only to check the start; the sensor is the only source of obstacle information.

        The main settings are OMPL parameters (params()): each numeric one is declared with a range
        "low:step:high", and its setter accepts exactly the values from low to high (both included), throwing
        ompl::Exception naming the parameter for any other. */
    class FRTree : public ompl::base::Planner
    {
    public:
        /** \brief start_clearance's default (m): what a limited field of view assumes free about the start
            footprint (setStartClearance). */
        static constexpr double kDefaultStartClearance = 0.03;

        /** \brief A planner for \e si; set a sensor (setSensor) before solving. */
        FRTree(const ompl::base::SpaceInformationPtr &si);
        ~FRTree() override;

        /** \brief Navigate: scan, Algorithm 1, Algorithm 2, trajectory optimization, drive, until the goal is
            within the goal tolerance (EXACT_SOLUTION), the tree is exhausted (the goal is unreachable from what was
            seen) or \e ptc fires: then APPROXIMATE_SOLUTION with the path driven so far and the distance left
            (getStats().exhausted tells the two apart). Bad input gives an
            OMPL_ERROR message and INVALID_START, INVALID_GOAL, UNRECOGNIZED_GOAL_TYPE or ABORT; never an
            exception. The sensor is asked for each scan at the pose the robot has driven to. */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /** \brief Forget the last navigation (tree, driven path, records, figures). */
        void clear() override;
        /** \brief Check the state space (it must be an SE2StateSpace). */
        void setup() override;
        /** \brief The tree's kept nodes as vertices (their replan points; tag = NodeStatus) and its edges, and the
            per-run figures as properties: replans, tree nodes, dead nodes, module time medians (ms). */
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief The sensor that scans the (unknown) world. */
        void setSensor(const SensorPtr &sensor) { sensor_ = sensor; }
        /** \brief The sensor in use (may be null). */
        const SensorPtr &getSensor() const { return sensor_; }

        /** \brief Called on the solving thread with each state of the timed path as the robot is to drive it, in
            order (the start state excepted). It may block: a real-time driver (NavigationSession) waits there for
            its clock to reach the state's time and sends the state's command. Returning false stops the
            navigation: the observer is not called again and solve() ends as when its termination condition fires.
            */
        using ExecutionObserver = std::function<bool(const TimedState &)>;
        /** \brief Set (or, with an empty function, remove) the execution observer. */
        void setExecutionObserver(ExecutionObserver observer);

        /** \brief The robot: footprint, motion model, speed and yaw-rate limits. */
        void setRobot(const RobotDescription &robot);
        /** \brief The robot in use. */
        const RobotDescription &getRobot() const;

        /** \brief Perception range limit (m): scan points beyond it are ignored (<= the sensor's range). */
        void setSensorRange(double range);
        /** \brief The perception range limit (m). */
        double getSensorRange() const;
        /** \brief theta0 of rule 3 (rad): wider free gaps get two directions. */
        void setTheta0(double theta0);
        /** \brief theta0 (rad). */
        double getTheta0() const;
        /** \brief alpha (rad): every direction is biased toward free space by this angle. */
        void setDirectionBias(double alpha);
        /** \brief alpha (rad). */
        double getDirectionBias() const;
        /** \brief Directions closer than this are merged (rad). */
        void setMinDirectionAngle(double angle);
        /** \brief The merge angle of directions (rad). */
        double getMinDirectionAngle() const;
        /** \brief Directions further than this from the travel direction are pruned (rad). */
        void setBackwardAngle(double angle);
        /** \brief The backward-angle threshold (rad). */
        double getBackwardAngle() const;
        /** \brief Maximum speed (m/s). */
        void setMaxSpeed(double speed);
        /** \brief Maximum speed (m/s). */
        double getMaxSpeed() const;
        /** \brief Maximum yaw rate (rad/s). */
        void setMaxYawRate(double rate);
        /** \brief Maximum yaw rate (rad/s). */
        double getMaxYawRate() const;
        /** \brief Maximum change of the linear velocity command per second (m/s^2, RobotDescription). */
        void setMaxAcceleration(double acceleration);
        /** \brief Maximum change of the linear velocity command per second (m/s^2). */
        double getMaxAcceleration() const;
        /** \brief Maximum change of the yaw rate command per second (rad/s^2). */
        void setMaxYawAcceleration(double acceleration);
        /** \brief Maximum change of the yaw rate command per second (rad/s^2). */
        double getMaxYawAcceleration() const;
        /** \brief Simulated time from the start of a plan to the moment it takes over (s): the robot keeps
            following its current trajectory meanwhile (or stands, if it is at rest). Fixed, so every run of a
            seeded navigation is the same whatever the machine's load. */
        void setPlanningLatency(double latency);
        /** \brief Simulated planning latency (s). */
        double getPlanningLatency() const;
        /** \brief recheck_distance (m, default 0.5): how far the robot drives between the rescans that stop it
            before any pose whose footprint would hold a newly seen point (an emergency stop). A sensor that sees
            an obstacle only from closer than this plus the footprint's reach ahead (dark or glass surfaces, a
            short range) needs less. Throws ompl::Exception outside [0.02, 2]. */
        void setRecheckDistance(double distance);
        /** \brief How far the robot drives between rescans (m). */
        double getRecheckDistance() const;
        /** \brief start_clearance (m): with a limited field of view, the robot's surroundings within this distance
            of its footprint at the start count as free, though the sensor has not seen them (behind it); later
            its place reaches this far only where earlier scans saw it free. 0 assumes nothing: the robot may then
            be unable to turn where it starts. */
        void setStartClearance(double clearance);
        /** \brief What is assumed free about the start footprint (m). */
        double getStartClearance() const;
        /** \brief drive_on: the robot drives on while the next plan is made, which takes over from its state then
            (off by default: each trajectory is driven to rest first, as before). */
        void setDriveOn(bool driveOn);
        /** \brief Whether the robot drives on while planning. */
        bool getDriveOn() const;
        /** \brief Knots of each trajectory optimization (upper bound; the optimizer uses fewer on short
            corridors). */
        void setKnots(unsigned int knots);
        /** \brief Knots of each trajectory optimization (upper bound). */
        unsigned int getKnots() const;
        /** \brief Distance to the goal position at which the goal counts as reached (m). */
        void setGoalTolerance(double tolerance);
        /** \brief The goal tolerance (m). FRTree uses it, not the goal's own threshold. */
        double getGoalTolerance() const;
        /** \brief Safety margin kept between the footprint and every free-region boundary (m; default 0.003). */
        void setSafetyMargin(double margin);
        /** \brief The footprint's safety margin (m). */
        double getSafetyMargin() const;
        /** \brief Clearance every free region keeps from every point a scan saw (m; default 0.005); the footprint
            keeps safety_margin more from the regions. The scans' boundary points are then filled in 1.5 x margin apart
            (TreeParams::boundarySpacing), so no region can reach between two of them into space no scan saw. */
        void setRegionMargin(double margin);
        /** \brief The free regions' clearance from seen points (m). */
        double getRegionMargin() const;
        /** \brief Each hit moves towards the sensor by this share of the gap between beams at its range before
            regions are built (TreeParams::beamGapShare; default 0.5, 0 is the paper's boundary): the clearance an
            obstacle's corner between two beams needs grows with the range, which a fixed region_margin does not.
            Above 0 the boundary also keeps a shadow edge's nearer range up to the farther beam's ray, so no flank
            bulges across it. */
        void setBeamGapClearance(double share);
        /** \brief The share of the beams' gap hits move towards the sensor by. */
        double getBeamGapClearance() const;
        /** \brief pivoting_reference (off by default): an omnidirectional robot's trajectory optimization that
            fails is tried once more from a reference that turns only where the footprint fits the turn
            (OptimizerParams::pivotRetry). */
        void setPivotingReference(bool pivot);
        /** \brief Whether failed optimizations start again from a pivoting reference. */
        bool getPivotingReference() const;
        /** \brief Grow the hand-over Q_A -> Q_B until it can hold the robot: where Q_A ∩ Q_B is smaller or
            narrower than the footprint, Q_B's sub-segment reaches back along the direction
            (RegionSequenceParams::handOverArea), instead of the child being pruned at once. */
        void setHandOverRepair(bool repair);
        /** \brief Whether the hand-over is grown to hold the robot. */
        bool getHandOverRepair() const;
        /** \brief Direction-aware regions (default on): where Q_A, Q_B or Q_C is narrower than the footprint (with
            passage clearance), each region is grown again around its sub-segment turned by up to 45 degrees either
            way, and the turn that widens the narrowest region most while consecutive regions still overlap is kept
            (RegionSequenceParams::tiltWidth). Off: the paper's regions along the ray. */
        void setDirectionAwareRegions(bool aware);
        /** \brief Whether narrow regions are grown again along turned sub-segments. */
        bool getDirectionAwareRegions() const;
        /** \brief Hand-overs along their edges (default on): every footprint placement in a hand-over (the
            hand-over test at expansion, the bridges, the corridor's targets) is also tried at the robot's heading
            and both ways along each edge of the hand-over, where a tight gap's strip holds the robot only within a
            few degrees of its axis (CorridorParams::placementAlongEdges). Off: with a full view 36 evenly spread
            headings alone. */
        void setHandOversAlongEdges(bool alongEdges);
        /** \brief Whether hand-overs are also tried along their edges. */
        bool getHandOversAlongEdges() const;
        /** \brief Bridges along the way (default off): a strip bridging a hand-over too tight for the footprint is
            also grown through the points a quarter of the way from either region's centroid, besides the meeting
            place of the two regions and the middle between them (CorridorParams::bridgeAlongTheWay), and the one
            with the most slack is kept. Off: the meeting place and the middle alone. */
        void setBridgeAlongTheWay(bool alongTheWay);
        /** \brief Whether bridges are also grown through points along the way between the regions. */
        bool getBridgeAlongTheWay() const;
        /** \brief The guide direction (default on; global choice only): at each expansion, the way of least
            cost-to-go from the robot (down the cost-to-go field, which prefers ways with room to turn), as far as
            the scan sees it free, is one more interesting direction; its regions are built along that way and
            only the drive to its replan point is tested. Off: the paper's rules and the sampled directions
            alone. */
        void setGuideDirection(bool guide);
        /** \brief Whether the guide direction is added. */
        bool getGuideDirection() const;
        /** \brief Directions evenly spread over the circle, tried at an expansion where none of the children of
            the paper's rules survives pruning (0: the paper's rules alone; default 36). Throws ompl::Exception
            above 3600. */
        void setSampledDirections(unsigned int count);
        /** \brief The number of evenly spread directions added at every expansion. */
        unsigned int getSampledDirections() const;
        /** \brief The intermediate-goal choice: "global", "hybrid" or "paper" (Algorithm 2 as published); see
            GoalSelectionMode. Throws ompl::Exception for any other name. */
        void setGoalSelection(const std::string &mode);
        /** \brief The intermediate-goal choice in use: "global", "hybrid" or "paper". */
        std::string getGoalSelection() const;
        /** \brief The intermediate-goal choice in use. */
        GoalSelectionMode getGoalSelectionMode() const;
        /** \brief Global choice: the extra cost (m) of a candidate outside the current node's subtree, so the
            robot does not alternate between two frontiers of nearly equal cost. Throws ompl::Exception when
            negative or not finite. */
        void setBranchSwitchCost(double cost);
        /** \brief The branch switch cost (m). */
        double getBranchSwitchCost() const;
        /** \brief Global choice: how many times the estimated cost-to-go counts against the drive (>= 1; 1 is
            the plain sum). Throws ompl::Exception below 1 or when not finite. */
        void setCostToGoWeight(double weight);
        /** \brief The cost-to-go weight. */
        double getCostToGoWeight() const;
        /** \brief How far along a direction its region sequence reaches at most (m, default 3): d = min(free
            length, this), and the robot replans at C(Q_B), about 0.55 d out. Throws ompl::Exception outside
            [1, 5]. */
        void setSequenceLength(double length);
        /** \brief The sequence length (m). */
        double getSequenceLength() const;
        /** \brief Global choice: ways nearer a seen point than the footprint's circumscribed radius (the room it
            needs to turn) count up to 1 + \e cost times their length in the cost-to-go, as behind a costmap's
            inflation layer (default 2; 0: every way its length). Throws ompl::Exception outside [0, 10]. */
        void setTightWayCost(double cost);
        /** \brief The tight way cost. */
        double getTightWayCost() const;
        /** \brief Global choice: when the guide's child fails a test of the footprint (area, narrow passage, region
            width, a hand-over other than the one out of the robot's own region) and its way's tightest point has
            less room than half the footprint's minimum width plus 5 cm, each step through that pinch costs \e cost
            times more in the cost-to-go (up to three failures add up) and the field's next way is tried as the
            guide, twice at most. Default 4; 0: off. Alone it shortened the paths through dense forests but reached a
            few worlds fewer; with close_narrow_gaps it shortens them and reaches as many or more (docs/benchmarks.md,
            "A pinch the guide failed in" and "Gaps too narrow for the box"). Throws ompl::Exception outside [0, 20]. */
        void setGuidePinchCost(double cost);
        /** \brief The guide pinch cost. */
        double getGuidePinchCost() const;
        /** \brief Global choice (default on): the cost-to-go closes every gap between two seen points nearer than
            the footprint lets its origin pass (Footprint::originChordBound plus the optimizer's margin on both
            sides), which its inflation, kept below half the footprint's width, leaves open. Exact: no pose with
            its origin on the segment between two such points keeps the margin from both, so no way the robot can
            drive is closed, and the choice and the guide no longer lead the robot back to a gap it cannot pass. */
        void setCloseNarrowGaps(bool close);
        /** \brief Whether the cost-to-go closes the gaps too narrow for the footprint. */
        bool getCloseNarrowGaps() const;
        /** \brief Global choice: a child pruned only to keep the search forward-looking (backward angle, merged
            with a sibling) is tested again, once, with every other check, as soon as the straight way to it plus
            its weighted cost-to-go is \e gain metres below the cost of the chosen node; otherwise only the tree's
            exhaustion reopens such children, after the robot has driven to every other frontier. A child reopened
            this way whose drives fail is pruned again, so that the exhaustion can still reopen it. Default 15: a
            child that promises that much more than the choice is one the robot passed by, not a rival frontier
            (ordinary choices differ by a few metres; docs/benchmarks.md, "Pruned children reopened early"). 0: off.
            Throws ompl::Exception outside [0, 50]. */
        void setReopenGain(double gain);
        /** \brief The reopen gain (m). */
        double getReopenGain() const;
        /** \brief Global choice: the cost-to-go grid's cell size (m, default 0.05; coarsened as needed to at most
            2 million cells); seen points block the cells within half the footprint's minimum width less 0.75
            cells. Throws ompl::Exception outside [0.02, 1]. */
        void setCostToGoResolution(double resolution);
        /** \brief The cost-to-go grid's cell size (m). */
        double getCostToGoResolution() const;
        /** \brief Upper bound on replanning cycles in one solve (a guard; the tree bounds them anyway). */
        void setMaxReplans(unsigned int replans);
        /** \brief The replanning guard. */
        unsigned int getMaxReplans() const;

        /** \brief The trajectory driven in the last solve (dense SE(2) poses). */
        const std::vector<Pose2> &getExecutedPath() const;
        /** \brief The free region tree of the last solve. */
        const FreeRegionTree &getTree() const;
        /** \brief The driven path of the last solve with the time of each pose and the command that led to it
            (same poses as getExecutedPath()). */
        const std::vector<TimedState> &getTimedPath() const;
        /** \brief Every plan that took over in the last solve, in order. */
        const std::vector<ExecutedPlan> &getExecutedPlans() const;
        /** \brief One record per replanning cycle of the last solve. */
        const std::vector<ReplanRecord> &getReplanHistory() const;
        /** \brief Figures of the last solve. */
        const NavigationStats &getStats() const;

    private:
        void freeDataStates();

        struct Impl;
        std::unique_ptr<Impl> impl_;
        SensorPtr sensor_;
        std::atomic<int> progressReplans_{0};
        std::atomic<int> progressNodes_{0};
    };
}  // namespace ompl_frtree

#endif
