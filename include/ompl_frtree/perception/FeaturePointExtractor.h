#ifndef OMPL_FRTREE_PERCEPTION_FEATURE_POINT_EXTRACTOR_
#define OMPL_FRTREE_PERCEPTION_FEATURE_POINT_EXTRACTOR_

#include <vector>

#include "ompl_frtree/geometry/Scan.h"

namespace ompl_frtree
{
    /** \brief Parameters of feature point extraction (LOAM-style smoothness). */
    struct FeaturePointParams
    {
        int window{5};                    ///< neighbours on each side in the smoothness sum
        double smoothnessThreshold{0.1};  ///< range-normalised smoothness above which a point is a corner
        int maxPoints{30};                ///< at most this many feature points (the sharpest)
        double suppressionRadius{0.05};   ///< neighbours closer than this to a kept point are suppressed (m)
    };

    /** \brief A corner-like point of the scan: the paper's feature point. */
    struct FeaturePoint
    {
        std::size_t beam{0};              ///< index of the beam in the scan
        Eigen::Vector2d point{0.0, 0.0};  ///< world-frame position
        double angle{0.0};                ///< world-frame azimuth from the sensor
        double range{0.0};                ///< range from the sensor (m)
        double smoothness{0.0};           ///< normalised smoothness value c
    };

    /** \brief Extracts feature points from a scan (paper, Algorithm 1 line 1). Output is ordered by beam angle. */
    class FeaturePointExtractor
    {
    public:
        /** \brief Throws std::invalid_argument naming the parameter when \e params is invalid. */
        explicit FeaturePointExtractor(const FeaturePointParams &params = FeaturePointParams());

        /** \brief The feature points of \e scan, ordered by increasing beam angle. */
        std::vector<FeaturePoint> extract(const Scan &scan) const;

        /** \brief The parameters in use. */
        const FeaturePointParams &params() const { return params_; }

    private:
        FeaturePointParams params_;
    };
}  // namespace ompl_frtree

#endif
