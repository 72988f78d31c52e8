#ifndef OMPL_FRTREE_OPTIMIZATION_CORRIDOR_PATH_OPTIMIZER_
#define OMPL_FRTREE_OPTIMIZATION_CORRIDOR_PATH_OPTIMIZER_

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "ompl_frtree/decomposition/LineSegmentDecomposition.h"
#include "ompl_frtree/optimization/CorridorOptimizer.h"
#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    /** \brief Length and smoothness of an SE(2) path. */
    struct PathQuality
    {
        double length{0.0};    ///< length of the positions (m)
        double rotation{0.0};  ///< total absolute heading change (rad)
        /** \brief Bending energy of the positions, sum of squared turning angles / resolution over the path
            resampled every \e resolution of arc length (rad^2/m): about the integral of squared curvature for a
            smooth path, and turning^2 / resolution for a corner, so paths measured at one resolution compare
            fairly however densely their states lie. */
        double bendingEnergy{0.0};
        double omplSmoothness{0.0};  ///< ompl::geometric::PathGeometric::smoothness() of the states as given

        /** \brief The quality of \e poses, bending energy at \e resolution (m). */
        static PathQuality measure(const std::vector<Pose2> &poses, double resolution = 0.05);
    };

    /** \brief Parameters of the post-processor. */
    struct PathOptimizerParams
    {
        /** \brief Free regions around the path's segments in a known world. Consecutive regions overlap by about
            twice the extension along the path, which must hold the robot's length with margins at every
            hand-over: the default extension (0.6 m; the decomposition's own default is 0.3) suits robots up to
            about 1 m long. */
        DecompositionParams decomposition{defaultDecomposition()};
        double obstacleSpacing{0.02};    ///< spacing of the world's boundary samples (m; at most 2 margin)
        double simplifyTolerance{0.05};  ///< Douglas-Peucker tolerance before regions are built (m)
        double maxSegmentLength{1.2};    ///< longer segments are split before regions are built (m)

        /** \brief Windows: optimize at most regionsPerWindow regions at once; a window that does not reach the
            path's end keeps its trajectory up to the hand-over into its region commitRegions and starts the next
            window there (with the velocity it has there). */
        int regionsPerWindow{5};
        int commitRegions{3};  ///< regions of a window kept before the next window starts (see above)

        double collisionResolution{0.005};  ///< FCL motion check of the result (m)
        double qualityResolution{0.05};     ///< PathQuality::measure resolution (m)
        bool requireNoLonger{true};         ///< reject a result longer than the input
        /** \brief For every window. The defaults differ from OptimizerParams' in the cost: with the goal fixed the
            progress term only bends the path towards it, and less weight on control differences keeps the result
            shorter than its input (on seeded forests all of 20 RRTstar paths, against 17 with the planner's
            weights). */
        OptimizerParams optimizer{defaultOptimizer()};

        /** \brief The optimizer defaults with the post-processing cost described above. */
        static OptimizerParams defaultOptimizer()
        {
            OptimizerParams o;
            o.weights.progress = 0.0;
            o.weights.speedSmoothness = 0.5;
            o.margin = 0.01;  // the 1 cm it was measured with (FRTree's 5 mm sits on top of a 2 cm region margin)
            return o;
        }

        /** \brief The decomposition defaults with the longer extension described above. */
        static DecompositionParams defaultDecomposition()
        {
            DecompositionParams d;
            d.extension = 0.6;
            // 3 cm from the world's samples and the plain disc of Liu et al.: a known world's regions need no
            // narrowing at gaps the robot does not aim through.
            d.margin = 0.03;
            d.maxShortAxis = std::numeric_limits<double>::infinity();
            return d;
        }
    };

    /** \brief What the last optimize() call did. */
    struct PathOptimizationStats
    {
        bool accepted{false};  ///< the path was replaced
        std::string message;   ///< "optimized" or why the path was left unchanged
        PathQuality before;    ///< of the path as given
        PathQuality after;     ///< of the optimized trajectory (also when it was rejected for being longer)
        int regions{0};        ///< free regions of the corridor
        int windows{0};        ///< optimization windows solved
        int iterations{0};     ///< Ipopt iterations, all windows
        double timeMs{0.0};    ///< wall time of the call (ms)
    };

    /** \brief A post-processor with the shape of ompl::geometric::PathSimplifier: it turns an SE(2) path into a
        smooth, geometry-aware trajectory through convex free regions with CorridorOptimizer, for (1) a given
        corridor (e.g. FRTree's) or (2) any OMPL planner's path in a known World, whose free regions it builds
        around the path's segments (LineSegmentDecomposition of the World's obstacle boundaries). Long corridors
        are optimized in windows. The path's first and last states are kept exactly. The path is replaced by the
        dense trajectory (<= OptimizerParams::denseStep and denseYawStep between states) only if every window
        passed the dense corridor check, every state is valid for the SpaceInformation, the motion is collision
        free in the World (FCL, if one is set) and, with requireNoLonger, it is no longer than before; otherwise
        optimize() returns false and leaves the path unchanged. lastStats() tells what happened.
        Not safe for concurrent optimize() calls on one instance. */
    class CorridorPathOptimizer
    {
    public:
        /** \brief Throws std::invalid_argument if the state space of \e si is not an SE2StateSpace or a parameter
            is invalid. */
        CorridorPathOptimizer(ompl::base::SpaceInformationPtr si, const Footprint &footprint, RobotModel model,
                              double maxSpeed, double maxYawRate,
                              const PathOptimizerParams &params = PathOptimizerParams());
        ~CorridorPathOptimizer();

        /** \brief The known world: regions are built from its obstacle boundaries and results are checked against
            it with FCL. Throws std::invalid_argument for an invalid world. */
        void setWorld(std::shared_ptr<const World> world);

        /** \brief (2) Optimize \e path in the known world (setWorld()). */
        bool optimize(ompl::geometric::PathGeometric &path, const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief (1) Optimize \e path through \e corridor: its first state must lie in the first region and its last
            state in the last one. */
        bool optimize(ompl::geometric::PathGeometric &path, const std::vector<ConvexPolygon> &corridor,
                      const ompl::base::PlannerTerminationCondition &ptc);

        /** \brief The free regions the known-world variant builds around \e poses (one per simplified, split
            segment); empty without a world. */
        std::vector<ConvexPolygon> buildCorridor(const std::vector<Pose2> &poses) const;

        /** \brief What the last optimize() call did. */
        const PathOptimizationStats &lastStats() const;

        /** \brief The parameters. */
        const PathOptimizerParams &params() const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_frtree

#endif
