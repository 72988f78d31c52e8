#ifndef OMPL_FRTREE_WORLD_SCENARIO_
#define OMPL_FRTREE_WORLD_SCENARIO_

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "ompl_frtree/geometry/Robot.h"
#include "ompl_frtree/world/Lidar.h"
#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    /** \brief A navigation problem: world, robot, sensor, start pose and goal position. */
    struct Scenario
    {
        std::string name;                ///< defaults to the file's stem when loaded
        World world;                     ///< bounds, obstacles and the map's grid (if any)
        RobotDescription robot;          ///< footprint, model, limits
        LidarParams sensor;              ///< range, fov_deg, beams (noise is not part of the file)
        Pose2 start;                     ///< x, y, yaw (rad)
        Eigen::Vector2d goal{0.0, 0.0};  ///< x, y
        double goalTolerance{0.3};       ///< m
        /** \brief The map_server YAML the grid came from (as resolved when loading: the scenario's directory joined
            with the file's `map:` value); empty if none. saveScenario writes it relative to the output file. */
        std::string mapFile;
    };

    /** \brief The most a scenario or map file may ask for: more is refused with a ScenarioError instead of being
        allocated or computed (docs/scenario-format.md, "Limits"). */
    struct ScenarioLimits
    {
        static constexpr std::uintmax_t maxFileBytes = 16u << 20;  ///< a scenario or map YAML file (16 MiB)
        static constexpr double maxMagnitude = 1e6;                ///< any number's absolute value
        static constexpr std::size_t maxObstacles = 100000;        ///< entries of `obstacles`
        static constexpr std::size_t maxPolygonVertices = 1000;    ///< vertices of an obstacle polygon
        static constexpr std::size_t maxFootprintVertices = 100;   ///< vertices of robot.footprint
        static constexpr long maxBeams = 36000;                    ///< sensor.beams (a 0.01 degree lidar)
        static constexpr long maxMapCells = 100000000;             ///< width x height of a map image
        static constexpr double minMapResolution = 1e-3;           ///< a map's resolution (m per cell)
    };

    /** \brief A problem in a scenario file. what() reads "FILE:LINE: FIELD: message" (LINE is 1-based; omitted
        when the problem has no line, e.g. an unreadable file). */
    class ScenarioError : public std::runtime_error
    {
    public:
        /** \brief The error \e message about \e field at \e line (1-based, 0 for none) of \e file. */
        ScenarioError(const std::string &file, int line, const std::string &field, const std::string &message);
        /** \brief The file the problem is in. */
        const std::string &file() const { return file_; }
        /** \brief The 1-based line of the problem, 0 when it has none. */
        int line() const { return line_; }
        /** \brief The field, as a path such as "obstacles[0].circle.radius" (empty when none). */
        const std::string &field() const { return field_; }

    private:
        std::string file_;
        int line_;
        std::string field_;
    };

    /** \brief Load and validate a scenario file (the schema in docs/scenario-format.md), including its map_server
        map (YAML + PGM image) if it names one. Throws ScenarioError for: an unreadable file or a YAML syntax
        error; an unknown or duplicate key; a value of the wrong type; a missing required field; a non-convex or
        degenerate polygon or footprint; a non-positive radius, size or limit; start or goal outside the bounds;
        the start pose in collision; an unreadable or invalid map YAML or image. */
    Scenario loadScenario(const std::string &path);

    /** \brief Write \e scenario in the same schema, numbers in shortest round-trip form, so loading the file gives
        the same scenario back. The grid itself is not written: the `map:` entry refers to Scenario::mapFile.
        The map path is written relative to the output file unless that would climb to the filesystem root.
        \e comment (may span lines) is written first as '#' lines. Throws ScenarioError if the file cannot be
        written. */
    void saveScenario(const Scenario &scenario, const std::string &path, const std::string &comment = "");

    /** \brief Human summary: name, bounds, obstacle counts, robot, sensor, start, goal. */
    std::string describeScenario(const Scenario &scenario);
}  // namespace ompl_frtree

#endif
