#include "ShardManifest.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace ompl_frtree
{
    namespace bench
    {
        std::string ShardSpec::str() const
        {
            return std::to_string(index) + "/" + std::to_string(count);
        }

        ShardSpec parseShard(const std::string &text)
        {
            // At most 9 digits each, so the numbers fit an unsigned int.
            static const std::regex pattern("([0-9]{1,9})/([0-9]{1,9})");
            std::smatch m;
            if (std::regex_match(text, m, pattern))
            {
                const ShardSpec s{static_cast<unsigned int>(std::stoul(m[1])),
                                  static_cast<unsigned int>(std::stoul(m[2]))};
                if (s.index < s.count)
                    return s;
            }
            throw std::invalid_argument(
                "--shard: expected K/N with 0 <= K < N (e.g. 0/3 for the first of three), got '" + text + "'");
        }

        std::vector<std::size_t> shardIndices(std::size_t worlds, const ShardSpec &shard)
        {
            std::vector<std::size_t> indices;
            for (std::size_t i = shard.index; i < worlds; i += shard.count)
                indices.push_back(i);
            return indices;
        }

        std::string ShardManifest::file(const std::string &dir)
        {
            return (fs::path(dir) / "manifest.json").string();
        }

        void ShardManifest::save(const std::string &path) const
        {
            nlohmann::json j;
            j["format"] = "frtree_benchmark manifest 1";
            j["shard"] = shard.index;
            j["shards"] = shard.count;
            j["output"] = output;
            j["configs"] = configs;
            j["worlds"] = nlohmann::json::array();
            for (const ManifestWorld &w : worlds)
                j["worlds"].push_back({{"name", w.name}, {"key", w.key}, {"here", w.here}});
            // Written aside and renamed, so that a reader never sees half a manifest.
            const std::string tmp = path + ".tmp";
            {
                std::ofstream out(tmp);
                out << j.dump(1) << '\n';
                if (!out)
                    throw std::runtime_error("cannot write " + tmp);
            }
            fs::rename(tmp, path);
        }

        ShardManifest ShardManifest::load(const std::string &path)
        {
            std::ifstream in(path);
            if (!in)
                throw std::runtime_error(path + ": cannot read it (not an frtree_benchmark output directory?)");
            try
            {
                const nlohmann::json j = nlohmann::json::parse(in);
                if (j.at("format") != "frtree_benchmark manifest 1")
                    throw std::runtime_error("unknown format " + j.at("format").dump());
                ShardManifest m;
                m.shard = {j.at("shard").get<unsigned int>(), j.at("shards").get<unsigned int>()};
                m.output = j.at("output").get<std::string>();
                m.configs = j.at("configs").get<std::vector<std::string>>();
                for (const nlohmann::json &w : j.at("worlds"))
                    m.worlds.push_back(
                        {w.at("name").get<std::string>(), w.at("key").get<std::string>(), w.at("here").get<bool>()});
                return m;
            }
            catch (const std::exception &e)  // nlohmann::json's parse, key and type errors
            {
                throw std::runtime_error(path + ": not a valid manifest: " + e.what());
            }
        }
    }  // namespace bench
}  // namespace ompl_frtree
