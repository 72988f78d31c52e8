#include "YamlReader.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "BoundedFile.h"
#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    namespace
    {
        int lineOf(const YAML::Node &node)
        {
            if (!node.IsDefined())
                return 0;
            const YAML::Mark mark = node.Mark();
            return mark.is_null() ? 0 : mark.line + 1;  // yaml-cpp counts lines from 0
        }

        std::string describe(const YAML::Node &node)
        {
            switch (node.Type())
            {
                case YAML::NodeType::Null:
                    return "nothing";
                case YAML::NodeType::Scalar:
                    return "'" + node.Scalar() + "'";
                case YAML::NodeType::Sequence:
                    return "a sequence";
                case YAML::NodeType::Map:
                    return "a mapping";
                default:
                    return "an undefined value";
            }
        }
    }  // namespace

    YamlReader::YamlReader(std::string path) : path_(std::move(path))
    {
        try
        {
            root_ = YAML::Load(readBoundedFile(path_));
        }
        catch (const YAML::Exception &e)
        {
            throw ScenarioError(path_, e.mark.is_null() ? 0 : e.mark.line + 1, "", "YAML syntax error: " + e.msg);
        }
    }

    void YamlReader::fail(const YAML::Node &node, const std::string &field, const std::string &message) const
    {
        throw ScenarioError(path_, lineOf(node), field, message);
    }

    std::string YamlReader::join(const std::string &field, const std::string &key)
    {
        return field.empty() ? key : field + "." + key;
    }

    std::string YamlReader::index(const std::string &field, std::size_t i)
    {
        return field + "[" + std::to_string(i) + "]";
    }

    void YamlReader::expectMap(const YAML::Node &node, const std::string &field,
                               std::initializer_list<const char *> allowed, bool strict) const
    {
        const std::string where = field.empty() ? "(document)" : field;
        if (!node.IsMap())
            fail(node, where, "expected a mapping, got " + describe(node));
        std::set<std::string> seen;
        for (auto it = node.begin(); it != node.end(); ++it)
        {
            // An empty key (a bare "!" or "''") would leave the error naming no field: refuse it by its map.
            if (!it->first.IsScalar() || it->first.Scalar().empty())
                fail(it->first, where, "keys must be plain names");
            const std::string key = it->first.Scalar();
            bool known = false;
            for (const char *a : allowed)
                known = known || key == a;
            if (!known && strict)
            {
                std::string list;
                for (const char *a : allowed)
                    list += (list.empty() ? "" : ", ") + std::string(a);
                fail(it->first, join(field, key), "unknown key (allowed: " + list + ")");
            }
            if (!seen.insert(key).second)
                fail(it->first, join(field, key), "duplicate key");
        }
    }

    YAML::Node YamlReader::required(const YAML::Node &map, const std::string &field, const char *key) const
    {
        const YAML::Node value = map[key];
        if (!value.IsDefined() || value.IsNull())
            fail(value.IsDefined() ? value : map, join(field, key), "missing required field");
        return value;
    }

    double YamlReader::number(const YAML::Node &node, const std::string &field) const
    {
        double value = 0.0;
        if (!node.IsScalar() || !YAML::convert<double>::decode(node, value))
            fail(node, field, "expected a number, got " + describe(node));
        if (!std::isfinite(value))
            fail(node, field, "must be a finite number, got " + describe(node));
        if (std::abs(value) > ScenarioLimits::maxMagnitude)
            fail(node, field, "must be at most 1e6 in magnitude, got " + describe(node));
        return value;
    }

    double YamlReader::positive(const YAML::Node &node, const std::string &field) const
    {
        const double value = number(node, field);
        if (!(value > 0.0))
            fail(node, field, "must be positive, got " + describe(node));
        return value;
    }

    long YamlReader::integer(const YAML::Node &node, const std::string &field) const
    {
        long value = 0;
        if (!node.IsScalar() || !YAML::convert<long>::decode(node, value))
            fail(node, field, "expected an integer, got " + describe(node));
        return value;
    }

    bool YamlReader::boolean(const YAML::Node &node, const std::string &field) const
    {
        bool value = false;
        if (node.IsScalar() && (node.Scalar() == "0" || node.Scalar() == "1"))
            return node.Scalar() == "1";
        if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
            fail(node, field, "expected true/false (or 1/0), got " + describe(node));
        return value;
    }

    std::string YamlReader::text(const YAML::Node &node, const std::string &field) const
    {
        if (!node.IsScalar())
            fail(node, field, "expected a string, got " + describe(node));
        return node.Scalar();
    }

    std::vector<double> YamlReader::numbers(const YAML::Node &node, const std::string &field, std::size_t count,
                                            const char *shape) const
    {
        if (!node.IsSequence() || node.size() != count)
            fail(node, field,
                 std::string("expected ") + shape + ", got " + describe(node) +
                     (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
        std::vector<double> values;
        for (std::size_t i = 0; i < count; ++i)
            values.push_back(number(node[i], index(field, i)));
        return values;
    }

    Eigen::Vector2d YamlReader::point(const YAML::Node &node, const std::string &field) const
    {
        const auto v = numbers(node, field, 2, "[x, y]");
        return {v[0], v[1]};
    }

    std::vector<Eigen::Vector2d> YamlReader::points(const YAML::Node &node, const std::string &field,
                                                    std::size_t maxCount) const
    {
        if (!node.IsSequence())
            fail(node, field, "expected a sequence of points [[x, y], ...], got " + describe(node));
        if (node.size() > maxCount)
            fail(node, field, "at most " + std::to_string(maxCount) + " vertices, got " + std::to_string(node.size()));
        std::vector<Eigen::Vector2d> result;
        for (std::size_t i = 0; i < node.size(); ++i)
            result.push_back(point(node[i], index(field, i)));
        return result;
    }
}  // namespace ompl_frtree
