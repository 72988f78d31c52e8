#include "ompl_frtree/optimization/CorridorOptimizer.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <array>
#include <chrono>
#include <limits>
#include <map>
#include <cstdio>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "ompl_frtree/optimization/CorridorReference.h"
#include "ompl_frtree/geometry/Segment.h"

namespace ompl_frtree
{
    namespace
    {
        /** \brief Ipopt's multipliers at the end of a solve: bounds (lower, upper) and constraints. */
        struct Duals
        {
            std::vector<double> lower, upper, constraints;
        };

        /** \brief The NLP as Ipopt sees it: a thin adapter over CorridorNlp. Starts from \e initial, and from
            \e duals when Ipopt asks for multipliers (warm_start_init_point). */
        class IpoptAdapter : public Ipopt::TNLP
        {
        public:
            IpoptAdapter(const CorridorNlp &nlp, std::vector<double> initial, const Duals *duals,
                         const std::function<bool()> &stop)
                : nlp_(nlp), initial_(std::move(initial)), startDuals_(duals), stop_(stop)
            {
            }

            /** \brief False (Ipopt stops with User_Requested_Stop) once the stop request fires. */
            bool intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                       Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                       Ipopt::Index, const Ipopt::IpoptData *,
                                       Ipopt::IpoptCalculatedQuantities *) override
            {
                stopped_ = stop_ && stop_();
                return !stopped_;
            }

            /** \brief Whether the stop request ended the solve. */
            bool stopped() const { return stopped_; }

            bool get_nlp_info(Ipopt::Index &n, Ipopt::Index &m, Ipopt::Index &nnzJac, Ipopt::Index &nnzHess,
                              IndexStyleEnum &style) override
            {
                n = nlp_.numVariables();
                m = nlp_.numConstraints();
                nnzJac = static_cast<Ipopt::Index>(nlp_.jacobianRows().size());
                nnzHess = static_cast<Ipopt::Index>(nlp_.hessianRows().size());
                style = C_STYLE;
                return true;
            }

            bool get_bounds_info(Ipopt::Index, Ipopt::Number *xl, Ipopt::Number *xu, Ipopt::Index, Ipopt::Number *gl,
                                 Ipopt::Number *gu) override
            {
                nlp_.bounds(xl, xu, gl, gu);
                return true;
            }

            bool get_starting_point(Ipopt::Index, bool initX, Ipopt::Number *x, bool initZ, Ipopt::Number *zL,
                                    Ipopt::Number *zU, Ipopt::Index, bool initLambda, Ipopt::Number *lambda) override
            {
                if (initX)
                    std::copy(initial_.begin(), initial_.end(), x);
                if ((initZ || initLambda) && startDuals_ == nullptr)
                    return false;
                if (initZ)
                {
                    std::copy(startDuals_->lower.begin(), startDuals_->lower.end(), zL);
                    std::copy(startDuals_->upper.begin(), startDuals_->upper.end(), zU);
                }
                if (initLambda)
                    std::copy(startDuals_->constraints.begin(), startDuals_->constraints.end(), lambda);
                return true;
            }

            bool eval_f(Ipopt::Index, const Ipopt::Number *x, bool, Ipopt::Number &f) override
            {
                f = nlp_.objective(x);
                return true;
            }

            bool eval_grad_f(Ipopt::Index, const Ipopt::Number *x, bool, Ipopt::Number *grad) override
            {
                nlp_.gradient(x, grad);
                return true;
            }

            bool eval_g(Ipopt::Index, const Ipopt::Number *x, bool, Ipopt::Index, Ipopt::Number *g) override
            {
                nlp_.constraints(x, g);
                return true;
            }

            bool eval_jac_g(Ipopt::Index, const Ipopt::Number *x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index *rows,
                            Ipopt::Index *cols, Ipopt::Number *values) override
            {
                if (values == nullptr)
                    copyStructure(nlp_.jacobianRows(), nlp_.jacobianCols(), rows, cols);
                else
                    nlp_.jacobianValues(x, values);
                return true;
            }

            bool eval_h(Ipopt::Index, const Ipopt::Number *x, bool, Ipopt::Number objFactor, Ipopt::Index,
                        const Ipopt::Number *lambda, bool, Ipopt::Index, Ipopt::Index *rows, Ipopt::Index *cols,
                        Ipopt::Number *values) override
            {
                if (values == nullptr)
                    copyStructure(nlp_.hessianRows(), nlp_.hessianCols(), rows, cols);
                else
                    nlp_.hessianValues(x, objFactor, lambda, values);
                return true;
            }

            void finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number *x, const Ipopt::Number *zL,
                                   const Ipopt::Number *zU, Ipopt::Index m, const Ipopt::Number *,
                                   const Ipopt::Number *lambda, Ipopt::Number, const Ipopt::IpoptData *,
                                   Ipopt::IpoptCalculatedQuantities *) override
            {
                solution_.assign(x, x + n);
                duals_.lower.assign(zL, zL + n);
                duals_.upper.assign(zU, zU + n);
                duals_.constraints.assign(lambda, lambda + m);
            }

            /** \brief The last iterate Ipopt reported (empty if none). */
            const std::vector<double> &solution() const { return solution_; }

            /** \brief Its multipliers. */
            const Duals &duals() const { return duals_; }

        private:
            static void copyStructure(const std::vector<int> &r, const std::vector<int> &c, Ipopt::Index *rows,
                                      Ipopt::Index *cols)
            {
                std::copy(r.begin(), r.end(), rows);
                std::copy(c.begin(), c.end(), cols);
            }

            const CorridorNlp &nlp_;
            std::vector<double> initial_;
            const Duals *startDuals_;
            const std::function<bool()> &stop_;
            bool stopped_{false};
            std::vector<double> solution_;
            Duals duals_;
        };

        /** \brief The containment multipliers of the last solve by constraint, so a re-solve with more constraints
            starts from them (the added ones from zero). The other constraints and the variables do not change
            between re-solves. */
        class ContainmentDuals
        {
        public:
            void remember(const std::set<std::array<int, 4>> &selected, int shared, const Duals &duals)
            {
                byKey_.clear();
                int index = shared;
                for (const std::array<int, 4> &key : selected)
                    byKey_[key] = duals.constraints[index++];
            }

            void restore(const std::set<std::array<int, 4>> &selected, int shared, Duals &duals) const
            {
                duals.constraints.resize(shared);
                for (const std::array<int, 4> &key : selected)
                {
                    const auto it = byKey_.find(key);
                    duals.constraints.push_back(it == byKey_.end() ? 0.0 : it->second);
                }
            }

        private:
            std::map<std::array<int, 4>, double> byKey_;
        };

        /** \brief A constraint left out by the filter counts as violated below margin - kViolation (m). */
        constexpr double kViolation = 1e-6;

        /** \brief Ipopt's return status as text. */
        std::string statusName(Ipopt::ApplicationReturnStatus status)
        {
            switch (status)
            {
                case Ipopt::Solve_Succeeded:
                    return "solve succeeded";
                case Ipopt::Solved_To_Acceptable_Level:
                    return "solved to acceptable level";
                case Ipopt::Infeasible_Problem_Detected:
                    return "infeasible problem detected";
                case Ipopt::Search_Direction_Becomes_Too_Small:
                    return "search direction becomes too small";
                case Ipopt::Diverging_Iterates:
                    return "diverging iterates";
                case Ipopt::Maximum_Iterations_Exceeded:
                    return "maximum iterations exceeded";
                case Ipopt::Maximum_CpuTime_Exceeded:
                    return "maximum CPU time exceeded";
                case Ipopt::Restoration_Failed:
                    return "restoration failed";
                case Ipopt::Error_In_Step_Computation:
                    return "error in step computation";
                default:
                    return "Ipopt status " + std::to_string(static_cast<int>(status));
            }
        }

        bool isFinite(const ConvexPolygon &polygon)
        {
            for (const Eigen::Vector2d &v : polygon.vertices())
                if (!v.allFinite())
                    return false;
            for (const HalfPlane &h : polygon.halfPlanes())
                if (!h.normal.allFinite() || !std::isfinite(h.offset))
                    return false;
            return true;
        }

        std::string formatWidth(double width)
        {
            char buffer[32];
            std::snprintf(buffer, sizeof(buffer), "%.3f m", width);
            return buffer;
        }

        /** \brief Yaws of \e knots unwrapped into a continuous sequence starting at \e firstYaw. */
        void unwrapYaws(std::vector<Pose2> &knots, double firstYaw)
        {
            double previous = firstYaw;
            for (Pose2 &pose : knots)
            {
                pose.yaw = previous + angleDifference(pose.yaw, previous);
                previous = pose.yaw;
            }
        }

        /** \brief Time on \e trajectory (s) of the point nearest \e p on its knot polyline. */
        double nearestTime(const Trajectory &trajectory, const Eigen::Vector2d &p)
        {
            double bestTime = 0.0, bestDistance = std::numeric_limits<double>::infinity();
            const std::vector<Pose2> &knots = trajectory.knots;
            for (std::size_t k = 0; k + 1 < knots.size(); ++k)
            {
                const Eigen::Vector2d a = knots[k].position(), b = knots[k + 1].position();
                const double t = nearestSegmentParameter(p, a, b);
                const double distance = (a + t * (b - a) - p).norm();
                if (distance < bestDistance)
                {
                    bestDistance = distance;
                    bestTime = (static_cast<double>(k) + t) * trajectory.dt;
                }
            }
            return bestTime;
        }

        /** \brief The containment constraints in use: (knot, region, row, footprint vertex). */
        using ConstraintSet = std::set<std::array<int, 4>>;

        /** \brief max over yaw in [yaw - window, yaw + window] of normal . R(yaw) v (normal of unit length). */
        double maxRotatedProjection(const Eigen::Vector2d &normal, const Eigen::Vector2d &v, double yaw, double window)
        {
            const double phase =
                std::abs(wrapAngle(std::atan2(normal.y(), normal.x()) - std::atan2(v.y(), v.x()) - yaw));
            return v.norm() * (phase <= window ? 1.0 : std::cos(phase - window));
        }
    }  // namespace

    struct CorridorOptimizer::Impl
    {
        Footprint footprint;
        RobotModel model;
        double maxSpeed;
        double maxYawRate;
        double maxAcceleration{INFINITY};
        double maxYawAcceleration{INFINITY};
        OptimizerParams params;
        Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
        std::function<bool()> stop;

        Impl(const Footprint &f, RobotModel m, double v, double w, const OptimizerParams &p)
            : footprint(f), model(m), maxSpeed(v), maxYawRate(w), params(p)
        {
        }

        void initializeIpopt();
        std::string checkFit(const CorridorProblem &problem) const;
        std::vector<Pose2> warmKnots(const Trajectory &warm, const CorridorProblem &problem, double dt,
                                     const std::vector<Pose2> &reference) const;
        struct Schedule;
        bool selectRows(const CorridorProblem &problem, const Schedule &s, std::size_t lastFree, double yawWindow,
                        double margin, ConstraintSet &selected) const;
        std::vector<double> startRowLimits(const CorridorProblem &problem) const;
        std::vector<double> initialPoint(const CorridorNlp &nlp, const std::vector<Pose2> &knots) const;
        bool runIpopt(const CorridorNlp &nlp, std::vector<double> &z, bool warm, Duals &duals, bool useDuals,
                      OptimizationResult &result);

        /** \brief Knot count, time step, region assignment and initial knots of one problem. */
        struct Schedule
        {
            int steps{0};
            double dt{0.0};
            std::vector<RegionAssignment> assignment;
            std::vector<Pose2> knots;
            std::vector<double> startRowLimits;  ///< the first region's rows' maxMargin (OptimizerParams::startRoom)

            /** \brief The most row \e row of region \e region is tightened. */
            double maxMargin(int region, int row) const { return region == 0 ? startRowLimits[row] : INFINITY; }
        };
        Schedule schedule(const CorridorProblem &problem, const Trajectory *warmStart, bool reversible,
                          bool pivot) const;
        CorridorNlpSetup nlpSetup(const CorridorProblem &problem, const Schedule &s) const;
        OptimizationResult solve(const CorridorProblem &problem, const Trajectory *warmStart);
        OptimizationResult solveScheduled(const CorridorProblem &problem, const Trajectory *warmStart, bool reversible,
                                          bool pivot = false);
    };

    void CorridorOptimizer::Impl::initializeIpopt()
    {
        app = IpoptApplicationFactory();
        Ipopt::SmartPtr<Ipopt::OptionsList> options = app->Options();
        options->SetIntegerValue("print_level", params.printLevel);
        options->SetStringValue("sb", "yes");
        options->SetIntegerValue("max_iter", params.maxIterations);
        options->SetNumericValue("tol", params.tolerance);
        options->SetNumericValue("dual_inf_tol", params.dualInfeasibilityTolerance);
        options->SetNumericValue("compl_inf_tol", params.complementarityTolerance);
        options->SetNumericValue("constr_viol_tol", params.constraintTolerance);
        options->SetNumericValue("acceptable_tol", params.acceptableTolerance);
        options->SetNumericValue("acceptable_constr_viol_tol", params.constraintTolerance);
        options->SetStringValue("fast_step_computation", "yes");
        options->SetNumericValue("constr_mult_init_max", 0.0);
        for (const char *push : {"warm_start_bound_push", "warm_start_bound_frac", "warm_start_slack_bound_push",
                                 "warm_start_slack_bound_frac", "warm_start_mult_bound_push"})
            options->SetNumericValue(push, params.resolvePush);
        if (params.maxCpuTime > 0.0)
            options->SetNumericValue("max_cpu_time", params.maxCpuTime);
        options->SetStringValue("hessian_approximation", "exact");
        options->SetStringValue("linear_solver", "mumps");
        options->SetIntegerValue("mumps_pivot_order", params.mumpsPivotOrder);
        options->SetIntegerValue("mumps_mem_percent", params.mumpsMemPercent);
        if (app->Initialize("") != Ipopt::Solve_Succeeded)  // "": read no ipopt.opt from the working directory
            throw std::runtime_error("CorridorOptimizer: Ipopt failed to initialize");
    }

    std::string CorridorOptimizer::validate(const CorridorProblem &problem) const
    {
        const std::vector<ConvexPolygon> &corridor = problem.corridor;
        if (corridor.empty())
            return "corridor is empty";
        if (!problem.start.isFinite())
            return "start pose is not finite";
        if (!problem.startVelocity.allFinite())
            return "start velocity is not finite";
        if (!problem.target.allFinite())
            return "target is not finite";
        if (problem.goal && !problem.goal->isFinite())
            return "goal pose is not finite";
        if (!problem.handOverPoses.empty() && problem.handOverPoses.size() + 1 != corridor.size())
            return "handOverPoses has " + std::to_string(problem.handOverPoses.size()) + " poses for " +
                   std::to_string(corridor.size()) + " regions (needs one fewer)";
        for (const Pose2 &pose : problem.handOverPoses)
            if (!pose.isFinite())
                return "a hand-over pose is not finite";
        for (std::size_t i = 0; i < corridor.size(); ++i)
        {
            if (!isFinite(corridor[i]))
                return "corridor region " + std::to_string(i) + " is not finite";
            if (corridor[i].isEmpty())
                return "corridor region " + std::to_string(i) + " is empty";
        }
        for (std::size_t i = 0; i + 1 < corridor.size(); ++i)
            if (!corridor[i].overlaps(corridor[i + 1]))
                return "corridor regions " + std::to_string(i) + " and " + std::to_string(i + 1) + " do not overlap";
        if (corridor.front().footprintSlack(impl_->footprint, problem.start) < 0.0)
            return "start footprint is outside corridor region 0";
        if (problem.goal && corridor.back().footprintSlack(impl_->footprint, *problem.goal) < 0.0)
            return "goal footprint is outside corridor region " + std::to_string(corridor.size() - 1);
        return "";
    }

    std::string CorridorOptimizer::Impl::checkFit(const CorridorProblem &problem) const
    {
        const std::vector<ConvexPolygon> &corridor = problem.corridor;
        const double needed = footprint.minimumWidth() + 2.0 * params.margin;
        const std::string robot = " than the robot's minimum width plus margins (" + formatWidth(needed) + ")";
        for (std::size_t i = 0; i < corridor.size(); ++i)
        {
            const double width = corridor[i].minimumWidth();
            if (width < needed)
                return "corridor region " + std::to_string(i) + " is narrower (" + formatWidth(width) + ")" + robot;
        }
        for (std::size_t i = 0; i + 1 < corridor.size(); ++i)
        {
            const double width = corridor[i].intersection(corridor[i + 1]).minimumWidth();
            if (width < needed)
                return "intersection of corridor regions " + std::to_string(i) + " and " + std::to_string(i + 1) +
                       " is narrower (" + formatWidth(width) + ")" + robot;
        }
        return "";
    }

    std::vector<Pose2> CorridorOptimizer::Impl::warmKnots(const Trajectory &warm, const CorridorProblem &problem,
                                                          double dt, const std::vector<Pose2> &reference) const
    {
        // The previous solution from the point nearest the new start on; where it ends, blend into the end of the
        // reference so the guess still reaches towards the target.
        const double t0 = nearestTime(warm, problem.start.position());
        const int steps = static_cast<int>(reference.size()) - 1;
        std::vector<Pose2> knots(steps + 1);
        knots[0] = problem.start;
        int lastCovered = 0;
        for (int k = 1; k <= steps; ++k)
        {
            const double t = t0 + k * dt;
            if (t > warm.duration())
                break;
            knots[k] = warm.poseAt(t);
            lastCovered = k;
        }
        const Pose2 from = knots[lastCovered];
        for (int k = lastCovered + 1; k <= steps; ++k)
        {
            const double s = static_cast<double>(k - lastCovered) / (steps - lastCovered);
            knots[k] = Pose2(from.position() + s * (reference.back().position() - from.position()),
                             from.yaw + s * angleDifference(reference.back().yaw, from.yaw));
        }
        if (problem.goal)
            knots[steps] = reference.back();
        unwrapYaws(knots, problem.start.yaw);
        return knots;
    }

    std::vector<double> CorridorOptimizer::Impl::startRowLimits(const CorridorProblem &problem) const
    {
        // An omnidirectional robot can slide straight off a side: it keeps the whole margin.
        std::vector<double> limits(problem.corridor.front().halfPlanes().size(), INFINITY);
        if (model == RobotModel::Omnidirectional)
            return limits;
        limits.clear();
        for (const HalfPlane &h : problem.corridor.front().halfPlanes())
        {
            double slack = INFINITY;
            for (const Eigen::Vector2d &v : footprint.vertices())
                slack = std::min(slack, h.slack(problem.start.transform(v)));
            limits.push_back(slack < params.margin + params.startRoom ? std::max(0.0, slack - params.startRoom)
                                                                      : INFINITY);
        }
        return limits;
    }

    bool CorridorOptimizer::Impl::selectRows(const CorridorProblem &problem, const Schedule &s, std::size_t lastFree,
                                             double yawWindow, double margin, ConstraintSet &selected) const
    {
        // A (knot, row, vertex) constraint can bind only if the vertex can get near the row: estimate its slack
        // from the knot's pose, letting the heading vary by yawWindow. With a margin, only rows violated below it
        // (less kViolation) are added; with -infinity, every row the estimate keeps.
        const std::vector<Eigen::Vector2d> &vertices = footprint.vertices();
        const std::vector<RegionAssignment> &assignment = s.assignment;
        const std::vector<Pose2> &knots = s.knots;
        bool added = false;
        for (std::size_t k = 1; k <= lastFree; ++k)
            for (int r = assignment[k].first; r <= assignment[k].last; ++r)
            {
                const std::vector<HalfPlane> &planes = problem.corridor[r].halfPlanes();
                for (std::size_t j = 0; j < planes.size(); ++j)
                {
                    const double violatedBelow = std::min(margin, s.maxMargin(r, static_cast<int>(j))) - kViolation;
                    const double positionSlack = planes[j].slack(knots[k].position());
                    for (std::size_t i = 0; i < vertices.size(); ++i)
                    {
                        const double estimate = positionSlack - maxRotatedProjection(planes[j].normal, vertices[i],
                                                                                     knots[k].yaw, yawWindow);
                        const bool violated =
                            positionSlack - planes[j].normal.dot(Eigen::Rotation2Dd(knots[k].yaw) * vertices[i]) <
                            violatedBelow;
                        if (estimate <= params.rowFilterDistance && (margin == -INFINITY || violated))
                            added |= selected.insert({static_cast<int>(k), r, static_cast<int>(j), static_cast<int>(i)})
                                         .second;
                    }
                }
            }
        return added;
    }

    std::vector<double> CorridorOptimizer::Impl::initialPoint(const CorridorNlp &nlp,
                                                              const std::vector<Pose2> &knots) const
    {
        std::vector<Eigen::Vector3d> controls = nlp.inverseDynamics(knots);
        for (Eigen::Vector3d &u : controls)
        {
            u.x() = std::clamp(u.x(), -maxSpeed, maxSpeed);
            u.y() = std::clamp(u.y(), -maxSpeed, maxSpeed);
            u.z() = std::clamp(u.z(), -maxYawRate, maxYawRate);
        }
        return nlp.pack(knots, controls);
    }

    bool CorridorOptimizer::Impl::runIpopt(const CorridorNlp &nlp, std::vector<double> &z, bool warm, Duals &duals,
                                           bool useDuals, OptimizationResult &result)
    {
        // A small initial barrier parameter keeps Ipopt near a good starting point instead of pushing it to the
        // analytic centre first; with the multipliers of the previous solve it can start almost where it stopped.
        Ipopt::SmartPtr<Ipopt::OptionsList> options = app->Options();
        options->SetNumericValue("mu_init", useDuals ? params.resolveMu
                                            : warm   ? params.warmStartMu
                                                     : params.coldStartMu);
        options->SetStringValue("warm_start_init_point", useDuals ? "yes" : "no");
        Ipopt::SmartPtr<IpoptAdapter> adapter = new IpoptAdapter(nlp, z, useDuals ? &duals : nullptr, stop);
        const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::GetRawPtr(adapter));
        ++result.solves;
        if (Ipopt::IsValid(app->Statistics()))
            result.iterations += app->Statistics()->IterationCount();
        if (!adapter->solution().empty())
        {
            z = adapter->solution();
            duals = adapter->duals();
        }
        if (adapter->stopped())
        {
            result.message = "stopped";
            return false;
        }
        if (status != Ipopt::Solve_Succeeded && status != Ipopt::Solved_To_Acceptable_Level)
        {
            result.message = "Ipopt: " + statusName(status);
            return false;
        }
        return true;
    }

    CorridorOptimizer::Impl::Schedule CorridorOptimizer::Impl::schedule(const CorridorProblem &problem,
                                                                        const Trajectory *warmStart, bool reversible,
                                                                        bool pivot) const
    {
        ReferenceOptions options;
        options.reversible = reversible;
        options.pivot = pivot;
        options.pivotClearance = params.margin;
        options.endClearance = 0.5 * footprint.minimumWidth();
        options.comfortSlack = params.handOverComfortSlack;
        options.yawStep = params.handOverYawStep;
        options.yawRange = params.handOverYawRange;
        const CorridorReference reference(problem, footprint, options);
        Schedule s;
        if (!reference.constructed())
            return s;  // no steps: nothing to solve
        const std::vector<double> durations =
            reference.segmentDurations(params.nominalSpeedRatio * maxSpeed, params.nominalYawRateRatio * maxYawRate);
        double horizon = 0.0;
        for (double d : durations)
            horizon += d;
        // Time to get up to the nominal speeds and back to rest within the acceleration limits (none without).
        const double nominalSpeed = params.nominalSpeedRatio * maxSpeed;
        const double nominalYawRate = params.nominalYawRateRatio * maxYawRate;
        if (std::isfinite(maxAcceleration))
            horizon += nominalSpeed / maxAcceleration;
        if (std::isfinite(maxYawAcceleration))
            horizon += nominalYawRate / maxYawAcceleration;
        horizon = std::max(horizon, params.minHorizon);
        const int regionCount = static_cast<int>(problem.corridor.size());
        const int wanted = static_cast<int>(
            std::ceil(reference.length() / params.knotSpacing + reference.totalRotation() / params.knotYawSpacing));
        s.steps = std::max(std::clamp(wanted, params.minSteps, params.maxSteps), regionCount + (problem.goal ? 1 : 0));
        s.dt = horizon / s.steps;
        const std::vector<int> handOvers = reference.handOverKnots(durations, s.steps, problem.goal.has_value());
        s.assignment = CorridorReference::assignment(handOvers, s.steps);
        s.startRowLimits = startRowLimits(problem);
        s.knots = reference.knots(handOvers, s.steps);
        if (warmStart != nullptr && warmStart->knots.size() >= 2)
            s.knots = warmKnots(*warmStart, problem, s.dt, s.knots);
        else if (!pivot)  // a pivoting reference lies in the corridor as it stands; smoothing could move it out
        {
            unwrapYaws(s.knots, problem.start.yaw);
            CorridorReference::smooth(s.knots, s.assignment, problem.corridor, problem.target, problem.goal.has_value(),
                                      params.smoothingClearance * footprint.minimumWidth(), params.smoothingSweeps);
        }
        return s;
    }

    CorridorNlpSetup CorridorOptimizer::Impl::nlpSetup(const CorridorProblem &problem, const Schedule &s) const
    {
        CorridorNlpSetup setup;
        setup.model = model;
        setup.footprintVertices = footprint.vertices();
        setup.maxSpeed = maxSpeed;
        setup.maxYawRate = maxYawRate;
        setup.maxAcceleration = maxAcceleration;
        setup.maxYawAcceleration = maxYawAcceleration;
        setup.allowReverse = params.allowReverse;
        setup.steps = s.steps;
        setup.dt = s.dt;
        setup.start = problem.start;
        setup.startVelocity = problem.startVelocity;
        setup.target = problem.target;
        if (problem.goal)
            setup.goal = s.knots.back();
        setup.weights = params.weights;
        setup.margin = params.margin;
        return setup;
    }

    OptimizationResult CorridorOptimizer::Impl::solve(const CorridorProblem &problem, const Trajectory *warmStart)
    {
        // A unicycle's reference drives forward; where that fails and it may reverse, a reference that backs up
        // where the way lies behind it (in a tight spot it has no room to turn round first).
        // With pivotRetry an omnidirectional robot whose reference fails starts again from one that is feasible by
        // construction (it turns only where the footprint fits the whole turn): Ipopt, started from a reference
        // that turns the body across a tight region's edge, can end in a local infeasibility although a way exists.
        const bool omnidirectional = model == RobotModel::Omnidirectional;
        OptimizationResult result = solveScheduled(problem, warmStart, omnidirectional);
        if (result.success || result.message == "stopped" ||
            (omnidirectional ? !params.pivotRetry || warmStart != nullptr : !params.allowReverse))
            return result;
        OptimizationResult second = solveScheduled(problem, warmStart, true, omnidirectional);
        second.iterations += result.iterations;
        second.solves += result.solves;
        if (second.success)
            return second;
        result.iterations = second.iterations;
        result.solves = second.solves;
        return result;
    }

    OptimizationResult CorridorOptimizer::Impl::solveScheduled(const CorridorProblem &problem,
                                                               const Trajectory *warmStart, bool reversible, bool pivot)
    {
        OptimizationResult result;
        Schedule s = schedule(problem, warmStart, reversible, pivot);
        if (s.steps == 0)
        {
            result.message = "the footprint fits no turn or hand-over of a pivoting reference";
            return result;
        }
        CorridorNlpSetup setup = nlpSetup(problem, s);
        ConstraintSet selected;
        const std::size_t lastFree = problem.goal ? s.steps - 1 : s.steps;
        selectRows(problem, s, lastFree, params.filterYawWindow, -INFINITY, selected);
        std::vector<double> z;
        Duals duals;
        ContainmentDuals kept;
        for (int attempt = 0; attempt <= params.maxRetries; ++attempt)
        {
            if (stop && stop())
            {
                result.message = "stopped";
                return result;
            }
            setup.containment.clear();
            for (const auto &[k, r, j, i] : selected)
                setup.containment.push_back({k, problem.corridor[r].halfPlanes()[j], i, s.maxMargin(r, j)});
            const CorridorNlp nlp(setup);
            const int shared = nlp.numConstraints() - nlp.numContainmentConstraints();
            if (attempt == 0)
                z = initialPoint(nlp, s.knots);
            else
                kept.restore(selected, shared, duals);
            if (!runIpopt(nlp, z, warmStart != nullptr, duals, attempt > 0, result))
                return result;
            kept.remember(selected, shared, duals);
            std::vector<Eigen::Vector3d> controls;
            nlp.unpack(z.data(), s.knots, controls);
            result.constraints = nlp.numConstraints();
            // Constraints hold to Ipopt's tolerance; one the filter left out may be violated by a wide margin.
            if (selectRows(problem, s, lastFree, 0.0, setup.margin, selected))
            {
                result.message = "a region row omitted by the filter is violated";
                continue;
            }
            Trajectory trajectory{s.knots, controls, s.dt, s.assignment};
            for (Pose2 &pose : trajectory.knots)
                pose.yaw = wrapAngle(pose.yaw);
            const CorridorCheck check =
                checkInCorridor(trajectory, problem.corridor, footprint, params.denseStep, params.denseYawStep);
            result.minSlack = check.minSlack;
            if (check.inside)
            {
                result.success = true;
                result.trajectory = std::move(trajectory);
                result.message = "solved";
                return result;
            }
            std::ostringstream why;
            why << "trajectory leaves the corridor between knots " << check.worstInterval << " and "
                << check.worstInterval + 1 << " (certified slack " << check.minSlack << " m)";
            result.message = why.str();
            setup.margin += params.marginGrowth;
        }
        result.message += " after " + std::to_string(result.solves) + " solves";
        return result;
    }

    CorridorOptimizer::CorridorOptimizer(const Footprint &footprint, RobotModel model, double maxSpeed,
                                         double maxYawRate, const OptimizerParams &params)
        : impl_(std::make_unique<Impl>(footprint, model, maxSpeed, maxYawRate, params))
    {
        auto require = [](bool ok, const char *what)
        {
            if (!ok)
                throw std::invalid_argument(std::string("CorridorOptimizer: ") + what);
        };
        require(maxSpeed > 0.0 && std::isfinite(maxSpeed), "maxSpeed must be positive and finite");
        require(maxYawRate > 0.0 && std::isfinite(maxYawRate), "maxYawRate must be positive and finite");
        require(params.knotSpacing > 0.0, "OptimizerParams::knotSpacing must be positive");
        require(params.knotYawSpacing > 0.0, "OptimizerParams::knotYawSpacing must be positive");
        require(params.minSteps >= 1, "OptimizerParams::minSteps must be at least 1");
        require(params.maxSteps >= params.minSteps, "OptimizerParams::maxSteps must be at least minSteps");
        require(params.nominalSpeedRatio > 0.0 && params.nominalSpeedRatio <= 1.0,
                "OptimizerParams::nominalSpeedRatio must be in (0, 1]");
        require(params.nominalYawRateRatio > 0.0 && params.nominalYawRateRatio <= 1.0,
                "OptimizerParams::nominalYawRateRatio must be in (0, 1]");
        require(params.minHorizon > 0.0, "OptimizerParams::minHorizon must be positive");
        require(params.margin >= 0.0, "OptimizerParams::margin must be non-negative");
        require(params.marginGrowth > 0.0, "OptimizerParams::marginGrowth must be positive");
        require(params.startRoom >= 0.0, "OptimizerParams::startRoom must be non-negative");
        require(params.maxRetries >= 0, "OptimizerParams::maxRetries must be non-negative");
        require(params.rowFilterDistance >= 0.0, "OptimizerParams::rowFilterDistance must be non-negative");
        require(params.filterYawWindow >= 0.0, "OptimizerParams::filterYawWindow must be non-negative");
        require(params.denseStep > 0.0, "OptimizerParams::denseStep must be positive");
        require(params.denseYawStep > 0.0, "OptimizerParams::denseYawStep must be positive");
        require(params.maxIterations >= 1, "OptimizerParams::maxIterations must be at least 1");
        require(params.tolerance > 0.0, "OptimizerParams::tolerance must be positive");
        require(params.acceptableTolerance > 0.0, "OptimizerParams::acceptableTolerance must be positive");
        require(params.dualInfeasibilityTolerance > 0.0,
                "OptimizerParams::dualInfeasibilityTolerance must be positive");
        require(params.complementarityTolerance > 0.0, "OptimizerParams::complementarityTolerance must be positive");
        require(params.constraintTolerance > 0.0, "OptimizerParams::constraintTolerance must be positive");
        require(params.maxCpuTime >= 0.0, "OptimizerParams::maxCpuTime must be non-negative");
        require(params.handOverComfortSlack >= 0.0, "OptimizerParams::handOverComfortSlack must be non-negative");
        require(params.handOverYawStep > 0.0, "OptimizerParams::handOverYawStep must be positive");
        require(params.handOverYawRange >= 0.0, "OptimizerParams::handOverYawRange must be non-negative");
        require(params.mumpsMemPercent >= 0, "OptimizerParams::mumpsMemPercent must be non-negative");
        require(params.smoothingSweeps >= 0, "OptimizerParams::smoothingSweeps must be non-negative");
        require(params.smoothingClearance >= 0.0, "OptimizerParams::smoothingClearance must be non-negative");
        require(params.resolveMu > 0.0, "OptimizerParams::resolveMu must be positive");
        require(params.resolvePush > 0.0, "OptimizerParams::resolvePush must be positive");
        require(params.coldStartMu > 0.0, "OptimizerParams::coldStartMu must be positive");
        require(params.warmStartMu > 0.0, "OptimizerParams::warmStartMu must be positive");
        impl_->initializeIpopt();
    }

    CorridorOptimizer::CorridorOptimizer(const RobotDescription &robot, const OptimizerParams &params)
        : CorridorOptimizer(robot.footprint, robot.model, robot.maxSpeed, robot.maxYawRate, params)
    {
        if (!(robot.maxAcceleration >= 0.0) || !(robot.maxYawAcceleration >= 0.0))
            throw std::invalid_argument(
                "CorridorOptimizer: maxAcceleration and maxYawAcceleration must be non-negative (0: no limit)");
        impl_->maxAcceleration = robot.maxAcceleration > 0.0 ? robot.maxAcceleration : INFINITY;
        impl_->maxYawAcceleration = robot.maxYawAcceleration > 0.0 ? robot.maxYawAcceleration : INFINITY;
    }

    CorridorOptimizer::~CorridorOptimizer() = default;

    OptimizationResult CorridorOptimizer::solve(const CorridorProblem &problem, const Trajectory *warmStart)
    {
        const auto begin = std::chrono::steady_clock::now();
        OptimizationResult result;
        result.message = validate(problem);
        if (result.message.empty() && warmStart != nullptr)
            for (const Pose2 &pose : warmStart->knots)
                if (!pose.isFinite() || !(warmStart->dt > 0.0))
                    result.message = "warm start trajectory is not finite";
        if (result.message.empty())
            result.message = impl_->checkFit(problem);
        if (result.message.empty())
            result = impl_->solve(problem, warmStart);
        result.solveTimeMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count();
        return result;
    }

    const Footprint &CorridorOptimizer::footprint() const
    {
        return impl_->footprint;
    }

    RobotModel CorridorOptimizer::model() const
    {
        return impl_->model;
    }

    const OptimizerParams &CorridorOptimizer::params() const
    {
        return impl_->params;
    }

    void CorridorOptimizer::setStopRequest(std::function<bool()> stop)
    {
        impl_->stop = std::move(stop);
    }
}  // namespace ompl_frtree
