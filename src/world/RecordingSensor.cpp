#include "ompl_frtree/world/RecordingSensor.h"

#include <stdexcept>

namespace ompl_frtree
{
    RecordingSensor::RecordingSensor(SensorPtr sensor) : sensor_(std::move(sensor))
    {
        if (!sensor_)
            throw std::invalid_argument("RecordingSensor: the sensor is null");
    }

    Scan RecordingSensor::scan(const Pose2 &pose)
    {
        records_.push_back({pose, sensor_->scan(pose)});
        return records_.back().scan;
    }

    void RecordingSensor::reset()
    {
        sensor_->reset();
        records_.clear();
    }
}  // namespace ompl_frtree
