#ifndef OMPL_FRTREE_WORLD_LIDAR_SENSOR_
#define OMPL_FRTREE_WORLD_LIDAR_SENSOR_

#include <cstdint>
#include <memory>
#include <random>

#include "ompl_frtree/world/Sensor.h"
#include "ompl_frtree/world/Lidar.h"

namespace ompl_frtree
{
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
