// Shared by the libFuzzer targets: each input is written to a file in a private directory and handed to the
// reader as a user would hand it a file. A finding is anything but a clean load or the reader's own error type
// with a message that names the file (and the field, unless the problem is the file's syntax as a whole).
#ifndef OMPL_FRTREE_FUZZ_FUZZ_SUPPORT_
#define OMPL_FRTREE_FUZZ_FUZZ_SUPPORT_

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace ompl_frtree
{
    namespace fuzz
    {
        /** \brief This process's directory for the files made of inputs (removed at exit). */
        inline const std::filesystem::path &workDir()
        {
            static const std::filesystem::path dir = []
            {
                const auto d = std::filesystem::temp_directory_path() / ("frtree_fuzz_" + std::to_string(::getpid()));
                std::filesystem::create_directories(d);
                std::atexit([] { std::filesystem::remove_all(workDir()); });
                return d;
            }();
            return dir;
        }

        /** \brief Writes \e size bytes at \e data to \e file; returns its path. */
        inline std::string writeFile(const std::filesystem::path &file, const std::uint8_t *data, std::size_t size)
        {
            std::ofstream out(file, std::ios::binary | std::ios::trunc);
            out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
            return file.string();
        }

        /** \brief Stops the run with \e why and \e detail: libFuzzer saves the input that led here. */
        [[noreturn]] inline void finding(const std::string &why, const std::string &detail)
        {
            std::fprintf(stderr, "FUZZ FINDING: %s\n  %s\n", why.c_str(), detail.c_str());
            std::abort();
        }

        /** \brief True iff \e text starts with \e prefix. */
        inline bool startsWith(const std::string &text, const std::string &prefix)
        {
            return text.compare(0, prefix.size(), prefix) == 0;
        }
    }  // namespace fuzz
}  // namespace ompl_frtree

#endif
