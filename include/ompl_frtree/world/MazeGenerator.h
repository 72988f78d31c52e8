#ifndef OMPL_FRTREE_WORLD_MAZE_GENERATOR_
#define OMPL_FRTREE_WORLD_MAZE_GENERATOR_

#include <cstdint>
#include <string>
#include <vector>

#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    /** \brief What separates two neighbouring maze cells. */
    enum class Opening
    {
        Wall,       ///< closed
        Open,       ///< no wall at all
        TurnOnly,   ///< a gap between the robot's minimum width and its length: passable only side-on
        Impassable  ///< a gap narrower than the robot's minimum width
    };

    /** \brief The edge between cells \e a and \e b (indices row * cols + col, a < b) and what is in it. */
    struct MazeEdge
    {
        int a{0};                        ///< the cell with the smaller index
        int b{0};                        ///< the cell with the larger index
        Opening opening{Opening::Wall};  ///< what separates them
    };

    /** \brief The maze as a graph of cells: cell (row, col) covers [col S, (col+1) S] x [row S, (row+1) S]. */
    struct MazeLayout
    {
        int rows{0};                  ///< cells along y
        int cols{0};                  ///< cells along x
        double cell{2.0};             ///< cell side S (m)
        std::vector<MazeEdge> edges;  ///< every interior edge, horizontal neighbours first
        int start{0};                 ///< start cell (corner (0, 0))
        int goal{0};                  ///< goal cell (the opposite corner)

        /** \brief True iff the robot can pass \e o (Open or TurnOnly). */
        static bool passable(Opening o) { return o == Opening::Open || o == Opening::TurnOnly; }

        /** \brief Shortest cell sequence from start to goal through edges accepted by \e usable (BFS), empty if
            none. */
        template <typename Usable>
        std::vector<int> route(Usable usable) const;

        /** \brief Shortest route through passable openings (empty if the maze is unsolvable). */
        std::vector<int> solution() const
        {
            return route([](Opening o) { return passable(o); });
        }

        /** \brief Shortest route through any opening, narrow or not: what looks like the way before it is seen. */
        std::vector<int> temptingRoute() const
        {
            return route([](Opening o) { return o != Opening::Wall; });
        }

        /** \brief Indices into edges of the edge between cells \e a and \e b, or -1. */
        int edgeBetween(int a, int b) const;

        /** \brief Cells other than start and goal with exactly one passable opening (bug traps). */
        int deadEnds() const;

        /** \brief Number of edges with opening \e o. */
        int count(Opening o) const;

        /** \brief A text drawing, top row first: '|' and '---' walls, ':' turn-only, 'x' impassable, S and G. */
        std::string ascii() const;
    };

    /** \brief Parameters of the maze generator. Defaults in braces. */
    struct MazeParams
    {
        int rows{3};                 ///< cells along y
        int cols{5};                 ///< cells along x
        double cell{2.0};            ///< cell side (m)
        double wallThickness{0.1};   ///< walls are boxes this thick (m); the bounds are the outer walls
        std::uint64_t seed{0};       ///< everything random comes from std::mt19937_64(seed)
        int extraOpenings{2};        ///< walls removed after the perfect maze, making loops (alternative routes)
        int impassableOpenings{1};   ///< openings narrowed below the robot's width, on the tempting shortest route
        int turnOnlyOpenings{2};     ///< openings narrowed to pass side-on only, on the solution where possible
        double impassableGap{0.30};  ///< m; must be below the robot's minimum width
        double turnOnlyGap{0.55};    ///< m; must be at least the robot's minimum width + passMargin
        double passMargin{0.05};     ///< m
        int minDeadEnds{2};          ///< redraw until there are at least this many dead ends
        int maxRedraws{1000};        ///< give up (std::invalid_argument) after this many draws
        std::string name{"maze"};    ///< Scenario::name of the result
        RobotDescription robot;      ///< 0.6 x 0.4 m box
        LidarParams sensor;          ///< range 5 m, 360 degrees, 720 beams
        double goalTolerance{0.3};   ///< Scenario::goalTolerance of the result (m)
    };

    /** \brief A generated maze: the scenario and the layout it was built from. */
    struct Maze
    {
        Scenario scenario;  ///< the world, robot, sensor, start and goal
        MazeLayout layout;  ///< the cells and openings it was built from
    };

    /** \brief A seeded maze: a perfect maze from a randomised depth-first search, plus extraOpenings loops; then
        impassableOpenings openings on the tempting (shortest, ignoring widths) route are narrowed to impassableGap
        where the maze stays solvable, and turnOnlyOpenings openings on the solution are narrowed to turnOnlyGap.
        Draws again (same generator stream) until the maze is solvable through passable openings, has the narrowed
        openings asked for and at least minDeadEnds dead ends. Start: centre of cell (0, 0), facing the first cell
        of the solution; goal: centre of the opposite corner cell. Walls are boxes; gaps are centred in their edge.
        Throws std::invalid_argument "NAME: problem" for bad parameters or when no draw succeeds. */
    Maze generateMaze(const MazeParams &params);

    template <typename Usable>
    std::vector<int> MazeLayout::route(Usable usable) const
    {
        const int n = rows * cols;
        std::vector<std::vector<int>> neighbours(static_cast<std::size_t>(n));
        for (const auto &e : edges)
            if (usable(e.opening))
            {
                neighbours[e.a].push_back(e.b);
                neighbours[e.b].push_back(e.a);
            }
        std::vector<int> parent(static_cast<std::size_t>(n), -1), queue{start};
        parent[start] = start;
        for (std::size_t head = 0; head < queue.size(); ++head)
            for (int next : neighbours[queue[head]])
                if (parent[next] < 0)
                {
                    parent[next] = queue[head];
                    queue.push_back(next);
                }
        if (parent[goal] < 0)
            return {};
        std::vector<int> path{goal};
        while (path.back() != start)
            path.push_back(parent[path.back()]);
        return {path.rbegin(), path.rend()};
    }
}  // namespace ompl_frtree

#endif
