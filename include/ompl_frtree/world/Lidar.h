#ifndef OMPL_FRTREE_WORLD_LIDAR_
#define OMPL_FRTREE_WORLD_LIDAR_

#include <cstdint>
#include <random>
#include <vector>

#include "ompl_frtree/geometry/Scan.h"
#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    /** \brief Parameters of the simulated planar lidar. */
    struct LidarParams
    {
        double range{5.0};               ///< maximum range (m)
        double fovDeg{360.0};            ///< field of view (degrees), centred on the heading
        int beams{720};                  ///< number of beams
        double noiseStddev{0.0};         ///< Gaussian range noise (m); 0 = none
        double dropoutProbability{0.0};  ///< probability that a beam with a return reports none; 0 = none, < 1
        /** \brief Where the lidar sits on the robot: its pose in the robot's body frame (x forward, y left, yaw
            of its centre line). Lidar::scan takes the lidar's own pose; LidarSensor, which takes the robot's,
            applies this. */
        Pose2 offset;
    };

    /** \brief A simulated 2D lidar over a World: exact ray casting against circles, boxes, polygons, the bounds
        (walls) and grid cells (Amanatides-Woo traversal). Deterministic; noise comes from the caller's seeded
        generator: Gaussian range noise on each return, and dropped beams (a beam whose ray hits something reports
        no return, +infinity, with probability dropoutProbability, as a real lidar loses returns off dark or
        glancing surfaces).

        Beams are spread evenly over the field of view centred on the heading, in increasing angle: with a full
        360 degree view, N beams at -pi + k 2pi/N (k = 0..N-1, no duplicate at +pi); otherwise from -fov/2 to +fov/2
        inclusive (a single beam looks straight ahead). A sensor inside an obstacle or outside the bounds reads 0.
        Per scan, obstacles are culled by their bounding circle against the range, and each is tested only
        against the beams inside its angular extent. The lidar caches the world's shapes at construction: \e world
        must outlive it and not change while it is used. */
    class Lidar
    {
    public:
        /** \brief Throws std::invalid_argument if \e params are out of range (range and fov positive, fov at most
            360, beams >= 1, noise >= 0, dropout probability in [0, 1), all finite, offset included) or the world
            is invalid (World::validate). */
        Lidar(const World &world, const LidarParams &params);

        /** \brief A scan from \e pose: ranges of beams with no return within the range are +infinity. With
            dropout, each beam that hits is dropped (reads +infinity) with probability dropoutProbability; with
            noise, each remaining hit range gets Gaussian noise and is clamped to [0, range]. Per beam in order,
            the dropout draw (if dropout > 0) comes before the noise draw (if noise > 0): with dropout 0 the
            generator is used exactly as without the dropout model. Throws std::invalid_argument if the pose is
            not finite, or noise or dropout > 0 and \e rng is null. */
        Scan scan(const Pose2 &pose, std::mt19937_64 *rng = nullptr) const;

        /** \brief Distance along the ray from \e origin at world angle \e angle to the first obstacle or wall,
            or +infinity if none within \e maxRange. */
        double castRay(const Eigen::Vector2d &origin, double angle, double maxRange) const;

        /** \brief The beam angles in the sensor frame, increasing. */
        std::vector<double> beamAngles() const;

        /** \brief The parameters. */
        const LidarParams &params() const { return params_; }

    private:
        /** \brief An obstacle ready for ray casting. */
        struct Shape
        {
            BoundingCircle bound;  ///< the circle itself for a circle obstacle
            bool isCircle{false};
            ConvexPolygon polygon;  ///< boxes and polygons
        };

        /** \brief Ray parameter of the first hit of the ray o + t d (unit d) with \e shape, or +infinity. */
        static double castShape(const Shape &shape, const Eigen::Vector2d &o, const Eigen::Vector2d &d);

        /** \brief First hit with the walls or the grid within \e maxRange, or +infinity. */
        double castStatic(const Eigen::Vector2d &o, const Eigen::Vector2d &d, double maxRange) const;

        /** \brief First hit with an occupied grid cell within \e maxRange, or +infinity. */
        double castGrid(const Eigen::Vector2d &o, const Eigen::Vector2d &d, double maxRange) const;

        const World &world_;
        LidarParams params_;
        std::vector<Shape> shapes_;
    };

    /** \brief The hit points of \e scan in the sensor frame (beams with a return only, in beam order). */
    std::vector<Eigen::Vector2d> sensorFrameHitPoints(const Scan &scan);
}  // namespace ompl_frtree

#endif
