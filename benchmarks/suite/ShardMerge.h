#ifndef OMPL_FRTREE_BENCHMARKS_SUITE_SHARD_MERGE_
#define OMPL_FRTREE_BENCHMARKS_SUITE_SHARD_MERGE_

#include <stdexcept>
#include <string>
#include <vector>

#include "ShardManifest.h"

namespace ompl_frtree
{
    namespace bench
    {
        /** \brief The shards given to --merge do not make one benchmark; problems() has one line per problem. */
        class MergeError : public std::runtime_error
        {
        public:
            /** \brief An error with \e problems (what() joins them with newlines). */
            explicit MergeError(std::vector<std::string> problems);

            /** \brief Each problem, e.g. "world quick_seed02 is in more than one shard: a (shard 1/3), b (shard
                1/3)". */
            const std::vector<std::string> &problems() const { return problems_; }

        private:
            std::vector<std::string> problems_;
        };

        /** \brief What --merge combines: every world's log, in benchmark order. */
        struct MergePlan
        {
            ShardManifest manifest;         ///< the merged benchmark: shard 0/1, every world here
            std::vector<std::string> logs;  ///< logs[i]: the log of manifest.worlds[i]
            std::vector<std::string> dirs;  ///< the shard directories, as given
        };

        /** \brief Reads the manifest of each output directory in \e dirs and checks that they are shards of one
            benchmark (same worlds, same output) that hold every world exactly once, with its log. Throws MergeError
            listing every unreadable manifest, foreign shard, world held twice and world missing (with the shard
            that should hold it, or the log that is absent). */
        MergePlan planMerge(const std::vector<std::string> &dirs);

        /** \brief Copies the plan's logs into \e outDir/logs and the shards' cached references into
            \e outDir/references (the shard directories may lie inside \e outDir, or be it); writes the merged
            manifest. Returns the copied logs, in the plan's order. Throws std::runtime_error (filesystem errors). */
        std::vector<std::string> gatherShards(const MergePlan &plan, const std::string &outDir);
    }  // namespace bench
}  // namespace ompl_frtree

#endif
