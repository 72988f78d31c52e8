#include "ompl_frtree/optimization/CorridorNlp.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace ompl_frtree
{
    namespace
    {
        /** \brief Ipopt's infinity. */
        constexpr double kInfinity = 1e20;

        /** \brief The 90-degree rotation J: d/dyaw R(yaw) v = J R(yaw) v. */
        Eigen::Vector2d perp(const Eigen::Vector2d &v)
        {
            return {-v.y(), v.x()};
        }

        /** \brief The quantities of one dynamics step that its derivatives share. */
        struct StepTerms
        {
            double phi;                 ///< midpoint heading yaw_k + dt w_k / 2
            Eigen::Vector2d r;          ///< world-frame velocity R(phi) v (or v (cos, sin))
            Eigen::Vector2d dr;         ///< dr/dphi = J r
            Eigen::Vector2d column[2];  ///< dr/du_j for the linear components j
        };
    }  // namespace

    CorridorNlp::CorridorNlp(CorridorNlpSetup setup) : setup_(std::move(setup))
    {
        const int n = setup_.steps;
        if (n < 1)
            throw std::invalid_argument("CorridorNlpSetup::steps must be at least 1");
        if (!(setup_.dt > 0.0) || !std::isfinite(setup_.dt))
            throw std::invalid_argument("CorridorNlpSetup::dt must be positive and finite");
        if (setup_.footprintVertices.empty())
            throw std::invalid_argument("CorridorNlpSetup::footprintVertices is empty");
        controlSize_ = setup_.model == RobotModel::Omnidirectional ? 3 : 2;
        numVariables_ = 3 * (n + 1) + controlSize_ * n;
        if (!(setup_.maxAcceleration > 0.0) || !(setup_.maxYawAcceleration > 0.0))
            throw std::invalid_argument("CorridorNlpSetup::maxAcceleration and maxYawAcceleration must be positive");
        speedBegin_ = 3 * n;
        accelerationBegin_ = speedBegin_ + (setup_.model == RobotModel::Omnidirectional ? n : 0);
        accelerationRows_ = limitsAcceleration() ? n + 1 : 0;
        containmentBegin_ = accelerationBegin_ + 2 * accelerationRows_;
        const int vertexCount = static_cast<int>(setup_.footprintVertices.size());
        for (const ContainmentRow &row : setup_.containment)
        {
            if (row.knot < 0 || row.knot > n || row.vertex < 0 || row.vertex >= vertexCount)
                throw std::invalid_argument("CorridorNlpSetup::containment: knot or vertex index out of range");
            if (!knotFixed(row.knot))
                containment_.push_back({row.knot, row.halfPlane.normal,
                                        row.halfPlane.offset - std::min(setup_.margin, row.maxMargin),
                                        setup_.footprintVertices[row.vertex]});
        }
        numConstraints_ = containmentBegin_ + static_cast<int>(containment_.size());
        buildSparsity();
    }

    bool CorridorNlp::knotFixed(int k) const
    {
        return k == 0 || (k == setup_.steps && setup_.goal.has_value());
    }

    bool CorridorNlp::limitsAcceleration() const
    {
        return std::isfinite(setup_.maxAcceleration) || std::isfinite(setup_.maxYawAcceleration);
    }

    template <typename Visit>
    void CorridorNlp::forDifference(int k, int j, Visit &&visit) const
    {
        visit(j, k < setup_.steps ? controlIndex(k) + j : -1, k > 0 ? controlIndex(k - 1) + j : -1);
    }

    Eigen::Vector3d CorridorNlp::control(const double *z, int k) const
    {
        if (k >= setup_.steps)
            return Eigen::Vector3d::Zero();  // at rest after the last knot
        if (k < 0)
        {
            const Eigen::Vector3d &v = setup_.startVelocity;
            return controlSize_ == 3 ? v : Eigen::Vector3d(v.x(), v.z(), 0.0);
        }
        const double *u = z + controlIndex(k);
        return controlSize_ == 3 ? Eigen::Vector3d(u[0], u[1], u[2]) : Eigen::Vector3d(u[0], u[1], 0.0);
    }

    Eigen::Vector3d CorridorNlp::effortWeights() const
    {
        const CostWeights &w = setup_.weights;
        return controlSize_ == 3 ? Eigen::Vector3d(w.speed, w.speed, w.yawRate)
                                 : Eigen::Vector3d(w.speed, w.yawRate, 0.0);
    }

    Eigen::Vector3d CorridorNlp::smoothnessWeights() const
    {
        const CostWeights &w = setup_.weights;
        return controlSize_ == 3 ? Eigen::Vector3d(w.speedSmoothness, w.speedSmoothness, w.yawRateSmoothness)
                                 : Eigen::Vector3d(w.speedSmoothness, w.yawRateSmoothness, 0.0);
    }

    namespace
    {
        StepTerms stepTerms(const double *z, int stateIdx, int controlIdx, int controlSize, double dt)
        {
            StepTerms t;
            const double *u = z + controlIdx;
            const double w = u[controlSize - 1];
            t.phi = z[stateIdx + 2] + 0.5 * dt * w;
            const double c = std::cos(t.phi), s = std::sin(t.phi);
            t.column[0] = {c, s};
            t.column[1] = {-s, c};
            t.r = u[0] * t.column[0];
            if (controlSize == 3)
                t.r += u[1] * t.column[1];
            t.dr = perp(t.r);
            return t;
        }
    }  // namespace

    void CorridorNlp::bounds(double *xLower, double *xUpper, double *gLower, double *gUpper) const
    {
        const int n = setup_.steps;
        for (int i = 0; i < 3 * (n + 1); ++i)
        {
            xLower[i] = -kInfinity;
            xUpper[i] = kInfinity;
        }
        auto fix = [&](int k, const Pose2 &pose)
        {
            const double values[3] = {pose.x, pose.y, pose.yaw};
            for (int c = 0; c < 3; ++c)
                xLower[stateIndex(k) + c] = xUpper[stateIndex(k) + c] = values[c];
        };
        fix(0, setup_.start);
        if (setup_.goal)
            fix(n, *setup_.goal);
        const double vmax = setup_.maxSpeed;
        for (int k = 0; k < n; ++k)
        {
            const int i = controlIndex(k);
            xLower[i] = (controlSize_ == 2 && !setup_.allowReverse) ? 0.0 : -vmax;
            xUpper[i] = vmax;
            if (controlSize_ == 3)
            {
                xLower[i + 1] = -vmax;
                xUpper[i + 1] = vmax;
            }
            xLower[i + controlSize_ - 1] = -setup_.maxYawRate;
            xUpper[i + controlSize_ - 1] = setup_.maxYawRate;
        }
        if (limitsAcceleration())
            for (int c = 0; c < controlSize_; ++c)  // the last step stands: the robot is at rest at knot N
                xLower[controlIndex(n - 1) + c] = xUpper[controlIndex(n - 1) + c] = 0.0;
        for (int j = 0; j < speedBegin_; ++j)
            gLower[j] = gUpper[j] = 0.0;
        for (int j = speedBegin_; j < containmentBegin_; ++j)
        {
            gLower[j] = -kInfinity;
            gUpper[j] = vmax * vmax;
        }
        const double dt = setup_.dt;
        const double linearStep = std::min(setup_.maxAcceleration * dt, kInfinity);
        const double yawStep = std::min(setup_.maxYawAcceleration * dt, kInfinity);
        for (int k = 0; k < accelerationRows_; ++k)
        {
            // The yaw row is w_k - w_{k-1} with a constant side moved into the bounds.
            const double constant = (k == 0 ? -control(nullptr, -1)[controlSize_ - 1] : 0.0);
            gLower[accelerationBegin_ + k] = -kInfinity;
            gUpper[accelerationBegin_ + k] = linearStep * linearStep;
            gLower[accelerationBegin_ + accelerationRows_ + k] = -yawStep - constant;
            gUpper[accelerationBegin_ + accelerationRows_ + k] = yawStep - constant;
        }
        for (std::size_t c = 0; c < containment_.size(); ++c)
        {
            gLower[containmentBegin_ + c] = -kInfinity;
            gUpper[containmentBegin_ + c] = containment_[c].bound;
        }
    }

    double CorridorNlp::objective(const double *z) const
    {
        const int n = setup_.steps;
        const Eigen::Vector3d we = effortWeights(), ws = smoothnessWeights();
        double f = 0.0;
        for (int k = 0; k < n; ++k)
        {
            const Eigen::Vector3d u = control(z, k), du = u - control(z, k - 1);
            f += we.dot(u.cwiseProduct(u)) + ws.dot(du.cwiseProduct(du));
        }
        const CostWeights &w = setup_.weights;
        for (int k = 1; k <= n; ++k)
        {
            const Eigen::Vector2d d = Eigen::Vector2d(z[stateIndex(k)], z[stateIndex(k) + 1]) - setup_.target;
            f += (w.progress / n + (k == n ? w.terminal : 0.0)) * d.squaredNorm();
        }
        return f;
    }

    void CorridorNlp::gradient(const double *z, double *grad) const
    {
        const int n = setup_.steps;
        std::fill(grad, grad + numVariables_, 0.0);
        const Eigen::Vector3d we = effortWeights(), ws = smoothnessWeights();
        for (int k = 0; k < n; ++k)
        {
            const Eigen::Vector3d u = control(z, k), du = u - control(z, k - 1);
            for (int c = 0; c < controlSize_; ++c)
            {
                grad[controlIndex(k) + c] += 2.0 * we[c] * u[c] + 2.0 * ws[c] * du[c];
                if (k > 0)
                    grad[controlIndex(k - 1) + c] -= 2.0 * ws[c] * du[c];
            }
        }
        const CostWeights &w = setup_.weights;
        for (int k = 1; k <= n; ++k)
        {
            const Eigen::Vector2d d = Eigen::Vector2d(z[stateIndex(k)], z[stateIndex(k) + 1]) - setup_.target;
            const double weight = w.progress / n + (k == n ? w.terminal : 0.0);
            grad[stateIndex(k)] += 2.0 * weight * d.x();
            grad[stateIndex(k) + 1] += 2.0 * weight * d.y();
        }
    }

    void CorridorNlp::constraints(const double *z, double *g) const
    {
        const int n = setup_.steps;
        const double dt = setup_.dt;
        for (int k = 0; k < n; ++k)
        {
            const int s = stateIndex(k), s1 = stateIndex(k + 1);
            const StepTerms t = stepTerms(z, s, controlIndex(k), controlSize_, dt);
            g[3 * k] = z[s1] - z[s] - dt * t.r.x();
            g[3 * k + 1] = z[s1 + 1] - z[s + 1] - dt * t.r.y();
            g[3 * k + 2] = z[s1 + 2] - z[s + 2] - dt * z[controlIndex(k) + controlSize_ - 1];
            if (controlSize_ == 3)
                g[speedBegin_ + k] =
                    z[controlIndex(k)] * z[controlIndex(k)] + z[controlIndex(k) + 1] * z[controlIndex(k) + 1];
        }
        const int yaw = controlSize_ - 1;
        for (int k = 0; k < accelerationRows_; ++k)
        {
            const Eigen::Vector3d du = control(z, k) - control(z, k - 1);
            double squared = 0.0;
            for (int j = 0; j < yaw; ++j)
                squared += du[j] * du[j];
            g[accelerationBegin_ + k] = squared;
            // Variable parts only: the start velocity's yaw rate is in the bounds.
            g[accelerationBegin_ + accelerationRows_ + k] =
                (k < n ? z[controlIndex(k) + yaw] : 0.0) - (k > 0 ? z[controlIndex(k - 1) + yaw] : 0.0);
        }
        for (std::size_t c = 0; c < containment_.size(); ++c)
        {
            const Containment &row = containment_[c];
            const Pose2 pose(z[stateIndex(row.knot)], z[stateIndex(row.knot) + 1], z[stateIndex(row.knot) + 2]);
            g[containmentBegin_ + c] = row.normal.dot(pose.transform(row.vertex));
        }
    }

    template <typename Sink>
    void CorridorNlp::visitJacobian(const double *z, Sink &&sink) const
    {
        const int n = setup_.steps;
        const double dt = setup_.dt, h = 0.5 * dt;
        const int linear = controlSize_ - 1;
        for (int k = 0; k < n; ++k)
        {
            const int s = stateIndex(k), s1 = stateIndex(k + 1), u = controlIndex(k), w = u + linear;
            const StepTerms t = stepTerms(z, s, u, controlSize_, dt);
            for (int axis = 0; axis < 2; ++axis)
            {
                const int row = 3 * k + axis;
                sink(row, s1 + axis, 1.0);
                sink(row, s + axis, -1.0);
                sink(row, s + 2, -dt * t.dr[axis]);
                sink(row, w, -dt * h * t.dr[axis]);
                for (int j = 0; j < linear; ++j)
                    sink(row, u + j, -dt * t.column[j][axis]);
            }
            sink(3 * k + 2, s1 + 2, 1.0);
            sink(3 * k + 2, s + 2, -1.0);
            sink(3 * k + 2, w, -dt);
            if (controlSize_ == 3)
            {
                sink(speedBegin_ + k, u, 2.0 * z[u]);
                sink(speedBegin_ + k, u + 1, 2.0 * z[u + 1]);
            }
        }
        for (int k = 0; k < accelerationRows_; ++k)
        {
            const Eigen::Vector3d du = control(z, k) - control(z, k - 1);
            auto linear = [&](int j, int newer, int older)
            {
                if (newer >= 0)
                    sink(accelerationBegin_ + k, newer, 2.0 * du[j]);
                if (older >= 0)
                    sink(accelerationBegin_ + k, older, -2.0 * du[j]);
            };
            for (int j = 0; j < controlSize_ - 1; ++j)
                forDifference(k, j, linear);
            forDifference(k, controlSize_ - 1,
                          [&](int, int newer, int older)
                          {
                              if (newer >= 0)
                                  sink(accelerationBegin_ + accelerationRows_ + k, newer, 1.0);
                              if (older >= 0)
                                  sink(accelerationBegin_ + accelerationRows_ + k, older, -1.0);
                          });
        }
        for (std::size_t c = 0; c < containment_.size(); ++c)
        {
            const Containment &row = containment_[c];
            const int s = stateIndex(row.knot), index = containmentBegin_ + static_cast<int>(c);
            const Eigen::Vector2d rotated = Eigen::Rotation2Dd(z[s + 2]) * row.vertex;
            sink(index, s, row.normal.x());
            sink(index, s + 1, row.normal.y());
            sink(index, s + 2, row.normal.dot(perp(rotated)));
        }
    }

    template <typename Sink>
    void CorridorNlp::visitHessian(const double *z, double objFactor, const double *lambda, Sink &&sink) const
    {
        const int n = setup_.steps;
        const double dt = setup_.dt, h = 0.5 * dt;
        const int linear = controlSize_ - 1;
        const Eigen::Vector3d we = effortWeights(), ws = smoothnessWeights();
        const CostWeights &weights = setup_.weights;
        // The cost: constant quadratic terms.
        for (int k = 0; k < n; ++k)
            for (int c = 0; c < controlSize_; ++c)
            {
                const int i = controlIndex(k) + c;
                sink(i, i, objFactor * 2.0 * (we[c] + ws[c] + (k + 1 < n ? ws[c] : 0.0)));
                if (k > 0)
                    sink(i, controlIndex(k - 1) + c, -objFactor * 2.0 * ws[c]);
            }
        for (int k = 1; k <= n; ++k)
        {
            const double weight = 2.0 * objFactor * (weights.progress / n + (k == n ? weights.terminal : 0.0));
            sink(stateIndex(k), stateIndex(k), weight);
            sink(stateIndex(k) + 1, stateIndex(k) + 1, weight);
        }
        // Dynamics: the world-frame velocity depends on phi = yaw_k + h w_k and linearly on the controls.
        for (int k = 0; k < n; ++k)
        {
            const int s = stateIndex(k), u = controlIndex(k), w = u + linear;
            const StepTerms t = stepTerms(z, s, u, controlSize_, dt);
            const Eigen::Vector2d l(lambda[3 * k], lambda[3 * k + 1]);
            const double a = dt * l.dot(t.r);
            sink(s + 2, s + 2, a);
            sink(w, s + 2, h * a);
            sink(w, w, h * h * a);
            for (int j = 0; j < linear; ++j)
            {
                const double b = -dt * l.dot(perp(t.column[j]));
                sink(u + j, s + 2, b);
                sink(w, u + j, h * b);
            }
            if (controlSize_ == 3)
            {
                sink(u, u, 2.0 * lambda[speedBegin_ + k]);
                sink(u + 1, u + 1, 2.0 * lambda[speedBegin_ + k]);
            }
        }
        // Linear acceleration: lambda |u_k - u_{k-1}|^2 per component.
        for (int k = 0; k < accelerationRows_; ++k)
            for (int j = 0; j < controlSize_ - 1; ++j)
                forDifference(k, j,
                              [&](int, int newer, int older)
                              {
                                  const double l2 = 2.0 * lambda[accelerationBegin_ + k];
                                  if (newer >= 0)
                                      sink(newer, newer, l2);
                                  if (older >= 0)
                                      sink(older, older, l2);
                                  if (newer >= 0 && older >= 0)
                                      sink(newer, older, -l2);
                              });
        // Containment: only yaw enters nonlinearly, d2/dyaw2 a . R(yaw) v = -a . R(yaw) v.
        for (std::size_t c = 0; c < containment_.size(); ++c)
        {
            const Containment &row = containment_[c];
            const int s = stateIndex(row.knot);
            const Eigen::Vector2d rotated = Eigen::Rotation2Dd(z[s + 2]) * row.vertex;
            sink(s + 2, s + 2, -lambda[containmentBegin_ + c] * row.normal.dot(rotated));
        }
    }

    void CorridorNlp::buildSparsity()
    {
        const std::vector<double> z(numVariables_, 0.0), lambda(numConstraints_, 0.0);
        visitJacobian(z.data(),
                      [this](int row, int col, double)
                      {
                          jacRows_.push_back(row);
                          jacCols_.push_back(col);
                      });
        std::unordered_map<long long, int> slotOf;
        visitHessian(z.data(), 1.0, lambda.data(),
                     [&](int i, int j, double)
                     {
                         if (i < j)
                             std::swap(i, j);
                         const long long key = static_cast<long long>(i) * numVariables_ + j;
                         auto it = slotOf.find(key);
                         if (it == slotOf.end())
                         {
                             it = slotOf.emplace(key, static_cast<int>(hessRows_.size())).first;
                             hessRows_.push_back(i);
                             hessCols_.push_back(j);
                         }
                         hessSlots_.push_back(it->second);
                     });
    }

    void CorridorNlp::jacobianValues(const double *z, double *values) const
    {
        std::size_t next = 0;
        visitJacobian(z, [&](int, int, double v) { values[next++] = v; });
    }

    void CorridorNlp::hessianValues(const double *z, double objFactor, const double *lambda, double *values) const
    {
        std::fill(values, values + hessRows_.size(), 0.0);
        std::size_t next = 0;
        visitHessian(z, objFactor, lambda, [&](int, int, double v) { values[hessSlots_[next++]] += v; });
    }

    std::vector<double> CorridorNlp::pack(const std::vector<Pose2> &knots,
                                          const std::vector<Eigen::Vector3d> &controls) const
    {
        const int n = setup_.steps;
        if (static_cast<int>(knots.size()) != n + 1 || static_cast<int>(controls.size()) != n)
            throw std::invalid_argument("CorridorNlp::pack: need steps + 1 knots and steps controls");
        std::vector<double> z(numVariables_);
        for (int k = 0; k <= n; ++k)
        {
            z[stateIndex(k)] = knots[k].x;
            z[stateIndex(k) + 1] = knots[k].y;
            z[stateIndex(k) + 2] = knots[k].yaw;
        }
        for (int k = 0; k < n; ++k)
        {
            const Eigen::Vector3d &u = controls[k];
            if (controlSize_ == 3)
                std::copy(u.data(), u.data() + 3, z.begin() + controlIndex(k));
            else
            {
                z[controlIndex(k)] = u.x();
                z[controlIndex(k) + 1] = u.z();
            }
        }
        return z;
    }

    void CorridorNlp::unpack(const double *z, std::vector<Pose2> &knots, std::vector<Eigen::Vector3d> &controls) const
    {
        const int n = setup_.steps;
        knots.resize(n + 1);
        controls.resize(n);
        for (int k = 0; k <= n; ++k)
            knots[k] = Pose2(z[stateIndex(k)], z[stateIndex(k) + 1], z[stateIndex(k) + 2]);
        for (int k = 0; k < n; ++k)
        {
            const Eigen::Vector3d u = control(z, k);
            controls[k] = controlSize_ == 3 ? u : Eigen::Vector3d(u.x(), 0.0, u.y());
        }
    }

    std::vector<Eigen::Vector3d> CorridorNlp::inverseDynamics(const std::vector<Pose2> &knots) const
    {
        std::vector<Eigen::Vector3d> controls;
        const double dt = setup_.dt;
        for (std::size_t k = 0; k + 1 < knots.size(); ++k)
        {
            const double dyaw = knots[k + 1].yaw - knots[k].yaw;
            const Eigen::Vector2d step = (knots[k + 1].position() - knots[k].position()) / dt;
            const Eigen::Vector2d body = Eigen::Rotation2Dd(-(knots[k].yaw + 0.5 * dyaw)) * step;
            controls.emplace_back(body.x(), controlSize_ == 3 ? body.y() : 0.0, dyaw / dt);
        }
        return controls;
    }
}  // namespace ompl_frtree
