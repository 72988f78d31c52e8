#ifndef OMPL_FRTREE_PERCEPTION_FEATURE_POINT_EXTRACTOR_
#define OMPL_FRTREE_PERCEPTION_FEATURE_POINT_EXTRACTOR_

#include <vector>

#include "ompl_frtree/geometry/Scan.h"
#include "ompl_frtree/perception/ScanTopology.h"

namespace ompl_frtree
{
    /** \brief Parameters of feature point extraction (LOAM-style smoothness).

        Smoothness of hit p_i over a window of w' beams on each side, with the LOAM sum
        S = sum_{0<|j|<=w'} (p_{i+j} - p_i) and the chord p_{i+w'} - p_{i-w'} of unit normal n:
            c_i = 2 |n . S| / ((w' + 1) |chord|).
        Projecting S on the chord's normal removes the along-surface part that the uneven spacing on an oblique
        flat wall produces; dividing by the chord (about 2 w' r_i dtheta) normalises by range and by angular
        resolution, so one threshold works near and far and for any lidar. For a vertex of interior angle phi
        seen symmetrically c = cot(phi / 2): 1 for a box corner, 0.58 for 120 deg, 0 on a flat wall; a circle
        whose beams are tau apart on it gives about (2 w' + 1) tau / 6.
        The window never reaches across a link that is not BeamLink::Continuous (no-return beam, depth jump,
        angular gap): a hit next to one is an edge (the end of a surface next to free space, or either side of a
        depth jump) and is a feature explicitly, with smoothness +infinity.
        The authors kept 30 points of a 3.5 m crop; a 5 m scan of the dense forest (1 tree per m^2) has ~53
        edges, and dropping some merges pairs across several trees (shorter directions), hence 60. */
    struct FeaturePointParams
    {
        int window{5};                      ///< w: neighbours on each side in the smoothness sum
        int minWindow{3};                   ///< hits with fewer continuous neighbours on a side are no corner
        double smoothnessThreshold{0.5};    ///< c above which a hit is a corner (0.5: sharper than ~127 deg)
        int maxPoints{60};                  ///< at most this many: edges (nearest first), then corners (sharpest)
        double suppressionRadius{0.05};     ///< corners closer than this to a kept point are suppressed (m)
        DiscontinuityParams discontinuity;  ///< what breaks the surface between neighbouring beams
    };

    /** \brief A corner-like point of the scan: the paper's feature point. */
    struct FeaturePoint
    {
        std::size_t beam{0};              ///< index of the beam in the scan
        Eigen::Vector2d point{0.0, 0.0};  ///< world-frame position
        double angle{0.0};                ///< world-frame azimuth from the sensor
        double range{0.0};                ///< range from the sensor (m)
        double smoothness{0.0};           ///< normalised smoothness value c (+infinity for an edge)
        bool edge{false};                 ///< true iff the end of a surface next to free space or a depth jump
    };

    /** \brief Extracts feature points from a scan (paper, Algorithm 1 line 1). Output is ordered by beam angle. */
    class FeaturePointExtractor
    {
    public:
        /** \brief Throws std::invalid_argument naming the parameter when \e params is invalid. */
        explicit FeaturePointExtractor(const FeaturePointParams &params = FeaturePointParams());

        /** \brief The feature points of \e scan, ordered by increasing beam angle. Throws std::invalid_argument
            for a malformed scan (see ScanTopology::validate()). */
        std::vector<FeaturePoint> extract(const Scan &scan) const;

        /** \brief The smoothness c of hit \e beam (see FeaturePointParams), +infinity for an edge, NaN when the
            beam has no return or too short a continuous window. */
        double smoothness(const ScanTopology &topology, const std::vector<Eigen::Vector2d> &points,
                          std::size_t beam) const;

        /** \brief The parameters in use. */
        const FeaturePointParams &params() const { return params_; }

    private:
        /** \brief Number of continuous neighbours of \e beam on one side (\e forward: counter-clockwise),
            at most the window. */
        int continuousRun(const ScanTopology &topology, std::size_t beam, bool forward) const;

        FeaturePointParams params_;
    };
}  // namespace ompl_frtree

#endif
