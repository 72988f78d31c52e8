#ifndef OMPL_FRTREE_WORLD_SCENARIO_
#define OMPL_FRTREE_WORLD_SCENARIO_

#include <stdexcept>
#include <string>

#include "ompl_frtree/geometry/Footprint.h"
#include "ompl_frtree/world/Lidar.h"
#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    /** \brief The robot's motion model. */
    enum class RobotModel
    {
        Omnidirectional,  ///< body-frame vx, vy and yaw rate
        Unicycle          ///< forward speed and yaw rate
    };

    /** \brief The robot: exact footprint, motion model and limits. */
    struct RobotDescription
    {
        Footprint footprint{Footprint::box(0.6, 0.4)};
        RobotModel model{RobotModel::Omnidirectional};
        double maxSpeed{1.0};    ///< m/s
        double maxYawRate{1.5};  ///< rad/s
    };

    /** \brief A navigation problem: world, robot, sensor, start pose and goal position. */
    struct Scenario
    {
        std::string name;
        World world;
        RobotDescription robot;
        LidarParams sensor;
        Pose2 start;
        Eigen::Vector2d goal{0.0, 0.0};
        double goalTolerance{0.3};
    };

    /** \brief A problem in a scenario file. what() reads "FILE:LINE: FIELD: message" (LINE is 1-based; omitted
        when the problem has no line, e.g. an unreadable file). */
    class ScenarioError : public std::runtime_error
    {
    public:
        ScenarioError(const std::string &file, int line, const std::string &field, const std::string &message);
        const std::string &file() const { return file_; }
        int line() const { return line_; }
        const std::string &field() const { return field_; }

    private:
        std::string file_;
        int line_;
        std::string field_;
    };

    /** \brief Load and validate a scenario file (the schema in docs/scenario-format.md). Throws ScenarioError. */
    Scenario loadScenario(const std::string &path);

    /** \brief Write \e scenario in the same schema (obstacles only; a grid is not written). */
    void saveScenario(const Scenario &scenario, const std::string &path);

    /** \brief Human summary: name, bounds, obstacle counts, robot, sensor, start, goal. */
    std::string describeScenario(const Scenario &scenario);
}  // namespace ompl_frtree

#endif
