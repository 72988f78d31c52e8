#include "ompl_frtree/world/Scenario.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "YamlReader.h"
#include "ompl_frtree/world/CollisionChecker.h"
#include "ompl_frtree/world/MapServerLoader.h"

namespace ompl_frtree
{
    namespace
    {
        using Eigen::Vector2d;
        namespace fs = std::filesystem;

        constexpr double kDegToRad = M_PI / 180.0;
        using Limits = ScenarioLimits;

        std::string formatMessage(const std::string &file, int line, const std::string &field,
                                  const std::string &message)
        {
            std::string s = file;
            if (line > 0)
                s += ":" + std::to_string(line);
            s += ": ";
            if (!field.empty())
                s += field + ": ";
            return s + message;
        }

        // Checks a polygon given in order; Footprint::isValidShape words its reasons for footprints.
        void requireConvex(const YamlReader &r, const YAML::Node &node, const std::string &field,
                           const std::vector<Vector2d> &vertices, const std::string &what)
        {
            std::string why;
            if (Footprint::isValidShape(vertices, &why))
                return;
            const std::string word = "footprint";
            if (const auto at = why.find(word); at != std::string::npos)
                why.replace(at, word.size(), what);
            r.fail(node, field, why);
        }

        Box2 readBounds(const YamlReader &r, const YAML::Node &node)
        {
            r.expectMap(node, "bounds", {"min", "max"});
            const Vector2d lo = r.point(r.required(node, "bounds", "min"), "bounds.min");
            const Vector2d hi = r.point(r.required(node, "bounds", "max"), "bounds.max");
            if (!(hi.x() > lo.x()) || !(hi.y() > lo.y()))
                r.fail(node["max"], "bounds.max", "must be greater than bounds.min in x and y");
            return {lo, hi};
        }

        Footprint readFootprint(const YamlReader &r, const YAML::Node &robot)
        {
            const YAML::Node box = robot["box"], footprint = robot["footprint"];
            if (box && footprint)
                r.fail(footprint, "robot.footprint", "give either robot.box or robot.footprint, not both");
            if (box)
            {
                r.expectMap(box, "robot.box", {"length", "width"});
                const double length = r.positive(r.required(box, "robot.box", "length"), "robot.box.length");
                const double width = r.positive(r.required(box, "robot.box", "width"), "robot.box.width");
                try
                {
                    return Footprint::box(length, width);
                }
                catch (const std::invalid_argument &e)  // too small
                {
                    r.fail(box, "robot.box", e.what());
                }
            }
            if (footprint)
            {
                const auto vertices = r.points(footprint, "robot.footprint", Limits::maxFootprintVertices);
                requireConvex(r, footprint, "robot.footprint", vertices, "footprint");
                return Footprint(vertices);
            }
            return RobotDescription().footprint;
        }

        RobotDescription readRobot(const YamlReader &r, const YAML::Node &node)
        {
            r.expectMap(
                node, "robot",
                {"box", "footprint", "model", "max_speed", "max_yaw_rate", "max_acceleration", "max_yaw_acceleration"});
            RobotDescription robot;
            robot.footprint = readFootprint(r, node);
            if (const YAML::Node model = node["model"])
            {
                const std::string name = r.text(model, "robot.model");
                if (name == "omnidirectional")
                    robot.model = RobotModel::Omnidirectional;
                else if (name == "unicycle")
                    robot.model = RobotModel::Unicycle;
                else
                    r.fail(model, "robot.model", "expected omnidirectional or unicycle, got '" + name + "'");
            }
            if (node["max_speed"])
                robot.maxSpeed = r.positive(node["max_speed"], "robot.max_speed");
            if (node["max_yaw_rate"])
                robot.maxYawRate = r.positive(node["max_yaw_rate"], "robot.max_yaw_rate");
            if (node["max_acceleration"])
                robot.maxAcceleration = r.positive(node["max_acceleration"], "robot.max_acceleration");
            if (node["max_yaw_acceleration"])
                robot.maxYawAcceleration = r.positive(node["max_yaw_acceleration"], "robot.max_yaw_acceleration");
            return robot;
        }

        LidarParams readSensor(const YamlReader &r, const YAML::Node &node)
        {
            r.expectMap(node, "sensor", {"range", "fov_deg", "beams", "offset"});
            LidarParams sensor;
            if (node["range"])
                sensor.range = r.positive(node["range"], "sensor.range");
            if (node["fov_deg"])
            {
                sensor.fovDeg = r.positive(node["fov_deg"], "sensor.fov_deg");
                if (sensor.fovDeg > 360.0)
                    r.fail(node["fov_deg"], "sensor.fov_deg", "must be at most 360");
            }
            if (node["beams"])
            {
                const long beams = r.integer(node["beams"], "sensor.beams");
                if (beams < 1 || beams > Limits::maxBeams)
                    r.fail(node["beams"], "sensor.beams", "must be between 1 and " + std::to_string(Limits::maxBeams));
                sensor.beams = static_cast<int>(beams);
            }
            if (node["offset"])
            {
                const auto offset = r.numbers(node["offset"], "sensor.offset", 3, "[x, y, yaw]");
                sensor.offset = Pose2(offset[0], offset[1], offset[2]);
            }
            return sensor;
        }

        Obstacle readObstacle(const YamlReader &r, const YAML::Node &node, const std::string &field)
        {
            r.expectMap(node, field, {"circle", "box", "polygon"});
            if (node.size() != 1)
                r.fail(node, field, "expected exactly one of circle, box, polygon");
            if (const YAML::Node c = node["circle"])
            {
                const std::string f = YamlReader::join(field, "circle");
                r.expectMap(c, f, {"center", "radius"});
                return CircleObstacle{r.point(r.required(c, f, "center"), f + ".center"),
                                      r.positive(r.required(c, f, "radius"), f + ".radius")};
            }
            if (const YAML::Node b = node["box"])
            {
                const std::string f = YamlReader::join(field, "box");
                r.expectMap(b, f, {"center", "size", "yaw"});
                BoxObstacle box;
                box.center = r.point(r.required(b, f, "center"), f + ".center");
                const YAML::Node size = r.required(b, f, "size");
                box.size = r.point(size, f + ".size");
                if (!(box.size.minCoeff() > 0.0))
                    r.fail(size, f + ".size", "both sides must be positive");
                if (b["yaw"])
                    box.yaw = r.number(b["yaw"], f + ".yaw");
                return box;
            }
            const std::string f = YamlReader::join(field, "polygon");
            const YAML::Node p = node["polygon"];
            const auto vertices = r.points(p, f, Limits::maxPolygonVertices);
            requireConvex(r, p, f, vertices, "polygon");
            return PolygonObstacle{ConvexPolygon::fromPoints(vertices)};
        }

        void requireInside(const YamlReader &r, const YAML::Node &node, const char *field, const Box2 &bounds,
                           const Vector2d &p)
        {
            if (!bounds.contains(p))
                r.fail(node, field, "lies outside the bounds");
        }

        // Names what the start footprint hits, for the error message.
        std::string startCollisionCause(const Scenario &s, const std::vector<int> &obstacleLines)
        {
            World walls(s.world.bounds());
            if (CollisionChecker(walls, s.robot.footprint).inCollision(s.start))
                return "touches or crosses the bounds";
            for (std::size_t i = 0; i < s.world.obstacles().size(); ++i)
            {
                World one(s.world.bounds());
                one.addObstacle(s.world.obstacles()[i]);
                if (CollisionChecker(one, s.robot.footprint).inCollision(s.start))
                    return "overlaps obstacles[" + std::to_string(i) + "] (line " + std::to_string(obstacleLines[i]) +
                           ")";
            }
            return "overlaps occupied cells of the map";
        }

        Scenario readScenario(const YamlReader &r)
        {
            const YAML::Node &root = r.root();
            r.expectMap(root, "",
                        {"name", "bounds", "robot", "sensor", "start", "goal", "goal_tolerance", "obstacles", "map"});
            Scenario s;
            s.name = root["name"] ? r.text(root["name"], "name") : fs::path(r.path()).stem().string();
            s.world.setBounds(readBounds(r, r.required(root, "", "bounds")));
            if (root["robot"])
                s.robot = readRobot(r, root["robot"]);
            if (root["sensor"])
            {
                s.sensor = readSensor(r, root["sensor"]);
                // The planner takes the robot's own place as seen free around the sensor: it must be on the robot.
                const YAML::Node offset = root["sensor"]["offset"];
                if (offset && !s.robot.footprint.polygon().containsStrictly(s.sensor.offset.position()))
                    r.fail(offset, "sensor.offset", "the sensor must lie inside the robot's footprint");
            }
            const YAML::Node start = r.required(root, "", "start");
            const auto pose = r.numbers(start, "start", 3, "[x, y, yaw]");
            s.start = Pose2(pose[0], pose[1], wrapAngle(pose[2]));  // any heading, kept in OMPL's [-pi, pi)
            const YAML::Node goal = r.required(root, "", "goal");
            s.goal = r.point(goal, "goal");
            if (root["goal_tolerance"])
                s.goalTolerance = r.positive(root["goal_tolerance"], "goal_tolerance");
            std::vector<int> obstacleLines;
            if (const YAML::Node obstacles = root["obstacles"])
            {
                if (!obstacles.IsSequence() && !obstacles.IsNull())
                    r.fail(obstacles, "obstacles", "expected a sequence of obstacles");
                if (obstacles.size() > Limits::maxObstacles)
                    r.fail(obstacles, "obstacles",
                           "at most " + std::to_string(Limits::maxObstacles) + " obstacles, got " +
                               std::to_string(obstacles.size()));
                for (std::size_t i = 0; obstacles.IsSequence() && i < obstacles.size(); ++i)
                {
                    s.world.addObstacle(readObstacle(r, obstacles[i], YamlReader::index("obstacles", i)));
                    obstacleLines.push_back(obstacles[i].Mark().line + 1);
                }
            }
            if (const YAML::Node map = root["map"])
            {
                fs::path file(r.text(map, "map"));
                if (file.is_relative())
                    file = fs::path(r.path()).parent_path() / file;
                s.mapFile = file.string();
                std::error_code error;
                if (!fs::is_regular_file(file, error))
                    r.fail(map, "map", "cannot open map file '" + s.mapFile + "'");
                s.world.setGrid(loadMapServerMap(s.mapFile));
            }
            requireInside(r, start, "start", s.world.bounds(), s.start.position());
            requireInside(r, goal, "goal", s.world.bounds(), s.goal);
            if (CollisionChecker(s.world, s.robot.footprint).inCollision(s.start))
                r.fail(start, "start",
                       "the robot's footprint at the start pose " + startCollisionCause(s, obstacleLines));
            return s;
        }

        // Shortest text that reads back as the same double.
        std::string num(double v)
        {
            char buffer[64];
            const auto result = std::to_chars(buffer, buffer + sizeof(buffer), v);
            return std::string(buffer, result.ptr);
        }

        // True iff the lidar is not at the robot's reference point looking along its heading.
        bool offCentre(const LidarParams &sensor)
        {
            return sensor.offset.x != 0.0 || sensor.offset.y != 0.0 || sensor.offset.yaw != 0.0;
        }

        // Millimetre rounding for the human summary.
        double rounded(double v)
        {
            return std::round(v * 1000.0) / 1000.0;
        }

        Vector2d rounded(const Vector2d &v)
        {
            return {rounded(v.x()), rounded(v.y())};
        }

        std::string point(const Vector2d &p)
        {
            return "[" + num(p.x()) + ", " + num(p.y()) + "]";
        }

        std::string points(const std::vector<Vector2d> &ps)
        {
            std::string s = "[";
            for (std::size_t i = 0; i < ps.size(); ++i)
                s += (i ? ", " : "") + point(ps[i]);
            return s + "]";
        }

        std::string quoted(const std::string &text)
        {
            YAML::Emitter e;
            e << text;
            return e.c_str();
        }

        // A footprint that Footprint::box(l, w) makes: an axis-aligned rectangle centred at the origin.
        bool isCentredBox(const Footprint &f, double &length, double &width)
        {
            const Box2 box = f.polygon().boundingBox();
            length = box.sizes().x();
            width = box.sizes().y();
            const auto &v = f.vertices();
            if (v.size() != 4)
                return false;
            for (const auto &p : v)
                if (std::abs(std::abs(p.x()) - 0.5 * length) > 1e-12 || std::abs(std::abs(p.y()) - 0.5 * width) > 1e-12)
                    return false;
            return true;
        }

        std::string obstacleLine(const Obstacle &o)
        {
            if (const auto *c = std::get_if<CircleObstacle>(&o))
                return "{circle: {center: " + point(c->center) + ", radius: " + num(c->radius) + "}}";
            if (const auto *b = std::get_if<BoxObstacle>(&o))
                return "{box: {center: " + point(b->center) + ", size: " + point(b->size) + ", yaw: " + num(b->yaw) +
                       "}}";
            return "{polygon: " + points(std::get<PolygonObstacle>(o).polygon.vertices()) + "}";
        }

        // The map's path as seen from the scenario file at `scenarioPath`.
        std::string mapReference(const std::string &mapFile, const std::string &scenarioPath)
        {
            const fs::path map = fs::absolute(mapFile), dir = fs::absolute(scenarioPath).parent_path();
            const fs::path relative = fs::relative(map, dir);
            const auto ups = std::count(relative.begin(), relative.end(), fs::path(".."));
            const fs::path below = dir.relative_path();
            const auto depth = std::distance(below.begin(), below.end());
            return (relative.empty() || ups >= depth ? map : relative).generic_string();
        }

        std::string modelName(RobotModel m)
        {
            return m == RobotModel::Unicycle ? "unicycle" : "omnidirectional";
        }
    }  // namespace

    ScenarioError::ScenarioError(const std::string &file, int line, const std::string &field,
                                 const std::string &message)
        : std::runtime_error(formatMessage(file, line, field, message)), file_(file), line_(line), field_(field)
    {
    }

    Scenario loadScenario(const std::string &path)
    {
        return readScenario(YamlReader(path));
    }

    void saveScenario(const Scenario &s, const std::string &path, const std::string &comment)
    {
        std::ostringstream out;
        std::istringstream lines(comment);
        for (std::string line; std::getline(lines, line);)
            out << "# " << line << "\n";
        out << "name: " << quoted(s.name) << "\n";
        out << "bounds: {min: " << point(s.world.bounds().min()) << ", max: " << point(s.world.bounds().max()) << "}\n";
        out << "robot:\n";
        double length = 0.0, width = 0.0;
        if (isCentredBox(s.robot.footprint, length, width))
            out << "  box: {length: " << num(length) << ", width: " << num(width) << "}\n";
        else
            out << "  footprint: " << points(s.robot.footprint.vertices()) << "\n";
        out << "  model: " << modelName(s.robot.model) << "\n";
        out << "  max_speed: " << num(s.robot.maxSpeed) << "\n";
        out << "  max_yaw_rate: " << num(s.robot.maxYawRate) << "\n";
        // Acceleration limits only when set (files written before they existed stay as they were).
        const RobotDescription defaults;
        if (s.robot.maxAcceleration != defaults.maxAcceleration)
            out << "  max_acceleration: " << num(s.robot.maxAcceleration) << "\n";
        if (s.robot.maxYawAcceleration != defaults.maxYawAcceleration)
            out << "  max_yaw_acceleration: " << num(s.robot.maxYawAcceleration) << "\n";
        out << "sensor: {range: " << num(s.sensor.range) << ", fov_deg: " << num(s.sensor.fovDeg)
            << ", beams: " << s.sensor.beams;
        if (offCentre(s.sensor))
            out << ", offset: [" << num(s.sensor.offset.x) << ", " << num(s.sensor.offset.y) << ", "
                << num(s.sensor.offset.yaw) << "]";
        out << "}\n";
        out << "start: [" << num(s.start.x) << ", " << num(s.start.y) << ", " << num(s.start.yaw) << "]\n";
        out << "goal: " << point(s.goal) << "\n";
        out << "goal_tolerance: " << num(s.goalTolerance) << "\n";
        if (!s.world.obstacles().empty())
        {
            out << "obstacles:\n";
            for (const auto &o : s.world.obstacles())
                out << "  - " << obstacleLine(o) << "\n";
        }
        if (!s.mapFile.empty())
            out << "map: " << quoted(mapReference(s.mapFile, path)) << "\n";
        std::ofstream file(path);
        file << out.str();
        file.close();
        if (!file)
            throw ScenarioError(path, 0, "", "cannot write file");
    }

    std::string describeScenario(const Scenario &s)
    {
        int circles = 0, boxes = 0, polygons = 0;
        for (const auto &o : s.world.obstacles())
        {
            circles += std::holds_alternative<CircleObstacle>(o);
            boxes += std::holds_alternative<BoxObstacle>(o);
            polygons += std::holds_alternative<PolygonObstacle>(o);
        }
        const Box2 &b = s.world.bounds();
        std::ostringstream out;
        out << "scenario " << s.name << "\n";
        out << "  bounds:    " << point(b.min()) << " to " << point(b.max()) << " (" << num(b.sizes().x()) << " x "
            << num(b.sizes().y()) << " m)\n";
        out << "  obstacles: " << s.world.obstacles().size() << " (" << circles << " circles, " << boxes << " boxes, "
            << polygons << " polygons)\n";
        if (s.world.grid())
        {
            const OccupancyGrid &g = *s.world.grid();
            const auto occupied = std::count(g.occupied.begin(), g.occupied.end(), true);
            out << "  map:       " << g.width << " x " << g.height << " cells of " << num(g.resolution) << " m, "
                << occupied << " occupied (" << s.mapFile << ")\n";
        }
        double length = 0.0, width = 0.0;
        const Footprint &f = s.robot.footprint;
        out << "  robot:     ";
        if (isCentredBox(f, length, width))
            out << "box " << num(length) << " x " << num(width) << " m";
        else
            out << f.vertices().size() << "-gon footprint, area " << num(f.area()) << " m^2";
        out << " (minimum width " << num(f.minimumWidth()) << " m), " << modelName(s.robot.model) << ", max speed "
            << num(s.robot.maxSpeed) << " m/s, max yaw rate " << num(s.robot.maxYawRate) << " rad/s, max acceleration "
            << num(s.robot.maxAcceleration) << " m/s^2, max yaw acceleration " << num(s.robot.maxYawAcceleration)
            << " rad/s^2\n";
        out << "  sensor:    range " << num(s.sensor.range) << " m, fov " << num(s.sensor.fovDeg) << " deg, "
            << s.sensor.beams << " beams";
        if (offCentre(s.sensor))
            out << ", mounted at " << point(rounded(s.sensor.offset.position())) << " yaw "
                << num(rounded(s.sensor.offset.yaw)) << " rad on the robot";
        out << "\n";
        out << "  start:     " << point(rounded(s.start.position())) << ", yaw " << num(rounded(s.start.yaw))
            << " rad (" << num(std::round(s.start.yaw / kDegToRad * 10.0) / 10.0) << " deg)\n";
        out << "  goal:      " << point(rounded(s.goal)) << ", tolerance " << num(s.goalTolerance) << " m, "
            << num(rounded((s.goal - s.start.position()).norm())) << " m from the start\n";
        return out.str();
    }
}  // namespace ompl_frtree
