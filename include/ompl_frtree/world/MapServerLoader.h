#ifndef OMPL_FRTREE_WORLD_MAP_SERVER_LOADER_
#define OMPL_FRTREE_WORLD_MAP_SERVER_LOADER_

#include <cstdint>
#include <string>
#include <vector>

#include "ompl_frtree/world/World.h"

namespace ompl_frtree
{
    /** \brief How map_server turns pixel values into occupancy. */
    enum class MapMode
    {
        Trinary,  ///< p = (255 - v) / 255 (v / 255 if negate); occupied iff p > occupied_thresh
        Scale,    ///< as trinary for what is occupied (scale only changes the cost of unknown cells)
        Raw       ///< v is the occupancy in percent (0..100; other values unknown); occupied iff v / 100 > thresh
    };

    /** \brief The fields of a ROS map_server / Nav2 map YAML. */
    struct MapServerMetadata
    {
        std::string image;                 ///< image path, relative to the YAML's directory unless absolute
        double resolution{0.05};           ///< m per cell
        Eigen::Vector2d origin{0.0, 0.0};  ///< world position of the lower-left pixel's lower-left corner
        bool negate{false};                ///< negate: swap black and white before thresholding
        double occupiedThresh{0.65};       ///< occupied_thresh: cells with occupancy above it are occupied
        double freeThresh{0.196};          ///< free_thresh: cells below it are free (the rest is unknown)
        MapMode mode{MapMode::Trinary};    ///< mode: how pixel values map to occupancy
    };

    /** \brief A grey image: rows from the top, values 0..maxValue. */
    struct GrayImage
    {
        int width{0};                       ///< columns
        int height{0};                      ///< rows
        int maxValue{255};                  ///< the PGM's maximum grey value (white)
        std::vector<std::uint16_t> pixels;  ///< row-major, top row first

        /** \brief The value at (row from the top, column). */
        std::uint16_t at(int row, int col) const
        {
            return pixels[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) + col];
        }
    };

    /** \brief Reads a binary (P5, 8 or 16 bit) or ASCII (P2) PGM image with comments. Throws std::runtime_error
        saying what is wrong (cannot open, not a PGM, bad header, truncated data, too large). */
    GrayImage readPgm(const std::string &path);

    /** \brief The occupancy grid map_server makes of \e image with \e metadata: only occupied cells are marked
        (free and unknown cells are not obstacles); grid row 0 is the image's bottom row. */
    OccupancyGrid occupancyFromImage(const GrayImage &image, const MapServerMetadata &metadata);

    /** \brief Loads a map_server YAML (image, resolution, origin [x, y, yaw] required with yaw 0; negate,
        occupied_thresh, free_thresh, mode optional; other keys ignored, as map_server does) and its PGM image.
        Throws ScenarioError naming the YAML file, the line and the field (for the image: the `image` field, with
        the reason the image could not be read). */
    OccupancyGrid loadMapServerMap(const std::string &yamlPath);
}  // namespace ompl_frtree

#endif
