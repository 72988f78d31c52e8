#ifndef OMPL_FRTREE_PLANNER_SENSOR_
#define OMPL_FRTREE_PLANNER_SENSOR_

#include <cstdint>
#include <memory>
#include <random>

#include "ompl_frtree/geometry/Scan.h"
#include "ompl_frtree/world/Lidar.h"

namespace ompl_frtree
{
    /** \brief Where FRTree's perception comes from: a planar scan taken at a pose. Implement it to feed a real
        laser scanner (or any 2D point cloud, see Scan::fromPoints) into the planner. */
    class Sensor
    {
    public:
        virtual ~Sensor() = default;

        /** \brief A scan taken with the robot at \e pose (world frame). Its Scan::pose is the sensor's own pose
            there: \e pose composed with mounting(). */
        virtual Scan scan(const Pose2 &pose) = 0;

        /** \brief The sensor's pose on the robot, in the robot's body frame (identity: at the robot's reference
            point, looking along its heading). */
        virtual Pose2 mounting() const { return Pose2(); }

        /** \brief The maximum range of the sensor (m). */
        virtual double range() const = 0;

        /** \brief Forget per-run state (e.g. reseed noise) before a new navigation. */
        virtual void reset() {}
    };

    /** \brief Shared handle to a sensor. */
    using SensorPtr = std::shared_ptr<Sensor>;

    /** \brief The simulated lidar over a known World: the sensor used in the demos, tests and benchmarks, mounted
        at LidarParams::offset. */
    class LidarSensor : public Sensor
    {
    public:
        /** \brief Scans \e world (kept alive by the pointer) with \e params; noise, if any, is seeded by \e seed. */
        LidarSensor(std::shared_ptr<const World> world, const LidarParams &params, std::uint64_t seed = 1);

        Scan scan(const Pose2 &pose) override;

        double range() const override { return lidar_.params().range; }

        Pose2 mounting() const override { return lidar_.params().offset; }

        void reset() override { rng_.seed(seed_); }

    private:
        std::shared_ptr<const World> world_;
        Lidar lidar_;
        std::uint64_t seed_;
        std::mt19937_64 rng_;
    };
}  // namespace ompl_frtree

#endif
