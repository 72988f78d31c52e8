#ifndef OMPL_FRTREE_BASELINES_OPTIMISTIC_GRID_NAVIGATOR_
#define OMPL_FRTREE_BASELINES_OPTIMISTIC_GRID_NAVIGATOR_

#include <vector>

#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/world/Lidar.h"
#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    /** \brief Parameters of the optimistic grid navigator (defaults in brackets). */
    struct OptimisticGridParams
    {
        double resolution{0.025};  ///< cell size (m) [0.025]
        /** \brief The disc's radius beyond half the footprint's minimum width (m) [0.01, the yardstick's 1 cm]. */
        double clearance{0.01};
        double rescanDistance{0.25};  ///< it scans and plans again after this much travel (m) [0.25]
        double maxTravel{1000.0};     ///< it gives up after driving this far (m) [1000]

        /** \brief Throws std::invalid_argument naming the first invalid field. */
        void validate() const;
    };

    /** \brief One navigation of the optimistic grid navigator, and the known-map optimum on the same grid. */
    struct OptimisticGridRun
    {
        bool passable{false};  ///< the known map has a way for the disc from the start to the goal disc
        bool reached{false};   ///< the navigation ended within the tolerance of the goal
        double optimum{0.0};   ///< the known-map optimum on the same grid (m; 0 when not passable)
        double driven{0.0};    ///< the length driven (m)
        int scans{0};          ///< scans taken, one per plan
        /** \brief Cells entered that the known map blocks: the disc came nearer an obstacle than its radius. A
            scan every rescanDistance sees what is ahead, so this stays 0 but where the grid cuts a corner. */
        int violations{0};
        std::vector<Eigen::Vector2d> path;  ///< the cell centres driven through, from the start's
    };

    /** \brief The price of an unknown world for an idealised navigator, a yardstick for FRTree's lengths: a disc
        (radius half the footprint's minimum width plus the clearance) on a grid, with the same lidar seeing all
        around. It assumes unknown space free, plans the shortest way to the goal around every point the scans
        saw (16-connected Dijkstra over the cells farther than the radius from every seen point and from the
        bounds), drives rescanDistance along it, scans and plans again: the free-space assumption of D* Lite
        navigation, replanned from scratch. Its length over the known-map optimum on the same grid and disc
        measures how much any navigator must pay for not knowing the map, apart from what its own corridor and
        footprint cost it. It turns in place for free and needs no corridor: an optimistic bound for a box, not
        a planner for one. Worlds with an occupancy grid are refused (ObstacleClearance does not cover them).
        Deterministic; thread-safe (immutable). */
    class OptimisticGridNavigator
    {
    public:
        /** \brief A navigator in \e world for \e footprint with \e sensor (its range and beams; it sees the full
            circle). Throws std::invalid_argument for invalid \e params, a world with an occupancy grid, or a grid
            of more than 2e7 cells. */
        OptimisticGridNavigator(const World &world, const Footprint &footprint, const LidarParams &sensor,
                                const OptimisticGridParams &params = {});

        /** \brief Navigates from \e start to within \e tolerance of \e goal. Throws std::invalid_argument for a
            start or goal outside the bounds or a non-positive tolerance. */
        OptimisticGridRun navigate(const Eigen::Vector2d &start, const Eigen::Vector2d &goal, double tolerance) const;

        /** \brief The disc's radius (m). */
        double radius() const { return radius_; }

    private:
        struct Cell
        {
            int i{0}, j{0};
        };
        Cell cellOf(const Eigen::Vector2d &p) const;
        Eigen::Vector2d centre(const Cell &c) const;
        std::size_t index(const Cell &c) const { return static_cast<std::size_t>(c.j) * nx_ + c.i; }
        /** \brief Distances to the goal disc over the unblocked cells (16-connected: a move passes only free cells). */
        std::vector<double> distances(const std::vector<char> &blocked, const Eigen::Vector2d &goal,
                                      double tolerance) const;
        /** \brief True iff \e move (di, dj) from \e from ends in a free cell and passes only free cells. */
        bool moveFree(const std::vector<char> &blocked, const Cell &from, const int *move) const;
        /** \brief Block every cell nearer than the radius to one of \e points. */
        void blockAround(const std::vector<Eigen::Vector2d> &points, std::vector<char> &blocked) const;

        World world_;
        LidarParams sensor_;
        OptimisticGridParams params_;
        double radius_;
        int nx_{0}, ny_{0};
        std::vector<char> truth_;       // cells the disc cannot hold in the true world
        std::vector<char> boundsBand_;  // cells the disc cannot hold for the walls alone (known beforehand)
    };
}  // namespace ompl_frtree

#endif
