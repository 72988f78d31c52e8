#ifndef OMPL_FRTREE_BENCHMARKS_SUITE_INI_FILE_
#define OMPL_FRTREE_BENCHMARKS_SUITE_INI_FILE_

#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_frtree
{
    namespace bench
    {
        /** \brief A problem in a benchmark configuration. what() reads "FILE:LINE: KEY: message" (LINE and KEY are
            left out when unknown). */
        class ConfigError : public std::runtime_error
        {
        public:
            ConfigError(const std::string &file, int line, const std::string &key, const std::string &message);
            /** \brief The file the problem is in. */
            const std::string &file() const { return file_; }
            /** \brief The 1-based line of the problem, 0 when it has none. */
            int line() const { return line_; }
            /** \brief The key at fault (empty when the problem is the line's or the file's). */
            const std::string &key() const { return key_; }

        private:
            std::string file_;
            int line_;
            std::string key_;
        };

        /** \brief One "key = value" line. */
        struct IniEntry
        {
            std::string key;    ///< lower-cased, trimmed
            std::string value;  ///< trimmed
            int line{0};        ///< 1-based
        };

        /** \brief One "[name]" section and its entries in file order. */
        struct IniSection
        {
            std::string name;  ///< lower-cased
            int line{0};
            std::vector<IniEntry> entries;

            /** \brief The entry with \e key, or null. */
            const IniEntry *find(const std::string &key) const;
        };

        /** \brief An INI file in the spirit of OMPL.app's benchmark .cfg: "[section]" headers, "key = value" lines
            (keys are case-insensitive and may contain dots, e.g. "rrtstar.range"), comments from '#' or ';' at the
            start of a line or after whitespace. Every entry keeps its line number for error messages. */
        class IniFile
        {
        public:
            /** \brief Reads \e path. Throws ConfigError for an unreadable file, one that is not a regular file or
                is over 1 MiB, a line outside any section, a line without '=', an empty key, a key repeated within a
                section, or a NUL byte. */
            static IniFile load(const std::string &path);

            /** \brief Parses \e text as if read from \e file. Same errors as load. */
            static IniFile parse(const std::string &text, const std::string &file);

            /** \brief The file name used in messages. */
            const std::string &file() const { return file_; }

            /** \brief Sections in file order (a repeated header continues the earlier section). */
            const std::vector<IniSection> &sections() const { return sections_; }

            /** \brief The section \e name, or null. */
            const IniSection *section(const std::string &name) const;

            /** \brief A ConfigError about \e entry of this file. */
            ConfigError error(const IniEntry &entry, const std::string &message) const
            {
                return ConfigError(file_, entry.line, entry.key, message);
            }

        private:
            std::string file_;
            std::vector<IniSection> sections_;
        };
    }  // namespace bench
}  // namespace ompl_frtree

#endif
