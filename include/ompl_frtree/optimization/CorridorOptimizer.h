#ifndef OMPL_FRTREE_OPTIMIZATION_CORRIDOR_OPTIMIZER_
#define OMPL_FRTREE_OPTIMIZATION_CORRIDOR_OPTIMIZER_

#include <cmath>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/geometry/Pose2.h"
#include "ompl_frtree/geometry/Robot.h"
#include "ompl_frtree/optimization/CorridorNlp.h"
#include "ompl_frtree/optimization/Trajectory.h"

namespace ompl_frtree
{
    /** \brief Parameters of the corridor trajectory optimization (defaults tuned for 0.5-1 m wide forest corridors
        and Debian's Ipopt 3.11 with MUMPS, see the optimization notes). */
    struct OptimizerParams
    {
        /** \brief Knot count: N = ceil(reference length / knotSpacing + reference rotation / knotYawSpacing),
            clamped to [minSteps, maxSteps] and raised to what the corridor needs (one step per region, one more
            with a fixed goal). Knots are 0..N. */
        double knotSpacing{0.2};     ///< m of reference path per step
        double knotYawSpacing{0.4};  ///< rad of reference rotation per step
        int minSteps{10};            ///< lower bound on N
        int maxSteps{30};            ///< upper bound on N

        /** \brief Horizon rule: each reference segment gets the longer of its length at nominalSpeedRatio *
            maxSpeed and its rotation at nominalYawRateRatio * maxYawRate; T = max(minHorizon, sum), dt = T / N.
            Knots are distributed over the regions in the same proportions. */
        double nominalSpeedRatio{0.5};
        double nominalYawRateRatio{0.5};  ///< nominal yaw rate as a fraction of maxYawRate (see above)
        double minHorizon{1.0};           ///< s

        /** \brief Cost weights. */
        CostWeights weights;

        /** \brief Every containment row is tightened by margin (m); after a failed dense check the margin grows
            by marginGrowth and the problem is re-solved from the last solution, at most maxRetries times (the same
            budget also covers re-solves after an omitted row turned out violated). */
        double margin{0.005};
        double marginGrowth{0.01};  ///< added to the margin after a failed dense check (m)
        int maxRetries{3};          ///< re-solves per solve() call after the first

        /** \brief Unicycle only: a row of the first region that the start footprint is nearer than margin +
            startRoom is tightened only to the start's slack less startRoom (never below 0, the region itself). A
            unicycle at rest with a side along a region's edge can leave it only by turning while it drives, which
            swings a corner towards the edge: it needs room there, which a margin the start does not have would take
            away. (An omnidirectional robot slides straight off.) */
        double startRoom{0.0025};  ///< m

        /** \brief A (knot, region row, footprint vertex) containment constraint is used only if the vertex's
            slack, estimated at the knot's initial position with the heading free within +-filterYawWindow of the
            initial heading, is at most rowFilterDistance: constraints farther away cannot bind. After each solve
            every row of every assigned region is checked at every knot, and violated ones are added (re-solve). */
        double rowFilterDistance{0.3};  ///< m
        double filterYawWindow{0.4};    ///< rad

        /** \brief Dense check resolution: position (m) and yaw (rad) steps between checked poses. */
        double denseStep{0.01};
        double denseYawStep{M_PI / 180.0};  ///< yaw step of the dense check (rad), 1 degree

        /** \brief Reference hand-overs (see ReferenceOptions): the footprint slack at the intersection's centroid
            above which the bisector heading is kept (m), and the heading search step and range (rad). */
        double handOverComfortSlack{0.05};
        double handOverYawStep{M_PI / 36.0};  ///< heading search step at a tight hand-over (rad), 5 degrees
        double handOverYawRange{M_PI / 2.0};  ///< heading search range (+-) around the bisector (rad)

        /** \brief Cold starts: elastic smoothing of the reference knots (CorridorReference::smooth), sweeps and
            the clearance kept from region boundaries as a fraction of the footprint's minimum width. */
        int smoothingSweeps{20};
        double smoothingClearance{0.5};  ///< clearance from region boundaries, times the minimum width

        /** \brief Unicycle only: allow negative forward speed. */
        bool allowReverse{true};

        /** \brief Omnidirectional only: a cold solve that fails is tried once more from a pivoting reference
            (ReferenceOptions::pivot), which lies in the corridor by construction. Off by default: FRTree's
            navigation with it was measured no better (docs/benchmarks.md, "Shorter sequences and a second start for
            the optimizer"). */
        bool pivotRetry{false};

        /** \brief Ipopt: iteration limit, CPU-time limit (s) and print level. Solves are bounded by iterations
            alone by default (maxCpuTime 0: no CPU-time limit), so no outcome depends on the machine's load. */
        int maxIterations{100};
        double maxCpuTime{0.0};  ///< Ipopt max_cpu_time per solve (s); 0: none
        int printLevel{0};       ///< Ipopt print_level (0: silent)

        /** \brief Ipopt termination: overall (scaled) tolerance, and the unscaled dual infeasibility,
            complementarity and constraint violation bounds. Only feasibility must be tight (the dense check
            verifies the result); loose optimality saves a third of the iterations, and an unconverged barrier
            leaves slightly more clearance rather than less. */
        double tolerance{1e-2};
        double dualInfeasibilityTolerance{0.1};  ///< Ipopt dual_inf_tol
        double complementarityTolerance{1e-2};   ///< Ipopt compl_inf_tol
        double constraintTolerance{1e-6};        ///< Ipopt constr_viol_tol (and acceptable_constr_viol_tol)
        double acceptableTolerance{1e-1};        ///< Ipopt acceptable_tol: "solved to acceptable level" counts

        /** \brief Linear algebra: MUMPS pivot order (0 = AMD, cheapest here) and workspace over its estimate (%;
            Ipopt's default 1000 makes every factorization allocate and fault in ten times the memory it needs,
            which cost a third of the time here; Ipopt raises it by itself if MUMPS runs short). Ipopt's
            fast_step_computation (no residual check, no iterative refinement) is always on, and the least-squares
            estimate of the initial multipliers off: each saved a factorization per solve or per iteration. */
        int mumpsPivotOrder{0};
        int mumpsMemPercent{10};  ///< Ipopt mumps_mem_percent (%)

        /** \brief Initial barrier parameter from the corridor reference, and from a previous solution. */
        double coldStartMu{1e-2};
        double warmStartMu{1e-3};  ///< mu_init when starting from a previous solution

        /** \brief A re-solve within one solve() call (added constraints or a larger margin) starts from the last
            solution and its multipliers (Ipopt's warm_start_init_point) with this barrier parameter, and pushes the
            start only this far from its bounds. */
        double resolveMu{1e-4};
        double resolvePush{1e-6};  ///< Ipopt warm_start_*_bound_push and _frac of a re-solve
    };

    /** \brief One corridor optimization problem (paper Eq. 1). */
    struct CorridorProblem
    {
        /** \brief Fixed start pose q_0. */
        Pose2 start;

        /** \brief Current body-frame velocity (vx, vy, yaw rate): the smoothness cost and the acceleration limits
            start from it. */
        Eigen::Vector3d startVelocity{0.0, 0.0, 0.0};

        /** \brief The ordered convex regions Q_0..Q_{m-1}; consecutive regions must overlap. */
        std::vector<ConvexPolygon> corridor;

        /** \brief The target (intermediate goal) position: only in the cost (it may itself be unsafe). */
        Eigen::Vector2d target{0.0, 0.0};

        /** \brief Optional fixed final pose (path post-processing: the path must still end at its goal state); it
            must lie in the last region. */
        std::optional<Pose2> goal;

        /** \brief Optional hint, one pose per consecutive pair of regions: pose i should lie in Q_i n Q_{i+1}
            (e.g. the input path's pose there when post-processing). The reference then passes through these poses
            instead of the intersections' centroids; they are not required to be feasible. */
        std::vector<Pose2> handOverPoses;
    };

    /** \brief Outcome of CorridorOptimizer::solve(). */
    struct OptimizationResult
    {
        /** \brief True iff a trajectory was found and passed the dense corridor check. */
        bool success{false};

        /** \brief The trajectory (empty unless success). */
        Trajectory trajectory;

        /** \brief "solved" on success, else what went wrong (bad input names the field and region). */
        std::string message;

        /** \brief Ipopt iterations over all solves of this call. */
        int iterations{0};

        /** \brief Wall time of the whole call (ms). */
        double solveTimeMs{0.0};

        /** \brief Certified containment slack of the trajectory (CorridorCheck::minSlack, m); -infinity if none. */
        double minSlack{-INFINITY};

        /** \brief Number of Ipopt solves (1 + re-solves). */
        int solves{0};

        /** \brief Constraints of the last NLP solved (dynamics, speed, containment). */
        int constraints{0};
    };

    /** \brief Geometry-aware trajectory optimization through a corridor of convex regions with Ipopt (exact
        Hessian): the whole footprint, not a point, stays inside the regions (see CorridorNlp for the NLP).

        Knots are assigned monotonically to the regions in proportion to the reference's nominal time in each
        (CorridorReference); hand-over knots lie in both neighbouring regions, so consecutive knots always share one
        convex region. A cold start begins at the reference, pulled tight by elastic smoothing; a warm start at the
        given previous trajectory, shifted to the new start. Only containment constraints that can bind are passed
        to Ipopt; after each solve every row is checked at every knot and violated ones are added, and the motion
        is checked densely (checkInCorridor). A failed check grows the margin. Each such re-solve starts from the
        last solution and its multipliers. A unicycle's reference drives forward; where that fails and it may
        reverse (allowReverse), the problem is solved once more from a reference that backs up where the way lies
        behind it (a spot too tight to turn round in); with pivotRetry an omnidirectional robot's cold solve that
        fails is tried once more from a reference that turns only where the footprint fits the turn. Success is never
        reported for a trajectory that leaves the corridor.

        Bad input (empty corridor, an empty region, disjoint consecutive regions, the start footprint outside the
        first region, a goal outside the last, NaN anywhere) never throws: solve() returns success = false with a
        message naming the problem, so a planner can call it in its loop. So does a corridor the robot cannot fit
        (a region or consecutive intersection narrower than its minimum width plus margins). Only the constructor
        throws (std::invalid_argument) for invalid limits or parameters. One instance is not safe for concurrent
        solve() calls (it keeps one Ipopt application); use one per thread. */
    class CorridorOptimizer
    {
    public:
        /** \brief Throws std::invalid_argument naming the parameter when a limit or parameter is invalid. */
        CorridorOptimizer(const Footprint &footprint, RobotModel model, double maxSpeed, double maxYawRate,
                          const OptimizerParams &params = OptimizerParams());

        /** \brief The robot's footprint, model, speed and acceleration limits: every trajectory keeps consecutive
            controls within the acceleration limits (from the problem's start velocity on) and ends at a velocity
            it can stop from within them, so the robot can come to rest at its last knot (CorridorNlpSetup). */
        explicit CorridorOptimizer(const RobotDescription &robot, const OptimizerParams &params = OptimizerParams());
        ~CorridorOptimizer();
        CorridorOptimizer(const CorridorOptimizer &) = delete;
        CorridorOptimizer &operator=(const CorridorOptimizer &) = delete;

        /** \brief Optimize a trajectory for \e problem; start from \e warmStart (a previous solution, shifted in
            time to the knot nearest the new start) when given, else from the corridor reference. */
        OptimizationResult solve(const CorridorProblem &problem, const Trajectory *warmStart = nullptr);

        /** \brief A stop request (e.g. a planner termination condition), asked at every Ipopt iteration and
            before every re-solve: once it returns true, solve() ends with success false and the message
            "stopped". Ipopt is otherwise bounded by iterations alone. None by default. */
        void setStopRequest(std::function<bool()> stop);

        /** \brief The reason \e problem cannot be solved as posed (empty when it is well formed). */
        std::string validate(const CorridorProblem &problem) const;

        /** \brief The footprint. */
        const Footprint &footprint() const;

        /** \brief The robot model. */
        RobotModel model() const;

        /** \brief The parameters. */
        const OptimizerParams &params() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_frtree

#endif
