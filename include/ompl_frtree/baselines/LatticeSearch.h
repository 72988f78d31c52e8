#ifndef OMPL_FRTREE_BASELINES_LATTICE_SEARCH_
#define OMPL_FRTREE_BASELINES_LATTICE_SEARCH_

#include <cstddef>
#include <cstdint>
#include <vector>

#include "ompl_frtree/world/CollisionChecker.h"

namespace ompl_frtree
{
    /** \brief Parameters of the SE(2) lattice search (defaults in brackets). */
    struct LatticeParams
    {
        double resolution{0.05};        ///< spacing of the position grid (m) [0.05]
        unsigned int headings{32};      ///< number of headings [32]
        double motionResolution{0.01};  ///< footprint travel between checked poses along an edge (m) [0.01]
        /** \brief Cost per radian turned (m/rad) [0.3]: about what the corners of a 0.6 x 0.4 m footprint travel.
            Without it headings tie and A* expands every heading of every cell it reaches; the reported length is
            the positions' length alone. */
        double rotationCost{0.3};
        double verifyResolution{
            0.005};  ///< the path found is re-checked at this travel (m); failing edges are dropped [0.005]
        unsigned int maxVerifyRounds{20};  ///< searches repeated after failed verifications before giving up [20]
        std::size_t maxNodes{40000000};    ///< guard on the lattice size (positions x headings) [4e7]
    };

    /** \brief The result of a lattice search. */
    struct LatticePath
    {
        bool found{false};          ///< a path to the goal disc exists on the lattice
        std::vector<Pose2> poses;   ///< lattice poses from the start to the first one within the goal tolerance
        double length{0.0};         ///< length of the positions (m)
        std::size_t expansions{0};  ///< nodes closed by the search
        std::size_t edgeChecks{0};  ///< dense edge checks made
    };

    /** \brief Shortest known-map paths for the exact footprint on an SE(2) lattice: positions on a grid anchored at
        the start, headings k 2 pi / headings (aligned with the world axes, so axis-aligned narrow openings are
        representable), moves to the 16 grid neighbours within a knight's move (optionally turning one heading step)
        and turns in place; the path begins with the exact start pose turning onto the nearest lattice heading.

        A* with, as heuristic, the larger of the planar distance to the goal disc and a 2D Dijkstra over the positions
        that can hold the footprint's inscribed disc (a relaxation that also proves many worlds infeasible at once).
        Every pose is checked exactly, every edge at motionResolution when the search closes its end node (lazy
        evaluation: only edges on the search frontier are ever checked), and the path found is re-checked at
        verifyResolution (that of the ground-truth checkPath); edges that fail are excluded and the search repeated.
        Holonomic (the robot may translate in any direction), like the geometric baselines. Used for the benchmark's
        reference lengths and feasibility detection; a lattice path is at most a few percent longer than the
        continuous optimum in its homotopy class, and shortcutting it closes most of that gap. */
    class LatticeSearch
    {
    public:
        /** \brief A search over \e checker's world. Throws std::invalid_argument for a non-positive resolution, fewer
            than 4 headings or a non-positive motion resolution. */
        LatticeSearch(const CollisionChecker &checker, const LatticeParams &params = {});

        /** \brief The shortest lattice path from \e start to any pose within \e tolerance of \e goal (empty, not
            found, if the start is in collision, cannot turn onto the lattice heading, or no path exists). Throws
           std::invalid_argument if the lattice would exceed maxNodes or the start is outside the bounds. */
        LatticePath search(const Pose2 &start, const Eigen::Vector2d &goal, double tolerance) const;

    private:
        const CollisionChecker &checker_;
        LatticeParams params_;
    };
}  // namespace ompl_frtree

#endif
