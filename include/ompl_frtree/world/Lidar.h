#ifndef OMPL_FRTREE_WORLD_LIDAR_
#define OMPL_FRTREE_WORLD_LIDAR_

#include <cstdint>
#include <random>

#include "ompl_frtree/geometry/Scan.h"
#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    /** \brief Parameters of the simulated planar lidar. */
    struct LidarParams
    {
        double range{5.0};        ///< maximum range (m)
        double fovDeg{360.0};     ///< field of view (degrees), centred on the heading
        int beams{720};           ///< number of beams
        double noiseStddev{0.0};  ///< Gaussian range noise (m); 0 = none
    };

    /** \brief A simulated 2D lidar over a World: exact ray casting against circles, boxes, polygons, the bounds
        (walls) and grid cells. Deterministic; noise comes from the caller's seeded generator. */
    class Lidar
    {
    public:
        Lidar(const World &world, const LidarParams &params);

        /** \brief A scan from \e pose. With noise > 0, \e rng must be given. */
        Scan scan(const Pose2 &pose, std::mt19937_64 *rng = nullptr) const;

        /** \brief Distance along the ray from \e origin at world angle \e angle to the first obstacle or wall,
            or +infinity if none within \e maxRange. */
        double castRay(const Eigen::Vector2d &origin, double angle, double maxRange) const;

        const LidarParams &params() const { return params_; }

    private:
        const World &world_;
        LidarParams params_;
    };
}  // namespace ompl_frtree

#endif
