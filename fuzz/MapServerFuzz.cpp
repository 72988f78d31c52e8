// libFuzzer target: the map_server loader (loadMapServerMap). An input is the map YAML, a NUL byte, then the
// image's bytes: the YAML is written to map.yaml and the rest to map.pgm beside it. A loaded grid must be valid
// and usable by the lidar.
#include <algorithm>
#include <cmath>
#include <exception>

#include "FuzzSupport.h"
#include "ompl_frtree/world/Lidar.h"
#include "ompl_frtree/world/MapServerLoader.h"
#include "ompl_frtree/world/Scenario.h"

using namespace ompl_frtree;

namespace
{
    void checkError(const ScenarioError &e, const std::string &yaml)
    {
        const std::string what = e.what();
        if (e.file() != yaml || !fuzz::startsWith(what, yaml + ":"))
            fuzz::finding("the error does not start with the map file", what);
        if (e.field().empty() && e.line() != 0 && what.find(": YAML syntax error: ") == std::string::npos)
            fuzz::finding("the error names no field", what);
    }

    // A few rays from the grid's centre across the whole grid.
    void checkLoaded(const OccupancyGrid &grid)
    {
        if (grid.occupied.size() != static_cast<std::size_t>(grid.width) * static_cast<std::size_t>(grid.height))
            fuzz::finding("the grid's cells do not match its size", std::to_string(grid.occupied.size()));
        const Eigen::Vector2d size(grid.width * grid.resolution, grid.height * grid.resolution);
        World world(Box2(grid.origin, grid.origin + size));
        world.setGrid(grid);
        world.validate();
        LidarParams params;
        params.range = std::max(size.x(), size.y());
        params.beams = 16;
        const Scan scan = Lidar(world, params).scan(Pose2(grid.origin + 0.5 * size, 0.0));
        for (double r : scan.ranges)
            if (std::isnan(r) || r < 0.0)
                fuzz::finding("a beam range is NaN or negative", std::to_string(r));
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::uint8_t *end = data + size, *split = std::find(data, end, std::uint8_t{0});
    const std::string yaml = fuzz::writeFile(fuzz::workDir() / "map.yaml", data, split - data);
    const std::uint8_t *image = split == end ? end : split + 1;
    fuzz::writeFile(fuzz::workDir() / "map.pgm", image, end - image);
    OccupancyGrid grid;
    try
    {
        grid = loadMapServerMap(yaml);
    }
    catch (const ScenarioError &e)
    {
        checkError(e, yaml);
        return 0;
    }
    catch (const std::exception &e)
    {
        fuzz::finding("an exception other than ScenarioError", e.what());
    }
    try
    {
        checkLoaded(grid);
    }
    catch (const std::exception &e)
    {
        fuzz::finding("a loaded map is not usable", e.what());
    }
    return 0;
}
