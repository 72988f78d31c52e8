// frtree_soak: many seeded random navigations with FRTree, each in its own child process, every driven path
// re-checked against the true world and, with a limited field of view, against what the scans saw free. Reports
// runs, reached, not reached (with the reason), collisions, unseen motions, crashes, hangs, termination-condition
// overruns and peak memory. Exit 0: none of these but reached and not reached, no overrun over the limit; 1: some;
// 2: bad arguments. See docs/reliability.md.
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Console.h>

#include <boost/program_options.hpp>
#include <nlohmann/json.hpp>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <thread>

#include "ompl_frtree/baselines/LatticeSearch.h"
#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/planner/FRTree.h"
#include "ompl_frtree/planner/ScenarioNavigation.h"
#include "ompl_frtree/world/ForestGenerator.h"
#include "ompl_frtree/world/GroundTruth.h"
#include "ompl_frtree/world/MapServerLoader.h"
#include "ompl_frtree/world/MazeGenerator.h"
#include "ompl_frtree/world/Scenario.h"
#include "suite/NarrowGapGenerator.h"

namespace ob = ompl::base;
namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace ompl_frtree;
using Eigen::Vector2d;
using Clock = std::chrono::steady_clock;

namespace
{
    const std::vector<std::string> kKinds{"forest", "maze", "narrow_gap", "polygons", "map"};

    struct Options
    {
        int worlds{100};
        std::uint64_t seed{1};
        int jobs{1};
        double timeLimit{10.0};
        double length{8.0}, width{5.0};
        std::vector<std::string> kinds{kKinds};
        std::vector<double> fovs{360.0, 270.0, 180.0};
        double overrunLimit{0.5};
        double cutFraction{0.25};  // the share of navigations given a time limit in [0.05, 1] s instead
        double memoryLimitMb{4096};
        std::string json, markdown, workDir;
    };

    // What one navigation did (written by the child as JSON, read back by the parent).
    struct Run
    {
        int index{0};
        std::uint64_t seed{0};
        // outcome: reached, not reached, collision, unseen (the footprint left what the scans saw free), wrong (a
        // reach claimed away from the goal), crash, hang, skipped
        std::string kind, outcome, reason;
        nlohmann::json details;
        double overrun{0.0};     // s past the time limit when solve returned (0 if it returned before)
        double peakMemoryMb{0};  // the child's maximum resident set
    };

    double uniform(std::mt19937_64 &rng, double lo, double hi)
    {
        return std::uniform_real_distribution<double>(lo, hi)(rng);
    }

    // ------------------------------------------------------------------------------------------ random worlds

    Scenario forestWorld(std::mt19937_64 &rng, const Options &o, nlohmann::json &d)
    {
        ForestParams p;
        p.length = o.length;
        p.width = o.width;
        p.density = uniform(rng, 0.2, 1.5);
        p.seed = rng();
        p.clearance = 0.0;  // the start and goal are drawn afterwards, anywhere free
        d["density"] = p.density;
        return generateForest(p);
    }

    Scenario mazeWorld(std::mt19937_64 &rng, const Options &o, nlohmann::json &)
    {
        MazeParams p;
        p.cell = 2.0;
        p.cols = std::max(2, static_cast<int>(o.length / p.cell));
        p.rows = std::max(2, static_cast<int>(o.width / p.cell));
        p.seed = rng();
        return generateMaze(p).scenario;
    }

    Scenario narrowGapWorld(std::mt19937_64 &rng, const Options &o, nlohmann::json &)
    {
        bench::NarrowGapParams p;
        p.length = o.length;
        p.width = o.width;
        p.trees = 3;
        p.seed = rng();
        return bench::generateNarrowGap(p);
    }

    // Random convex polygons (3-8 vertices on a circle of radius 0.1-0.5 m), 0.2-0.8 per m^2, overlaps allowed.
    Scenario polygonWorld(std::mt19937_64 &rng, const Options &o, nlohmann::json &d)
    {
        Scenario s;
        s.world = World(Box2(Vector2d(0, 0), Vector2d(o.length, o.width)));
        const double density = uniform(rng, 0.2, 0.8);
        d["density"] = density;
        const long count = std::lround(density * o.length * o.width);
        for (long i = 0; i < count; ++i)
        {
            const Vector2d c(uniform(rng, 0.0, o.length), uniform(rng, 0.0, o.width));
            const double radius = uniform(rng, 0.1, 0.5);
            const int n = std::uniform_int_distribution<int>(3, 8)(rng);
            std::vector<double> angles;
            for (int k = 0; k < n; ++k)
                angles.push_back(uniform(rng, 0.0, 2.0 * M_PI));
            std::vector<Vector2d> points;
            for (double a : angles)
                points.push_back(c + radius * Vector2d(std::cos(a), std::sin(a)));
            const ConvexPolygon polygon = ConvexPolygon::fromPoints(points);
            if (!polygon.isEmpty() && polygon.area() > 1e-4)
                s.world.addObstacle(PolygonObstacle{polygon});
        }
        return s;
    }

    // A map_server map written as PGM + YAML and loaded back: outer walls, a few interior walls with doors,
    // and random blocks, at 5 cm per cell.
    Scenario mapWorld(std::mt19937_64 &rng, const Options &o, nlohmann::json &, const fs::path &dir)
    {
        constexpr double res = 0.05;
        const int w = static_cast<int>(std::lround(o.length / res)), h = static_cast<int>(std::lround(o.width / res));
        std::vector<unsigned char> pixels(static_cast<std::size_t>(w) * h, 254);
        auto fill = [&](int c0, int r0, int c1, int r1)
        {
            for (int r = std::max(0, r0); r < std::min(h, r1); ++r)
                for (int c = std::max(0, c0); c < std::min(w, c1); ++c)
                    pixels[static_cast<std::size_t>(r) * w + c] = 0;
        };
        fill(0, 0, w, 2), fill(0, h - 2, w, h), fill(0, 0, 2, h), fill(w - 2, 0, w, h);
        const int walls = std::uniform_int_distribution<int>(1, 3)(rng);
        for (int k = 0; k < walls; ++k)
        {
            const int x = std::uniform_int_distribution<int>(w / 5, 4 * w / 5)(rng);
            const int door = std::uniform_int_distribution<int>(4, h - 24)(rng);
            fill(x, 0, x + 2, door), fill(x, door + 20, x + 2, h);  // a 1 m door
        }
        const int blocks = std::uniform_int_distribution<int>(2, 10)(rng);
        for (int k = 0; k < blocks; ++k)
        {
            const int c = std::uniform_int_distribution<int>(0, w - 1)(rng),
                      r = std::uniform_int_distribution<int>(0, h - 1)(rng);
            fill(c, r, c + std::uniform_int_distribution<int>(2, 12)(rng),
                 r + std::uniform_int_distribution<int>(2, 12)(rng));
        }
        const fs::path image = dir / "map.pgm", yaml = dir / "map.yaml";
        std::ofstream(image, std::ios::binary) << "P5\n"
                                               << w << " " << h << "\n255\n"
                                               << std::string(pixels.begin(), pixels.end());
        std::ofstream(yaml) << "image: map.pgm\nresolution: " << res << "\norigin: [0.0, 0.0, 0.0]\n";
        Scenario s;
        s.world = World(Box2(Vector2d(0, 0), Vector2d(w * res, h * res)));
        s.world.setGrid(loadMapServerMap(yaml.string()));
        s.mapFile = yaml.string();
        return s;
    }

    // The world of \e kind, with a random robot and sensor (start and goal are drawn by the caller).
    Scenario randomScenario(const std::string &kind, std::mt19937_64 &rng, const Options &o, const fs::path &dir,
                            nlohmann::json &d)
    {
        Scenario s = kind == "forest"       ? forestWorld(rng, o, d)
                     : kind == "maze"       ? mazeWorld(rng, o, d)
                     : kind == "narrow_gap" ? narrowGapWorld(rng, o, d)
                     : kind == "polygons"   ? polygonWorld(rng, o, d)
                                            : mapWorld(rng, o, d, dir);
        const double length = uniform(rng, 0.3, 0.7);
        const double width = uniform(rng, 0.2, std::min(length, 0.5));
        s.robot.footprint = Footprint::box(length, width);
        s.robot.model = rng() % 2 ? RobotModel::Unicycle : RobotModel::Omnidirectional;
        s.robot.maxSpeed = uniform(rng, 0.5, 1.5);
        s.robot.maxYawRate = uniform(rng, 1.0, 2.0);
        s.sensor.range = uniform(rng, 2.0, 6.0);
        s.sensor.fovDeg = o.fovs[rng() % o.fovs.size()];
        s.sensor.beams = std::uniform_int_distribution<int>(360, 720)(rng);
        s.goalTolerance = 0.3;
        d["robot"] = {{"length", length},
                      {"width", width},
                      {"model", s.robot.model == RobotModel::Unicycle ? "unicycle" : "omnidirectional"}};
        d["sensor"] = {{"range", s.sensor.range}, {"fov_deg", s.sensor.fovDeg}, {"beams", s.sensor.beams}};
        return s;
    }

    // A random collision-free start pose and goal position at least 2 m apart with a lattice path between them
    // (so the problem is feasible); false after 30 draws without one. With a limited field of view the start keeps
    // FRTree's start clearance from every obstacle and wall: the planner assumes that much free about the start,
    // where its sensor has not looked (a start closer than that is outside what it promises).
    bool drawFeasiblePair(Scenario &s, std::mt19937_64 &rng)
    {
        const CollisionChecker checker(s.world, s.robot.footprint);
        const Box2 &b = s.world.bounds();
        auto randomPose = [&]
        {
            return Pose2(uniform(rng, b.min().x(), b.max().x()), uniform(rng, b.min().y(), b.max().y()),
                         uniform(rng, -M_PI, M_PI));
        };
        LatticeParams lattice;
        lattice.resolution = 0.1;
        lattice.headings = 16;
        const LatticeSearch search(checker, lattice);
        const double startRoom = s.sensor.fovDeg < 360.0 ? FRTree::kDefaultStartClearance : 0.0;
        for (int draw = 0; draw < 30; ++draw)
        {
            Pose2 start = randomPose(), goal = randomPose();
            if (checker.inCollision(start) || checker.inCollision(goal) || checker.signedDistance(start) < startRoom ||
                (goal.position() - start.position()).norm() < 2.0)
                continue;
            if (!search.search(start, goal.position(), s.goalTolerance).found)
                continue;
            s.start = start;
            s.goal = goal.position();
            return true;
        }
        return false;
    }

    // ------------------------------------------------------------------------------------------ one navigation

    // The outcomes that fail the soak (their worlds' files are kept).
    bool unsafeOutcome(const std::string &outcome)
    {
        return outcome == "collision" || outcome == "unseen" || outcome == "wrong" || outcome == "crash" ||
               outcome == "hang";
    }

    nlohmann::json navigate(const Scenario &s, double timeLimit, bool cut)
    {
        auto world = std::make_shared<const World>(s.world);
        const CollisionChecker truth(*world, s.robot.footprint);
        const ob::StateSpacePtr space = makeSE2StateSpace(world->bounds());
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([&truth](const ob::State *st) { return !truth.inCollision(stateToPose(st)); });
        si->setup();
        const ob::ProblemDefinitionPtr pdef = scenarioProblem(si, s);
        auto planner = scenarioPlanner(si, s, world, pdef);
        const auto scans = recordScans(*planner);
        planner->setup();

        const auto t0 = Clock::now();
        const ob::PlannerStatus status = planner->ob::Planner::solve(timeLimit);
        const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
        const PathCheck check = checkPath(truth, planner->getExecutedPath());
        const NavigationStats &stats = planner->getStats();

        const std::vector<Pose2> &driven = planner->getExecutedPath();
        const double left = driven.empty() ? -1.0 : (driven.back().position() - s.goal).norm();
        const std::size_t unseen = firstUnseenPose(*planner, *scans, world->bounds());

        nlohmann::json j;
        j["status"] = status.asString();
        j["time_limit_s"] = timeLimit;
        j["cut"] = cut;
        j["distance_left"] = left;
        j["solve_s"] = seconds;
        j["overrun_s"] = std::max(0.0, seconds - timeLimit);
        j["collision_free"] = check.collisionFree;
        j["path_length"] = check.length;
        j["replans"] = stats.replans;
        if (!check.collisionFree)
            j["outcome"] = "collision", j["reason"] = "pose " + std::to_string(check.firstCollision);
        else if (unseen < driven.size())
            j["outcome"] = "unseen", j["reason"] = "pose " + std::to_string(unseen) + " leaves what the scans saw free";
        else if (status == ob::PlannerStatus::CRASH)
            j["outcome"] = "crash", j["reason"] = "the planner reported a crash";
        else if (driven.empty() || (driven.front().position() - s.start.position()).norm() > 1e-9)
            j["outcome"] = "wrong", j["reason"] = "the driven path does not begin at the start";
        else if (stats.reached != (status == ob::PlannerStatus::EXACT_SOLUTION) ||
                 (stats.reached && !(left <= s.goalTolerance + 1e-9)))
            j["outcome"] = "wrong", j["reason"] = "reached = " + std::to_string(stats.reached) + ", status " +
                                                  status.asString() + ", " + std::to_string(left) + " m from the goal";
        else if (stats.reached)
            j["outcome"] = "reached";
        else
        {
            j["outcome"] = "not reached";
            j["reason"] = seconds >= timeLimit ? (cut ? "short time limit" : "time limit")
                          : stats.exhausted
                              ? (s.sensor.fovDeg < 360.0 ? "tree exhausted, field of view < 360" : "tree exhausted")
                              : "status " + status.asString();
        }
        return j;
    }

    // In the child: world, feasible pair, navigation; the record goes to \e out.
    void child(int index, std::uint64_t seed, const Options &o, const fs::path &out)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        // Memory growth without bound ends in std::bad_alloc (a crash below), not in the machine swapping.
        const rlim_t bytes = static_cast<rlim_t>(o.memoryLimitMb * 1024.0 * 1024.0);
        const rlimit limit{bytes, bytes};
        setrlimit(RLIMIT_AS, &limit);
        std::mt19937_64 rng(seed);
        const std::string kind = o.kinds[index % o.kinds.size()];
        nlohmann::json j{{"index", index}, {"seed", seed}, {"kind", kind}};
        const fs::path dir = out.parent_path() / ("world_" + std::to_string(index));
        fs::create_directories(dir);
        try
        {
            Scenario s = randomScenario(kind, rng, o, dir, j);
            const bool cut = uniform(rng, 0.0, 1.0) < o.cutFraction;
            const double timeLimit = cut ? uniform(rng, 0.05, 1.0) : o.timeLimit;
            if (!drawFeasiblePair(s, rng))
                j["outcome"] = "skipped", j["reason"] = "no feasible start and goal in 30 draws";
            else
            {
                j["start"] = {s.start.x, s.start.y, s.start.yaw};
                j["goal"] = {s.goal.x(), s.goal.y()};
                j["time_limit_s"] = timeLimit;
                // Kept when the run is not safe (below, or by the parent after a crash or hang):
                // frtree_navigate --scenario FILE --time-limit T repeats it.
                saveScenario(s, (dir / "scenario.yaml").string(),
                             "frtree_soak world " + std::to_string(index) + " (" + kind + ", seed " +
                                 std::to_string(seed) + ")");
                j.update(navigate(s, timeLimit, cut));
            }
        }
        catch (const std::exception &e)
        {
            j["outcome"] = "crash", j["reason"] = std::string("exception: ") + e.what();
        }
        std::ofstream(out) << j.dump() << "\n";
        const std::string outcome = j.value("outcome", "");
        if (!unsafeOutcome(outcome) && !(j.value("overrun_s", 0.0) > o.overrunLimit))
            fs::remove_all(dir);
    }

    // ------------------------------------------------------------------------------------------ the parent

    struct Child
    {
        int index;
        std::uint64_t seed;
        fs::path out;
        Clock::time_point started;
        bool killed{false};
    };

    Run collect(const Child &c, int status, const rusage &usage, const Options &o)
    {
        Run r;
        r.index = c.index;
        r.seed = c.seed;
        r.kind = o.kinds[static_cast<std::size_t>(c.index) % o.kinds.size()];
        r.peakMemoryMb = usage.ru_maxrss / 1024.0;
        std::ifstream in(c.out);
        std::string line;
        if (c.killed)
            r.outcome = "hang", r.reason = "killed after the watchdog's limit";
        else if (WIFSIGNALED(status))
            r.outcome = "crash", r.reason = std::string("signal ") + strsignal(WTERMSIG(status));
        else if (!std::getline(in, line))
            r.outcome = "crash", r.reason = "no record (exit " + std::to_string(WEXITSTATUS(status)) + ")";
        if (!line.empty())
        {
            r.details = nlohmann::json::parse(line);
            r.kind = r.details["kind"];
            if (r.outcome.empty())
            {
                r.outcome = r.details["outcome"];
                r.reason = r.details.value("reason", "");
                r.overrun = r.details.value("overrun_s", 0.0);
            }
        }
        r.details["peak_memory_mb"] = r.peakMemoryMb;
        return r;
    }

    std::vector<Run> runAll(const Options &o, const fs::path &dir)
    {
        std::vector<Run> runs;
        std::map<pid_t, Child> active;
        // Setup (world, lattice search) plus the navigation plus the check: far more than any honest run needs.
        const auto watchdog = std::chrono::duration<double>(3.0 * o.timeLimit + 120.0);
        int next = 0;
        while (next < o.worlds || !active.empty())
        {
            while (next < o.worlds && static_cast<int>(active.size()) < o.jobs)
            {
                Child c{next, o.seed + static_cast<std::uint64_t>(next),
                        dir / ("run_" + std::to_string(next) + ".json"), Clock::now()};
                std::cout.flush();
                const pid_t pid = fork();
                if (pid == 0)
                {
                    child(c.index, c.seed, o, c.out);
                    std::_Exit(0);
                }
                if (pid < 0)
                    throw std::runtime_error("fork failed");
                active.emplace(pid, c);
                ++next;
            }
            int status = 0;
            rusage usage{};
            const pid_t done = wait4(-1, &status, WNOHANG, &usage);
            if (done > 0)
            {
                runs.push_back(collect(active.at(done), status, usage, o));
                const Run &r = runs.back();
                std::cerr << "frtree_soak: world " << r.index << " (" << r.kind << ", seed " << r.seed
                          << "): " << r.outcome << (r.reason.empty() ? "" : " (" + r.reason + ")") << "\n";
                active.erase(done);
                continue;
            }
            for (auto &[pid, c] : active)
                if (!c.killed && Clock::now() - c.started > watchdog)
                {
                    kill(pid, SIGKILL);
                    c.killed = true;
                }
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        }
        std::sort(runs.begin(), runs.end(), [](const Run &a, const Run &b) { return a.index < b.index; });
        return runs;
    }

    // ------------------------------------------------------------------------------------------ the report

    struct Tally
    {
        int runs{0}, reached{0}, notReached{0}, collisions{0}, unseen{0}, wrong{0}, crashes{0}, hangs{0}, skipped{0};
        int overruns{0};
        double maxOverrun{0.0}, peakMemoryMb{0.0};
        std::map<std::string, int> reasons;

        void add(const Run &r, double overrunLimit)
        {
            ++runs;
            reached += r.outcome == "reached";
            collisions += r.outcome == "collision";
            unseen += r.outcome == "unseen";
            wrong += r.outcome == "wrong";
            crashes += r.outcome == "crash";
            hangs += r.outcome == "hang";
            skipped += r.outcome == "skipped";
            if (r.outcome == "not reached")
                ++notReached, ++reasons[r.reason];
            overruns += r.overrun > overrunLimit;
            maxOverrun = std::max(maxOverrun, r.overrun);
            peakMemoryMb = std::max(peakMemoryMb, r.peakMemoryMb);
        }

        std::string row(const std::string &name) const
        {
            std::ostringstream out;
            std::string why;
            for (const auto &[reason, n] : reasons)
                why += (why.empty() ? "" : ", ") + std::to_string(n) + " " + reason;
            out << std::fixed << std::setprecision(2) << "| " << name << " | " << runs << " | " << skipped << " | "
                << reached << " | " << notReached << (why.empty() ? "" : " (" + why + ")") << " | " << collisions
                << " | " << unseen << " | " << wrong << " | " << crashes << " | " << hangs << " | " << overruns << " | "
                << maxOverrun << " s | " << std::setprecision(0) << peakMemoryMb << " MB |";
            return out.str();
        }
    };

    std::string report(const std::vector<Run> &runs, const Options &o)
    {
        std::map<std::string, Tally> byKind;
        Tally all;
        for (const Run &r : runs)
        {
            byKind[r.kind].add(r, o.overrunLimit);
            all.add(r, o.overrunLimit);
        }
        std::ostringstream out;
        out << "| worlds | runs | skipped (no feasible pair) | reached | not reached (reason) | collisions | "
               "unseen motions | wrong results | crashes | hangs | overruns > "
            << o.overrunLimit
            << " s | max overrun | peak memory |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
        for (const std::string &kind : o.kinds)
            if (byKind.count(kind))
                out << byKind[kind].row(kind) << "\n";
        out << all.row("all") << "\n";
        return out.str();
    }

    bool safe(const std::vector<Run> &runs, double overrunLimit)
    {
        for (const Run &r : runs)
            if (unsafeOutcome(r.outcome) || r.overrun > overrunLimit)
                return false;
        return true;
    }

    // Parses the command line; returns false (after printing why) on bad input.
    bool parseOptions(int argc, char **argv, Options &o)
    {
        std::string kinds, fovs;
        po::options_description desc("frtree_soak: seeded random navigations with FRTree, each in a child process");
        desc.add_options()("help,h", "show this help")("worlds", po::value(&o.worlds)->default_value(100),
                                                       "number of worlds (one navigation each)")(
            "seed", po::value(&o.seed)->default_value(1), "seed of world 0 (world i uses seed + i)")(
            "jobs,j", po::value(&o.jobs)->default_value(1), "navigations at once (1 or 2 on a shared machine)")(
            "time-limit", po::value(&o.timeLimit)->default_value(10.0), "planner time limit per navigation (s)")(
            "length", po::value(&o.length)->default_value(8.0), "world extent along x (m)")(
            "width", po::value(&o.width)->default_value(5.0), "world extent along y (m)")(
            "kinds", po::value(&kinds)->default_value("forest,maze,narrow_gap,polygons,map"),
            "world kinds, taken in turn")("fov", po::value(&fovs)->default_value("360,270,180"),
                                          "sensor fields of view to draw from (degrees, comma separated)")(
            "cut-fraction", po::value(&o.cutFraction)->default_value(0.25),
            "share of navigations given a random time limit in [0.05, 1] s (the termination condition mid-drive)")(
            "memory-limit-mb", po::value(&o.memoryLimitMb)->default_value(4096),
            "address-space limit of each child (MB)")("overrun-limit", po::value(&o.overrunLimit)->default_value(0.5),
                                                      "largest accepted return after the time limit (s)")(
            "json", po::value(&o.json), "write every run as a JSON line to this file")(
            "markdown", po::value(&o.markdown), "write the table to this file")(
            "work-dir", po::value(&o.workDir), "folder for the runs' files (default: a fresh temporary one)");
        try
        {
            po::variables_map vm;
            po::store(po::parse_command_line(argc, argv, desc), vm);
            if (vm.count("help"))
            {
                std::cout << desc << "\n";
                std::exit(0);
            }
            po::notify(vm);
            o.kinds.clear();
            std::istringstream k(kinds), f(fovs);
            for (std::string item; std::getline(k, item, ',');)
            {
                if (std::find(kKinds.begin(), kKinds.end(), item) == kKinds.end())
                    throw po::error("--kinds: unknown kind '" + item + "'");
                o.kinds.push_back(item);
            }
            o.fovs.clear();
            for (std::string item; std::getline(f, item, ',');)
            {
                const double fov = std::stod(item);
                if (!(fov > 0.0 && fov <= 360.0))
                    throw po::error("--fov: each must be in (0, 360]");
                o.fovs.push_back(fov);
            }
        }
        catch (const std::exception &e)
        {
            std::cerr << "frtree_soak: " << e.what() << "\n" << desc << "\n";
            return false;
        }
        if (o.worlds < 1 || o.jobs < 1 || !(o.timeLimit > 0.0) || !(o.length >= 4.0) || !(o.width >= 4.0) ||
            o.kinds.empty() || o.fovs.empty() || !(o.overrunLimit >= 0.0) || !(o.cutFraction >= 0.0) ||
            !(o.cutFraction <= 1.0) || !(o.memoryLimitMb >= 64.0))
        {
            std::cerr << "frtree_soak: --worlds and --jobs must be >= 1, --time-limit positive, --length and --width "
                         "at least 4 m, --kinds and --fov not empty, --cut-fraction in [0, 1], --memory-limit-mb at "
                         "least 64\n";
            return false;
        }
        return true;
    }
}  // namespace

int main(int argc, char **argv)
{
    Options o;
    if (!parseOptions(argc, argv, o))
        return 2;
    const fs::path dir = o.workDir.empty() ? fs::temp_directory_path() / ("frtree_soak_" + std::to_string(getpid()))
                                           : fs::path(o.workDir);
    fs::create_directories(dir);
    const auto t0 = Clock::now();
    const std::vector<Run> runs = runAll(o, dir);
    const double minutes = std::chrono::duration<double>(Clock::now() - t0).count() / 60.0;
    const std::string table = report(runs, o);
    std::cout << table << std::fixed << std::setprecision(1) << "\n"
              << runs.size() << " navigations in " << minutes << " min with " << o.jobs << " job(s), time limit "
              << o.timeLimit << " s\n";
    if (!o.markdown.empty())
        std::ofstream(o.markdown) << table;
    if (!o.json.empty())
    {
        std::ofstream out(o.json);
        for (const Run &r : runs)
            out << r.details.dump() << "\n";
    }
    const bool ok = safe(runs, o.overrunLimit);
    if (!ok)
        std::cout << "the scenarios of the failed runs are kept in " << dir.string() << "/world_<index>/\n";
    else if (o.workDir.empty())
        fs::remove_all(dir);
    return ok ? 0 : 1;
}
