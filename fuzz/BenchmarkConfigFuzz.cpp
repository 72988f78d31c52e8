// libFuzzer target: the benchmark configuration reader (frtree_benchmark's INI file, loadSuite). Every input
// either loads or gets a ConfigError whose message starts with the file at fault (the input or a file it
// names).
#include <exception>

#include "FuzzSupport.h"
#include "suite/SuiteConfig.h"

using namespace ompl_frtree;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string file = fuzz::writeFile(fuzz::workDir() / "input.cfg", data, size);
    try
    {
        const bench::Suite suite = bench::loadSuite(file);
        if (suite.configs.empty())
            fuzz::finding("a suite without configurations loaded", file);
        for (const bench::SuiteConfig &c : suite.configs)
            if (c.planners.empty() || c.problem.scenarioFiles.empty() == c.problem.generator.empty())
                fuzz::finding("an incomplete configuration loaded", c.file);
    }
    catch (const bench::ConfigError &e)
    {
        if (e.file().empty() || !fuzz::startsWith(e.what(), e.file() + ":"))
            fuzz::finding("the error does not start with the file", e.what());
    }
    catch (const std::exception &e)
    {
        fuzz::finding("an exception other than ConfigError", e.what());
    }
    return 0;
}
