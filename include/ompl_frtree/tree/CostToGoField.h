#ifndef OMPL_FRTREE_TREE_COST_TO_GO_FIELD_
#define OMPL_FRTREE_TREE_COST_TO_GO_FIELD_

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "ompl_frtree/geometry/ConvexPolygon.h"

namespace ompl_frtree
{
    /** \brief Parameters of the cost-to-go estimate over the obstacles seen so far. */
    struct CostToGoParams
    {
        /** \brief Cell size of the grid (m); coarsened as needed so the grid has at most maxCells cells. */
        double resolution{0.1};

        /** \brief A cell is blocked when a seen obstacle point lies within this distance of its centre (m). Keep it
            below half the robot's minimum width minus 0.75 cells, so every gap the robot can pass stays open in
            the grid (the estimate must be optimistic). */
        double inflation{0.125};

        /** \brief Ways with less room than this (m, the distance from a cell's centre to the nearest seen point)
            cost more, as behind a costmap's inflation layer: the robot keeps to ways it can drive through free
            regions, and takes a tight gap only where it saves enough. 0 (or below inflation): every free cell
            costs its length. */
        double room{0.0};

        /** \brief The extra cost of a cell at the inflation's edge, per metre, falling linearly to none at room. */
        double tightCost{0.0};

        /** \brief A gap between two seen points nearer than this (m) is closed as the points are seen: the cells
            the segment between them passes through are blocked. Exact for a
            footprint whose origin needs at least this much to pass between two points (Footprint::originChordBound
            plus the margins), so it may be set to that and the estimate stays optimistic. 0: none. */
        double closedGap{0.0};

        /** \brief Largest number of cells; bounds memory and time for very large worlds. */
        std::size_t maxCells{2000000};

        /** \brief Throws std::invalid_argument naming the first invalid field. */
        void validate() const;
    };

    /** \brief An estimate of the length of the way from any point to the goal that respects the obstacles seen so
        far, unknown space counted free: 8-connected Dijkstra from the goal over a grid whose cells near seen
        obstacle points are blocked. Replaces the straight line of Algorithm 2's cost-to-go in the global choice of
        the intermediate goal, so a frontier behind a seen wall of trunks no longer looks close to the goal. */
    class CostToGoField
    {
    public:
        /** \brief An empty field over \e bounds. Throws std::invalid_argument for empty or non-finite bounds or
            invalid \e params. */
        CostToGoField(const Box2 &bounds, const CostToGoParams &params = CostToGoParams());

        /** \brief Block the cells near \e points (seen obstacle points; points outside the bounds are ignored). */
        void addObstaclePoints(const std::vector<Eigen::Vector2d> &points);

        /** \brief Make each step into a cell within \e radius of \e centre cost \e extra more times its length (up to
            \e most extra in all): a passage the robot's footprint was found not to fit, which the inflation, kept
            optimistic, leaves open. Takes effect at the next update(); a point outside the bounds changes nothing.
            Throws std::invalid_argument for a negative or non-finite \e radius, \e extra or \e most. */
        void addPassageCost(const Eigen::Vector2d &centre, double radius, double extra, double most);

        /** \brief The distance from the centre of the cell of \e p to the nearest seen point, as far as it is kept
            (up to CostToGoParams::room; +infinity beyond, or outside the bounds). */
        double room(const Eigen::Vector2d &p) const;

        /** \brief Recompute the field towards \e goal (its own cell is never blocked). */
        void update(const Eigen::Vector2d &goal);

        /** \brief The estimated length from \e p to the goal: through the grid from the cell of \e p (or the
            cheapest free cell next to it), plus the way to that cell's centre; +infinity when the seen obstacles
            enclose \e p or the goal, or \e p lies outside the bounds. */
        double costToGo(const Eigen::Vector2d &p) const;

        /** \brief The way of least cost-to-go from \e from, at most about \e maxLength long: down the field cell
            by cell (steepest descent), then straightened, each vertex the furthest later point of the way that a
            straight line reaches over unblocked cells with as much room and no more passage cost (addPassageCost) as
            the way between them had. Starts at \e from; empty when \e from has no finite cost-to-go or is the goal's
            cell. */
        std::vector<Eigen::Vector2d> wayFrom(const Eigen::Vector2d &from, double maxLength) const;

        /** \brief True iff the segment \e a - \e b crosses no blocked cell beyond the first cell's length from
            \e a (sampled every quarter cell; a may lie in a cell the inflation blocked). */
        bool lineFree(const Eigen::Vector2d &a, const Eigen::Vector2d &b) const;

        /** \brief True iff the cell of \e p is blocked (false outside the bounds). */
        bool blocked(const Eigen::Vector2d &p) const;

        /** \brief The cell size in use (m). */
        double resolution() const { return resolution_; }

    private:
        bool cellOf(const Eigen::Vector2d &p, int &i, int &j) const;
        Eigen::Vector2d centre(int i, int j) const;
        std::size_t index(int i, int j) const { return static_cast<std::size_t>(j) * nx_ + i; }
        /** \brief The cell about (ci, cj) (3 x 3) whose cost plus the way from \e p to its centre is least. */
        double cheapestNear(const Eigen::Vector2d &p, int ci, int cj, int &bi, int &bj) const;
        /** \brief lineFree() over cells with at least \e leastRoom of room (the distance to the nearest seen point,
            as far as it is kept: up to CostToGoParams::room) and at most \e mostExtra of passage cost. */
        bool lineFree(const Eigen::Vector2d &a, const Eigen::Vector2d &b, float leastRoom, double mostExtra) const;
        /** \brief How many times its length a step into a cell with \e room costs (tightCost: more where the room
            is short). */
        double stepFactor(float room) const;
        static std::uint64_t pointCellKey(int i, int j);
        /** \brief Keeps \e p unless a kept point lies within 1 cm; true when kept. */
        bool keepPoint(const Eigen::Vector2d &p);
        /** \brief The kept points nearer \e p than \e distance. */
        std::vector<Eigen::Vector2d> pointsWithin(const Eigen::Vector2d &p, double distance) const;
        /** \brief Blocks the segments from \e p to the kept points nearer than CostToGoParams::closedGap. */
        void closeGapsAt(const Eigen::Vector2d &p);
        /** \brief Calls \e visit with the index of each cell the segment \e a - \e b passes through, from \e a's,
            consecutive cells sharing a side, until it returns false (nothing when an end lies outside the bounds). */
        template <typename Visit>
        void forEachCellOn(const Eigen::Vector2d &a, const Eigen::Vector2d &b, Visit visit) const;

        CostToGoParams params_;
        Box2 bounds_;
        double resolution_;
        int nx_{0}, ny_{0};
        std::vector<std::uint8_t> blocked_;
        std::vector<float> room_;          ///< distance to the nearest seen point, kept up to params_.room
        std::vector<double> factor_;       ///< stepFactor(room_) per cell
        std::vector<double> passageCost_;  ///< addPassageCost()'s extra factor per cell
        std::vector<double> cost_;
        static constexpr double kPointCell = 0.25;  ///< cell size of the kept points' hash (m)
        std::unordered_map<std::uint64_t, std::vector<Eigen::Vector2d>> points_;  ///< kept seen points (closedGap)
    };
}  // namespace ompl_frtree

#endif
