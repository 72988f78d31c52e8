#ifndef OMPL_FRTREE_BASELINES_SEEN_OBSTACLE_MAP_
#define OMPL_FRTREE_BASELINES_SEEN_OBSTACLE_MAP_

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/geometry/Scan.h"

namespace ompl_frtree
{
    /** \brief The obstacle points a sensor has returned so far (scan hit points), in a spatial hash of square
        cells so that "does any seen point lie inside the footprint at this pose" touches only the cells under the
        footprint. Not thread-safe for concurrent modification; concurrent const queries are safe. */
    class SeenObstacleMap
    {
    public:
        /** \brief An empty map with cells of \e cellSize (m) in which points closer than \e minSpacing (m) to a
            stored point are dropped as duplicates. Throws std::invalid_argument if \e cellSize is not positive and
            finite or \e minSpacing is negative or not smaller than \e cellSize. */
        explicit SeenObstacleMap(double cellSize = 0.1, double minSpacing = 0.005);

        /** \brief Forgets every point. */
        void clear();

        /** \brief Adds one point (non-finite points are ignored). Returns true iff it was stored. */
        bool addPoint(const Eigen::Vector2d &point);

        /** \brief Adds every point of \e points; returns how many were stored. */
        std::size_t addPoints(const std::vector<Eigen::Vector2d> &points);

        /** \brief Number of stored points. */
        std::size_t size() const { return size_; }

        /** \brief True iff some stored point lies inside the footprint at \e pose inflated by \e margin (each edge
            pushed out by \e margin, i.e. the mitred offset polygon, which contains the rounded one). */
        bool footprintHits(const Footprint &footprint, const Pose2 &pose, double margin) const;

        /** \brief The stored point nearest the footprint (edge-offset distance) and that distance. */
        struct Nearest
        {
            double clearance;                      ///< distance, negative inside; maxDistance when none is nearer
            std::optional<Eigen::Vector2d> point;  ///< the point, if one is nearer than maxDistance
        };

        /** \brief The stored point nearest the footprint at \e pose within \e maxDistance. */
        Nearest nearestToFootprint(const Footprint &footprint, const Pose2 &pose, double maxDistance) const;

        /** \brief The smallest edge-offset distance from the footprint at \e pose to a stored point (negative for a
            point inside), or \e maxDistance if no point is nearer: the largest margin footprintHits accepts. */
        double footprintClearance(const Footprint &footprint, const Pose2 &pose, double maxDistance) const;

        /** \brief Distance from \e point to the nearest stored point within \e maxDistance, or \e maxDistance if
            there is none that close. */
        double nearestDistance(const Eigen::Vector2d &point, double maxDistance) const;

        /** \brief The hit points of \e scan, plus points every \e spacing (m) on the segment between the hits of
            neighbouring beams that lie less than \e maxGap (m) apart: a surface seen at a grazing angle is sampled
            sparsely, and its unsampled stretch would otherwise count as free. With \e maxGap below the robot's
            minimum width no passable gap is closed (the robot cannot pass between two points closer than that). */
        static std::vector<Eigen::Vector2d> surfacePoints(const Scan &scan, double maxGap, double spacing);

        /** \brief Keeps, on a grid of \e cellSize over \e bounds, the distance from each cell centre to the nearest
            stored point, capped at \e cap (m), updated as points are added; distanceLowerBound reads it. Throws
            std::invalid_argument for empty bounds or a non-positive cell size or cap. */
        void enableDistanceField(const Box2 &bounds, double cellSize, double cap);

        /** \brief A lower bound on the distance from \e q to the nearest stored point (at most the cap); 0 outside
            the field's bounds or without a field. */
        double distanceLowerBound(const Eigen::Vector2d &q) const;

        /** \brief Every stored point (unordered). */
        std::vector<Eigen::Vector2d> points() const;

    private:
        using Key = std::int64_t;
        Key key(std::int64_t ix, std::int64_t iy) const;
        std::int64_t cellIndex(double v) const;

        /** \brief Calls \e visit(point) for every point in the cells overlapping the box; stops when it returns
            true and returns true then. */
        template <typename Visit>
        bool anyInBox(const Box2 &box, Visit &&visit) const;

        /** \brief Lowers the distance field around a newly stored point. */
        void updateField(const Eigen::Vector2d &point);
        long fieldCell(const Eigen::Vector2d &q) const;

        double cellSize_;
        double minSpacing_;
        struct Field
        {
            Box2 bounds;
            double cell{0.0};
            double cap{0.0};
            long width{0};
            long height{0};
            std::vector<float> distance;  ///< per cell, from its centre; cap when no point is nearer
        };
        std::optional<Field> field_;
        std::size_t size_{0};
        std::unordered_map<Key, std::vector<Eigen::Vector2d>> cells_;
    };
}  // namespace ompl_frtree

#endif
