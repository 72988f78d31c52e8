// libFuzzer target: the scenario reader (loadScenario), and what every loaded scenario must then allow: a valid
// world, a summary, a lidar scan from the start pose and a save/load round trip.
#include <cmath>
#include <exception>

#include "FuzzSupport.h"
#include "ompl_frtree/world/Lidar.h"
#include "ompl_frtree/world/Scenario.h"

using namespace ompl_frtree;
namespace fs = std::filesystem;

namespace
{
    // Problems of the file as a whole, which have no field.
    bool isFileLevel(const ScenarioError &e)
    {
        const std::string what = e.what();
        return e.line() == 0 || what.find(": YAML syntax error: ") != std::string::npos;
    }

    void checkError(const ScenarioError &e)
    {
        const std::string what = e.what();
        if (e.file().empty() || !fuzz::startsWith(what, e.file() + ":"))
            fuzz::finding("the error does not start with the file", what);
        if (e.field().empty() && !isFileLevel(e))
            fuzz::finding("the error names no field", what);
    }

    void checkLoaded(const Scenario &s, const std::string &file)
    {
        s.world.validate();
        describeScenario(s);
        const Scan scan = Lidar(s.world, s.sensor).scan(s.start);
        if (scan.ranges.size() != static_cast<std::size_t>(s.sensor.beams))
            fuzz::finding("the scan has the wrong number of beams", std::to_string(scan.ranges.size()));
        for (double r : scan.ranges)
            if (std::isnan(r) || r < 0.0)
                fuzz::finding("a beam range is NaN or negative", std::to_string(r));
        const std::string copy = file + ".saved.yaml";
        saveScenario(s, copy);
        const Scenario again = loadScenario(copy);
        if (again.world.obstacles().size() != s.world.obstacles().size() || again.start.x != s.start.x ||
            again.goal != s.goal || again.sensor.beams != s.sensor.beams)
            fuzz::finding("the saved scenario loads differently", copy);
    }
}  // namespace

// The shipped map is copied next to the input so the `map: maps/office.yaml` of the seeds resolves.
extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    const fs::path maps = fuzz::workDir() / "maps";
    fs::create_directories(maps);
    for (const char *name : {"office.yaml", "office.pgm"})
        fs::copy_file(fs::path(FRTREE_SOURCE_DIR) / "scenarios" / "maps" / name, maps / name,
                      fs::copy_options::overwrite_existing);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string file = fuzz::writeFile(fuzz::workDir() / "input.yaml", data, size);
    Scenario scenario;
    try
    {
        scenario = loadScenario(file);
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
    try
    {
        checkLoaded(scenario, file);
    }
    catch (const std::exception &e)
    {
        fuzz::finding("a loaded scenario is not usable", e.what());
    }
    return 0;
}
