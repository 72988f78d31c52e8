#include "ShardMerge.h"

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace ompl_frtree
{
    namespace bench
    {
        namespace
        {
            std::string join(const std::vector<std::string> &lines, const std::string &separator)
            {
                std::string text;
                for (std::size_t i = 0; i < lines.size(); ++i)
                    text += (i > 0 ? separator : "") + lines[i];
                return text;
            }

            /** \brief The experiment name in an OMPL benchmark log (its "Experiment NAME" line), or "" if none. */
            std::string loggedExperiment(const fs::path &log)
            {
                std::ifstream in(log);
                const std::string tag = "Experiment ";
                std::string line;
                for (int i = 0; i < 5 && std::getline(in, line); ++i)
                    if (line.compare(0, tag.size(), tag) == 0)
                        return line.substr(tag.size());
                return "";
            }

            bool sameBenchmark(const ShardManifest &a, const ShardManifest &b)
            {
                if (a.output != b.output || a.worlds.size() != b.worlds.size())
                    return false;
                for (std::size_t i = 0; i < a.worlds.size(); ++i)
                    if (a.worlds[i].name != b.worlds[i].name || a.worlds[i].key != b.worlds[i].key)
                        return false;
                return true;
            }

            /** \brief The log of world \e i, or a problem (no log, or the log of another experiment). */
            std::string findLog(const std::string &dir, const std::string &world, std::vector<std::string> &problems)
            {
                const fs::path log = fs::path(dir) / "logs" / (world + ".log");
                if (!fs::exists(log))
                    problems.push_back("world " + world + " is missing: no log " + log.string() +
                                       " (its benchmark failed or has not finished)");
                else if (loggedExperiment(log) != world)
                    problems.push_back(log.string() + " is not a complete benchmark log of " + world);
                return log.string();
            }

            /** \brief The manifest of each of \e dirs. Throws MergeError naming every unreadable manifest and every
                shard of another benchmark than the first. */
            std::vector<ShardManifest> loadManifests(const std::vector<std::string> &dirs)
            {
                if (dirs.empty())
                    throw MergeError({"no shard directory given"});
                std::vector<std::string> problems;
                std::vector<ShardManifest> manifests;
                std::string first;  // the directory of manifests.front()
                for (const std::string &dir : dirs)
                {
                    try
                    {
                        manifests.push_back(ShardManifest::load(ShardManifest::file(dir)));
                        if (first.empty())
                            first = dir;
                        else if (!sameBenchmark(manifests.front(), manifests.back()))
                            problems.push_back(dir + " is a shard of another benchmark than " + first +
                                               " (its output or its worlds differ)");
                    }
                    catch (const std::runtime_error &e)
                    {
                        problems.push_back(e.what());
                    }
                }
                if (!problems.empty())
                    throw MergeError(problems);
                return manifests;
            }
        }  // namespace

        MergeError::MergeError(std::vector<std::string> problems)
            : std::runtime_error(join(problems, "\n")), problems_(std::move(problems))
        {
        }

        MergePlan planMerge(const std::vector<std::string> &dirs)
        {
            const std::vector<ShardManifest> manifests = loadManifests(dirs);
            MergePlan plan;
            plan.dirs = dirs;
            plan.manifest = manifests.front();
            plan.manifest.shard = ShardSpec{};
            std::vector<std::string> problems;
            for (std::size_t i = 0; i < plan.manifest.worlds.size(); ++i)
            {
                ManifestWorld &world = plan.manifest.worlds[i];
                std::vector<std::size_t> holders;
                for (std::size_t d = 0; d < dirs.size(); ++d)
                    if (manifests[d].worlds[i].here)
                        holders.push_back(d);
                if (holders.empty())
                {
                    const unsigned int n = manifests.front().shard.count;
                    problems.push_back("world " + world.name +
                                       " is missing: no directory given holds it (it is in shard " +
                                       ShardSpec{static_cast<unsigned int>(i % n), n}.str() + ")");
                    continue;
                }
                if (holders.size() > 1)
                {
                    std::vector<std::string> where;
                    for (std::size_t d : holders)
                        where.push_back(dirs[d] + " (shard " + manifests[d].shard.str() + ")");
                    problems.push_back("world " + world.name + " is in more than one shard: " + join(where, ", "));
                }
                world.here = true;
                plan.logs.push_back(findLog(dirs[holders.front()], world.name, problems));
            }
            if (!problems.empty())
                throw MergeError(problems);
            return plan;
        }

        std::vector<std::string> gatherShards(const MergePlan &plan, const std::string &outDir)
        {
            const fs::path logDir = fs::path(outDir) / "logs";
            const fs::path refDir = fs::path(outDir) / "references";
            fs::create_directories(logDir);
            fs::create_directories(refDir);
            std::vector<std::string> logs;
            for (const std::string &log : plan.logs)
            {
                const fs::path to = logDir / fs::path(log).filename();
                if (!fs::exists(to) || !fs::equivalent(log, to))
                    fs::copy_file(log, to, fs::copy_options::overwrite_existing);
                logs.push_back(to.string());
            }
            // The references make a later run of the same worlds in outDir skip computing them.
            for (const std::string &dir : plan.dirs)
                if (fs::is_directory(fs::path(dir) / "references"))
                    for (const fs::directory_entry &ref : fs::directory_iterator(fs::path(dir) / "references"))
                        if (ref.path().extension() == ".ref")
                            fs::copy_file(ref.path(), refDir / ref.path().filename(), fs::copy_options::skip_existing);
            plan.manifest.save(ShardManifest::file(outDir));
            return logs;
        }
    }  // namespace bench
}  // namespace ompl_frtree
