// Internal (not installed): strict, typed access to a YAML document whose errors name the file, line and field.
#ifndef OMPL_FRTREE_SRC_WORLD_YAML_READER_
#define OMPL_FRTREE_SRC_WORLD_YAML_READER_

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <vector>

namespace ompl_frtree
{
    /** \brief Reads values out of one YAML file; every problem becomes a ScenarioError "FILE:LINE: FIELD: message"
        where FIELD is a dotted path such as obstacles[3].circle.radius. */
    class YamlReader
    {
    public:
        /** \brief Parses \e path. Throws ScenarioError if it is not a regular file, cannot be read, is larger than
            ScenarioLimits::maxFileBytes or is not valid YAML. */
        explicit YamlReader(std::string path);

        /** \brief The parsed document. */
        const YAML::Node &root() const { return root_; }

        /** \brief The file's path as given. */
        const std::string &path() const { return path_; }

        /** \brief Throws the ScenarioError for \e node (its line) and \e field. */
        [[noreturn]] void fail(const YAML::Node &node, const std::string &field, const std::string &message) const;

        /** \brief Requires \e node to be a mapping whose keys are all in \e allowed, none repeated; unless
            \e strict is false, when unknown keys are ignored. */
        void expectMap(const YAML::Node &node, const std::string &field, std::initializer_list<const char *> allowed,
                       bool strict = true) const;

        /** \brief The value of \e key in the mapping \e map (at \e field), or a "missing required field" error. */
        YAML::Node required(const YAML::Node &map, const std::string &field, const char *key) const;

        /** \brief A finite number of magnitude at most ScenarioLimits::maxMagnitude. */
        double number(const YAML::Node &node, const std::string &field) const;

        /** \brief A number (as number()) > 0. */
        double positive(const YAML::Node &node, const std::string &field) const;

        /** \brief An integer. */
        long integer(const YAML::Node &node, const std::string &field) const;

        /** \brief A boolean (true/false, or 0/1 as map_server writes it). */
        bool boolean(const YAML::Node &node, const std::string &field) const;

        /** \brief A scalar string. */
        std::string text(const YAML::Node &node, const std::string &field) const;

        /** \brief A sequence of exactly \e count finite numbers; \e shape names it in errors, e.g. "[x, y]". */
        std::vector<double> numbers(const YAML::Node &node, const std::string &field, std::size_t count,
                                    const char *shape) const;

        /** \brief A point [x, y]. */
        Eigen::Vector2d point(const YAML::Node &node, const std::string &field) const;

        /** \brief A sequence of at most \e maxCount points [[x, y], ...]. */
        std::vector<Eigen::Vector2d> points(const YAML::Node &node, const std::string &field,
                                            std::size_t maxCount) const;

        /** \brief \e field + "." + \e key (or just \e key at the top level). */
        static std::string join(const std::string &field, const std::string &key);

        /** \brief \e field + "[" + \e index + "]". */
        static std::string index(const std::string &field, std::size_t i);

    private:
        std::string path_;
        YAML::Node root_;
    };
}  // namespace ompl_frtree

#endif
