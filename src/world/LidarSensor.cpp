#include "ompl_frtree/world/LidarSensor.h"

namespace ompl_frtree
{
    LidarSensor::LidarSensor(std::shared_ptr<const World> world, const LidarParams &params, std::uint64_t seed)
        : world_(std::move(world)), lidar_(*world_, params), seed_(seed), rng_(seed)
    {
    }

    Scan LidarSensor::scan(const Pose2 &pose)
    {
        return lidar_.scan(pose.compose(mounting()), &rng_);
    }
}  // namespace ompl_frtree
