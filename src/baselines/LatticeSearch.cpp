#include "ompl_frtree/baselines/LatticeSearch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <unordered_set>

#include "ompl_frtree/baselines/ObstacleClearance.h"

namespace ompl_frtree
{
    namespace
    {
        /** \brief One lattice move: grid offset and heading steps. */
        struct Move
        {
            int dx;
            int dy;
            int dk;
            float cost;
        };

        /** \brief A candidate edge parent -> node on the open list (lazy: checked when popped). */
        struct Entry
        {
            float f;
            float g;
            std::uint32_t node;
            std::uint32_t parent;
            bool operator>(const Entry &o) const { return f > o.f || (f == o.f && g < o.g); }
        };

        constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
        constexpr float kInf = std::numeric_limits<float>::infinity();
        enum PoseState : std::uint8_t
        {
            Unknown = 0,
            Free = 1,
            Blocked = 2,
            Closed = 3
        };

        std::vector<Move> makeMoves(const LatticeParams &p)
        {
            const int offsets[16][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 1},   {-1, 1},  {-1, -1}, {1, -1},
                                        {2, 1}, {1, 2}, {-1, 2}, {-2, 1}, {-2, -1}, {-1, -2}, {1, -2},  {2, -1}};
            const double turn = 2.0 * M_PI / p.headings;
            std::vector<Move> moves;
            for (const auto &o : offsets)
                for (int dk = -1; dk <= 1; ++dk)
                    moves.push_back({o[0], o[1], dk,
                                     static_cast<float>(p.resolution * std::hypot(o[0], o[1]) +
                                                        p.rotationCost * turn * std::abs(dk))});
            for (int dk : {-1, 1})
                moves.push_back({0, 0, dk, static_cast<float>(p.rotationCost * turn)});
            return moves;
        }

        /** \brief The lattice geometry and the per-node search state of one query. */
        class Lattice
        {
        public:
            Lattice(const CollisionChecker &checker, const LatticeParams &p, const Pose2 &start)
                : checker_(checker),
                  p_(p),
                  start_(start),
                  field_(checker.world()),
                  outer_(checker.footprint().circumscribedRadius() + checker.params().contactTolerance + kFieldSlack),
                  inner_(ObstacleClearance::inscribedRadius(checker.footprint()) - kFieldSlack)
            {
                const Box2 &b = checker.world().bounds();
                if (!b.contains(start.position()))
                    throw std::invalid_argument("LatticeSearch: the start lies outside the world bounds");
                ix0_ = static_cast<long>(std::floor((start.x - b.min().x()) / p.resolution));
                iy0_ = static_cast<long>(std::floor((start.y - b.min().y()) / p.resolution));
                nx_ = ix0_ + static_cast<long>(std::floor((b.max().x() - start.x) / p.resolution)) + 1;
                ny_ = iy0_ + static_cast<long>(std::floor((b.max().y() - start.y) / p.resolution)) + 1;
                const double nodes = static_cast<double>(nx_) * ny_ * p.headings;
                if (nodes > static_cast<double>(p.maxNodes))
                    throw std::invalid_argument("LatticeSearch: the lattice would have " +
                                                std::to_string(static_cast<long long>(nodes)) +
                                                " nodes, more than maxNodes");
                state_.assign(static_cast<std::size_t>(nodes), Unknown);
                clearance_.assign(static_cast<std::size_t>(nx_ * ny_), -1.0f);
                g_.assign(state_.size(), kInf);
                parent_.assign(state_.size(), kNone);
            }

            /** \brief The lattice node at the start position with the heading nearest the start's. */
            std::uint32_t startNode() const
            {
                const double turn = 2.0 * M_PI / p_.headings;
                const long h = static_cast<long>(p_.headings);
                const long k = static_cast<long>(std::lround(wrapAngle(start_.yaw) / turn));
                return index(ix0_, iy0_, (k % h + h) % h);
            }

            std::uint32_t index(long ix, long iy, long k) const
            {
                return static_cast<std::uint32_t>((iy * nx_ + ix) * p_.headings + k);
            }

            /** \brief The node reached from \e node by \e m (sign -1: the reverse move), or kNone off the grid. */
            std::uint32_t neighbour(std::uint32_t node, const Move &m, int sign) const
            {
                const long k = node % p_.headings;
                const long cell = node / p_.headings;
                const long ix = cell % nx_ + sign * m.dx;
                const long iy = cell / nx_ + sign * m.dy;
                if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_)
                    return kNone;
                const long h = static_cast<long>(p_.headings);
                return index(ix, iy, ((k + sign * m.dk) % h + h) % h);
            }

            Pose2 pose(std::uint32_t node) const
            {
                const long k = node % p_.headings;
                const long cell = node / p_.headings;
                return {start_.x + (cell % nx_ - ix0_) * p_.resolution, start_.y + (cell / nx_ - iy0_) * p_.resolution,
                        wrapAngle(2.0 * M_PI * k / p_.headings)};
            }

            /** \brief True iff the pose of \e node is collision free (cached). */
            bool free(std::uint32_t node)
            {
                std::uint8_t &s = state_[node];
                if (s == Unknown)
                {
                    // Without a closed-form clearance (a world with a grid) only the exact test decides.
                    const double c = field_.enabled() ? clearance(node) : inner_;
                    const bool blocked = c > outer_ ? false : c < inner_ ? true : checker_.inCollision(pose(node));
                    s = blocked ? Blocked : Free;
                }
                return s != Blocked;
            }

            /** \brief Clearance of the position of \e node (cached per cell). */
            double clearance(std::uint32_t node) { return cellClearance(node / p_.headings); }

            double cellClearance(std::size_t cell)
            {
                float &c = clearance_[cell];
                if (c < 0.0f)
                    c = static_cast<float>(field_.at(cellPosition(cell)));
                return c;
            }

            Eigen::Vector2d cellPosition(std::size_t cell) const
            {
                const long c = static_cast<long>(cell);
                return {start_.x + (c % nx_ - ix0_) * p_.resolution, start_.y + (c / nx_ - iy0_) * p_.resolution};
            }

            bool closed(std::uint32_t node) const { return state_[node] == Closed; }

            /** \brief Forgets the search (closed nodes, costs, parents); pose verdicts stay cached. */
            void resetSearch()
            {
                for (std::uint8_t &st : state_)
                    if (st == Closed)
                        st = Free;
                std::fill(g_.begin(), g_.end(), kInf);
                std::fill(parent_.begin(), parent_.end(), kNone);
            }

            std::uint32_t parent(std::uint32_t node) const { return parent_[node]; }

            void close(std::uint32_t node, std::uint32_t parent, float g)
            {
                state_[node] = Closed;
                parent_[node] = parent;
                g_[node] = g;
            }

            /** \brief Dense check of the edge, skipped where the clearance field proves every pose along it free
                (clearance is 1-Lipschitz: an end with clearance above radius + length covers the segment). */
            bool edgeValid(std::uint32_t from, std::uint32_t to)
            {
                const Pose2 a = pose(from), b = pose(to);
                const double length = (b.position() - a.position()).norm();
                if (std::min(clearance(from), clearance(to)) > outer_ + length)
                    return true;
                return checker_.motionValid(a, b, p_.motionResolution);
            }

            std::vector<Pose2> trace(std::uint32_t node) const
            {
                std::vector<Pose2> poses;
                for (std::uint32_t n = node; n != kNone; n = parent_[n])
                    poses.push_back(pose(n));
                poses.push_back(start_);  // then a turn in place onto the lattice heading, if they differ
                std::reverse(poses.begin(), poses.end());
                return poses;
            }

            std::vector<float> &g() { return g_; }

            /** \brief Lower bounds on the remaining length from every cell: a 2D Dijkstra from the goal disc over the
                cells whose centre could hold the footprint's inscribed disc (every valid pose has it free, so this
                relaxes the problem), scaled down for grid effects; the planar distance where the world has no
                closed-form clearance. A cell the relaxation cannot connect to the goal gets +infinity. */
            void prepareHeuristic(const Eigen::Vector2d &goal, double tolerance, const std::vector<Move> &moves)
            {
                const std::size_t cells = static_cast<std::size_t>(nx_ * ny_);
                h_.assign(cells, 0.0f);
                std::vector<float> dist(cells, kInf);
                const double relaxed =
                    inner_ - p_.resolution * std::sqrt(0.5);  // a cell centre is this near its points
                auto open = [&](std::size_t c) { return !field_.enabled() || cellClearance(c) >= relaxed; };
                using Item = std::pair<float, std::size_t>;
                std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
                for (std::size_t c = 0; c < cells; ++c)
                    if ((cellPosition(c) - goal).norm() <= tolerance && open(c))
                        queue.push({dist[c] = 0.0f, c});
                while (!queue.empty())
                {
                    const auto [d, c] = queue.top();
                    queue.pop();
                    if (d > dist[c])
                        continue;
                    for (const Move &m : moves)
                    {
                        if (m.dk != 0 || (m.dx == 0 && m.dy == 0))
                            continue;
                        const long ix = static_cast<long>(c) % nx_ + m.dx, iy = static_cast<long>(c) / nx_ + m.dy;
                        if (ix < 0 || iy < 0 || ix >= nx_ || iy >= ny_)
                            continue;
                        const std::size_t n = static_cast<std::size_t>(iy * nx_ + ix);
                        const float nd = d + static_cast<float>(p_.resolution * std::hypot(m.dx, m.dy));
                        if (nd < dist[n] && open(n))
                            queue.push({dist[n] = nd, n});
                    }
                }
                for (std::size_t c = 0; c < cells; ++c)
                {
                    const double euclid = std::max(0.0, (cellPosition(c) - goal).norm() - tolerance);
                    h_[c] = !field_.enabled() ? static_cast<float>(euclid)
                            : dist[c] == kInf
                                ? kInf
                                : static_cast<float>(std::max(euclid, kGridFactor * dist[c] - 2.0 * p_.resolution));
                }
            }

            /** \brief The heuristic of \e node (prepareHeuristic first). */
            float heuristic(std::uint32_t node) const { return h_[node / p_.headings]; }

        private:
            // Margin (m) between the clearance field's verdicts and contact, covering FCL's contact tolerance.
            static constexpr double kFieldSlack = 1e-3;
            // The 2D grid distance over-estimates the continuous one by a few percent (16 directions) and by cell
            // effects near obstacles: the heuristic uses this fraction of it, minus two cells.
            static constexpr double kGridFactor = 0.9;

            const CollisionChecker &checker_;
            const LatticeParams &p_;
            Pose2 start_;
            ObstacleClearance field_;
            double outer_;                  ///< clearance above which every heading is free
            double inner_;                  ///< clearance below which every heading collides
            std::vector<float> clearance_;  ///< per cell; negative: not computed yet
            std::vector<float> h_;          ///< per cell: lower bound on the remaining length
            long ix0_, iy0_, nx_, ny_;
            std::vector<std::uint8_t> state_;
            std::vector<float> g_;  ///< best cost pushed so far (final once closed)
            std::vector<std::uint32_t> parent_;
        };
    }  // namespace

    LatticeSearch::LatticeSearch(const CollisionChecker &checker, const LatticeParams &params)
        : checker_(checker), params_(params)
    {
        if (!(params.resolution > 0.0 && std::isfinite(params.resolution)))
            throw std::invalid_argument("LatticeSearch: resolution must be positive and finite");
        if (params.headings < 4)
            throw std::invalid_argument("LatticeSearch: headings must be at least 4");
        if (!(params.motionResolution > 0.0 && std::isfinite(params.motionResolution)))
            throw std::invalid_argument("LatticeSearch: motionResolution must be positive and finite");
    }

    namespace
    {
        using EdgeSet = std::unordered_set<std::uint64_t>;  // parent << 32 | node

        std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b)
        {
            return (static_cast<std::uint64_t>(a) << 32) | b;
        }

        /** \brief One lazy A* over \e lattice avoiding \e failed edges (and adding those it finds blocked); returns
            the goal node reached, or kNone. */
        std::uint32_t astar(Lattice &lattice, const std::vector<Move> &moves, const Eigen::Vector2d &goal,
                            double tolerance, EdgeSet &failed, LatticePath &stats)
        {
            auto h = [&](std::uint32_t n) { return lattice.heuristic(n); };
            std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
            std::vector<float> &g = lattice.g();
            const std::uint32_t s = lattice.startNode();
            g[s] = 0.0f;
            open.push({h(s), 0.0f, s, kNone});
            while (!open.empty())
            {
                const Entry e = open.top();
                open.pop();
                if (lattice.closed(e.node) || e.g > g[e.node])
                    continue;  // done already, or a better candidate is pending
                if (e.parent != kNone)
                {
                    ++stats.edgeChecks;
                    if (!lattice.edgeValid(e.parent, e.node))
                    {
                        // The best candidate edge failed: offer the node again from every closed neighbour.
                        failed.insert(edgeKey(e.parent, e.node));
                        g[e.node] = kInf;
                        for (const Move &m : moves)
                        {
                            const std::uint32_t q = lattice.neighbour(e.node, m, -1);
                            if (q == kNone || !lattice.closed(q) || failed.count(edgeKey(q, e.node)))
                                continue;
                            const float gq = g[q] + m.cost;
                            if (gq < g[e.node])
                            {
                                g[e.node] = gq;
                                open.push({gq + h(e.node), gq, e.node, q});
                            }
                        }
                        continue;
                    }
                }
                lattice.close(e.node, e.parent, e.g);
                ++stats.expansions;
                if ((lattice.pose(e.node).position() - goal).norm() <= tolerance)
                    return e.node;
                for (const Move &m : moves)
                {
                    const std::uint32_t n = lattice.neighbour(e.node, m, +1);
                    if (n == kNone || lattice.closed(n) || !lattice.free(n) || failed.count(edgeKey(e.node, n)))
                        continue;
                    const float gn = e.g + m.cost;
                    if (gn < g[n] && h(n) < kInf)
                    {
                        g[n] = gn;
                        open.push({gn + h(n), gn, n, e.node});
                    }
                }
            }
            return kNone;
        }
    }  // namespace

    LatticePath LatticeSearch::search(const Pose2 &start, const Eigen::Vector2d &goal, double tolerance) const
    {
        LatticePath result;
        Lattice lattice(checker_, params_, start);
        if (checker_.inCollision(start))
            return result;
        const std::vector<Move> moves = makeMoves(params_);
        lattice.prepareHeuristic(goal, tolerance, moves);
        const std::uint32_t s = lattice.startNode();
        if (lattice.heuristic(s) == kInf || !checker_.motionValid(start, lattice.pose(s), params_.verifyResolution))
            return result;  // even the relaxed problem has no path, or the robot cannot turn onto the lattice
        EdgeSet failed;
        for (unsigned int round = 0; round < params_.maxVerifyRounds; ++round)
        {
            lattice.resetSearch();
            const std::uint32_t end = astar(lattice, moves, goal, tolerance, failed, result);
            if (end == kNone)
                return result;
            // Edges were checked at motionResolution; re-check the path's at verifyResolution and search again
            // without those that fail.
            bool verified = true;
            for (std::uint32_t n = end; lattice.parent(n) != kNone; n = lattice.parent(n))
                if (!checker_.motionValid(lattice.pose(lattice.parent(n)), lattice.pose(n), params_.verifyResolution))
                {
                    failed.insert(edgeKey(lattice.parent(n), n));
                    verified = false;
                }
            if (verified)
            {
                result.found = true;
                result.poses = lattice.trace(end);
                for (std::size_t i = 1; i < result.poses.size(); ++i)
                    result.length += (result.poses[i].position() - result.poses[i - 1].position()).norm();
                return result;
            }
        }
        return result;
    }
}  // namespace ompl_frtree
