#include "ompl_frtree/world/MazeGenerator.h"

#include <algorithm>
#include <optional>
#include <random>

#include "GeneratorSupport.h"

namespace ompl_frtree
{
    namespace
    {
        using Eigen::Vector2d;
        // The checks and helpers both generators share.
        using namespace generator;

        // More cells than this is surely a mistake.
        constexpr int kMaxCells = 10000;

        void validate(const MazeParams &p)
        {
            require(p.rows >= 1 && p.rows <= kMaxCells, "rows:", "must be between 1 and 10000", p.rows);
            require(p.cols >= 1 && p.cols <= kMaxCells, "cols:", "must be between 1 and 10000", p.cols);
            require(p.rows * p.cols >= 2 && p.rows * p.cols <= kMaxCells,
                    "cols:", "rows x cols must be between 2 and 10000", p.rows * p.cols);
            requirePositive(p.cell, "cell:");
            require(positive(p.wallThickness) && 2.0 * p.wallThickness < p.cell,
                    "wall_thickness:", "must be positive and below half the cell", p.wallThickness);
            const double minWidth = p.robot.footprint.minimumWidth();
            require(p.cell - p.wallThickness >= 2.0 * p.robot.footprint.circumscribedRadius() + p.passMargin,
                    "cell:", "leaves the robot no room to turn inside a cell", p.cell);
            require(p.extraOpenings >= 0, "extra_openings:", "must be >= 0", p.extraOpenings);
            require(p.impassableOpenings >= 0, "impassable_openings:", "must be >= 0", p.impassableOpenings);
            require(p.turnOnlyOpenings >= 0, "turn_only_openings:", "must be >= 0", p.turnOnlyOpenings);
            requireNonNegative(p.passMargin, "pass_margin:");
            require(positive(p.impassableGap) && p.impassableGap < minWidth,
                    "impassable_gap:", "must be positive and below the robot's minimum width", p.impassableGap);
            require(p.turnOnlyGap >= minWidth + p.passMargin && p.turnOnlyGap < p.cell - p.wallThickness,
                    "turn_only_gap:", "must be at least the robot's minimum width + pass_margin and fit the cell",
                    p.turnOnlyGap);
            require(p.minDeadEnds >= 0, "min_dead_ends:", "must be >= 0", p.minDeadEnds);
            require(p.maxRedraws >= 1, "max_redraws:", "must be >= 1", p.maxRedraws);
        }

        int pick(std::mt19937_64 &rng, std::size_t size)
        {
            return std::uniform_int_distribution<int>(0, static_cast<int>(size) - 1)(rng);
        }

        // Every interior edge closed: horizontal neighbours first, then vertical ones.
        MazeLayout closedGrid(const MazeParams &p)
        {
            MazeLayout m;
            m.rows = p.rows;
            m.cols = p.cols;
            m.cell = p.cell;
            m.start = 0;
            m.goal = p.rows * p.cols - 1;
            for (int r = 0; r < p.rows; ++r)
                for (int c = 0; c + 1 < p.cols; ++c)
                    m.edges.push_back({r * p.cols + c, r * p.cols + c + 1, Opening::Wall});
            for (int r = 0; r + 1 < p.rows; ++r)
                for (int c = 0; c < p.cols; ++c)
                    m.edges.push_back({r * p.cols + c, (r + 1) * p.cols + c, Opening::Wall});
            return m;
        }

        // Randomised depth-first search: opens a spanning tree of the cells (a perfect maze).
        void carvePerfectMaze(std::mt19937_64 &rng, MazeLayout &m)
        {
            const int n = m.rows * m.cols;
            std::vector<char> visited(static_cast<std::size_t>(n), 0);
            std::vector<int> stack{pick(rng, static_cast<std::size_t>(n))};
            visited[stack.back()] = 1;
            while (!stack.empty())
            {
                const int cell = stack.back();
                std::vector<int> options;  // edge indices to unvisited neighbours
                for (std::size_t i = 0; i < m.edges.size(); ++i)
                {
                    const MazeEdge &e = m.edges[i];
                    const int other = e.a == cell ? e.b : (e.b == cell ? e.a : -1);
                    if (other >= 0 && !visited[other])
                        options.push_back(static_cast<int>(i));
                }
                if (options.empty())
                {
                    stack.pop_back();
                    continue;
                }
                MazeEdge &e = m.edges[options[pick(rng, options.size())]];
                e.opening = Opening::Open;
                const int next = e.a == cell ? e.b : e.a;
                visited[next] = 1;
                stack.push_back(next);
            }
        }

        // Edge indices of `route` (consecutive cells) whose opening is `kind`, shuffled.
        std::vector<int> edgesOn(std::mt19937_64 &rng, const MazeLayout &m, const std::vector<int> &route, Opening kind)
        {
            std::vector<int> result;
            for (std::size_t i = 1; i < route.size(); ++i)
            {
                const int e = m.edgeBetween(route[i - 1], route[i]);
                if (m.edges[e].opening == kind)
                    result.push_back(e);
            }
            std::shuffle(result.begin(), result.end(), rng);
            return result;
        }

        std::vector<int> edgesWith(std::mt19937_64 &rng, const MazeLayout &m, Opening kind)
        {
            std::vector<int> result;
            for (std::size_t i = 0; i < m.edges.size(); ++i)
                if (m.edges[i].opening == kind)
                    result.push_back(static_cast<int>(i));
            std::shuffle(result.begin(), result.end(), rng);
            return result;
        }

        // Narrows one opening of the tempting route to impassable, keeping the maze solvable.
        bool blockTemptingRoute(std::mt19937_64 &rng, MazeLayout &m)
        {
            for (int e : edgesOn(rng, m, m.temptingRoute(), Opening::Open))
            {
                m.edges[e].opening = Opening::Impassable;
                if (!m.solution().empty())
                    return true;
                m.edges[e].opening = Opening::Open;
            }
            return false;
        }

        // Narrows `count` openings to turn-only, those on the solution first.
        bool addTurnOnly(std::mt19937_64 &rng, MazeLayout &m, int count)
        {
            std::vector<int> candidates = edgesOn(rng, m, m.solution(), Opening::Open);
            for (int e : edgesWith(rng, m, Opening::Open))
                if (std::find(candidates.begin(), candidates.end(), e) == candidates.end())
                    candidates.push_back(e);
            if (static_cast<int>(candidates.size()) < count)
                return false;
            for (int i = 0; i < count; ++i)
                m.edges[candidates[i]].opening = Opening::TurnOnly;
            return true;
        }

        std::optional<MazeLayout> draw(std::mt19937_64 &rng, const MazeParams &p)
        {
            MazeLayout m = closedGrid(p);
            carvePerfectMaze(rng, m);
            const std::vector<int> walls = edgesWith(rng, m, Opening::Wall);
            for (std::size_t i = 0; i < walls.size() && static_cast<int>(i) < p.extraOpenings; ++i)
                m.edges[walls[i]].opening = Opening::Open;
            for (int i = 0; i < p.impassableOpenings; ++i)
                if (!blockTemptingRoute(rng, m))
                    return std::nullopt;
            if (!addTurnOnly(rng, m, p.turnOnlyOpenings) || m.solution().empty() || m.deadEnds() < p.minDeadEnds)
                return std::nullopt;
            return m;
        }

        // A wall along one edge: a box, or two boxes leaving a centred gap. `along` is the axis the wall runs on.
        void addWall(World &world, int along, double across, double from, double to, double thickness, double gap,
                     const Box2 &bounds)
        {
            const double lo = std::max(from - 0.5 * thickness, bounds.min()[along]);
            const double hi = std::min(to + 0.5 * thickness, bounds.max()[along]);
            const double mid = 0.5 * (from + to);
            auto piece = [&](double a, double b)
            {
                Vector2d center, size;
                center[along] = 0.5 * (a + b);
                center[1 - along] = across;
                size[along] = b - a;
                size[1 - along] = thickness;
                world.addObstacle(BoxObstacle{center, size, 0.0});
            };
            if (gap <= 0.0)
                piece(lo, hi);
            else
            {
                piece(lo, mid - 0.5 * gap);
                piece(mid + 0.5 * gap, hi);
            }
        }

        Vector2d cellCentre(const MazeLayout &m, int cell)
        {
            return m.cell * Vector2d(cell % m.cols + 0.5, cell / m.cols + 0.5);
        }

        Scenario buildScenario(const MazeLayout &m, const MazeParams &p)
        {
            const Box2 bounds(Vector2d(0.0, 0.0), p.cell * Vector2d(p.cols, p.rows));
            Scenario s = generator::emptyScenario(p, bounds);
            for (const auto &e : m.edges)
            {
                if (e.opening == Opening::Open)
                    continue;
                const double gap = e.opening == Opening::Wall
                                       ? 0.0
                                       : (e.opening == Opening::TurnOnly ? p.turnOnlyGap : p.impassableGap);
                const int ra = e.a / m.cols, ca = e.a % m.cols;
                if (e.b == e.a + 1)  // horizontal neighbours: a wall along y at x = (ca + 1) S
                    addWall(s.world, 1, (ca + 1) * p.cell, ra * p.cell, (ra + 1) * p.cell, p.wallThickness, gap,
                            bounds);
                else  // vertical neighbours: a wall along x at y = (ra + 1) S
                    addWall(s.world, 0, (ra + 1) * p.cell, ca * p.cell, (ca + 1) * p.cell, p.wallThickness, gap,
                            bounds);
            }
            const std::vector<int> solution = m.solution();
            const Vector2d start = cellCentre(m, m.start), next = cellCentre(m, solution[1]);
            s.start = Pose2(start, std::atan2(next.y() - start.y(), next.x() - start.x()));
            s.goal = cellCentre(m, m.goal);
            return s;
        }

        const char *verticalMark(Opening o)
        {
            switch (o)
            {
                case Opening::Wall:
                    return "|";
                case Opening::TurnOnly:
                    return ":";
                case Opening::Impassable:
                    return "x";
                default:
                    return " ";
            }
        }

        const char *horizontalMark(Opening o)
        {
            switch (o)
            {
                case Opening::Wall:
                    return "---";
                case Opening::TurnOnly:
                    return " : ";
                case Opening::Impassable:
                    return " x ";
                default:
                    return "   ";
            }
        }
    }  // namespace

    int MazeLayout::edgeBetween(int a, int b) const
    {
        const int lo = std::min(a, b), hi = std::max(a, b);
        for (std::size_t i = 0; i < edges.size(); ++i)
            if (edges[i].a == lo && edges[i].b == hi)
                return static_cast<int>(i);
        return -1;
    }

    int MazeLayout::deadEnds() const
    {
        std::vector<int> degree(static_cast<std::size_t>(rows * cols), 0);
        for (const auto &e : edges)
            if (passable(e.opening))
            {
                ++degree[e.a];
                ++degree[e.b];
            }
        int count = 0;
        for (int c = 0; c < rows * cols; ++c)
            count += c != start && c != goal && degree[c] == 1;
        return count;
    }

    int MazeLayout::count(Opening o) const
    {
        return static_cast<int>(
            std::count_if(edges.begin(), edges.end(), [o](const MazeEdge &e) { return e.opening == o; }));
    }

    std::string MazeLayout::ascii() const
    {
        auto opening = [this](int a, int b) { return edges[edgeBetween(a, b)].opening; };
        std::string border = "+";
        for (int c = 0; c < cols; ++c)
            border += "---+";
        std::string out = border + "\n";
        for (int r = rows - 1; r >= 0; --r)
        {
            std::string line = "|";
            for (int c = 0; c < cols; ++c)
            {
                const int cell = r * cols + c;
                line += cell == start ? " S " : (cell == goal ? " G " : "   ");
                line += c + 1 < cols ? verticalMark(opening(cell, cell + 1)) : "|";
            }
            out += line + "\n";
            if (r == 0)
                break;
            std::string below = "+";
            for (int c = 0; c < cols; ++c)
                below += std::string(horizontalMark(opening((r - 1) * cols + c, r * cols + c))) + "+";
            out += below + "\n";
        }
        return out + border + "\n";
    }

    Maze generateMaze(const MazeParams &p)
    {
        validate(p);
        std::mt19937_64 rng(p.seed);
        for (int attempt = 0; attempt < p.maxRedraws; ++attempt)
            if (const auto layout = draw(rng, p))
                return {buildScenario(*layout, p), *layout};
        throw std::invalid_argument("seed: no maze meeting the constraints in " + std::to_string(p.maxRedraws) +
                                    " draws; change the counts or the size (got " + std::to_string(p.seed) + ")");
    }
}  // namespace ompl_frtree
