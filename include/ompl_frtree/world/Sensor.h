#ifndef OMPL_FRTREE_WORLD_SENSOR_
#define OMPL_FRTREE_WORLD_SENSOR_

#include <memory>

#include "ompl_frtree/geometry/Scan.h"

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
}  // namespace ompl_frtree

#endif
