// Worlds made of an occupancy grid, for the world-layer tests: a free grid, cells occupied one by one, and the
// world holding it.
#ifndef OMPL_FRTREE_TESTS_SUPPORT_GRID_WORLD_
#define OMPL_FRTREE_TESTS_SUPPORT_GRID_WORLD_

#include <cstddef>

#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    namespace testing
    {
        /** \brief A free grid of \e width x \e height cells of side \e resolution, cell (0, 0) at the origin. */
        inline OccupancyGrid freeGrid(double resolution, int width, int height)
        {
            OccupancyGrid grid;
            grid.resolution = resolution;
            grid.width = width;
            grid.height = height;
            grid.occupied.assign(static_cast<std::size_t>(width) * height, false);
            return grid;
        }

        /** \brief Marks cell (\e row, \e col) occupied (no range check). */
        inline void occupy(OccupancyGrid &grid, int row, int col)
        {
            grid.occupied[static_cast<std::size_t>(row) * grid.width + col] = true;
        }

        /** \brief A world with \e bounds whose only obstacles are the occupied cells of \e grid. */
        inline World gridWorld(const Box2 &bounds, const OccupancyGrid &grid)
        {
            World world(bounds);
            world.setGrid(grid);
            return world;
        }
    }  // namespace testing
}  // namespace ompl_frtree

#endif
