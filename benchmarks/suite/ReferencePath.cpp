#include "ReferencePath.h"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include "KnownMap.h"
#include "ompl_frtree/adapter/StatePose.h"
#include "ompl_frtree/world/GroundTruth.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace fs = std::filesystem;

namespace ompl_frtree
{
    namespace bench
    {
        namespace
        {
            // Bump when the way references are computed changes: old cache entries are then ignored.
            constexpr const char *kVersion = "reference-v3";
            constexpr int kShortcutRounds = 6;
            // checkPath's motion resolution (CollisionChecker::motionValid's default), m.
            constexpr double kVerifyResolution = 0.005;

            /** \brief A PathSimplifier whose random shortcuts follow \e seed. OMPL's own draws its seed from the
                process-wide sequence, which would make a world's reference depend on the worlds computed before it in
                the same process (and differ between a whole run and its shards, or a cached and a fresh run). */
            class SeededPathSimplifier : public og::PathSimplifier
            {
            public:
                SeededPathSimplifier(const ob::SpaceInformationPtr &si, const ob::GoalPtr &goal, std::uint32_t seed)
                    : og::PathSimplifier(si, goal)
                {
                    rng_.setLocalSeed(seed);
                }
            };

            /** \brief \e poses shortened by PathSimplifier (vertex reduction and shortcuts, random choices from
                \e seed), or \e poses unchanged if the shortened path fails the dense ground-truth check or is not
                shorter. */
            std::vector<Pose2> shorten(const KnownMap &map, const std::vector<Pose2> &poses, std::uint32_t seed)
            {
                og::PathGeometric path(map.setup->getSpaceInformation());
                appendPoses(poses, path);
                SeededPathSimplifier simplifier(map.setup->getSpaceInformation(), map.goal, seed);
                for (int i = 0; i < kShortcutRounds; ++i)
                {
                    simplifier.reduceVertices(path);
                    simplifier.shortcutPath(path);
                }
                std::vector<Pose2> shorter = pathPoses(path);
                const bool better = pathLength(shorter) < pathLength(poses) &&
                                    checkPath(map.truth->checker(), shorter).collisionFree &&
                                    map.goal->isSatisfied(path.getState(path.getStateCount() - 1));
                return better ? shorter : poses;
            }

            std::optional<std::vector<Pose2>> rrtstarPath(const KnownMap &map, double seconds)
            {
                if (seconds <= 0.0)
                    return std::nullopt;
                auto planner = std::make_shared<og::RRTstar>(map.setup->getSpaceInformation());
                auto pdef = std::make_shared<ob::ProblemDefinition>(map.setup->getSpaceInformation());
                pdef->addStartState(map.setup->getProblemDefinition()->getStartState(0));
                pdef->setGoal(map.goal);
                planner->setProblemDefinition(pdef);
                planner->setup();
                if (planner->ob::Planner::solve(seconds) != ob::PlannerStatus::EXACT_SOLUTION)
                    return std::nullopt;
                std::vector<Pose2> poses = pathPoses(*pdef->getSolutionPath()->as<og::PathGeometric>());
                if (!checkPath(map.truth->checker(), poses).collisionFree)
                    return std::nullopt;
                return poses;
            }

            /** \brief The lattice path, or none. LatticeSearch re-checks the path it returns at verifyResolution and
                drops failing edges before searching again, so it passes the ground-truth check as it is. */
            std::optional<std::vector<Pose2>> latticePath(const KnownMap &map, const Scenario &scenario,
                                                          const LatticeParams &params)
            {
                LatticeParams checked = params;
                checked.verifyResolution = std::min(params.verifyResolution, kVerifyResolution);
                const LatticePath lattice = LatticeSearch(map.truth->checker(), checked)
                                                .search(scenario.start, scenario.goal, scenario.goalTolerance);
                if (!lattice.found)
                    return std::nullopt;
                return lattice.poses;
            }

            void hashInto(std::uint64_t &h, const std::string &text)
            {
                for (unsigned char c : text)  // FNV-1a
                {
                    h ^= c;
                    h *= 1099511628211ULL;
                }
            }

            std::string describeWorld(const Scenario &s)
            {
                std::ostringstream out;
                out << std::setprecision(17);
                const World &w = s.world;
                out << w.bounds().min().transpose() << ' ' << w.bounds().max().transpose() << '\n';
                for (const Obstacle &o : w.obstacles())
                {
                    if (const auto *c = std::get_if<CircleObstacle>(&o))
                        out << "c " << c->center.transpose() << ' ' << c->radius << '\n';
                    else if (const auto *b = std::get_if<BoxObstacle>(&o))
                        out << "b " << b->center.transpose() << ' ' << b->size.transpose() << ' ' << b->yaw << '\n';
                    else
                        for (const auto &v : std::get<PolygonObstacle>(o).polygon.vertices())
                            out << "p " << v.transpose() << '\n';
                }
                if (const auto &g = w.grid())
                {
                    out << "g " << g->resolution << ' ' << g->origin.transpose() << ' ' << g->width << ' ' << g->height;
                    for (bool cell : g->occupied)
                        out << (cell ? '1' : '0');
                    out << '\n';
                }
                for (const auto &v : s.robot.footprint.vertices())
                    out << "f " << v.transpose() << '\n';
                out << "s " << s.start.x << ' ' << s.start.y << ' ' << s.start.yaw << " g " << s.goal.transpose() << ' '
                    << s.goalTolerance << '\n';
                return out.str();
            }

            /** \brief A seed that is a function of the world alone (never 0). */
            std::uint32_t worldSeed(const Scenario &s)
            {
                std::uint64_t h = 1469598103934665603ULL;
                hashInto(h, describeWorld(s));
                return static_cast<std::uint32_t>(h ^ (h >> 32)) | 1u;
            }
        }  // namespace

        Reference computeReference(const Scenario &scenario, const ReferenceSettings &settings, double motionResolution)
        {
            const auto t0 = std::chrono::steady_clock::now();
            // Shortcuts are checked at the resolution of the final ground-truth check, so they survive it.
            const KnownMap map(scenario, std::min(motionResolution, kVerifyResolution));
            Reference ref;
            ref.method = "none";
            std::optional<std::vector<Pose2>> found = latticePath(map, scenario, settings.lattice);
            if (found)
                ref.method = "lattice";
            else if ((found = rrtstarPath(map, settings.fallbackTime)))
                ref.method = "rrtstar";
            if (found)
            {
                ref.feasible = true;
                ref.path = settings.shortcut ? shorten(map, *found, worldSeed(scenario)) : *found;
                if (pathLength(ref.path) < pathLength(*found))
                    ref.method += "+shortcut";
            }
            ref.length = ref.feasible ? pathLength(ref.path) : 0.0;
            ref.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            return ref;
        }

        ReferenceCache::ReferenceCache(std::string directory) : directory_(std::move(directory)) {}

        std::string ReferenceCache::key(const Scenario &scenario, const ReferenceSettings &settings,
                                        double motionResolution)
        {
            std::ostringstream text;
            text << std::setprecision(17) << kVersion << ' ' << settings.lattice.resolution << ' '
                 << settings.lattice.headings << ' ' << settings.lattice.motionResolution << ' '
                 << settings.lattice.rotationCost << ' ' << settings.fallbackTime << ' ' << settings.shortcut << ' '
                 << std::min(motionResolution, kVerifyResolution) << '\n'
                 << describeWorld(scenario);
            std::uint64_t h = 1469598103934665603ULL;
            hashInto(h, text.str());
            std::ostringstream hex;
            hex << std::hex << std::setw(16) << std::setfill('0') << h;
            return hex.str();
        }

        std::optional<Reference> ReferenceCache::load(const std::string &key) const
        {
            std::ifstream in(fs::path(directory_) / (key + ".ref"));
            Reference ref;
            std::string word;
            std::size_t n = 0;
            if (!(in >> word >> ref.feasible >> word >> ref.length >> word >> ref.method >> word >> ref.seconds >>
                  word >> n))
                return std::nullopt;
            ref.path.resize(n);
            for (Pose2 &p : ref.path)
                if (!(in >> p.x >> p.y >> p.yaw))
                    return std::nullopt;
            return ref;
        }

        void ReferenceCache::store(const std::string &key, const Reference &ref) const
        {
            fs::create_directories(directory_);
            const fs::path file = fs::path(directory_) / (key + ".ref");
            const fs::path tmp = file.string() + ".tmp";
            {
                std::ofstream out(tmp);
                out << std::setprecision(17) << "feasible " << ref.feasible << "\nlength " << ref.length << "\nmethod "
                    << ref.method << "\nseconds " << ref.seconds << "\nposes " << ref.path.size() << '\n';
                for (const Pose2 &p : ref.path)
                    out << p.x << ' ' << p.y << ' ' << p.yaw << '\n';
                if (!out)
                    throw std::runtime_error("cannot write " + tmp.string());
            }
            fs::rename(tmp, file);  // atomic: a concurrent reader never sees half a file
        }
    }  // namespace bench
}  // namespace ompl_frtree
