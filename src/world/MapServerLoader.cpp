#include "ompl_frtree/world/MapServerLoader.h"

#include <cerrno>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "YamlReader.h"
#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    namespace
    {
        // Larger images are refused rather than allocated (Nav2's warehouse map is 1.7 million cells).
        constexpr long kMaxPixels = ScenarioLimits::maxMapCells;
        // No header number or pixel value is longer (the longest is 100000000); a longer token is not a PGM.
        constexpr std::size_t kMaxTokenLength = 16;
        constexpr double kGreyMax = 255.0;
        constexpr double kRawMax = 100.0;

        /** Reads the whitespace-separated tokens of a PGM, skipping '#' comments. */
        class PgmTokens
        {
        public:
            explicit PgmTokens(std::istream &in) : in_(in) {}

            std::string next()
            {
                int c = in_.get();
                while (c != EOF && (std::isspace(c) || c == '#'))
                {
                    if (c == '#')
                        while (c != EOF && c != '\n')
                            c = in_.get();
                    c = in_.get();
                }
                std::string token;
                while (c != EOF && !std::isspace(c) && c != '#')
                {
                    if (token.size() == kMaxTokenLength)
                        throw std::runtime_error("a PGM header or data token longer than " +
                                                 std::to_string(kMaxTokenLength) + " characters");
                    token.push_back(static_cast<char>(c));
                    c = in_.get();
                }
                if (c == '#')
                    in_.unget();
                return token;
            }

            long number(const char *what, long low, long high)
            {
                const std::string token = next();
                char *end = nullptr;
                const long value = std::strtol(token.c_str(), &end, 10);
                if (token.empty() || *end != '\0')
                    throw std::runtime_error(std::string("bad ") + what + " '" + token + "' in the PGM header or data");
                if (value < low || value > high)
                    throw std::runtime_error(std::string(what) + " " + token + " out of range [" + std::to_string(low) +
                                             ", " + std::to_string(high) + "]");
                return value;
            }

        private:
            std::istream &in_;
        };

        void readBinaryPixels(std::istream &in, GrayImage &image)
        {
            const int bytes = image.maxValue < 256 ? 1 : 2;
            std::vector<unsigned char> raw(image.pixels.size() * bytes);
            in.read(reinterpret_cast<char *>(raw.data()), static_cast<std::streamsize>(raw.size()));
            if (static_cast<std::size_t>(in.gcount()) != raw.size())
                throw std::runtime_error("truncated pixel data (" + std::to_string(in.gcount()) + " of " +
                                         std::to_string(raw.size()) + " bytes)");
            for (std::size_t i = 0; i < image.pixels.size(); ++i)
            {
                const std::uint16_t v =
                    bytes == 1 ? raw[i] : static_cast<std::uint16_t>(raw[2 * i] << 8 | raw[2 * i + 1]);
                if (v > image.maxValue)
                    throw std::runtime_error("pixel value " + std::to_string(v) + " above the maximum " +
                                             std::to_string(image.maxValue));
                image.pixels[i] = v;
            }
        }

        // The pixels must be in the file before they are allocated: P5 holds 1 or 2 bytes per pixel, P2 at least
        // a digit and a separator.
        void requireData(std::istream &in, const std::string &path, const std::string &magic, const GrayImage &image)
        {
            std::error_code error;
            const auto bytes = std::filesystem::file_size(path, error);
            const auto at = in.tellg();
            if (error || at < 0)
                return;  // the read itself reports what is missing
            const std::uintmax_t left = bytes - static_cast<std::uintmax_t>(at);
            const std::uintmax_t pixels = static_cast<std::uintmax_t>(image.width) * image.height;
            const std::uintmax_t needed = magic == "P5" ? pixels * (image.maxValue < 256 ? 1 : 2) : 2 * pixels - 1;
            if (left < needed)
                throw std::runtime_error("truncated pixel data (" + std::to_string(left) + " of " +
                                         std::to_string(needed) + (magic == "P5" ? "" : " or more") + " bytes)");
        }

        MapMode parseMode(const YamlReader &r, const YAML::Node &node)
        {
            const std::string mode = r.text(node, "mode");
            if (mode == "trinary")
                return MapMode::Trinary;
            if (mode == "scale")
                return MapMode::Scale;
            if (mode == "raw")
                return MapMode::Raw;
            r.fail(node, "mode", "expected trinary, scale or raw, got '" + mode + "'");
        }

        double threshold(const YamlReader &r, const YAML::Node &map, const char *key, double fallback)
        {
            if (!map[key])
                return fallback;
            const double value = r.number(map[key], key);
            if (value < 0.0 || value > 1.0)
                r.fail(map[key], key, "must be in [0, 1]");
            return value;
        }

        MapServerMetadata readMetadata(const YamlReader &r)
        {
            const YAML::Node &root = r.root();
            r.expectMap(root, "", {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"},
                        false);
            MapServerMetadata m;
            m.image = r.text(r.required(root, "", "image"), "image");
            const YAML::Node resolution = r.required(root, "", "resolution");
            m.resolution = r.positive(resolution, "resolution");
            // Finer cells would vanish beside the origin's coordinates (1e-300 m at x = 4 gives a map of no extent).
            if (m.resolution < ScenarioLimits::minMapResolution)
                r.fail(resolution, "resolution",
                       "must be at least 0.001 m per cell, got '" + resolution.Scalar() + "'");
            const YAML::Node origin = r.required(root, "", "origin");
            const auto o = r.numbers(origin, "origin", 3, "[x, y, yaw]");
            if (o[2] != 0.0)
                r.fail(origin, "origin", "a rotated map (yaw != 0) is not supported");
            m.origin = {o[0], o[1]};
            if (root["negate"])
                m.negate = r.boolean(root["negate"], "negate");
            m.occupiedThresh = threshold(r, root, "occupied_thresh", m.occupiedThresh);
            m.freeThresh = threshold(r, root, "free_thresh", m.freeThresh);
            if (m.freeThresh > m.occupiedThresh)
                r.fail(root["free_thresh"], "free_thresh", "must not exceed occupied_thresh");
            if (root["mode"])
                m.mode = parseMode(r, root["mode"]);
            return m;
        }
    }  // namespace

    GrayImage readPgm(const std::string &path)
    {
        std::error_code error;
        const auto status = std::filesystem::status(path, error);
        if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
            throw std::runtime_error("not a regular file");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw std::runtime_error(std::string("cannot open: ") + std::strerror(errno));
        PgmTokens tokens(in);
        const std::string magic = tokens.next();
        if (magic != "P5" && magic != "P2")
            throw std::runtime_error("not a PGM image (only binary P5 and ASCII P2 are supported)");
        GrayImage image;
        image.width = static_cast<int>(tokens.number("width", 1, kMaxPixels));
        image.height = static_cast<int>(tokens.number("height", 1, kMaxPixels));
        if (static_cast<long>(image.width) * image.height > kMaxPixels)
            throw std::runtime_error("image too large (more than " + std::to_string(kMaxPixels) + " pixels)");
        image.maxValue = static_cast<int>(tokens.number("maximum value", 1, 65535));
        requireData(in, path, magic, image);
        image.pixels.resize(static_cast<std::size_t>(image.width) * image.height);
        if (magic == "P5")
            readBinaryPixels(in, image);  // the single whitespace after the maximum was consumed by the tokenizer
        else
            for (auto &p : image.pixels)
                p = static_cast<std::uint16_t>(tokens.number("pixel value", 0, image.maxValue));
        return image;
    }

    OccupancyGrid occupancyFromImage(const GrayImage &image, const MapServerMetadata &m)
    {
        OccupancyGrid grid;
        grid.resolution = m.resolution;
        grid.origin = m.origin;
        grid.width = image.width;
        grid.height = image.height;
        grid.occupied.assign(static_cast<std::size_t>(image.width) * image.height, false);
        for (int row = 0; row < image.height; ++row)
            for (int col = 0; col < image.width; ++col)
            {
                const double v = image.at(image.height - 1 - row, col);
                bool occupied = false;
                if (m.mode == MapMode::Raw)
                    occupied = v <= kRawMax && v / kRawMax > m.occupiedThresh;
                else
                {
                    const double grey = v * kGreyMax / image.maxValue;  // map_server works on 8-bit values
                    const double p = m.negate ? grey / kGreyMax : (kGreyMax - grey) / kGreyMax;
                    occupied = p > m.occupiedThresh;
                }
                grid.occupied[static_cast<std::size_t>(row) * image.width + col] = occupied;
            }
        return grid;
    }

    OccupancyGrid loadMapServerMap(const std::string &yamlPath)
    {
        const YamlReader reader(yamlPath);
        const MapServerMetadata metadata = readMetadata(reader);
        std::filesystem::path image(metadata.image);
        if (image.is_relative())
            image = std::filesystem::path(yamlPath).parent_path() / image;
        try
        {
            return occupancyFromImage(readPgm(image.string()), metadata);
        }
        catch (const std::runtime_error &e)
        {
            reader.fail(reader.root()["image"], "image", "cannot read image '" + image.string() + "': " + e.what());
        }
    }
}  // namespace ompl_frtree
