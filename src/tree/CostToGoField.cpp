#include "ompl_frtree/tree/CostToGoField.h"

#include <algorithm>
#include <cmath>
#include <limits>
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
        requireNonNegative(room, "CostToGoParams: room");
        requireNonNegative(tightCost, "CostToGoParams: tightCost");
        requireNonNegative(closedGap, "CostToGoParams: closedGap");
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
        room_.assign(blocked_.size(), std::numeric_limits<float>::infinity());
        factor_.assign(blocked_.size(), 1.0);
        passageCost_.assign(blocked_.size(), 0.0);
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
        const double r = std::max(params_.inflation, params_.room);
        const int reach = static_cast<int>(std::ceil(r / resolution_)) + 1;
        std::vector<Eigen::Vector2d> fresh;  // not kept before: the gaps they make are not closed yet
        for (const Eigen::Vector2d &p : points)
        {
            int ci, cj;
            if (!cellOf(p, ci, cj))
                continue;
            if (params_.closedGap > 0.0 && keepPoint(p))
                fresh.push_back(p);
            for (int j = std::max(0, cj - reach); j <= std::min(ny_ - 1, cj + reach); ++j)
                for (int i = std::max(0, ci - reach); i <= std::min(nx_ - 1, ci + reach); ++i)
                {
                    const double d2 = (centre(i, j) - p).squaredNorm();
                    if (d2 > r * r)
                        continue;
                    const float d = static_cast<float>(std::sqrt(d2));
                    if (d < room_[index(i, j)])
                    {
                        room_[index(i, j)] = d;
                        factor_[index(i, j)] = stepFactor(d);
                    }
                    if (d <= params_.inflation)
                        blocked_[index(i, j)] = 1;
                }
        }
        for (const Eigen::Vector2d &p : fresh)
            closeGapsAt(p);
    }

    void CostToGoField::update(const Eigen::Vector2d &goal)
    {
        std::fill(cost_.begin(), cost_.end(), kInf);
        int gi, gj;
        if (!cellOf(goal, gi, gj))
            return;
        // Dijkstra with buckets one cell wide (Dial's queue): every step costs at least one cell, so no cell can
        // improve another of its own bucket, and the costs are those of a heap, without its log factor.
        std::vector<std::vector<std::uint32_t>> buckets;
        const auto push = [&](double c, std::size_t k)
        {
            const std::size_t b = static_cast<std::size_t>(c / resolution_);
            if (b >= buckets.size())
                buckets.resize(b + 1);
            buckets[b].push_back(static_cast<std::uint32_t>(k));
        };
        std::vector<std::uint8_t> settled(cost_.size(), 0);
        cost_[index(gi, gj)] = (centre(gi, gj) - goal).norm();
        push(cost_[index(gi, gj)], index(gi, gj));
        const double diagonal = resolution_ * std::sqrt(2.0);
        for (std::size_t b = 0; b < buckets.size(); ++b)
            for (std::size_t n = 0; n < buckets[b].size(); ++n)
            {
                const std::size_t k = buckets[b][n];
                if (settled[k] || static_cast<std::size_t>(cost_[k] / resolution_) != b)
                    continue;  // done already, or improved into an earlier bucket since
                settled[k] = 1;
                const double c = cost_[k];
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
                        const double nc =
                            c + (di != 0 && dj != 0 ? diagonal : resolution_) * (factor_[nk] + passageCost_[nk]);
                        if (nc < cost_[nk])
                        {
                            cost_[nk] = nc;
                            push(nc, nk);
                        }
                    }
            }
    }

    std::uint64_t CostToGoField::pointCellKey(int i, int j)
    {
        // Both halves as unsigned bits: cells left of or below the origin have negative indices.
        return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
    }

    bool CostToGoField::keepPoint(const Eigen::Vector2d &p)
    {
        constexpr double kApart = 0.01;  // finer than any gap that matters, coarse enough to bound the count
        std::vector<Eigen::Vector2d> &kept = points_[pointCellKey(static_cast<int>(std::floor(p.x() / kPointCell)),
                                                                  static_cast<int>(std::floor(p.y() / kPointCell)))];
        if (std::any_of(kept.begin(), kept.end(),
                        [&p](const Eigen::Vector2d &q) { return (q - p).squaredNorm() < kApart * kApart; }))
            return false;
        kept.push_back(p);
        return true;
    }

    std::vector<Eigen::Vector2d> CostToGoField::pointsWithin(const Eigen::Vector2d &p, double distance) const
    {
        std::vector<Eigen::Vector2d> near;
        const int i0 = static_cast<int>(std::floor((p.x() - distance) / kPointCell));
        const int j0 = static_cast<int>(std::floor((p.y() - distance) / kPointCell));
        const int i1 = static_cast<int>(std::floor((p.x() + distance) / kPointCell));
        const int j1 = static_cast<int>(std::floor((p.y() + distance) / kPointCell));
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
            {
                const auto kept = points_.find(pointCellKey(i, j));
                if (kept == points_.end())
                    continue;
                for (const Eigen::Vector2d &q : kept->second)
                    if ((q - p).squaredNorm() < distance * distance)
                        near.push_back(q);
            }
        return near;
    }

    void CostToGoField::closeGapsAt(const Eigen::Vector2d &p)
    {
        // Blocking is idempotent: a chord of one obstacle, inside the inflation already, changes nothing.
        for (const Eigen::Vector2d &q : pointsWithin(p, params_.closedGap))
            forEachCellOn(p, q,
                          [this](std::size_t k)
                          {
                              blocked_[k] = 1;
                              return true;
                          });
    }

    template <typename Visit>
    void CostToGoField::forEachCellOn(const Eigen::Vector2d &a, const Eigen::Vector2d &b, Visit visit) const
    {
        // Amanatides-Woo: one axis per step, so consecutive cells share a side and no diagonal step slips between.
        int i, j, bi, bj;
        if (!cellOf(a, i, j) || !cellOf(b, bi, bj))
            return;
        const Eigen::Vector2d d = b - a, origin = bounds_.min();
        const int si = d.x() > 0.0 ? 1 : -1, sj = d.y() > 0.0 ? 1 : -1;
        const auto firstCrossing = [&](double from, double along, int cell, int step, double o)
        {
            if (along == 0.0)
                return kInf;
            return ((cell + (step > 0 ? 1 : 0)) * resolution_ + o - from) / along;
        };
        double ti = firstCrossing(a.x(), d.x(), i, si, origin.x()), tj = firstCrossing(a.y(), d.y(), j, sj, origin.y());
        const double dti = d.x() != 0.0 ? resolution_ / std::abs(d.x()) : kInf;
        const double dtj = d.y() != 0.0 ? resolution_ / std::abs(d.y()) : kInf;
        for (int steps = std::abs(bi - i) + std::abs(bj - j); steps >= 0; --steps)
        {
            if (!visit(index(i, j)) || (i == bi && j == bj))
                return;
            if (ti < tj)
            {
                i += si;
                ti += dti;
            }
            else
            {
                j += sj;
                tj += dtj;
            }
            if (i < 0 || j < 0 || i >= nx_ || j >= ny_)
                return;
        }
    }

    void CostToGoField::addPassageCost(const Eigen::Vector2d &p, double radius, double extra, double most)
    {
        requireNonNegative(radius, "CostToGoField::addPassageCost: radius");
        requireNonNegative(extra, "CostToGoField::addPassageCost: extra");
        requireNonNegative(most, "CostToGoField::addPassageCost: most");
        int ci, cj;
        if (!cellOf(p, ci, cj))
            return;
        const int reach = static_cast<int>(std::ceil(radius / resolution_));
        for (int j = std::max(0, cj - reach); j <= std::min(ny_ - 1, cj + reach); ++j)
            for (int i = std::max(0, ci - reach); i <= std::min(nx_ - 1, ci + reach); ++i)
                if ((centre(i, j) - p).squaredNorm() <= radius * radius)
                    passageCost_[index(i, j)] = std::min(most, passageCost_[index(i, j)] + extra);
    }

    double CostToGoField::room(const Eigen::Vector2d &p) const
    {
        int i, j;
        return cellOf(p, i, j) ? static_cast<double>(room_[index(i, j)]) : kInf;
    }

    double CostToGoField::stepFactor(float room) const
    {
        const double shortBy = params_.room - room;
        if (params_.tightCost <= 0.0 || shortBy <= 0.0 || params_.room <= params_.inflation)
            return 1.0;
        return 1.0 + params_.tightCost * shortBy / (params_.room - params_.inflation);
    }

    double CostToGoField::cheapestNear(const Eigen::Vector2d &p, int ci, int cj, int &bi, int &bj) const
    {
        double best = kInf;
        for (int j = std::max(0, cj - 1); j <= std::min(ny_ - 1, cj + 1); ++j)
            for (int i = std::max(0, ci - 1); i <= std::min(nx_ - 1, ci + 1); ++i)
            {
                const double c = cost_[index(i, j)] + (centre(i, j) - p).norm();
                if (c < best)
                {
                    best = c;
                    bi = i;
                    bj = j;
                }
            }
        return best;
    }

    double CostToGoField::costToGo(const Eigen::Vector2d &p) const
    {
        int ci, cj, bi, bj;
        if (!cellOf(p, ci, cj))
            return kInf;
        // The point's own cell, or a free neighbour: a point in free space may lie in a cell the inflation blocked.
        return cheapestNear(p, ci, cj, bi, bj);
    }

    std::vector<Eigen::Vector2d> CostToGoField::wayFrom(const Eigen::Vector2d &from, double maxLength) const
    {
        int i, j;
        if (!cellOf(from, i, j) || !std::isfinite(cheapestNear(from, i, j, i, j)))
            return {};
        // Down the field: to the neighbour of least cost until the goal's cell (cost below one cell) or maxLength.
        std::vector<Eigen::Vector2d> cells{from, centre(i, j)};
        std::vector<float> room{room_[index(i, j)], room_[index(i, j)]};
        std::vector<double> extra{passageCost_[index(i, j)], passageCost_[index(i, j)]};
        double walked = (cells[1] - from).norm();
        while (walked < maxLength && cost_[index(i, j)] > resolution_)
        {
            int ni = i, nj = j;
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di)
                {
                    const int ci = i + di, cj = j + dj;
                    if (ci >= 0 && cj >= 0 && ci < nx_ && cj < ny_ && cost_[index(ci, cj)] < cost_[index(ni, nj)])
                    {
                        ni = ci;
                        nj = cj;
                    }
                }
            if (ni == i && nj == j)
                break;
            i = ni;
            j = nj;
            walked += (centre(i, j) - cells.back()).norm();
            cells.push_back(centre(i, j));
            room.push_back(room_[index(i, j)]);
            extra.push_back(passageCost_[index(i, j)]);
        }
        if (cells.size() < 3)
            return {};
        // Straightened: from each vertex on to the furthest later cell in line of sight over cells with as much
        // room and no more passage cost as the way there had (a shortcut must not cut through the tight gap or the
        // pinch the costs steered around).
        std::vector<Eigen::Vector2d> way{from};
        for (std::size_t at = 0; at + 1 < cells.size();)
        {
            std::size_t next = cells.size() - 1;
            while (next > at + 1 &&
                   !lineFree(cells[at], cells[next], *std::min_element(room.begin() + at + 1, room.begin() + next + 1),
                             *std::max_element(extra.begin() + at + 1, extra.begin() + next + 1)))
                --next;
            way.push_back(cells[next]);
            at = next;
        }
        return way;
    }

    bool CostToGoField::lineFree(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const
    {
        return lineFree(a, b, 0.0f, kInf);
    }

    bool CostToGoField::lineFree(const Eigen::Vector2d &a, const Eigen::Vector2d &b, float leastRoom,
                                 double mostExtra) const
    {
        const int samples = static_cast<int>(std::ceil((b - a).norm() / (0.25 * resolution_)));
        for (int k = 1; k <= samples; ++k)
        {
            const Eigen::Vector2d p = a + (b - a) * (static_cast<double>(k) / samples);
            int i, j;
            if ((p - a).norm() > resolution_ && cellOf(p, i, j) &&
                (blocked_[index(i, j)] || room_[index(i, j)] < leastRoom || passageCost_[index(i, j)] > mostExtra))
                return false;
        }
        return true;
    }

    bool CostToGoField::blocked(const Eigen::Vector2d &p) const
    {
        int i, j;
        return cellOf(p, i, j) && blocked_[index(i, j)] != 0;
    }
}  // namespace ompl_frtree
