#ifndef OMPL_FRTREE_WORLD_RECORDING_SENSOR_
#define OMPL_FRTREE_WORLD_RECORDING_SENSOR_

#include <vector>

#include "ompl_frtree/world/Sensor.h"

namespace ompl_frtree
{
    /** \brief A Sensor that passes another's scans through and keeps each with the robot pose it was taken at:
        what a navigation saw, for checking afterwards that it drove only where it had seen free space
        (SeenFreeArea::firstPoseOutside). */
    class RecordingSensor : public Sensor
    {
    public:
        /** \brief One scan and the robot's pose when it was taken. */
        struct Record
        {
            Pose2 pose;  ///< the robot's pose (the argument of scan())
            Scan scan;   ///< what the sensor returned
        };

        /** \brief Records the scans of \e sensor (not null; throws std::invalid_argument otherwise). */
        explicit RecordingSensor(SensorPtr sensor);

        Scan scan(const Pose2 &pose) override;

        Pose2 mounting() const override { return sensor_->mounting(); }

        double range() const override { return sensor_->range(); }

        /** \brief Resets the recorded sensor and forgets the records (a new navigation). */
        void reset() override;

        /** \brief Every scan since construction or the last reset(), in order. */
        const std::vector<Record> &records() const { return records_; }

    private:
        SensorPtr sensor_;
        std::vector<Record> records_;
    };
}  // namespace ompl_frtree

#endif
