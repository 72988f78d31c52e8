// libFuzzer target: the Gazebo world reader (readSdfWorld), with the shipped model directory on its model path so
// that model://pillar resolves; every world it reads must then make a valid World.
#include <exception>

#include "FuzzSupport.h"
#include "ompl_frtree/world/Scenario.h"
#include "ompl_frtree/world/SdfWorldReader.h"

using namespace ompl_frtree;

namespace
{
    // Problems of a file as a whole (unreadable, not XML, no <world> or <model>), which have no element.
    bool isFileLevel(const ScenarioError &e)
    {
        const std::string what = e.what();
        return e.line() == 0 || what.find(": XML syntax error: ") != std::string::npos ||
               what.find(": expected a <") != std::string::npos;
    }

    void checkError(const ScenarioError &e)
    {
        const std::string what = e.what();
        if (e.file().empty() || !fuzz::startsWith(what, e.file() + ":"))
            fuzz::finding("the error does not start with the file", what);
        if (e.field().empty() && !isFileLevel(e))
            fuzz::finding("the error names no element", what);
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string file = fuzz::writeFile(fuzz::workDir() / "input.world", data, size);
    SdfReadOptions options;
    options.modelPath = {FRTREE_SOURCE_DIR "/scenarios/worlds/models"};
    SdfWorld sdf;
    try
    {
        sdf = readSdfWorld(file, options);
    }
    catch (const ScenarioError &e)
    {
        checkError(e);
        return 0;
    }
    catch (const std::exception &e)
    {
        fuzz::finding("an exception other than ScenarioError", e.what());
    }
    World world;
    for (const Obstacle &o : sdf.obstacles)
        world.addObstacle(o);
    try
    {
        world.validate();
    }
    catch (const std::exception &e)
    {
        fuzz::finding("the world read is not valid", e.what());
    }
    return 0;
}
