#ifndef OMPL_FRTREE_OPTIMIZATION_CORRIDOR_NLP_
#define OMPL_FRTREE_OPTIMIZATION_CORRIDOR_NLP_

#include <cmath>
#include <optional>
#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"
#include "ompl_frtree/geometry/Pose2.h"
#include "ompl_frtree/geometry/Robot.h"

namespace ompl_frtree
{
    /** \brief Weights of the trajectory cost (paper Eq. 1: the running cost J and the terminal cost phi_T). */
    struct CostWeights
    {
        double speed{1.0};              ///< effort: sum of squared linear velocity components ((m/s)^-2)
        double yawRate{0.2};            ///< effort: sum of squared yaw rates ((rad/s)^-2)
        double speedSmoothness{2.0};    ///< sum of squared differences of consecutive linear velocity components
        double yawRateSmoothness{0.5};  ///< sum of squared differences of consecutive yaw rates
        double terminal{20.0};          ///< squared distance of the last knot to the target (m^-2)
        /** \brief Mean over knots 1..N of the squared distance to the target (m^-2). Small: a strong pull presses
            the knots against the region boundaries and costs iterations (1.0 took half as many again as 0.3). */
        double progress{0.3};
    };

    /** \brief One containment constraint: footprint vertex \e vertex of knot \e knot must satisfy \e halfPlane
        tightened by min(CorridorNlpSetup::margin, maxMargin). */
    struct ContainmentRow
    {
        int knot{0};                 ///< the knot k (0..N)
        HalfPlane halfPlane;         ///< the region row a . x <= b the vertex must satisfy
        int vertex{0};               ///< index into CorridorNlpSetup::footprintVertices
        double maxMargin{INFINITY};  ///< the most this row is tightened (m): none beyond the setup's margin by default
    };

    /** \brief Everything that defines one corridor NLP (built by CorridorOptimizer from a CorridorProblem). */
    struct CorridorNlpSetup
    {
        RobotModel model{RobotModel::Omnidirectional};   ///< omnidirectional (vx, vy, w) or unicycle (v, w)
        std::vector<Eigen::Vector2d> footprintVertices;  ///< body frame
        double maxSpeed{1.0};                            ///< m/s
        double maxYawRate{1.5};                          ///< rad/s
        /** \brief Limits on the change of consecutive controls per second (see RobotDescription): infinite means
            none. With either limit finite the trajectory ends at rest: the last control u_{N-1} is zero (knot N =
            knot N-1), reached within the limits, so the robot can always stop inside the corridor and a plan
            taking over at knot N starts from rest. */
        double maxAcceleration{INFINITY};
        double maxYawAcceleration{INFINITY};           ///< rad/s^2, see maxAcceleration
        bool allowReverse{true};                       ///< unicycle: v in [-maxSpeed, maxSpeed], else [0, maxSpeed]
        int steps{10};                                 ///< N: knots 0..N, controls 0..N-1
        double dt{0.1};                                ///< time step (s)
        Pose2 start;                                   ///< knot 0, fixed
        Eigen::Vector3d startVelocity{0.0, 0.0, 0.0};  ///< body frame (vx, vy, yaw rate): u_{-1} for smoothness
        Eigen::Vector2d target{0.0, 0.0};              ///< only in the cost
        std::optional<Pose2> goal;                     ///< when set, knot N is fixed to it
        /** \brief The cost (see CostWeights). */
        CostWeights weights;
        double margin{0.0};  ///< every containment row is tightened by this much (m), at most by its maxMargin
        /** \brief The containment constraints. Rows of fixed knots (0, and N when the goal is set) are ignored:
            they are constants. */
        std::vector<ContainmentRow> containment;
    };

    /** \brief The trajectory NLP in Ipopt's terms but free of Ipopt types, so it can be tested on its own.

        Variables z = [x_0 y_0 yaw_0 ... x_N y_N yaw_N | u_0 ... u_{N-1}], u_k = (vx, vy, w) body frame for the
        omnidirectional model, (v, w) for the unicycle. Constraints, in this order:
        - dynamics (3N equalities), explicit midpoint-heading Euler in the world frame: with
          phi_k = yaw_k + dt w_k / 2,
          p_{k+1} = p_k + dt R(phi_k) (vx, vy)  (omnidirectional) or p_k + dt v (cos phi_k, sin phi_k)  (unicycle),
          yaw_{k+1} = yaw_k + dt w_k. The chord direction is exact for a constant-control arc;
        - speed (N, omnidirectional only): vx^2 + vy^2 <= maxSpeed^2 (a smooth norm bound; the box
          |vx|, |vy| <= maxSpeed is also given as variable bounds);
        - acceleration (N + 1 each, only when the limits are finite; u_{N-1} is then fixed to zero), for k = 0..N
          with u_{-1} the start velocity and u_N = 0: |linear part of u_k - u_{k-1}|^2 <= (maxAcceleration dt)^2 and
          -maxYawAcceleration dt <= w_k - w_{k-1} <= maxYawAcceleration dt;
        - containment: for each given (knot k, row (a, b), footprint vertex v_i) of a free knot,
          a . (p_k + R(yaw_k) v_i) <= b - margin.
        Control bounds (|w| <= maxYawRate, speed box) and the fixed start (and goal) are variable bounds.
        Cost: see CostWeights. First and second derivatives are exact (closed forms). */
    class CorridorNlp
    {
    public:
        /** \brief Throws std::invalid_argument naming the field when \e setup is inconsistent. */
        explicit CorridorNlp(CorridorNlpSetup setup);

        /** \brief Number of variables. */
        int numVariables() const { return numVariables_; }

        /** \brief Number of constraints. */
        int numConstraints() const { return numConstraints_; }

        /** \brief Number of containment constraints (the last block of constraints). */
        int numContainmentConstraints() const { return static_cast<int>(containment_.size()); }

        /** \brief Controls per step: 3 (omnidirectional) or 2 (unicycle). */
        int controlSize() const { return controlSize_; }

        /** \brief Index of x_k (y_k, yaw_k follow). */
        int stateIndex(int k) const { return 3 * k; }

        /** \brief Index of the first component of u_k. */
        int controlIndex(int k) const { return 3 * (setup_.steps + 1) + controlSize_ * k; }

        /** \brief The setup. */
        const CorridorNlpSetup &setup() const { return setup_; }

        /** \brief Variable and constraint bounds (+-infinity as +-1e20, Ipopt's convention). */
        void bounds(double *xLower, double *xUpper, double *gLower, double *gUpper) const;

        /** \brief The cost at \e z. */
        double objective(const double *z) const;

        /** \brief Gradient of the cost. */
        void gradient(const double *z, double *grad) const;

        /** \brief All constraint values. */
        void constraints(const double *z, double *g) const;

        /** \brief Jacobian sparsity (row, column) pairs, one per non-zero, fixed. */
        const std::vector<int> &jacobianRows() const { return jacRows_; }
        /** \brief The column of each Jacobian non-zero, in the order of jacobianRows(). */
        const std::vector<int> &jacobianCols() const { return jacCols_; }

        /** \brief Jacobian values in the order of jacobianRows(). */
        void jacobianValues(const double *z, double *values) const;

        /** \brief Lower-triangle sparsity (row >= column) of the Hessian of the Lagrangian, fixed. */
        const std::vector<int> &hessianRows() const { return hessRows_; }
        /** \brief The column of each Hessian non-zero, in the order of hessianRows(). */
        const std::vector<int> &hessianCols() const { return hessCols_; }

        /** \brief Values of objFactor * Hess(f) + sum_i lambda_i Hess(g_i), in the order of hessianRows(). */
        void hessianValues(const double *z, double objFactor, const double *lambda, double *values) const;

        /** \brief Pack knot poses (N+1, yaw unwrapped) and body-frame controls (N; vy ignored for the unicycle). */
        std::vector<double> pack(const std::vector<Pose2> &knots, const std::vector<Eigen::Vector3d> &controls) const;

        /** \brief Unpack \e z into knot poses (yaw as solved, unwrapped) and body-frame controls. */
        void unpack(const double *z, std::vector<Pose2> &knots, std::vector<Eigen::Vector3d> &controls) const;

        /** \brief Body-frame controls that reproduce the knot sequence exactly under the dynamics (speed and yaw
            rate not clipped): the inverse of the integration scheme, used for initial guesses. */
        std::vector<Eigen::Vector3d> inverseDynamics(const std::vector<Pose2> &knots) const;

    private:
        /** \brief One containment constraint: knot, row and footprint vertex. */
        struct Containment
        {
            int knot;
            Eigen::Vector2d normal;
            double bound;  ///< the row's offset less its tightening
            Eigen::Vector2d vertex;
        };

        template <typename Sink>
        void visitJacobian(const double *z, Sink &&sink) const;
        template <typename Sink>
        void visitHessian(const double *z, double objFactor, const double *lambda, Sink &&sink) const;
        void buildSparsity();

        /** \brief u_{k} as a vector of controlSize() components; k = -1 gives the start velocity. */
        Eigen::Vector3d control(const double *z, int k) const;
        Eigen::Vector3d effortWeights() const;
        Eigen::Vector3d smoothnessWeights() const;
        bool knotFixed(int k) const;
        bool limitsAcceleration() const;
        /** \brief Calls visit(j, newer, older) for component j of u_k - u_{k-1}, newer/older the variable index or
            -1 where that control is a constant (the start velocity, or u_N = 0). */
        template <typename Visit>
        void forDifference(int k, int j, Visit &&visit) const;

        CorridorNlpSetup setup_;
        int controlSize_{3};
        int numVariables_{0};
        int numConstraints_{0};
        int speedBegin_{0};
        int accelerationBegin_{0};  ///< the linear acceleration rows, then the yaw ones
        int accelerationRows_{0};   ///< per block: N + 1 or 0
        int containmentBegin_{0};
        std::vector<Containment> containment_;
        std::vector<int> jacRows_, jacCols_;
        std::vector<int> hessRows_, hessCols_;
        std::vector<int> hessSlots_;  ///< for each visited Hessian term in order, its index in the sparse values
    };
}  // namespace ompl_frtree

#endif
