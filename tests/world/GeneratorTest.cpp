// Forest and maze generators: determinism, counts, clearances, maze solvability and narrow openings checked
// geometrically, save/load round trip, the shipped scenarios, and the frtree_generate command line.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <queue>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "ompl_frtree/world/CollisionChecker.h"
#include "ompl_frtree/world/ForestGenerator.h"
#include "ompl_frtree/world/MazeGenerator.h"

using namespace ompl_frtree;
using Eigen::Vector2d;
namespace fs = std::filesystem;

namespace
{
    fs::path tempDir()
    {
        const auto *info = testing::UnitTest::GetInstance()->current_test_info();
        const fs::path dir =
            fs::temp_directory_path() / ("frtree_generator_test_" + std::to_string(::getpid())) / info->name();
        fs::create_directories(dir);
        return dir;
    }

    std::string readText(const fs::path &file)
    {
        std::ifstream in(file);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    // Saved text: equal texts mean equal scenarios (numbers are written in round-trip form).
    std::string asText(const Scenario &s, const fs::path &file)
    {
        saveScenario(s, file.string());
        return readText(file);
    }

    // Exact distance from p to an obstacle (0 inside).
    double distanceTo(const Obstacle &o, const Vector2d &p)
    {
        if (const auto *c = std::get_if<CircleObstacle>(&o))
            return std::max(0.0, (p - c->center).norm() - c->radius);
        const ConvexPolygon poly = obstaclePolygon(o);
        if (poly.contains(p))
            return 0.0;
        double best = std::numeric_limits<double>::infinity();
        const auto &v = poly.vertices();
        for (std::size_t i = 0; i < v.size(); ++i)
        {
            const Vector2d a = v[i], b = v[(i + 1) % v.size()];
            const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
            best = std::min(best, (a + t * (b - a) - p).norm());
        }
        return best;
    }

    // The footprint grown by `margin` on every side.
    Footprint inflated(const Footprint &robot, double margin)
    {
        std::vector<HalfPlane> rows = robot.polygon().halfPlanes();
        for (auto &h : rows)
            h.offset += margin;
        const Box2 big(Vector2d(-10, -10), Vector2d(10, 10));
        return Footprint(ConvexPolygon::fromHalfPlanes(rows, big).vertices());
    }

    // Greedy best-first search over a lattice of poses (position step h, kYaws headings) from start to goal. Each
    // lattice pose is checked with the footprint grown by half the largest motion of any footprint point to a
    // neighbouring pose, so the motions between lattice poses are collision free too: a path found is a path.
    bool latticePathExists(const Scenario &s, double h)
    {
        constexpr int kYaws = 32;
        const double dYaw = 2.0 * M_PI / kYaws;
        const Footprint &robot = s.robot.footprint;
        const CollisionChecker c(s.world, inflated(robot, 0.5 * std::max(h, robot.circumscribedRadius() * dYaw)));
        const Box2 &b = s.world.bounds();
        const int nx = static_cast<int>(b.sizes().x() / h), ny = static_cast<int>(b.sizes().y() / h);
        auto index = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * ny + j) * nx + i; };
        auto pose = [&](int i, int j, int k)
        { return Pose2(b.min().x() + h * (i + 0.5), b.min().y() + h * (j + 0.5), k * dYaw); };
        const int gi = static_cast<int>((s.goal.x() - b.min().x()) / h),
                  gj = static_cast<int>((s.goal.y() - b.min().y()) / h);
        std::vector<char> seen(static_cast<std::size_t>(nx) * ny * kYaws, 0);
        using Node = std::pair<double, std::array<int, 3>>;  // (distance to the goal, lattice pose)
        std::priority_queue<Node, std::vector<Node>, std::greater<Node>> queue;
        auto push = [&](int i, int j, int k) { queue.push({std::hypot(i - gi, j - gj), {i, j, k}}); };
        const int si = static_cast<int>((s.start.x - b.min().x()) / h),
                  sj = static_cast<int>((s.start.y - b.min().y()) / h);
        for (int k = 0; k < kYaws; ++k)
            if (!c.inCollision(pose(si, sj, k)))
            {
                push(si, sj, k);
                seen[index(si, sj, k)] = 1;
            }
        const int moves[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, kYaws - 1}};
        while (!queue.empty())
        {
            const auto [i, j, k] = queue.top().second;
            queue.pop();
            if (std::abs(i - gi) <= 1 && std::abs(j - gj) <= 1)
                return true;
            for (const auto &m : moves)
            {
                const int a = i + m[0], bb = j + m[1], kk = (k + m[2]) % kYaws;
                if (a < 0 || bb < 0 || a >= nx || bb >= ny || seen[index(a, bb, kk)])
                    continue;
                seen[index(a, bb, kk)] = 1;
                if (!c.inCollision(pose(a, bb, kk)))
                    push(a, bb, kk);
            }
        }
        return false;
    }

    // The generator command recorded in a shipped file's first line.
    std::vector<std::string> recordedCommand(const fs::path &file)
    {
        std::istringstream first(readText(file).substr(0, readText(file).find('\n')));
        std::vector<std::string> words;
        for (std::string w; first >> w;)
            words.push_back(w);
        return words;
    }

    // Runs a command, returning its exit status and what it wrote to stderr.
    // Runs \e command in a shell: its exit status and its stderr; its stdout goes to \e out when given.
    std::pair<int, std::string> run(const std::string &command, const fs::path &dir, std::string *out = nullptr)
    {
        const fs::path err = dir / "stderr.txt", stdoutFile = dir / "stdout.txt";
        const std::string sink = out ? stdoutFile.string() : "/dev/null";
        const int status = std::system((command + " > " + sink + " 2> " + err.string()).c_str());
        if (out)
            *out = readText(stdoutFile);
        return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readText(err)};
    }
}  // namespace

TEST(Generator, ForestIsDeterministicForASeed)
{
    const fs::path dir = tempDir();
    ForestParams p;
    p.seed = 17;
    const std::string a = asText(generateForest(p), dir / "a.yaml");
    EXPECT_EQ(a, asText(generateForest(p), dir / "b.yaml"));
    p.seed = 18;
    EXPECT_NE(a, asText(generateForest(p), dir / "c.yaml"));
}

TEST(Generator, ForestObstacleCountIsRoundedDensityTimesArea)
{
    for (double density : {0.0, 0.4, 0.7, 1.0, 0.45})
    {
        ForestParams p;
        p.density = density;
        p.seed = 5;
        if (density == 0.45)
        {
            p.length = 10.0;
            p.width = 4.1;  // 18.45 obstacles -> 18
        }
        EXPECT_EQ(static_cast<long>(generateForest(p).world.obstacles().size()),
                  std::lround(density * p.length * p.width))
            << density;
    }
}

TEST(Generator, ForestKeepsClearancesGapsAndSizes)
{
    for (std::uint64_t seed = 0; seed < 5; ++seed)
    {
        ForestParams p;
        p.density = 1.0;
        p.seed = seed;
        const Scenario s = generateForest(p);
        int circles = 0, boxes = 0;
        std::vector<BoundingCircle> bounds;
        for (const auto &o : s.world.obstacles())
        {
            EXPECT_GE(distanceTo(o, s.start.position()), 1.0);
            EXPECT_GE(distanceTo(o, s.goal), 1.0);
            const BoundingCircle c = boundingCircle(o);
            EXPECT_TRUE(s.world.bounds().contains(c.center));
            EXPECT_GE(c.center.x() - c.radius, 0.0);
            EXPECT_LE(c.center.y() + c.radius, 5.0);
            for (const auto &other : bounds)
                EXPECT_GE((c.center - other.center).norm() - c.radius - other.radius, p.minGap - 1e-12);
            bounds.push_back(c);
            if (const auto *ci = std::get_if<CircleObstacle>(&o))
            {
                ++circles;
                EXPECT_GE(ci->radius, 0.1);
                EXPECT_LE(ci->radius, 0.2);
            }
            else
            {
                ++boxes;
                const auto &b = std::get<BoxObstacle>(o);
                EXPECT_GE(b.size.minCoeff(), 0.15);
                EXPECT_LE(b.size.maxCoeff(), 0.35);
            }
        }
        EXPECT_GT(circles, 0);
        EXPECT_GT(boxes, 0);
    }
}

TEST(Generator, ForestStartAndGoalAtTheShortEndsFacingEachOther)
{
    std::set<double> laterals;
    for (std::uint64_t seed = 0; seed < 5; ++seed)
    {
        ForestParams p;
        p.seed = seed;
        const Scenario s = generateForest(p);
        EXPECT_DOUBLE_EQ(s.start.x, 0.5);
        EXPECT_DOUBLE_EQ(s.goal.x(), 14.5);
        EXPECT_GE(s.start.y, 1.0);
        EXPECT_LE(s.start.y, 4.0);
        EXPECT_GE(s.goal.y(), 1.0);
        EXPECT_LE(s.goal.y(), 4.0);
        const Vector2d heading = unitVector(s.start.yaw), toGoal = (s.goal - s.start.position()).normalized();
        EXPECT_NEAR(heading.dot(toGoal), 1.0, 1e-12);
        EXPECT_FALSE(CollisionChecker(s.world, s.robot.footprint).inCollision(s.start));
        laterals.insert(s.start.y);
    }
    EXPECT_EQ(laterals.size(), 5u) << "the lateral position varies with the seed";
}

TEST(Generator, ForestBadParametersNameTheParameter)
{
    auto message = [](ForestParams p)
    {
        try
        {
            generateForest(p);
        }
        catch (const std::invalid_argument &e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    ForestParams p;
    p.density = -1.0;
    EXPECT_EQ(message(p).rfind("density: ", 0), 0u) << message(p);
    p.density = 30.0;  // cannot be packed with 0.1 m gaps
    EXPECT_EQ(message(p).rfind("density: ", 0), 0u) << message(p);
    p = ForestParams();
    p.width = 0.0;
    EXPECT_EQ(message(p).rfind("width: ", 0), 0u) << message(p);
}

TEST(Generator, MazeIsDeterministicForASeed)
{
    const fs::path dir = tempDir();
    MazeParams p;
    p.seed = 4;
    const Maze a = generateMaze(p), b = generateMaze(p);
    EXPECT_EQ(asText(a.scenario, dir / "a.yaml"), asText(b.scenario, dir / "b.yaml"));
    EXPECT_EQ(a.layout.ascii(), b.layout.ascii());
    p.seed = 5;
    EXPECT_NE(a.layout.ascii(), generateMaze(p).layout.ascii());
}

TEST(Generator, MazeIsSolvableWithTrapsAndNarrowOpenings)
{
    for (std::uint64_t seed = 0; seed < 20; ++seed)
    {
        MazeParams p;
        p.seed = seed;
        p.rows = 3 + seed % 3;
        p.cols = 4 + seed % 4;
        const MazeLayout m = generateMaze(p).layout;
        SCOPED_TRACE(m.ascii());
        const auto solution = m.solution(), tempting = m.temptingRoute();
        ASSERT_FALSE(solution.empty());
        EXPECT_EQ(solution.front(), 0);
        EXPECT_EQ(solution.back(), p.rows * p.cols - 1);
        EXPECT_EQ(m.count(Opening::Impassable), 1);
        EXPECT_EQ(m.count(Opening::TurnOnly), 2);
        EXPECT_GE(m.deadEnds(), 2);
        // The tempting shortest route is blocked by the impassable opening; the way round is longer.
        bool blocked = false;
        for (std::size_t i = 1; i < tempting.size(); ++i)
            blocked = blocked || m.edges[m.edgeBetween(tempting[i - 1], tempting[i])].opening == Opening::Impassable;
        EXPECT_TRUE(blocked);
        EXPECT_GE(solution.size(), tempting.size());
        // A perfect maze plus 2 loops: (cells - 1) + 2 openings.
        EXPECT_EQ(static_cast<int>(m.edges.size()) - m.count(Opening::Wall), p.rows * p.cols + 1);
    }
}

TEST(Generator, MazeOpeningsAreGeometricallyWhatTheLayoutSays)
{
    MazeParams p;
    p.seed = 2;
    p.rows = 4;
    p.cols = 6;
    const Maze maze = generateMaze(p);
    const MazeLayout &m = maze.layout;
    const CollisionChecker c(maze.scenario.world, maze.scenario.robot.footprint);
    int checked = 0;
    for (const auto &e : m.edges)
    {
        // The edge's midpoint, and the direction across it.
        const Vector2d a = m.cell * Vector2d(e.a % m.cols + 0.5, e.a / m.cols + 0.5);
        const Vector2d b = m.cell * Vector2d(e.b % m.cols + 0.5, e.b / m.cols + 0.5);
        const Vector2d mid = 0.5 * (a + b), across = (b - a).normalized(), along(-across.y(), across.x());
        const double crossing = std::atan2(across.y(), across.x());
        switch (e.opening)
        {
            case Opening::Impassable:
                // No posture fits through: every pose centred on the wall line near the gap collides.
                for (double s = -0.3; s <= 0.3; s += 0.02)
                    for (double yaw = 0.0; yaw < M_PI; yaw += M_PI / 36.0)
                        EXPECT_TRUE(c.inCollision({mid + s * along, yaw}));
                ++checked;
                break;
            case Opening::TurnOnly:
                // Passes facing through the gap, not side-on.
                EXPECT_TRUE(c.motionValid({mid - 0.6 * across, crossing}, {mid + 0.6 * across, crossing}));
                EXPECT_TRUE(c.inCollision({mid, crossing + M_PI / 2.0}));
                EXPECT_FALSE(c.motionValid({mid - 0.6 * across, crossing + M_PI / 2.0},
                                           {mid + 0.6 * across, crossing + M_PI / 2.0}));
                ++checked;
                break;
            case Opening::Open:
                EXPECT_FALSE(c.inCollision({mid, crossing + M_PI / 2.0}));
                break;
            case Opening::Wall:
                EXPECT_TRUE(c.inCollision({mid, crossing}));
                break;
        }
    }
    EXPECT_EQ(checked, 3);
}

TEST(Generator, SaveLoadRoundTrip)
{
    const fs::path dir = tempDir();
    ForestParams fp;
    fp.seed = 9;
    MazeParams mp;
    mp.seed = 9;
    for (const Scenario &s : {generateForest(fp), generateMaze(mp).scenario})
    {
        const std::string file = (dir / (s.name + ".yaml")).string();
        saveScenario(s, file);
        const Scenario back = loadScenario(file);
        ASSERT_EQ(back.world.obstacles().size(), s.world.obstacles().size());
        for (std::size_t i = 0; i < s.world.obstacles().size(); ++i)
        {
            EXPECT_EQ(back.world.obstacles()[i].index(), s.world.obstacles()[i].index());
            EXPECT_EQ(boundingCircle(back.world.obstacles()[i]).center, boundingCircle(s.world.obstacles()[i]).center);
            EXPECT_EQ(boundingCircle(back.world.obstacles()[i]).radius, boundingCircle(s.world.obstacles()[i]).radius);
        }
        EXPECT_EQ(back.start.position(), s.start.position());
        EXPECT_EQ(back.start.yaw, s.start.yaw);
        EXPECT_EQ(back.goal, s.goal);
        EXPECT_EQ(asText(back, dir / "again.yaml"), readText(file));
    }
}

TEST(Generator, ShippedScenariosAreReproducibleFromTheirRecordedCommand)
{
    const fs::path bin = fs::path(FRTREE_BINARY_DIR) / "bin" / "frtree_generate";
    if (!fs::exists(bin))
        GTEST_SKIP() << "build frtree_generate first";
    const fs::path dir = tempDir(), scenarios = fs::path(FRTREE_SOURCE_DIR) / "scenarios";
    for (const char *name : {"forest_sparse", "forest_moderate", "forest_dense", "maze"})
    {
        SCOPED_TRACE(name);
        const fs::path file = scenarios / (std::string(name) + ".yaml");
        const auto words = recordedCommand(file);
        ASSERT_GE(words.size(), 5u);
        ASSERT_EQ(words[3], "frtree_generate");
        // The recorded command names no output: the regenerated file takes the shipped file's name, and with it
        // the scenario's name.
        std::string command = bin.string();
        for (std::size_t i = 4; i < words.size(); ++i)
            command += " " + words[i];
        const fs::path regenerated = dir / file.filename();
        const auto [status, err] = run(command + " --output " + regenerated.string(), dir);
        ASSERT_EQ(status, 0) << err;
        // The whole file, the recorded command included.
        EXPECT_EQ(readText(regenerated), readText(file));
    }
}

TEST(Generator, ShippedForestsAreTraversable)
{
    // Sufficient condition: a path on a lattice of poses for the slightly grown robot (0.67 x 0.47 m). The
    // forests' densities are 0.4, 0.7 and 1.0 obstacles per m^2.
    for (const char *name : {"forest_sparse", "forest_moderate", "forest_dense"})
    {
        const Scenario s = loadScenario(FRTREE_SOURCE_DIR "/scenarios/" + std::string(name) + ".yaml");
        EXPECT_TRUE(latticePathExists(s, 0.05)) << name;
    }
    // The check is not vacuous: a wall with a gap narrower than the robot blocks it; a wider gap does not.
    for (double gap : {0.38, 0.55})
    {
        Scenario wall;
        wall.world.setBounds(Box2(Vector2d(0, 0), Vector2d(4, 2)));
        wall.start = Pose2(0.5, 1.0, 0.0);
        wall.goal = Vector2d(3.5, 1.0);
        wall.world.addObstacle(BoxObstacle{{2.0, 0.5 * (1.0 - 0.5 * gap)}, {0.1, 1.0 - 0.5 * gap}, 0.0});
        wall.world.addObstacle(BoxObstacle{{2.0, 2.0 - 0.5 * (1.0 - 0.5 * gap)}, {0.1, 1.0 - 0.5 * gap}, 0.0});
        EXPECT_EQ(latticePathExists(wall, 0.05), gap > 0.5) << gap;
    }
}

TEST(Generator, CommandLine)
{
    const fs::path bin = fs::path(FRTREE_BINARY_DIR) / "bin" / "frtree_generate";
    if (!fs::exists(bin))
        GTEST_SKIP() << "build frtree_generate first";
    const fs::path dir = tempDir();
    const std::string out = (dir / "f.yaml").string();
    auto [status, err] =
        run(bin.string() + " forest --density 0.5 --seed 3 --length 10 --width 4 --output " + out, dir);
    EXPECT_EQ(status, 0) << err;
    const Scenario forest = loadScenario(out);
    EXPECT_EQ(forest.world.obstacles().size(), 20u);
    EXPECT_EQ(forest.name, "f");
    std::tie(status, err) =
        run(bin.string() + " maze --seed 3 --rows 4 --cols 4 --output " + (dir / "m.yaml").string(), dir);
    EXPECT_EQ(status, 0) << err;
    EXPECT_DOUBLE_EQ(loadScenario((dir / "m.yaml").string()).world.bounds().max().x(), 8.0);
    // Bad arguments: exit 2 and a message naming the option.
    const std::vector<std::pair<std::string, std::string>> bad{
        {" forest --density -1 --seed 1 --output " + out, "--density"},
        {" forest --density abc --seed 1 --output " + out, "--density"},
        {" forest --seed 1 --output " + out, "--density"},
        {" forest --density 0.5 --seed -3 --output " + out, "--seed"},
        {" forest --density 0.5 --output " + out, "--seed"},
        {" forest --density 0.5 --seed 1", "--output"},
        {" maze --seed 1 --density 0.5 --output " + out, "--density"},
        {" maze --seed 1 --rows 0 --output " + out, "--rows"},
        {" maze --seed 1 --cell 0.5 --output " + out, "--cell"},
        {" forest --density 0.5 --seed 1 --colour red --output " + out, "--colour"},
        {" desert --seed 1 --output " + out, "mode"},
        {" forest --density 0.5 --seed 1 --output " + (dir / "no" / "such" / "dir.yaml").string(), "--output"}};
    for (const auto &[args, name] : bad)
    {
        std::tie(status, err) = run(bin.string() + args, dir);
        EXPECT_EQ(status, 2) << args;
        EXPECT_NE(err.find(name), std::string::npos) << args << " -> " << err;
    }
}

TEST(Generator, ScenarioInfoCommandLine)
{
    const fs::path bin = fs::path(FRTREE_BINARY_DIR) / "bin" / "frtree_scenario_info";
    if (!fs::exists(bin))
        GTEST_SKIP() << "build frtree_scenario_info first";
    const fs::path dir = tempDir();
    auto [status, err] = run(bin.string() + " --scenario " FRTREE_SOURCE_DIR "/scenarios/narrow_gap.yaml", dir);
    EXPECT_EQ(status, 0) << err;
    const std::string bad = (dir / "bad.yaml").string();
    std::ofstream(bad) << "bounds: {min: [0, 0], max: [15, 5]}\nstart: [0.5, 2.5, 0.0]\ngoal: [14.5, 2.5]\nfoo: 1\n";
    std::tie(status, err) = run(bin.string() + " --scenario " + bad, dir);
    EXPECT_EQ(status, 2);
    EXPECT_NE(err.find(bad + ":4: foo: unknown key"), std::string::npos) << err;
    std::tie(status, err) = run(bin.string(), dir);
    EXPECT_EQ(status, 2);
    EXPECT_NE(err.find("--scenario"), std::string::npos) << err;
}

namespace
{
    const char *const kReferenceFound = "  reference: ";
    const char *const kReferenceSuffix = " m (length scale ";
    const char *const kNoReference = "  reference: no path for the exact footprint (SE(2) lattice search)\n";

    // The output of frtree_scenario_info --scenario \e file --reference (empty when the program is not built).
    std::string referenceInfo(const std::string &file, const fs::path &dir)
    {
        const fs::path bin = fs::path(FRTREE_BINARY_DIR) / "bin" / "frtree_scenario_info";
        if (!fs::exists(bin))
            return {};
        std::string out;
        const auto [status, err] = run(bin.string() + " --scenario " + file + " --reference", dir, &out);
        EXPECT_EQ(status, 0) << err;
        return out;
    }

    // A box of 0.1 m thick walls around (3, 1.5) with a 0.8 m square inside, in a 4 x 3 m field with the start at
    // (0.6, 1.5) and the goal at the box's centre; the right wall left out when \e closed is false.
    std::string boxedGoalScenario(bool closed)
    {
        std::string yaml =
            "bounds: {min: [0, 0], max: [4, 3]}\nstart: [0.6, 1.5, 0.0]\ngoal: [3.0, 1.5]\n"
            "obstacles:\n"
            "  - {box: {center: [3.0, 1.95], size: [1.0, 0.1]}}\n"
            "  - {box: {center: [3.0, 1.05], size: [1.0, 0.1]}}\n"
            "  - {box: {center: [2.55, 1.5], size: [0.1, 0.8]}}\n";
        if (closed)
            yaml += "  - {box: {center: [3.45, 1.5], size: [0.1, 0.8]}}\n";
        return yaml;
    }
}  // namespace

TEST(Generator, ScenarioInfoReferencePathThroughTheWideGap)
{
    const fs::path dir = tempDir();
    const std::string file = FRTREE_SOURCE_DIR "/scenarios/narrow_gap.yaml";
    const std::string out = referenceInfo(file, dir);
    if (out.empty())
        GTEST_SKIP() << "build frtree_scenario_info first";
    const std::size_t at = out.find(kReferenceFound);
    ASSERT_NE(at, std::string::npos) << out;
    EXPECT_EQ(out.find(kNoReference), std::string::npos) << out;
    const std::string line = out.substr(at, out.find('\n', at) - at);
    EXPECT_NE(line.find("), SE(2) lattice search for the exact footprint"), std::string::npos) << line;
    double length = 0.0, scale = 0.0;
    std::istringstream in(line.substr(std::string(kReferenceFound).size()));
    in >> length;
    std::string words;
    std::getline(in, words, '(');
    in >> words >> words >> scale;  // "length scale <s>"
    ASSERT_TRUE(in) << line;
    const Scenario s = loadScenario(file);
    const double straight = (s.goal - s.start.position()).norm();
    EXPECT_GE(length, straight) << line;
    EXPECT_NEAR(scale, length / straight, 1e-4) << line;
    // The 0.36 m opening on the straight line is too narrow: the centre crosses the wall (x = 7.5) at y >= 4.15,
    // in the 0.55 m opening 0.2 m (the robot's half width) above its lower edge, then comes within the tolerance of
    // the goal.
    const Vector2d crossing(7.5, 4.15);
    EXPECT_GE(length, (crossing - s.start.position()).norm() + (s.goal - crossing).norm() - s.goalTolerance) << line;
    EXPECT_LT(length, 1.5 * straight) << line;
}

TEST(Generator, ScenarioInfoReferenceForAnEnclosedGoal)
{
    const fs::path dir = tempDir();
    const std::string closed = (dir / "closed.yaml").string(), open = (dir / "open.yaml").string();
    std::ofstream(closed) << boxedGoalScenario(true);
    std::ofstream(open) << boxedGoalScenario(false);
    const std::string enclosed = referenceInfo(closed, dir);
    if (enclosed.empty())
        GTEST_SKIP() << "build frtree_scenario_info first";
    EXPECT_NE(enclosed.find(kNoReference), std::string::npos) << enclosed;
    // The same box open on the far side: a path around it and in.
    const std::string reachable = referenceInfo(open, dir);
    EXPECT_EQ(reachable.find(kNoReference), std::string::npos) << reachable;
    EXPECT_NE(reachable.find(kReferenceSuffix), std::string::npos) << reachable;
}

TEST(Generator, ScenarioInfoOptimisticNavigatorDrivesTheOpenBoxAndFindsTheClosedOneShut)
{
    const fs::path dir = tempDir();
    const fs::path bin = fs::path(FRTREE_BINARY_DIR) / "bin" / "frtree_scenario_info";
    if (!fs::exists(bin))
        GTEST_SKIP() << "build frtree_scenario_info first";
    const std::string closed = (dir / "closed.yaml").string(), open = (dir / "open.yaml").string();
    std::ofstream(closed) << boxedGoalScenario(true);
    std::ofstream(open) << boxedGoalScenario(false);
    const std::string prefix = "  optimistic navigator (disc of radius 0.21 m, unknown space free): ";
    std::string out;
    auto [status, err] = run(bin.string() + " --scenario " + closed + " --optimistic --clearance 0.01", dir, &out);
    EXPECT_EQ(status, 0) << err;
    EXPECT_NE(out.find(prefix + "no way on the known map\n"), std::string::npos) << out;
    std::tie(status, err) = run(bin.string() + " --scenario " + open + " --optimistic --clearance 0.01", dir, &out);
    EXPECT_EQ(status, 0) << err;
    const std::size_t at = out.find(prefix + "driven ");
    ASSERT_NE(at, std::string::npos) << out;
    // Around the box and in through its open side: longer than the straight 2.4 m less the tolerance.
    std::istringstream in(out.substr(at + prefix.size() + std::string("driven ").size()));
    double driven = 0.0;
    in >> driven;
    EXPECT_GT(driven, 2.4) << out;
    EXPECT_NE(out.find("m over a known-map optimum of "), std::string::npos) << out;
}
