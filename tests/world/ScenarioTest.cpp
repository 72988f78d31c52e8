// Scenario files: every shipped scenario loads; each kind of bad input gets one error naming file, line and field;
// map_server maps (PGM P2/P5, negate, thresholds); save/load round trip.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "ompl_frtree/world/CollisionChecker.h"
#include "ompl_frtree/world/MapServerLoader.h"
#include "ompl_frtree/world/Scenario.h"

using namespace ompl_frtree;
namespace fs = std::filesystem;

namespace
{
    // The part of a valid file every bad case below starts from (lines 1-3).
    const std::string kHead =
        "bounds: {min: [0, 0], max: [15, 5]}\n"
        "start: [0.5, 2.5, 0.0]\n"
        "goal: [14.5, 2.5]\n";

    // A fresh directory per test.
    fs::path tempDir()
    {
        const auto *info = testing::UnitTest::GetInstance()->current_test_info();
        const fs::path dir =
            fs::temp_directory_path() / ("frtree_scenario_test_" + std::to_string(::getpid())) / info->name();
        fs::create_directories(dir);
        return dir;
    }

    std::string write(const fs::path &file, const std::string &text)
    {
        std::ofstream(file, std::ios::binary) << text;
        return file.string();
    }

    // Loads `text` as a scenario and expects one ScenarioError "FILE:LINE: FIELD: ..." containing `fragment`.
    void expectError(const std::string &text, int line, const std::string &field, const std::string &fragment)
    {
        const std::string file = write(tempDir() / "bad.yaml", text);
        try
        {
            loadScenario(file);
            ADD_FAILURE() << "no error for:\n" << text;
        }
        catch (const ScenarioError &e)
        {
            const std::string what = e.what();
            EXPECT_EQ(e.file(), file);
            EXPECT_EQ(e.line(), line) << what;
            EXPECT_EQ(e.field(), field) << what;
            const std::string prefix = file + ":" + std::to_string(line) + ": " + (field.empty() ? "" : field + ": ");
            EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
            EXPECT_NE(what.find(fragment), std::string::npos) << what;
        }
    }

    std::vector<fs::path> shippedScenarios()
    {
        std::vector<fs::path> files;
        for (const auto &entry : fs::directory_iterator(fs::path(FRTREE_SOURCE_DIR) / "scenarios"))
            if (entry.path().extension() == ".yaml")
                files.push_back(entry.path());
        std::sort(files.begin(), files.end());
        return files;
    }

    // A map_server YAML plus image in `dir`.
    std::string writeMap(const fs::path &dir, const std::string &yaml, const std::string &image)
    {
        write(dir / "map.pgm", image);
        return write(dir / "map.yaml", yaml);
    }
}  // namespace

TEST(Scenario, LoadsEveryShippedScenario)
{
    const auto files = shippedScenarios();
    std::vector<std::string> names;
    for (const auto &f : files)
    {
        SCOPED_TRACE(f.string());
        const Scenario s = loadScenario(f.string());
        names.push_back(f.stem().string());
        EXPECT_EQ(s.name, f.stem().string());
        EXPECT_TRUE(s.world.bounds().contains(s.goal));
        EXPECT_FALSE(CollisionChecker(s.world, s.robot.footprint).inCollision(s.start));
        EXPECT_FALSE(describeScenario(s).empty());
    }
    for (const char *expected : {"forest_sparse", "forest_moderate", "forest_dense", "maze", "narrow_gap", "office"})
        EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
}

TEST(Scenario, NarrowGapHasOneTooNarrowAndOneWideEnoughOpening)
{
    const Scenario s = loadScenario(FRTREE_SOURCE_DIR "/scenarios/narrow_gap.yaml");
    // The wall pieces on x = 7.5, sorted by y: the openings are the gaps between consecutive pieces.
    std::vector<std::pair<double, double>> pieces;
    for (const auto &o : s.world.obstacles())
        if (const auto *b = std::get_if<BoxObstacle>(&o))
            pieces.emplace_back(b->center.y() - 0.5 * b->size.y(), b->center.y() + 0.5 * b->size.y());
    std::sort(pieces.begin(), pieces.end());
    ASSERT_EQ(pieces.size(), 3u);
    const double width = s.robot.footprint.minimumWidth();
    const double straight = pieces[1].first - pieces[0].second, other = pieces[2].first - pieces[1].second;
    EXPECT_LT(straight, width);
    EXPECT_GT(straight, width - 0.05);
    EXPECT_GT(other, width + 0.05);  // room for FRTree's 2.5 cm from what it saw, on each side
    EXPECT_LT(other, width + 0.2);
    EXPECT_LT(pieces[0].second, s.start.y);  // the narrow one is on the straight line y = 2.5
    EXPECT_GT(pieces[1].first, s.start.y);
    // The robot fits the wide opening facing along x, not the narrow one.
    const CollisionChecker c(s.world, s.robot.footprint);
    EXPECT_FALSE(c.inCollision({7.5, 0.5 * (pieces[1].second + pieces[2].first), 0.0}));
    for (double yaw = -M_PI; yaw < M_PI; yaw += 0.05)
        EXPECT_TRUE(c.inCollision({7.5, 2.5, yaw}));
}

TEST(Scenario, OfficeUsesTheMapServerMap)
{
    const Scenario s = loadScenario(FRTREE_SOURCE_DIR "/scenarios/office.yaml");
    ASSERT_TRUE(s.world.grid().has_value());
    EXPECT_EQ(s.world.grid()->width, 200);
    EXPECT_EQ(s.world.grid()->height, 100);
    EXPECT_DOUBLE_EQ(s.world.grid()->resolution, 0.05);
    // The outer wall is occupied, the corridor is free.
    EXPECT_TRUE(s.world.grid()->isOccupied(0, 0));
    EXPECT_FALSE(s.world.grid()->isOccupied(50, 100));
}

TEST(Scenario, DefaultsApply)
{
    const Scenario s = loadScenario(write(tempDir() / "minimal.yaml", kHead));
    EXPECT_EQ(s.name, "minimal");
    EXPECT_DOUBLE_EQ(s.robot.footprint.area(), 0.24);
    EXPECT_EQ(s.robot.model, RobotModel::Omnidirectional);
    EXPECT_DOUBLE_EQ(s.robot.maxSpeed, 1.0);
    EXPECT_DOUBLE_EQ(s.robot.maxYawRate, 1.5);
    EXPECT_DOUBLE_EQ(s.robot.maxAcceleration, 0.0);  // no limit
    EXPECT_DOUBLE_EQ(s.robot.maxYawAcceleration, 0.0);
    EXPECT_DOUBLE_EQ(s.sensor.range, 5.0);
    EXPECT_DOUBLE_EQ(s.sensor.fovDeg, 360.0);
    EXPECT_EQ(s.sensor.beams, 720);
    EXPECT_DOUBLE_EQ(s.goalTolerance, 0.3);
    EXPECT_TRUE(s.world.obstacles().empty());
}

TEST(Scenario, AccelerationLimitsAreReadAndChecked)
{
    const Scenario s = loadScenario(
        write(tempDir() / "limits.yaml", kHead + "robot:\n  max_acceleration: 0.4\n  max_yaw_acceleration: 0.8\n"));
    EXPECT_DOUBLE_EQ(s.robot.maxAcceleration, 0.4);
    EXPECT_DOUBLE_EQ(s.robot.maxYawAcceleration, 0.8);
    expectError(kHead + "robot:\n  max_acceleration: 0\n", 5, "robot.max_acceleration", "positive");
    expectError(kHead + "robot:\n  max_speed: 1\n  max_yaw_acceleration: -2\n", 6, "robot.max_yaw_acceleration",
                "positive");
}

TEST(Scenario, ErrorUnknownKey)
{
    expectError(kHead + "colour: red\n", 4, "colour", "unknown key");
    expectError(kHead + "robot:\n  box: {length: 0.6, width: 0.4}\n  wheels: 4\n", 6, "robot.wheels", "unknown key");
    expectError(kHead + "obstacles:\n  - {cirle: {center: [3, 2], radius: 0.2}}\n", 5, "obstacles[0].cirle",
                "unknown key");
}

TEST(Scenario, ErrorEmptyKeyNamesItsMap)
{
    // A bare tag or an empty string as a key (found by fuzz_scenario) has no name of its own to report.
    expectError(kHead + "!", 4, "(document)", "keys must be plain names");
    expectError(kHead + "'': 3\n", 4, "(document)", "keys must be plain names");
    expectError(kHead + "robot:\n  '': 4\n", 5, "robot", "keys must be plain names");
}

TEST(Scenario, ErrorDuplicateKey)
{
    expectError(kHead + "goal: [3, 3]\n", 4, "goal", "duplicate key");
}

TEST(Scenario, ErrorWrongType)
{
    expectError(kHead + "obstacles:\n  - circle:\n      center: [3, 2]\n      radius: abc\n", 7,
                "obstacles[0].circle.radius", "expected a number");
    expectError(kHead + "sensor: {beams: 7.5}\n", 4, "sensor.beams", "expected an integer");
    expectError("bounds: {min: [0, 0], max: [15, 5]}\nstart: [0.5, 2.5]\ngoal: [14.5, 2.5]\n", 2, "start",
                "expected [x, y, yaw]");
    expectError(kHead + "robot: {model: tank}\n", 4, "robot.model", "omnidirectional or unicycle");
    expectError(kHead + "obstacles: {circle: {center: [3, 2], radius: 0.2}}\n", 4, "obstacles", "sequence");
}

TEST(Scenario, ErrorMissingRequiredField)
{
    expectError("bounds: {min: [0, 0], max: [15, 5]}\ngoal: [14.5, 2.5]\n", 1, "start", "missing required field");
    expectError(kHead + "obstacles:\n  - {circle: {center: [3, 2]}}\n", 5, "obstacles[0].circle.radius",
                "missing required field");
    expectError(kHead + "robot:\n  box: {length: 0.6}\n", 5, "robot.box.width", "missing required field");
}

TEST(Scenario, ErrorNonConvexPolygon)
{
    expectError(kHead +
                    "obstacles:\n  - {circle: {center: [3, 2], radius: 0.2}}\n"
                    "  - {polygon: [[7, 1], [8, 1], [7.2, 1.2], [7.5, 2]]}\n",
                6, "obstacles[1].polygon", "polygon is not convex");
    expectError(kHead + "robot:\n  footprint: [[0.3, 0.2], [-0.3, 0.2], [0, 0], [-0.3, -0.2], [0.3, -0.2]]\n", 5,
                "robot.footprint", "footprint is not convex");
}

TEST(Scenario, ErrorDegeneratePolygon)
{
    expectError(kHead + "obstacles:\n  - {polygon: [[7, 1], [8, 1], [9, 1]]}\n", 5, "obstacles[0].polygon",
                "degenerate");
    expectError(kHead + "obstacles:\n  - {polygon: [[7, 1], [8, 1]]}\n", 5, "obstacles[0].polygon",
                "at least 3 vertices");
}

TEST(Scenario, ErrorFootprintTooSmall)
{
    // A 1 nm robot: the scenario error naming the field, not an exception from deep inside the loader.
    expectError(kHead + "robot:\n  box: {length: 1e-9, width: 1e-9}\n", 5, "robot.box",
                "footprint is too small: area below 1e-06 m^2");
    expectError(kHead + "robot:\n  footprint: [[0, 0], [1e-4, 0], [0, 1e-4]]\n", 5, "robot.footprint",
                "footprint is too small: area below 1e-06 m^2");
}

TEST(Scenario, StartYawIsWrappedIntoOmplsRange)
{
    // Any heading is accepted and stored in [-pi, pi), the range of OMPL's SO2StateSpace.
    const fs::path dir = tempDir();
    for (const auto &[text, yaw] : std::vector<std::pair<std::string, double>>{{"3.141592653589793", -M_PI},
                                                                               {"-3.141592653589793", -M_PI},
                                                                               {"7.0", 7.0 - 2.0 * M_PI},
                                                                               {"6.283185307179586", 0.0},
                                                                               {"-9.42477796076938", -M_PI},
                                                                               {"0.25", 0.25}})
    {
        const Scenario s =
            loadScenario(write(dir / "yaw.yaml", "bounds: {min: [0, 0], max: [15, 5]}\nstart: [7, 2.5, " + text +
                                                     "]\ngoal: [14.5, 2.5]\n"));
        EXPECT_GE(s.start.yaw, -M_PI) << text;
        EXPECT_LT(s.start.yaw, M_PI) << text;
        EXPECT_NEAR(std::abs(angleDifference(s.start.yaw, yaw)), 0.0, 1e-12) << text;
        if (text == "3.141592653589793")
        {
            EXPECT_EQ(s.start.yaw, -M_PI);
        }
    }
}

TEST(Scenario, ErrorNonPositiveRadiusOrSize)
{
    expectError(kHead + "obstacles:\n  - {circle: {center: [3, 2], radius: 0}}\n", 5, "obstacles[0].circle.radius",
                "must be positive");
    expectError(kHead + "obstacles:\n  - {box: {center: [5, 1], size: [0.4, -1.2]}}\n", 5, "obstacles[0].box.size",
                "must be positive");
    expectError(kHead + "robot:\n  box: {length: 0.6, width: -0.4}\n", 5, "robot.box.width", "must be positive");
    expectError(kHead + "sensor: {range: 0}\n", 4, "sensor.range", "must be positive");
}

TEST(Scenario, ErrorStartOrGoalOutsideBounds)
{
    expectError("bounds: {min: [0, 0], max: [15, 5]}\nstart: [-0.5, 2.5, 0.0]\ngoal: [14.5, 2.5]\n", 2, "start",
                "outside the bounds");
    expectError("bounds: {min: [0, 0], max: [15, 5]}\nstart: [0.5, 2.5, 0.0]\ngoal: [14.5, 5.5]\n", 3, "goal",
                "outside the bounds");
}

TEST(Scenario, ErrorStartInCollision)
{
    expectError(kHead +
                    "obstacles:\n  - {box: {center: [5, 1], size: [0.4, 1.2]}}\n"
                    "  - {circle: {center: [0.9, 2.5], radius: 0.2}}\n",
                2, "start", "overlaps obstacles[1] (line 6)");
    expectError("bounds: {min: [0, 0], max: [15, 5]}\nstart: [0.2, 2.5, 0.0]\ngoal: [14.5, 2.5]\n", 2, "start",
                "bounds");
}

TEST(Scenario, ErrorUnreadableFile)
{
    const std::string file = (tempDir() / "does_not_exist.yaml").string();
    try
    {
        loadScenario(file);
        FAIL();
    }
    catch (const ScenarioError &e)
    {
        EXPECT_EQ(std::string(e.what()).rfind(file + ": cannot open file", 0), 0u) << e.what();
    }
}

TEST(Scenario, ErrorYamlSyntax)
{
    expectError("bounds: {min: [0, 0], max: [15, 5]}\nstart: [0.5, 2.5, 0.0]\ngoal: [14.5, 2.5\n", 4, "",
                "YAML syntax error");
}

TEST(Scenario, ErrorUnreadableMap)
{
    expectError(kHead + "map: no_such_map.yaml\n", 4, "map", "cannot open map file");
}

TEST(Scenario, ErrorUnreadableImage)
{
    const fs::path dir = tempDir();
    const std::string scenario = write(dir / "s.yaml", kHead + "map: map.yaml\n");
    auto expectImageError = [&](const std::string &image, const std::string &fragment, bool remove = false)
    {
        const std::string map = writeMap(dir, "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n", image);
        if (remove)
            fs::remove(dir / "map.pgm");
        try
        {
            loadScenario(scenario);
            ADD_FAILURE() << "no error for image " << fragment;
        }
        catch (const ScenarioError &e)
        {
            EXPECT_EQ(std::string(e.what()).rfind(map + ":1: image: cannot read image", 0), 0u) << e.what();
            EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
        }
    };
    expectImageError("P5\n4 3\n255\nab", "truncated pixel data");
    expectImageError("\x89PNG\r\n", "not a PGM image");
    expectImageError("P2\n2 2\n255\n0 0 300 0\n", "out of range");
    expectImageError("P2\n2 2\n255\n0 0 0 0\n", "cannot open", true);
}

TEST(Scenario, ErrorBadMapYaml)
{
    const fs::path dir = tempDir();
    const std::string scenario = write(dir / "s.yaml", kHead + "map: map.yaml\n");
    const std::string map =
        writeMap(dir, "image: map.pgm\nresolution: -0.05\norigin: [0, 0, 0]\n", "P2\n1 1\n255\n0\n");
    try
    {
        loadScenario(scenario);
        FAIL();
    }
    catch (const ScenarioError &e)
    {
        EXPECT_EQ(std::string(e.what()).rfind(map + ":2: resolution: must be positive", 0), 0u) << e.what();
    }
}

TEST(Scenario, MapServerSemantics)
{
    // A 4 x 3 ASCII image; rows from the top. With negate 0: p = (255 - v) / 255; occupied iff p > 0.65.
    const fs::path dir = tempDir();
    const std::string image =
        "P2\n# a comment\n4 3\n255\n"
        "0 255 100 80\n"
        "254 205 0 89\n"
        "255 255 255 0\n";
    MapServerMetadata m;
    m.resolution = 0.5;
    m.origin = {-1.0, 2.0};
    write(dir / "m.pgm", image);
    const GrayImage img = readPgm((dir / "m.pgm").string());
    const OccupancyGrid g = occupancyFromImage(img, m);
    ASSERT_EQ(g.width, 4);
    ASSERT_EQ(g.height, 3);
    // Grid row 0 is the image's bottom row.
    const std::vector<bool> bottom{false, false, false, true}, middle{false, false, true, true},
        top{true, false, false, true};
    for (int col = 0; col < 4; ++col)
    {
        EXPECT_EQ(g.isOccupied(0, col), bottom[col]) << col;
        EXPECT_EQ(g.isOccupied(1, col), middle[col]) << col;
        EXPECT_EQ(g.isOccupied(2, col), top[col]) << col;
    }
    // Negated: p = v / 255, so only the bright pixels are occupied.
    m.negate = true;
    const OccupancyGrid n = occupancyFromImage(img, m);
    EXPECT_TRUE(n.isOccupied(0, 0));
    EXPECT_FALSE(n.isOccupied(2, 0));
    // The same image as binary P5 with 16-bit samples reads the same values.
    std::string p5 = "P5\n4 3\n65535\n";
    for (std::uint16_t v : img.pixels)
    {
        const unsigned w = v * 257u;
        p5 += static_cast<char>(w >> 8);
        p5 += static_cast<char>(w & 0xff);
    }
    write(dir / "m16.pgm", p5);
    const GrayImage img16 = readPgm((dir / "m16.pgm").string());
    m.negate = false;
    EXPECT_EQ(occupancyFromImage(img16, m).occupied, g.occupied);
    // Through a map YAML, relative image path and origin.
    const OccupancyGrid loaded =
        loadMapServerMap(write(dir / "m.yaml",
                               "image: m.pgm\nresolution: 0.5\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
                               "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n"));
    EXPECT_EQ(loaded.occupied, g.occupied);
    EXPECT_EQ(loaded.origin, Eigen::Vector2d(-1.0, 2.0));
}

TEST(Scenario, SaveLoadRoundTrip)
{
    const fs::path dir = tempDir();
    for (const auto &f : shippedScenarios())
    {
        SCOPED_TRACE(f.string());
        const Scenario a = loadScenario(f.string());
        const std::string copy = (dir / f.filename()).string();
        saveScenario(a, copy);
        const Scenario b = loadScenario(copy);
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.world.bounds().min(), b.world.bounds().min());
        EXPECT_EQ(a.world.bounds().max(), b.world.bounds().max());
        EXPECT_EQ(a.robot.footprint.vertices(), b.robot.footprint.vertices());
        EXPECT_EQ(a.robot.model, b.robot.model);
        EXPECT_EQ(a.robot.maxSpeed, b.robot.maxSpeed);
        EXPECT_EQ(a.robot.maxAcceleration, b.robot.maxAcceleration);
        EXPECT_EQ(a.robot.maxYawAcceleration, b.robot.maxYawAcceleration);
        EXPECT_EQ(a.sensor.beams, b.sensor.beams);
        EXPECT_EQ(a.sensor.range, b.sensor.range);
        EXPECT_EQ(a.start.x, b.start.x);
        EXPECT_EQ(a.start.yaw, b.start.yaw);
        EXPECT_EQ(a.goal, b.goal);
        EXPECT_EQ(a.goalTolerance, b.goalTolerance);
        ASSERT_EQ(a.world.obstacles().size(), b.world.obstacles().size());
        for (std::size_t i = 0; i < a.world.obstacles().size(); ++i)
        {
            const Obstacle &oa = a.world.obstacles()[i], &ob = b.world.obstacles()[i];
            ASSERT_EQ(oa.index(), ob.index());
            EXPECT_EQ(boundingCircle(oa).center, boundingCircle(ob).center);
            EXPECT_EQ(boundingCircle(oa).radius, boundingCircle(ob).radius);
        }
        EXPECT_EQ(a.world.grid().has_value(), b.world.grid().has_value());
        if (a.world.grid())
        {
            EXPECT_EQ(a.world.grid()->occupied, b.world.grid()->occupied);
        }
    }
}

TEST(Scenario, SavedMapPathIsRelativeToTheNewFile)
{
    const fs::path dir = tempDir();
    fs::create_directories(dir / "maps");
    writeMap(dir / "maps", "image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n", "P2\n2 2\n255\n0 255 255 255\n");
    const Scenario s = loadScenario(write(dir / "in.yaml", kHead + "map: maps/map.yaml\n"));
    saveScenario(s, (dir / "out.yaml").string(), "a comment\nover two lines");
    std::ifstream in(dir / "out.yaml");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.rfind("# a comment\n# over two lines\n", 0), 0u) << text;
    EXPECT_NE(text.find("\nmap: maps/map.yaml\n"), std::string::npos) << text;
    EXPECT_EQ(loadScenario((dir / "out.yaml").string()).world.grid()->occupied, s.world.grid()->occupied);
}

namespace
{
    // Every number a scenario can hold, one slot each: its field, its line in kEveryNumber and a valid value.
    struct NumberSlot
    {
        std::string field;
        int line;
        std::string value;
    };

    const std::vector<NumberSlot> kNumberSlots{
        {"bounds.min[0]", 2, "0"},
        {"bounds.min[1]", 2, "0"},
        {"bounds.max[0]", 3, "15"},
        {"bounds.max[1]", 3, "5"},
        {"robot.footprint[0][0]", 5, "-0.3"},
        {"robot.footprint[0][1]", 5, "0.2"},
        {"robot.max_speed", 6, "1.0"},
        {"robot.max_yaw_rate", 7, "1.5"},
        {"sensor.range", 8, "5"},
        {"sensor.fov_deg", 8, "360"},
        {"start[0]", 9, "0.5"},
        {"start[1]", 9, "2.5"},
        {"start[2]", 9, "0.0"},
        {"goal[0]", 10, "14.5"},
        {"goal[1]", 10, "2.5"},
        {"goal_tolerance", 11, "0.3"},
        {"obstacles[0].circle.center[0]", 13, "3"},
        {"obstacles[0].circle.center[1]", 13, "2"},
        {"obstacles[0].circle.radius", 13, "0.2"},
        {"obstacles[1].box.center[0]", 14, "5"},
        {"obstacles[1].box.center[1]", 14, "1"},
        {"obstacles[1].box.size[0]", 14, "0.4"},
        {"obstacles[1].box.size[1]", 14, "1.2"},
        {"obstacles[1].box.yaw", 14, "0.3"},
        {"obstacles[2].polygon[0][0]", 15, "7"},
        {"obstacles[2].polygon[0][1]", 15, "1"},
    };

    // The scenario with slot `replaced` (an index into kNumberSlots, or -1 for none) written as `value`.
    std::string everyNumber(int replaced, const std::string &value)
    {
        std::vector<std::string> v;
        for (std::size_t i = 0; i < kNumberSlots.size(); ++i)
            v.push_back(static_cast<int>(i) == replaced ? value : kNumberSlots[i].value);
        return "bounds:\n  min: [" + v[0] + ", " + v[1] + "]\n  max: [" + v[2] + ", " + v[3] +
               "]\nrobot:\n  footprint: [[" + v[4] + ", " + v[5] +
               "], [-0.3, -0.2], [0.3, -0.2], [0.3, 0.2]]\n  max_speed: " + v[6] + "\n  max_yaw_rate: " + v[7] +
               "\nsensor: {range: " + v[8] + ", fov_deg: " + v[9] + "}\nstart: [" + v[10] + ", " + v[11] + ", " +
               v[12] + "]\ngoal: [" + v[13] + ", " + v[14] + "]\ngoal_tolerance: " + v[15] +
               "\nobstacles:\n  - {circle: {center: [" + v[16] + ", " + v[17] + "], radius: " + v[18] +
               "}}\n  - {box: {center: [" + v[19] + ", " + v[20] + "], size: [" + v[21] + ", " + v[22] +
               "], yaw: " + v[23] + "}}\n  - {polygon: [[" + v[24] + ", " + v[25] + "], [8, 1], [7.5, 2]]}\n";
    }

    // Loads `text` and expects exactly the message "FILE:LINE: " + `rest`.
    void expectMessage(const std::string &text, int line, const std::string &rest)
    {
        const std::string file = write(tempDir() / "bad.yaml", text);
        try
        {
            loadScenario(file);
            ADD_FAILURE() << "no error for:\n" << text;
        }
        catch (const ScenarioError &e)
        {
            EXPECT_EQ(std::string(e.what()), file + ":" + std::to_string(line) + ": " + rest);
        }
    }

    // The message of loading the map YAML `yaml` (with a 2 x 2 image), or "loaded".
    std::string mapMessage(const std::string &yaml, const std::string &image = "P2\n2 2\n255\n0 255 255 255\n")
    {
        const std::string file = writeMap(tempDir(), yaml, image);
        try
        {
            loadMapServerMap(file);
            return "loaded";
        }
        catch (const ScenarioError &e)
        {
            return std::string(e.what()).substr(file.size());
        }
    }
}  // namespace

TEST(Scenario, EveryNumberMayBeAnyFiniteValueOnlyNotNanOrInfinite)
{
    const Scenario s = loadScenario(write(tempDir() / "ok.yaml", everyNumber(-1, "")));
    EXPECT_EQ(s.world.obstacles().size(), 3u);
    for (std::size_t i = 0; i < kNumberSlots.size(); ++i)
        for (const char *bad : {".nan", ".inf", "-.inf"})
        {
            SCOPED_TRACE(kNumberSlots[i].field + " = " + bad);
            expectMessage(everyNumber(static_cast<int>(i), bad), kNumberSlots[i].line,
                          kNumberSlots[i].field + ": must be a finite number, got '" + bad + "'");
        }
    expectMessage(everyNumber(10, "2e6"), 9, "start[0]: must be at most 1e6 in magnitude, got '2e6'");
    expectMessage(everyNumber(1, "-1e300"), 2, "bounds.min[1]: must be at most 1e6 in magnitude, got '-1e300'");
    expectMessage(kHead + "robot: {box: {length: .nan, width: 0.4}}\n", 4,
                  "robot.box.length: must be a finite number, got '.nan'");
}

TEST(Scenario, MapNumbersMustBeFinite)
{
    EXPECT_EQ(mapMessage("image: map.pgm\nresolution: .inf\norigin: [0, 0, 0]\n"),
              ":2: resolution: must be a finite number, got '.inf'");
    EXPECT_EQ(mapMessage("image: map.pgm\nresolution: 0.05\norigin: [0, .nan, 0]\n"),
              ":3: origin[1]: must be a finite number, got '.nan'");
    EXPECT_EQ(mapMessage("image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\noccupied_thresh: -.inf\n"),
              ":4: occupied_thresh: must be a finite number, got '-.inf'");
    EXPECT_EQ(mapMessage("image: map.pgm\nresolution: 0.05\norigin: [-1e300, 0, 0]\n"),
              ":3: origin[0]: must be at most 1e6 in magnitude, got '-1e300'");
}

TEST(Scenario, StartTouchingAnObstacleEdgeOrTheBoundsIsInCollision)
{
    // The 0.6 x 0.4 m box at (0.5, 2.5) facing +x spans x 0.2..0.8 and y 2.3..2.7.
    expectMessage(kHead + "obstacles:\n  - {box: {center: [0.5, 2.0], size: [1.0, 0.6]}}\n", 2,
                  "start: the robot's footprint at the start pose overlaps obstacles[0] (line 5)");
    expectMessage(kHead + "obstacles:\n  - {circle: {center: [1.0, 2.5], radius: 0.2}}\n", 2,
                  "start: the robot's footprint at the start pose overlaps obstacles[0] (line 5)");
    expectMessage(kHead + "obstacles:\n  - {polygon: [[0.8, 2.9], [0.8, 2.7], [1.5, 2.9]]}\n", 2,
                  "start: the robot's footprint at the start pose overlaps obstacles[0] (line 5)");
    expectMessage("bounds: {min: [0.2, 0], max: [15, 5]}\nstart: [0.5, 2.5, 0.0]\ngoal: [14.5, 2.5]\n", 2,
                  "start: the robot's footprint at the start pose touches or crosses the bounds");
    // 20 micrometres away is free (the contact tolerance is 10).
    const Scenario apart = loadScenario(
        write(tempDir() / "apart.yaml", kHead + "obstacles:\n  - {box: {center: [0.5, 1.99998], size: [1.0, 0.6]}}\n"));
    EXPECT_EQ(apart.world.obstacles().size(), 1u);
}

TEST(Scenario, ObstaclesOverlappingTheStartAreNamed)
{
    expectMessage(kHead +
                      "obstacles:\n  - {circle: {center: [3, 2], radius: 0.2}}\n"
                      "  - {box: {center: [0.5, 2.5], size: [0.1, 0.1]}}\n"
                      "  - {circle: {center: [0.5, 2.5], radius: 1.0}}\n",
                  2, "start: the robot's footprint at the start pose overlaps obstacles[1] (line 6)");
    expectMessage(kHead + "obstacles:\n  - {polygon: [[-1, -1], [16, -1], [16, 6], [-1, 6]]}\n", 2,
                  "start: the robot's footprint at the start pose overlaps obstacles[0] (line 5)");
}

TEST(Scenario, GoalOnTheBoundsLoads)
{
    const Scenario s = loadScenario(write(
        tempDir() / "corner.yaml", "bounds: {min: [0, 0], max: [15, 5]}\nstart: [0.5, 2.5, 0.0]\ngoal: [15, 5]\n"));
    EXPECT_EQ(s.goal, Eigen::Vector2d(15, 5));
    expectMessage("bounds: {min: [0, 0], max: [15, 5]}\nstart: [0.5, 2.5, 0.0]\ngoal: [15.000001, 5]\n", 3,
                  "goal: lies outside the bounds");
}

TEST(Scenario, DuplicatedAndCollinearVerticesAreDropped)
{
    const Scenario s = loadScenario(write(
        tempDir() / "vertices.yaml", kHead + "robot:\n  footprint: [[0.3, 0.2], [0.3, 0.2], [-0.3, 0.2], [-0.3, "
                                             "-0.2], [0, -0.2], [0.3, -0.2]]\n"
                                             "obstacles:\n  - {polygon: [[3, 1], [3, 1], [3.5, 1], [4, 1], [4, 2], "
                                             "[3, 2], [3, 1]]}\n"));
    const std::vector<Eigen::Vector2d> square{{3, 1}, {4, 1}, {4, 2}, {3, 2}};
    EXPECT_EQ(std::get<PolygonObstacle>(s.world.obstacles()[0]).polygon.vertices(), square);
    EXPECT_EQ(s.robot.footprint.vertices().size(), 4u);
    EXPECT_DOUBLE_EQ(s.robot.footprint.area(), 0.24);
    expectMessage(kHead + "obstacles:\n  - {polygon: [[3, 1], [3, 1], [3, 1]]}\n", 5,
                  "obstacles[0].polygon: polygon is degenerate (zero area)");
    expectMessage(kHead + "obstacles:\n  - {polygon: [[3, 1], [4, 1], [5, 1], [4, 1]]}\n", 5,
                  "obstacles[0].polygon: polygon is degenerate (zero area)");
}

TEST(Scenario, ZeroWidthBoxesAreRefused)
{
    expectMessage(kHead + "obstacles:\n  - {box: {center: [5, 1], size: [0, 1.2]}}\n", 5,
                  "obstacles[0].box.size: both sides must be positive");
    expectMessage(kHead + "obstacles:\n  - {box: {center: [5, 1], size: [0.4, -0.0]}}\n", 5,
                  "obstacles[0].box.size: both sides must be positive");
    expectMessage(kHead + "robot: {box: {length: 0.6, width: 0}}\n", 4, "robot.box.width: must be positive, got '0'");
    expectMessage(kHead + "robot: {box: {length: 1e-13, width: 0.4}}\n", 4,
                  "robot.box: footprint is too small: area below 1e-06 m^2");
}

TEST(Scenario, SensorWithOneBeamLoads)
{
    const Scenario s = loadScenario(write(tempDir() / "one.yaml", kHead + "sensor: {beams: 1, fov_deg: 90}\n"));
    EXPECT_EQ(s.sensor.beams, 1);
    expectMessage(kHead + "sensor: {beams: 0}\n", 4, "sensor.beams: must be between 1 and 36000");
    expectMessage(kHead + "sensor: {beams: 36001}\n", 4, "sensor.beams: must be between 1 and 36000");
}

TEST(Scenario, LimitsAreErrorsNotAllocations)
{
    std::string many = kHead + "obstacles: [";
    for (std::size_t i = 0; i <= ScenarioLimits::maxObstacles; ++i)
        many += i ? ", {}" : "{}";
    expectMessage(many + "]\n", 4, "obstacles: at most 100000 obstacles, got 100001");
    std::string polygon = kHead + "obstacles:\n  - {polygon: [";
    for (std::size_t i = 0; i <= ScenarioLimits::maxPolygonVertices; ++i)
        polygon +=
            (i ? ", [" : "[") + std::to_string(std::cos(i * 0.006)) + ", " + std::to_string(std::sin(i * 0.006)) + "]";
    expectMessage(polygon + "]}\n", 5, "obstacles[0].polygon: at most 1000 vertices, got 1001");
    std::string footprint = kHead + "robot:\n  footprint: [";
    for (std::size_t i = 0; i <= ScenarioLimits::maxFootprintVertices; ++i)
        footprint += std::string(i ? ", " : "") + "[0, 0]";
    expectMessage(footprint + "]\n", 5, "robot.footprint: at most 100 vertices, got 101");

    const fs::path dir = tempDir();
    const std::string big =
        write(dir / "big.yaml", kHead + "# " + std::string(ScenarioLimits::maxFileBytes, 'x') + "\n");
    try
    {
        loadScenario(big);
        ADD_FAILURE() << "a file over 16 MiB loaded";
    }
    catch (const ScenarioError &e)
    {
        EXPECT_EQ(std::string(e.what()),
                  big + ": file too large (" + std::to_string(fs::file_size(big)) + " bytes, at most 16777216)");
    }
    for (const std::string &special : {dir.string(), std::string("/dev/zero")})
    {
        try
        {
            loadScenario(special);
            ADD_FAILURE() << special << " loaded";
        }
        catch (const ScenarioError &e)
        {
            EXPECT_EQ(std::string(e.what()), special + ": not a regular file");
        }
    }
}

TEST(Scenario, MapLimitsAreErrorsNotAllocations)
{
    const std::string yaml = "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
    EXPECT_EQ(mapMessage("image: map.pgm\nresolution: 0.0001\norigin: [0, 0, 0]\n"),
              ":2: resolution: must be at least 0.001 m per cell, got '0.0001'");
    EXPECT_EQ(mapMessage(yaml, "P5\n10000 10000\n255\n"), ":1: image: cannot read image '" +
                                                              (tempDir() / "map.pgm").string() +
                                                              "': truncated pixel data (0 of 100000000 bytes)");
    EXPECT_EQ(mapMessage(yaml, "P2\n100 100\n255\n0 0 0\n"), ":1: image: cannot read image '" +
                                                                 (tempDir() / "map.pgm").string() +
                                                                 "': truncated pixel data (6 of 19999 or more bytes)");
    EXPECT_EQ(mapMessage(yaml, "P5\n10001 10000\n255\n"), ":1: image: cannot read image '" +
                                                              (tempDir() / "map.pgm").string() +
                                                              "': image too large (more than 100000000 pixels)");
    EXPECT_EQ(mapMessage(yaml, "P2\n00000000000000002 2\n255\n0 0 0 0\n"),
              ":1: image: cannot read image '" + (tempDir() / "map.pgm").string() +
                  "': a PGM header or data token longer than 16 characters");
    EXPECT_EQ(mapMessage("image: /dev/zero\nresolution: 0.05\norigin: [0, 0, 0]\n"),
              ":1: image: cannot read image '/dev/zero': not a regular file");
}

TEST(Scenario, SensorOffsetIsTheMountingPoseOnTheRobot)
{
    const Scenario s =
        loadScenario(write(tempDir() / "offset.yaml", kHead + "sensor: {fov_deg: 270, offset: [0.1, -0.05, 0.2]}\n"));
    EXPECT_DOUBLE_EQ(s.sensor.offset.x, 0.1);
    EXPECT_DOUBLE_EQ(s.sensor.offset.y, -0.05);
    EXPECT_DOUBLE_EQ(s.sensor.offset.yaw, 0.2);
    // Saved and loaded again, the mounting survives; a centred sensor writes no offset.
    const std::string copy = (tempDir() / "copy.yaml").string();
    saveScenario(s, copy);
    EXPECT_DOUBLE_EQ(loadScenario(copy).sensor.offset.x, 0.1);
    EXPECT_DOUBLE_EQ(loadScenario(copy).sensor.offset.yaw, 0.2);
    EXPECT_EQ(loadScenario(write(tempDir() / "centred.yaml", kHead)).sensor.offset.position().norm(), 0.0);
    // The planner takes the robot's own place as free around the sensor: a sensor off the robot is an error.
    expectMessage(kHead + "sensor: {offset: [0.5, 0, 0]}\n", 4,
                  "sensor.offset: the sensor must lie inside the robot's footprint");
    expectMessage(kHead + "sensor: {offset: [0.1, 0]}\n", 4,
                  "sensor.offset: expected [x, y, yaw], got a sequence of 2");
}
