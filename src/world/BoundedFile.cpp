#include "BoundedFile.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    std::string readBoundedFile(const std::string &path)
    {
        // A device or a pipe could block or never end: only regular files of bounded size are read.
        std::error_code error;
        const auto status = std::filesystem::status(path, error);
        if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
            throw ScenarioError(path, 0, "", "not a regular file");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw ScenarioError(path, 0, "", std::string("cannot open file: ") + std::strerror(errno));
        const auto bytes = std::filesystem::file_size(path, error);
        if (!error && bytes > ScenarioLimits::maxFileBytes)
            throw ScenarioError(path, 0, "",
                                "file too large (" + std::to_string(bytes) + " bytes, at most " +
                                    std::to_string(ScenarioLimits::maxFileBytes) + ")");
        std::stringstream text;
        text << in.rdbuf();
        if (in.bad())
            throw ScenarioError(path, 0, "", "cannot read file");
        return text.str();
    }
}  // namespace ompl_frtree
