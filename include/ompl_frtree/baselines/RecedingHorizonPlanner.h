#ifndef OMPL_FRTREE_BASELINES_RECEDING_HORIZON_PLANNER_
#define OMPL_FRTREE_BASELINES_RECEDING_HORIZON_PLANNER_

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_frtree/baselines/SeenFreeSpace.h"
#include "ompl_frtree/baselines/SeenObstacleMap.h"
#include "ompl_frtree/baselines/SeenObstacleValidityChecker.h"
#include "ompl_frtree/geometry/Robot.h"
#include "ompl_frtree/world/Sensor.h"

namespace ompl_frtree
{
    /** \brief Parameters of the receding-horizon wrapper (defaults in brackets). */
    struct RecedingHorizonParams
    {
        double innerTime{0.5};  ///< time budget of each inner planning query (s) [0.5]
        /// if > 0, each inner query may evaluate its termination condition this many times before it fires (one
        /// evaluation per iteration for OMPL's sampling planners), instead of running for innerTime, so outcomes do not
        /// depend on the machine's load (tests); doubled after each failed cycle as the time is [0: innerTime]
        unsigned int innerIterations{0};
        double horizon{0.0};  ///< path length driven per cycle before rescanning (m); 0: half the sensor range [0]
        double margin{0.05};  ///< the footprint is inflated by this much against seen points (m) [0.05]
        unsigned int maxFailures{5};         ///< consecutive cycles without progress before giving up [5]
        unsigned int maxInnerTimeFactor{8};  ///< the inner time doubles after each failed cycle, up to this factor [8]
        double motionResolution{0.01};       ///< footprint travel between states the inner planner checks (m) [0.01]
        double pathStep{0.01};               ///< position step of the driven trajectory (m) [0.01]
        double pathYawStep{0.0174533};       ///< heading step of the driven trajectory (rad) [1 degree]
        double minProgress{0.02};            ///< a cycle that drives less than this is a failure (m) [0.02]
        double surfaceGap{
            0.0};  ///< neighbouring hits closer than this are joined (m); 0: 0.75 x footprint min width [0]
        double pointCellSize{0.1};       ///< cell size of the seen-point hash (m) [0.1]
        double freeCellSize{0.02};       ///< cell size of the seen-free grid (m) [0.02]
        double freeHitClearance{0.01};   ///< beams mark cells free up to this short of their hit (m) [0.01]
        double freeSampleSpacing{0.02};  ///< spacing of the footprint points tested against seen-free space (m) [0.02]
        bool stayInSeenFree{true};       ///< stop driving where the footprint would leave seen-free space [true]
    };

    /** \brief What one solve did (times are wall clock, seconds). */
    struct RecedingHorizonStats
    {
        int cycles{0};              ///< scan-plan-drive cycles
        int replans{0};             ///< inner planning queries
        int failures{0};            ///< cycles that drove less than minProgress
        double scanSeconds{0.0};    ///< sensor scans and map updates: not planning time
        double innerSeconds{0.0};   ///< inner planner queries
        std::size_t seenPoints{0};  ///< obstacle points known at the end
        bool reached{false};        ///< the goal was reached
    };

    /** \brief A receding-horizon baseline with the same sensor as FRTree: it wraps any OMPL geometric planner
        (given by an allocator) that knows only the obstacles seen so far. Each cycle scans with the Sensor,
        stores the hit points (SeenObstacleMap), plans from the current pose to the goal treating unknown space as
        free (the inner planner, on its own SpaceInformation with a SeenObstacleValidityChecker and a dense
        FootprintMotionValidator), then drives a prefix of that path: up to the horizon, while the footprint stays
        clear of seen points and, optionally, inside the space the scans saw free (SeenFreeSpace). It stops when
        the goal is satisfied, the termination condition fires, or maxFailures cycles in a row make no progress.

        The solution is the driven trajectory, densely (pathStep, pathYawStep); exact iff the goal was reached,
        approximate otherwise. The planner is named "RecedingHorizon<Inner>", e.g. "RecedingHorizonRRTstar"; the
        inner planner's parameters are exposed as "inner.<name>". Works on SE2StateSpace problems whose goal is a
        PositionGoal or any GoalSampleableRegion. The outer SpaceInformation's validity checker is never used for
        planning (only to check the start): the sensor is the only source of obstacle information. */
    class RecedingHorizonPlanner : public ompl::base::Planner
    {
    public:
        /** \brief Wraps the planner made by \e inner (on an internal SpaceInformation over \e si's state space).
            Throws std::invalid_argument if \e inner is empty or returns null. */
        RecedingHorizonPlanner(const ompl::base::SpaceInformationPtr &si, const ompl::base::PlannerAllocator &inner);
        ~RecedingHorizonPlanner() override;

        /** \brief Scan, plan and drive cycles until the goal is satisfied, \e ptc fires or maxFailures cycles in a
            row make no progress (see the class description). */
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        /** \brief Forget the seen obstacles, the driven path and the statistics. */
        void clear() override;
        /** \brief Set up the inner problem: seen-obstacle validity checker, dense motion validator, seen-free
            grid over the state space's bounds. */
        void setup() override;
        /** \brief The driven trajectory sampled where each cycle started (vertices, chained by edges), with
            this planner's statistics as properties. */
        void getPlannerData(ompl::base::PlannerData &data) const override;

        /** \brief The sensor that scans the (unknown) world. Required before solving. */
        void setSensor(const SensorPtr &sensor) { sensor_ = sensor; }
        /** \brief The sensor in use (may be null). */
        const SensorPtr &getSensor() const { return sensor_; }

        /** \brief The robot's exact footprint (default: RobotDescription's 0.6 x 0.4 m box). */
        void setFootprint(const Footprint &footprint);
        /** \brief The footprint in use. */
        const Footprint &getFootprint() const { return footprint_; }

        /** \brief All parameters at once (checked; throws std::invalid_argument naming a bad field). */
        void setParams(const RecedingHorizonParams &params);
        /** \brief The parameters in use. */
        const RecedingHorizonParams &getParams() const { return params_; }

        /** \brief Time budget of each inner planning query (s, > 0). */
        void setInnerTime(double seconds) { setField(&RecedingHorizonParams::innerTime, seconds); }
        /** \brief Time budget of each inner planning query (s). */
        double getInnerTime() const { return params_.innerTime; }
        /** \brief Inner query budget in termination-condition evaluations (0: use the inner time). */
        void setInnerIterations(unsigned int iterations)
        {
            setField(&RecedingHorizonParams::innerIterations, iterations);
        }
        /** \brief Inner query budget in termination-condition evaluations (0: the inner time is used). */
        unsigned int getInnerIterations() const { return params_.innerIterations; }
        /** \brief Path length driven per cycle (m, >= 0; 0: half the sensor range). */
        void setHorizon(double horizon) { setField(&RecedingHorizonParams::horizon, horizon); }
        /** \brief Path length driven per cycle (m; 0: half the sensor range). */
        double getHorizon() const { return params_.horizon; }
        /** \brief Inflation of the footprint against seen points (m, >= 0). */
        void setMargin(double margin) { setField(&RecedingHorizonParams::margin, margin); }
        /** \brief Inflation of the footprint against seen points (m). */
        double getMargin() const { return params_.margin; }
        /** \brief Consecutive cycles without progress before giving up (>= 1). */
        void setMaxFailures(unsigned int failures) { setField(&RecedingHorizonParams::maxFailures, failures); }
        /** \brief Consecutive cycles without progress before giving up. */
        unsigned int getMaxFailures() const { return params_.maxFailures; }
        /** \brief Whether driving stops where the footprint would leave seen-free space. */
        void setStayInSeenFree(bool stay);
        /** \brief Whether driving stops where the footprint would leave seen-free space. */
        bool getStayInSeenFree() const { return params_.stayInSeenFree; }

        /** \brief The wrapped planner. */
        const ompl::base::PlannerPtr &getInnerPlanner() const { return inner_; }
        /** \brief The trajectory driven in the last solve (dense SE(2) poses). */
        const std::vector<Pose2> &getExecutedPath() const { return executed_; }
        /** \brief The obstacle points seen in the last solve. */
        const SeenObstacleMap &getSeenObstacles() const { return *seen_; }
        /** \brief Figures of the last solve. */
        const RecedingHorizonStats &getStats() const { return stats_; }

    private:
        /** \brief setParams() with one field changed (checked like the rest). */
        template <typename T>
        void setField(T RecedingHorizonParams::*field, T value)
        {
            RecedingHorizonParams p = params_;
            p.*field = value;
            setParams(p);
        }

        /** \brief Builds the inner problem (checker, motion validator, goal) for the outer problem's goal. */
        bool prepareInner();
        /** \brief Scans at \e pose and adds what it saw to the maps. */
        void scanAt(const Pose2 &pose);
        /** \brief An exact inner solution from \e pose within \e factor times the inner budget (innerIterations
            evaluations if set, else innerTime seconds), or no poses. */
        std::vector<Pose2> planFrom(const Pose2 &pose, double factor,
                                    const ompl::base::PlannerTerminationCondition &ptc);
        /** \brief Drives a prefix of \e plan from the last executed pose; returns the distance driven. */
        double drive(const std::vector<Pose2> &plan);
        /** \brief Backs straight away from the nearest seen point while that gains clearance, up to the margin
            (a scan showed a point inside it); returns the distance moved. */
        double escape();
        /** \brief True iff the outer goal is satisfied at \e pose; \e distance receives the goal distance. */
        bool goalSatisfied(const Pose2 &pose, double *distance = nullptr) const;
        /** \brief Edge-offset distance from the footprint at \e pose to the nearest seen point or wall, capped at
            the margin. */
        double clearanceAt(const Pose2 &pose) const;
        /** \brief The margin usable at \e pose: the configured one, or less if seen points are nearer. */
        double marginAt(const Pose2 &pose) const;
        void declareParams();

        RecedingHorizonParams params_;  // first: the members below are built from it
        ompl::base::PlannerPtr inner_;
        ompl::base::SpaceInformationPtr innerSi_;
        ompl::base::ProblemDefinitionPtr innerPdef_;
        std::shared_ptr<SeenObstacleValidityChecker> innerChecker_;
        std::shared_ptr<SeenObstacleMap> seen_;
        std::unique_ptr<SeenFreeSpace> free_;
        std::vector<Eigen::Vector2d> freeSamples_;
        SensorPtr sensor_;
        Footprint footprint_{RobotDescription{}.footprint};
        Box2 bounds_;
        std::vector<Pose2> executed_;
        std::vector<std::size_t> cycleStarts_;                    ///< index in executed_ where each cycle started
        std::shared_ptr<ompl::geometric::PathGeometric> driven_;  ///< executed_ as the solution path
        RecedingHorizonStats stats_;
        std::atomic<int> progressCycles_{0};
    };
}  // namespace ompl_frtree

#endif
