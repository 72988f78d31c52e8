#include "ompl_frtree/tree/CostToGoField.h"

#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>
#include "ompl_frtree/geometry/Validation.h"

namespace ompl_frtree
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
    }

    void CostToGoParams::validate() const
    {
        requirePositive(resolution, "CostToGoParams: resolution");
        requireNonNegative(inflation, "CostToGoParams: inflation");
        if (maxCells < 1)
            throw std::invalid_argument("CostToGoParams: maxCells must be at least 1");
    }

    CostToGoField::CostToGoField(const Box2 &bounds, const CostToGoParams &params)
        : params_(params), bounds_(bounds), resolution_(params.resolution)
    {
        params_.validate();
        const Eigen::Vector2d size = bounds.sizes();
        if (bounds.isEmpty() || !size.allFinite() || !(size.minCoeff() > 0.0))
            throw std::invalid_argument("CostToGoField: the bounds must be finite and non-empty");
        // Coarsen until the grid fits maxCells.
        const double cells = std::ceil(size.x() / resolution_) * std::ceil(size.y() / resolution_);
        if (cells > static_cast<double>(params_.maxCells))
            resolution_ *= std::sqrt(cells / static_cast<double>(params_.maxCells)) * 1.01;
        nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / resolution_)));
        ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / resolution_)));
        blocked_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
        cost_.assign(blocked_.size(), kInf);
    }

    bool CostToGoField::cellOf(const Eigen::Vector2d &p, int &i, int &j) const
    {
        if (!p.allFinite() || !bounds_.contains(p))
            return false;
        const Eigen::Vector2d q = (p - bounds_.min()) / resolution_;
        i = std::min(nx_ - 1, static_cast<int>(q.x()));
        j = std::min(ny_ - 1, static_cast<int>(q.y()));
        return true;
    }

    Eigen::Vector2d CostToGoField::centre(int i, int j) const
    {
        return bounds_.min() + resolution_ * Eigen::Vector2d(i + 0.5, j + 0.5);
    }

    void CostToGoField::addObstaclePoints(const std::vector<Eigen::Vector2d> &points)
    {
        const double r = params_.inflation;
        const int reach = static_cast<int>(std::ceil(r / resolution_)) + 1;
        for (const Eigen::Vector2d &p : points)
        {
            int ci, cj;
            if (!cellOf(p, ci, cj))
                continue;
            for (int j = std::max(0, cj - reach); j <= std::min(ny_ - 1, cj + reach); ++j)
                for (int i = std::max(0, ci - reach); i <= std::min(nx_ - 1, ci + reach); ++i)
                    if ((centre(i, j) - p).squaredNorm() <= r * r)
                        blocked_[index(i, j)] = 1;
        }
    }

    void CostToGoField::update(const Eigen::Vector2d &goal)
    {
        std::fill(cost_.begin(), cost_.end(), kInf);
        int gi, gj;
        if (!cellOf(goal, gi, gj))
            return;
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
        cost_[index(gi, gj)] = (centre(gi, gj) - goal).norm();
        open.emplace(cost_[index(gi, gj)], index(gi, gj));
        const double diagonal = resolution_ * std::sqrt(2.0);
        while (!open.empty())
        {
            const auto [c, k] = open.top();
            open.pop();
            if (c > cost_[k])
                continue;
            const int i = static_cast<int>(k % nx_), j = static_cast<int>(k / nx_);
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di)
                {
                    const int ni = i + di, nj = j + dj;
                    if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= nx_ || nj >= ny_)
                        continue;
                    const std::size_t nk = index(ni, nj);
                    if (blocked_[nk])
                        continue;
                    const double nc = c + (di != 0 && dj != 0 ? diagonal : resolution_);
                    if (nc < cost_[nk])
                    {
                        cost_[nk] = nc;
                        open.emplace(nc, nk);
                    }
                }
        }
    }

    double CostToGoField::costToGo(const Eigen::Vector2d &p) const
    {
        int ci, cj;
        if (!cellOf(p, ci, cj))
            return kInf;
        // The point's own cell, or a free neighbour: a point in free space may lie in a cell the inflation blocked.
        double best = kInf;
        for (int j = std::max(0, cj - 1); j <= std::min(ny_ - 1, cj + 1); ++j)
            for (int i = std::max(0, ci - 1); i <= std::min(nx_ - 1, ci + 1); ++i)
                best = std::min(best, cost_[index(i, j)] + (centre(i, j) - p).norm());
        return best;
    }

    bool CostToGoField::blocked(const Eigen::Vector2d &p) const
    {
        int i, j;
        return cellOf(p, i, j) && blocked_[index(i, j)] != 0;
    }
}  // namespace ompl_frtree
