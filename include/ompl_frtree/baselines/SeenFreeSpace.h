#ifndef OMPL_FRTREE_BASELINES_SEEN_FREE_SPACE_
#define OMPL_FRTREE_BASELINES_SEEN_FREE_SPACE_

#include <vector>

#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/geometry/Scan.h"

namespace ompl_frtree
{
    /** \brief The part of the workspace the sensor has seen free so far: a grid over the bounds whose cells are
        marked when a beam passes through them short of its hit point (or up to the maximum range for a beam with
        no return). The receding-horizon baselines drive only where their footprint stays in this seen-free space,
        so they never enter a shadow that could hide an obstacle. */
    class SeenFreeSpace
    {
    public:
        /** \brief An unseen grid over \e bounds with square cells of \e cellSize (m). Throws std::invalid_argument
            if the bounds are empty or \e cellSize is not positive and finite. */
        SeenFreeSpace(const Box2 &bounds, double cellSize = 0.05);

        /** \brief Forgets everything seen. */
        void clear();

        /** \brief Marks the cells that \e scan's beams traverse, each up to \e hitClearance (m) short of the nearest
            hit among the beam and its two neighbours (the full range for a beam whose neighbourhood saw nothing). */
        void addScan(const Scan &scan, double hitClearance);

        /** \brief True iff \e point lies in a cell seen free. Points outside the bounds are never free. */
        bool isSeenFree(const Eigen::Vector2d &point) const;

        /** \brief True iff every sample point of \e samples (body frame, e.g. footprintSamples) at \e pose is seen
            free. */
        bool containsAll(const std::vector<Eigen::Vector2d> &samples, const Pose2 &pose) const;

        /** \brief Body-frame points covering \e footprint (its vertices, its edges and its inside) no more than
            \e spacing (m) apart. */
        static std::vector<Eigen::Vector2d> footprintSamples(const Footprint &footprint, double spacing);

        /** \brief Number of cells seen free. */
        std::size_t seenCount() const { return seenCount_; }

    private:
        /** \brief Index of the cell holding \e point, or -1 outside the bounds. */
        long cellOf(const Eigen::Vector2d &point) const;
        void mark(const Eigen::Vector2d &point);

        Box2 bounds_;
        double cellSize_;
        long width_;
        long height_;
        std::vector<bool> seen_;
        std::size_t seenCount_{0};
    };
}  // namespace ompl_frtree

#endif
