#ifndef OMPL_FRTREE_WORLD_WORLD_
#define OMPL_FRTREE_WORLD_WORLD_

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"

namespace ompl_frtree
{
    /** \brief A disc obstacle (a tree trunk). */
    struct CircleObstacle
    {
        Eigen::Vector2d center{0.0, 0.0};  ///< centre (m, world frame)
        double radius{0.1};                ///< radius (m)
    };

    /** \brief A rotated rectangle obstacle. */
    struct BoxObstacle
    {
        Eigen::Vector2d center{0.0, 0.0};  ///< centre (m, world frame)
        Eigen::Vector2d size{0.2, 0.2};    ///< side lengths along the box's own x and y axes (m)
        double yaw{0.0};                   ///< rotation of the box's x axis from the world x axis (rad)
    };

    /** \brief A convex polygon obstacle. */
    struct PolygonObstacle
    {
        ConvexPolygon polygon;  ///< the obstacle's shape (world frame)
    };

    /** \brief One obstacle of any supported shape. */
    using Obstacle = std::variant<CircleObstacle, BoxObstacle, PolygonObstacle>;

    /** \brief A disc enclosing an obstacle, for cheap culling. */
    struct BoundingCircle
    {
        Eigen::Vector2d center{0.0, 0.0};  ///< centre (m, world frame)
        double radius{0.0};                ///< radius (m)
    };

    /** \brief The smallest disc around the obstacle's centre (circle: itself; box: its centre and half diagonal;
        polygon: its centroid and farthest vertex). */
    BoundingCircle boundingCircle(const Obstacle &obstacle);

    /** \brief A box or polygon obstacle as a convex polygon (world frame). Throws std::invalid_argument for a
        circle. */
    ConvexPolygon obstaclePolygon(const Obstacle &obstacle);

    /** \brief Short shape name: "circle", "box" or "polygon". */
    const char *obstacleKind(const Obstacle &obstacle);

    /** \brief An occupancy grid as ROS map_server / Nav2 write it, already thresholded: row 0 is the bottom row
        (world y increasing), cell (row, col) covers [origin + col*res, origin + (col+1)*res) in x, likewise y. */
    struct OccupancyGrid
    {
        double resolution{0.05};           ///< side of a cell (m)
        Eigen::Vector2d origin{0.0, 0.0};  ///< world position of the lower-left corner of cell (0, 0) (m)
        int width{0};                      ///< number of columns (cells along x)
        int height{0};                     ///< number of rows (cells along y)
        /** \brief Row-major occupancy, size width*height, true = occupied. */
        std::vector<bool> occupied;

        /** \brief True iff cell (\e row, \e col) is occupied (no range check). */
        bool isOccupied(int row, int col) const { return occupied[static_cast<std::size_t>(row) * width + col]; }
    };

    /** \brief The true environment: rectangular bounds (which act as walls), obstacles, and an optional occupancy
        grid. The planner never sees it; the simulated lidar and the ground-truth checks do. */
    class World
    {
    public:
        /** \brief An empty world with the unit square [0, 1] x [0, 1] as bounds. */
        World() = default;
        /** \brief An empty world with \e bounds. */
        explicit World(const Box2 &bounds) : bounds_(bounds) {}

        /** \brief The rectangular workspace; everything outside is wall. */
        const Box2 &bounds() const { return bounds_; }
        /** \brief Replace the bounds. */
        void setBounds(const Box2 &bounds) { bounds_ = bounds; }

        /** \brief The obstacles. */
        const std::vector<Obstacle> &obstacles() const { return obstacles_; }
        /** \brief Add an obstacle (checked by validate(), not here). */
        void addObstacle(const Obstacle &o) { obstacles_.push_back(o); }

        /** \brief The occupancy grid, if any. */
        const std::optional<OccupancyGrid> &grid() const { return grid_; }
        /** \brief Set the occupancy grid (checked by validate(), not here). */
        void setGrid(OccupancyGrid grid) { grid_ = std::move(grid); }

        /** \brief Throws std::invalid_argument naming the problem if the bounds are empty or not finite, an
            obstacle has a non-finite coordinate, a non-positive radius or size, or an empty (degenerate) polygon,
            or the grid's size, resolution or origin is invalid. Used by everything that consumes a World. */
        void validate() const;

    private:
        Box2 bounds_{Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(1.0, 1.0)};
        std::vector<Obstacle> obstacles_;
        std::optional<OccupancyGrid> grid_;
    };
}  // namespace ompl_frtree

#endif
