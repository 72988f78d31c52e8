#ifndef OMPL_FRTREE_BENCHMARKS_SUITE_SHARD_MANIFEST_
#define OMPL_FRTREE_BENCHMARKS_SUITE_SHARD_MANIFEST_

#include <cstddef>
#include <string>
#include <vector>

namespace ompl_frtree
{
    namespace bench
    {
        /** \brief The K-th (0-based, as Slurm's array task ids) of N shares of a benchmark's worlds. */
        struct ShardSpec
        {
            unsigned int index{0};  ///< K
            unsigned int count{1};  ///< N

            /** \brief "K/N". */
            std::string str() const;
        };

        /** \brief Parses "K/N" (0 <= K < N). Throws std::invalid_argument with a message naming the option. */
        ShardSpec parseShard(const std::string &text);

        /** \brief The indices of the worlds (of \e worlds, in benchmark order) that \e shard runs: every N-th from
            K, so each shard gets a part of every suite (the full suite lists the easy forests first) and the world
            list itself never depends on N. */
        std::vector<std::size_t> shardIndices(std::size_t worlds, const ShardSpec &shard);

        /** \brief One world of a benchmark, as a manifest lists it. */
        struct ManifestWorld
        {
            std::string name;  ///< the world's (and its log's) name
            std::string key;   ///< its reference cache key: a hash of the world, robot, start, goal and settings
            bool here{false};  ///< run by this output directory (its log is logs/<name>.log)
        };

        /** \brief What an frtree_benchmark output directory holds: written as manifest.json by every run (a run
            without --shard is shard 0/1), read back by --merge to check that the shards belong together and hold
            every world exactly once. */
        struct ShardManifest
        {
            ShardSpec shard;
            std::string output;                 ///< database and summary stem
            std::vector<std::string> configs;   ///< the --config files, absolute
            std::vector<ManifestWorld> worlds;  ///< every world of the benchmark, in benchmark order

            /** \brief The manifest's file in output directory \e dir. */
            static std::string file(const std::string &dir);

            /** \brief Writes the manifest to \e path (throws std::runtime_error if it cannot). */
            void save(const std::string &path) const;

            /** \brief Reads \e path. Throws std::runtime_error naming the file if it is absent or malformed. */
            static ShardManifest load(const std::string &path);
        };
    }  // namespace bench
}  // namespace ompl_frtree

#endif
