#include "IniFile.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace ompl_frtree
{
    namespace bench
    {
        namespace
        {
            // A configuration is a few dozen lines; a megabyte is surely not one.
            constexpr std::uintmax_t kMaxFileBytes = 1u << 20;

            std::string trim(const std::string &s)
            {
                const auto b = s.find_first_not_of(" \t\r");
                if (b == std::string::npos)
                    return "";
                return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
            }

            std::string lower(std::string s)
            {
                std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
                return s;
            }

            /** \brief \e line without a comment: '#' or ';' at the start or after whitespace. */
            std::string stripComment(const std::string &line)
            {
                for (std::size_t i = 0; i < line.size(); ++i)
                    if ((line[i] == '#' || line[i] == ';') &&
                        (i == 0 || std::isspace(static_cast<unsigned char>(line[i - 1]))))
                        return line.substr(0, i);
                return line;
            }
        }  // namespace

        ConfigError::ConfigError(const std::string &file, int line, const std::string &key, const std::string &message)
            : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : "") + ": " +
                                 (key.empty() ? "" : key + ": ") + message),
              file_(file),
              line_(line),
              key_(key)
        {
        }

        const IniEntry *IniSection::find(const std::string &key) const
        {
            for (const IniEntry &e : entries)
                if (e.key == key)
                    return &e;
            return nullptr;
        }

        const IniSection *IniFile::section(const std::string &name) const
        {
            for (const IniSection &s : sections_)
                if (s.name == name)
                    return &s;
            return nullptr;
        }

        IniFile IniFile::load(const std::string &path)
        {
            // A device or a pipe could block or never end: only regular files of bounded size are read.
            std::error_code error;
            const auto status = fs::status(path, error);
            if (fs::exists(status) && !fs::is_regular_file(status))
                throw ConfigError(path, 0, "", "not a regular file");
            std::ifstream in(path);
            if (!in)
                throw ConfigError(path, 0, "", "cannot read the file");
            if (const auto bytes = fs::file_size(path, error); !error && bytes > kMaxFileBytes)
                throw ConfigError(path, 0, "",
                                  "file too large (" + std::to_string(bytes) + " bytes, at most " +
                                      std::to_string(kMaxFileBytes) + ")");
            std::stringstream text;
            text << in.rdbuf();
            return parse(text.str(), path);
        }

        IniFile IniFile::parse(const std::string &text, const std::string &file)
        {
            IniFile ini;
            ini.file_ = file;
            std::istringstream in(text);
            std::string raw;
            IniSection *current = nullptr;
            for (int number = 1; std::getline(in, raw); ++number)
            {
                // A NUL would cut file names and messages short where they become C strings.
                if (raw.find('\0') != std::string::npos)
                    throw ConfigError(file, number, "", "contains a NUL byte (not a text file)");
                const std::string line = trim(stripComment(raw));
                if (line.empty())
                    continue;
                if (line.front() == '[')
                {
                    if (line.back() != ']' || line.size() < 3)
                        throw ConfigError(file, number, "", "malformed section header '" + line + "'");
                    const std::string name = lower(trim(line.substr(1, line.size() - 2)));
                    auto it = std::find_if(ini.sections_.begin(), ini.sections_.end(),
                                           [&](const IniSection &s) { return s.name == name; });
                    if (it == ini.sections_.end())
                        it = ini.sections_.insert(ini.sections_.end(), IniSection{name, number, {}});
                    current = &*it;
                    continue;
                }
                const auto eq = line.find('=');
                if (eq == std::string::npos)
                    throw ConfigError(file, number, "", "expected 'key = value', got '" + line + "'");
                IniEntry entry{lower(trim(line.substr(0, eq))), trim(line.substr(eq + 1)), number};
                if (entry.key.empty())
                    throw ConfigError(file, number, "", "empty key");
                if (current == nullptr)
                    throw ConfigError(file, number, entry.key, "entry outside any [section]");
                if (const IniEntry *prev = current->find(entry.key))
                    throw ConfigError(
                        file, number, entry.key,
                        "repeated in [" + current->name + "] (first on line " + std::to_string(prev->line) + ")");
                current->entries.push_back(entry);
            }
            return ini;
        }
    }  // namespace bench
}  // namespace ompl_frtree
