#include "ompl_frtree/baselines/OptimisticGridNavigator.h"

#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <string>

#include "ompl_frtree/baselines/ObstacleClearance.h"
#include "ompl_frtree/geometry/Validation.h"

namespace ompl_frtree
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr double kMaxCells = 2e7;
        // The 16 moves within a knight's move; a knight's move passes the two cells beside its middle.
        constexpr int kMoves[16][2] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},  {1, 1}, {1, -1}, {-1, 1}, {-1, -1},
                                       {2, 1}, {2, -1}, {-2, 1}, {-2, -1}, {1, 2}, {1, -2}, {-1, 2}, {-1, -2}};
    }  // namespace

    void OptimisticGridParams::validate() const
    {
        requirePositive(resolution, "OptimisticGridParams: resolution");
        requireNonNegative(clearance, "OptimisticGridParams: clearance");
        requirePositive(rescanDistance, "OptimisticGridParams: rescanDistance");
        requirePositive(maxTravel, "OptimisticGridParams: maxTravel");
    }

    OptimisticGridNavigator::OptimisticGridNavigator(const World &world, const Footprint &footprint,
                                                     const LidarParams &sensor, const OptimisticGridParams &params)
        : world_(world), sensor_(sensor), params_(params), radius_(0.5 * footprint.minimumWidth() + params.clearance)
    {
        params_.validate();
        if (world.grid())
            throw std::invalid_argument("OptimisticGridNavigator: worlds with an occupancy grid are not supported");
        const Eigen::Vector2d size = world.bounds().sizes();
        const double cells = std::ceil(size.x() / params_.resolution) * std::ceil(size.y() / params_.resolution);
        if (!(cells <= kMaxCells))
            throw std::invalid_argument("OptimisticGridNavigator: the grid would have " +
                                        std::to_string(static_cast<long long>(cells)) +
                                        " cells (at most 2e7); choose a coarser resolution");
        nx_ = std::max(1, static_cast<int>(std::ceil(size.x() / params_.resolution)));
        ny_ = std::max(1, static_cast<int>(std::ceil(size.y() / params_.resolution)));
        sensor_.fovDeg = 360.0;
        sensor_.offset = Pose2();
        sensor_.noiseStddev = 0.0;
        sensor_.dropoutProbability = 0.0;
        const ObstacleClearance clearance(world);
        World walls(world.bounds());
        const ObstacleClearance wallClearance(walls);
        truth_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
        boundsBand_ = truth_;
        for (int j = 0; j < ny_; ++j)
            for (int i = 0; i < nx_; ++i)
            {
                const Eigen::Vector2d p = centre({i, j});
                truth_[index({i, j})] = clearance.at(p) < radius_;
                boundsBand_[index({i, j})] = wallClearance.at(p) < radius_;
            }
    }

    OptimisticGridNavigator::Cell OptimisticGridNavigator::cellOf(const Eigen::Vector2d &p) const
    {
        const Eigen::Vector2d q = (p - world_.bounds().min()) / params_.resolution;
        return {std::clamp(static_cast<int>(std::floor(q.x())), 0, nx_ - 1),
                std::clamp(static_cast<int>(std::floor(q.y())), 0, ny_ - 1)};
    }

    Eigen::Vector2d OptimisticGridNavigator::centre(const Cell &c) const
    {
        return world_.bounds().min() + params_.resolution * Eigen::Vector2d(c.i + 0.5, c.j + 0.5);
    }

    std::vector<double> OptimisticGridNavigator::distances(const std::vector<char> &blocked,
                                                           const Eigen::Vector2d &goal, double tolerance) const
    {
        std::vector<double> d(blocked.size(), kInf);
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
        for (int j = 0; j < ny_; ++j)
            for (int i = 0; i < nx_; ++i)
                if (!blocked[index({i, j})] && (centre({i, j}) - goal).norm() <= tolerance)
                    open.emplace(d[index({i, j})] = 0.0, index({i, j}));
        while (!open.empty())
        {
            const auto [c, k] = open.top();
            open.pop();
            if (c > d[k])
                continue;
            const Cell from{static_cast<int>(k % nx_), static_cast<int>(k / nx_)};
            for (const auto &m : kMoves)
            {
                if (!moveFree(blocked, from, m))
                    continue;
                const double nc = c + params_.resolution * std::hypot(m[0], m[1]);
                const std::size_t nk = index({from.i + m[0], from.j + m[1]});
                if (nc < d[nk])
                    open.emplace(d[nk] = nc, nk);
            }
        }
        return d;
    }

    bool OptimisticGridNavigator::moveFree(const std::vector<char> &blocked, const Cell &from, const int *move) const
    {
        const auto freeCell = [&](int i, int j) {
            return i >= 0 && j >= 0 && i < nx_ && j < ny_ && !blocked[index({i, j})];
        };
        const int di = move[0], dj = move[1];
        if (!freeCell(from.i + di, from.j + dj))
            return false;
        // A diagonal passes both cells beside it, a knight's move the two it crosses.
        if (std::abs(di) + std::abs(dj) == 3)
        {
            const int si = std::abs(di) == 2 ? di / 2 : di, sj = std::abs(dj) == 2 ? dj / 2 : dj;
            return freeCell(from.i + si, from.j + sj) && freeCell(from.i + di - si, from.j + dj - sj);
        }
        return di == 0 || dj == 0 || (freeCell(from.i + di, from.j) && freeCell(from.i, from.j + dj));
    }

    void OptimisticGridNavigator::blockAround(const std::vector<Eigen::Vector2d> &points,
                                              std::vector<char> &blocked) const
    {
        const int reach = static_cast<int>(std::ceil(radius_ / params_.resolution)) + 1;
        for (const Eigen::Vector2d &p : points)
        {
            const Cell c = cellOf(p);
            for (int j = std::max(0, c.j - reach); j <= std::min(ny_ - 1, c.j + reach); ++j)
                for (int i = std::max(0, c.i - reach); i <= std::min(nx_ - 1, c.i + reach); ++i)
                    if ((centre({i, j}) - p).norm() < radius_)
                        blocked[index({i, j})] = 1;
        }
    }

    OptimisticGridRun OptimisticGridNavigator::navigate(const Eigen::Vector2d &start, const Eigen::Vector2d &goal,
                                                        double tolerance) const
    {
        if (!start.allFinite() || !world_.bounds().contains(start))
            throw std::invalid_argument("OptimisticGridNavigator::navigate: the start is outside the bounds");
        if (!goal.allFinite() || !world_.bounds().contains(goal))
            throw std::invalid_argument("OptimisticGridNavigator::navigate: the goal is outside the bounds");
        if (!(tolerance > 0.0) || !std::isfinite(tolerance))
            throw std::invalid_argument("OptimisticGridNavigator::navigate: the tolerance must be positive and finite");
        OptimisticGridRun run;
        Cell at = cellOf(start);
        const double optimum = distances(truth_, goal, tolerance)[index(at)];
        run.passable = std::isfinite(optimum) && !truth_[index(at)];
        if (!run.passable)
            return run;
        run.optimum = optimum;
        const Lidar lidar(world_, sensor_);
        std::vector<char> known = boundsBand_;
        run.path.push_back(centre(at));
        while ((centre(at) - goal).norm() > tolerance && run.driven < params_.maxTravel)
        {
            const Eigen::Vector2d p = centre(at);
            blockAround(lidar.scan(Pose2(p.x(), p.y(), 0.0)).hitPoints(), known);
            ++run.scans;
            known[index(at)] = 0;  // it stands here
            const std::vector<double> d = distances(known, goal, tolerance);
            // Down the distances, rescanDistance far (every step strictly nearer the goal, so it never loops).
            double moved = 0.0;
            while (moved < params_.rescanDistance && (centre(at) - goal).norm() > tolerance)
            {
                const double here = d[index(at)];
                Cell next = at;
                double best = kInf;
                for (const auto &m : kMoves)
                {
                    const Cell c{at.i + m[0], at.j + m[1]};
                    if (!moveFree(known, at, m) || !(d[index(c)] < here))
                        continue;
                    const double via = d[index(c)] + params_.resolution * std::hypot(m[0], m[1]);
                    if (via < best)
                    {
                        best = via;
                        next = c;
                    }
                }
                if (!std::isfinite(best))
                    break;
                moved += (centre(next) - centre(at)).norm();
                at = next;
                run.path.push_back(centre(at));
                run.violations += truth_[index(at)];
            }
            if (moved == 0.0)
                break;  // the seen obstacles enclose it (or the goal): no way left
            run.driven += moved;
        }
        run.reached = (centre(at) - goal).norm() <= tolerance;
        return run;
    }
}  // namespace ompl_frtree
