#include "ompl_frtree/world/SdfWorldReader.h"

#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

#include "BoundedFile.h"
#include "ompl_frtree/world/Scenario.h"

namespace ompl_frtree
{
    namespace
    {
        namespace fs = std::filesystem;
        using tinyxml2::XMLElement;

        // Where an element is: its file and its path from the world, e.g. world/model[a]/link[b].
        struct Place
        {
            std::string file;
            std::string path;

            Place child(const XMLElement *e) const
            {
                const char *name = e->Attribute("name");
                return {file, path + "/" + e->Name() + (name ? std::string("[") + name + "]" : "")};
            }
        };

        std::string trimmed(const char *text)
        {
            std::string s = text ? text : "";
            const auto first = s.find_first_not_of(" \t\r\n");
            if (first == std::string::npos)
                return "";
            return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
        }

        // A parsed XML file; its elements live as long as it does.
        class Document
        {
        public:
            // Parses \e file and returns its <sdf> (or <model> for a model.config) root's child \e child.
            Document(const std::string &file, const char *root, const char *child) : file_(file)
            {
                const std::string text = readBoundedFile(file);
                if (doc_.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
                    throw ScenarioError(file, doc_.ErrorLineNum(), "",
                                        std::string("XML syntax error: ") + doc_.ErrorName() + describeError());
                const XMLElement *top = doc_.RootElement();
                child_ = top && std::string(top->Name()) == root ? top->FirstChildElement(child) : nullptr;
                if (!child_)
                    throw ScenarioError(file, top ? top->GetLineNum() : 0, "",
                                        std::string("expected a <") + root + "> element with a <" + child + ">");
            }

            const XMLElement *element() const { return child_; }

        private:
            // tinyxml2's own detail (the element or text it stopped at), without its repeated code and line.
            std::string describeError() const
            {
                const std::string s = doc_.ErrorStr();
                const auto at = s.find(": ", s.find("Line number="));
                return at == std::string::npos ? "" : " (" + s.substr(at + 2) + ")";
            }

            std::string file_;
            tinyxml2::XMLDocument doc_;
            const XMLElement *child_{nullptr};
        };

        class Reader
        {
        public:
            explicit Reader(const SdfReadOptions &options) : options_(options) {}

            SdfWorld read(const std::string &path)
            {
                const Document doc(path, "sdf", "world");
                const XMLElement *world = doc.element();
                result_.name = world->Attribute("name") ? world->Attribute("name") : "";
                const Place place{path, "world"};
                for (const XMLElement *e = world->FirstChildElement(); e; e = e->NextSiblingElement())
                {
                    const std::string name = e->Name();
                    if (name == "model")
                        readModel(e, Pose2(), false, place.child(e), 1);
                    else if (name == "include")
                        readInclude(e, Pose2(), false, place.child(e), 1);
                    else if (name == "state")
                        warn(place.child(e), e, "the saved state is ignored: models stay at their own poses");
                }
                return std::move(result_);
            }

        private:
            [[noreturn]] void fail(const Place &place, const XMLElement *e, const std::string &message) const
            {
                throw ScenarioError(place.file, e->GetLineNum(), place.path, message);
            }

            void warn(const Place &place, const XMLElement *e, const std::string &message)
            {
                result_.warnings.push_back(place.file + ":" + std::to_string(e->GetLineNum()) + ": " + place.path +
                                           ": " + message);
            }

            // The numbers of \e e's text: exactly \e count, finite, within the scenario limits.
            std::vector<double> numbers(const XMLElement *e, const Place &place, std::size_t count,
                                        const std::string &expected) const
            {
                const std::string text = trimmed(e->GetText());
                std::istringstream in(text);
                std::vector<double> values;
                for (std::string token; in >> token;)
                {
                    char *end = nullptr;
                    const double v = std::strtod(token.c_str(), &end);
                    if (*end != '\0' || !std::isfinite(v))
                        fail(place, e, "expected " + expected + ", got '" + text + "'");
                    if (std::abs(v) > ScenarioLimits::maxMagnitude)
                        fail(place, e, "must be at most 1e6 in magnitude, got '" + token + "'");
                    values.push_back(v);
                }
                if (values.size() != count)
                    fail(place, e, "expected " + expected + ", got '" + text + "'");
                return values;
            }

            // The required child \e name of \e parent.
            const XMLElement *required(const XMLElement *parent, const Place &place, const char *name) const
            {
                const XMLElement *e = parent->FirstChildElement(name);
                if (!e)
                    fail(place, parent, std::string("missing <") + name + ">");
                return e;
            }

            double positive(const XMLElement *parent, const Place &place, const char *name) const
            {
                const XMLElement *e = required(parent, place, name);
                const Place at{place.file, place.path + "/" + name};
                const double v = numbers(e, at, 1, "a number")[0];
                if (!(v > 0.0))
                    fail(at, e, "must be positive, got '" + trimmed(e->GetText()) + "'");
                return v;
            }

            // \e e's <pose> (the identity without one) as a planar pose: roll and pitch must be 0.
            Pose2 pose(const XMLElement *e, const Place &place) const
            {
                const XMLElement *p = e->FirstChildElement("pose");
                if (!p)
                    return {};
                const Place at{place.file, place.path + "/pose"};
                for (const char *attribute : {"relative_to", "frame"})
                    if (!trimmed(p->Attribute(attribute)).empty())
                        fail(at, p,
                             std::string("poses relative to another frame (") + attribute + ") are not supported");
                if (p->Attribute("rotation_format") && trimmed(p->Attribute("rotation_format")) != "euler_rpy")
                    fail(at, p, "only the euler_rpy rotation format is supported");
                std::vector<double> v = numbers(p, at, 6, "6 numbers 'x y z roll pitch yaw'");
                if (p->BoolAttribute("degrees", false))
                    for (int i = 3; i < 6; ++i)
                        v[i] *= M_PI / 180.0;
                if (std::abs(wrapAngle(v[3])) > 1e-9 || std::abs(wrapAngle(v[4])) > 1e-9)
                    fail(at, p, "a tilted pose (roll or pitch not 0) does not fit a 2-D world");
                return {v[0], v[1], v[5]};
            }

            // \e e's <static>, if it has one.
            std::optional<bool> staticFlag(const XMLElement *e, const Place &place) const
            {
                const XMLElement *s = e->FirstChildElement("static");
                if (!s)
                    return std::nullopt;
                const std::string text = trimmed(s->GetText());
                if (text == "true" || text == "1")
                    return true;
                if (text == "false" || text == "0")
                    return false;
                fail({place.file, place.path + "/static"}, s, "expected true or false, got '" + text + "'");
            }

            void checkDepth(const XMLElement *e, const Place &place, int depth) const
            {
                if (depth > options_.maxDepth)
                    fail(place, e,
                         "models nested deeper than " + std::to_string(options_.maxDepth) +
                             " levels (an include cycle?)");
            }

            void add(const Obstacle &obstacle, const XMLElement *e, const Place &place)
            {
                if (result_.obstacles.size() >= ScenarioLimits::maxObstacles)
                    fail(place, e, "more than " + std::to_string(ScenarioLimits::maxObstacles) + " obstacles");
                result_.obstacles.push_back(obstacle);
            }

            // A model placed in its parent's frame at \e parent; an include gives its pose (\e own) and its
            // <static> (\e ownStatic), which replace the model's. A static parent makes its models static.
            void readModel(const XMLElement *model, const Pose2 &parent, bool parentStatic, const Place &place,
                           int depth, const Pose2 *own = nullptr, std::optional<bool> ownStatic = std::nullopt)
            {
                checkDepth(model, place, depth);
                const Pose2 at = parent.compose(own ? *own : pose(model, place));
                if (!ownStatic)
                    ownStatic = staticFlag(model, place);
                if (!parentStatic && !ownStatic.value_or(false))
                {
                    warn(place, model, "not static: skipped (only static models are obstacles)");
                    return;
                }
                for (const XMLElement *e = model->FirstChildElement(); e; e = e->NextSiblingElement())
                {
                    const std::string name = e->Name();
                    if (name == "link")
                        readLink(e, at, place.child(e));
                    else if (name == "model")
                        readModel(e, at, true, place.child(e), depth + 1);
                    else if (name == "include")
                        readInclude(e, at, true, place.child(e), depth + 1);
                }
            }

            void readLink(const XMLElement *link, const Pose2 &model, const Place &place)
            {
                const Pose2 at = model.compose(pose(link, place));
                for (const XMLElement *c = link->FirstChildElement("collision"); c;
                     c = c->NextSiblingElement("collision"))
                    readCollision(c, at, place.child(c));
            }

            void readCollision(const XMLElement *collision, const Pose2 &link, const Place &place)
            {
                const Pose2 at = link.compose(pose(collision, place));
                const XMLElement *geometry = required(collision, place, "geometry");
                const XMLElement *shape = geometry->FirstChildElement();
                const Place inGeometry{place.file, place.path + "/geometry"};
                if (!shape)
                    fail(inGeometry, geometry, "empty <geometry>");
                const std::string kind = shape->Name();
                const Place where{place.file, inGeometry.path + "/" + kind};
                if (kind == "cylinder" || kind == "sphere")
                    add(CircleObstacle{at.position(), positive(shape, where, "radius")}, shape, where);
                else if (kind == "box")
                {
                    const XMLElement *size = required(shape, where, "size");
                    const Place sizePlace{place.file, where.path + "/size"};
                    const std::vector<double> s = numbers(size, sizePlace, 3, "3 numbers 'x y z'");
                    if (!(s[0] > 0.0 && s[1] > 0.0 && s[2] > 0.0))
                        fail(sizePlace, size, "every side must be positive, got '" + trimmed(size->GetText()) + "'");
                    add(BoxObstacle{at.position(), {s[0], s[1]}, wrapAngle(at.yaw)}, shape, where);
                }
                else if (kind != "plane")  // a plane is the ground
                    warn(where, shape,
                         "unsupported geometry <" + kind + ">: skipped (cylinder, box and sphere are read)");
            }

            void readInclude(const XMLElement *include, const Pose2 &parent, bool parentStatic, const Place &place,
                             int depth)
            {
                checkDepth(include, place, depth);
                const XMLElement *uri = required(include, place, "uri");
                const std::string file = resolve(uri, {place.file, place.path + "/uri"});
                const Document doc(file, "sdf", "model");
                const XMLElement *model = doc.element();
                const char *name = include->FirstChildElement("name") ? include->FirstChildElement("name")->GetText()
                                                                      : model->Attribute("name");
                const Place inModel{file, place.path + "/model" + (name ? "[" + trimmed(name) + "]" : "")};
                const Pose2 own = include->FirstChildElement("pose") ? pose(include, place) : pose(model, inModel);
                readModel(model, parent, parentStatic, inModel, depth, &own, staticFlag(include, place));
            }

            // The model file a model://NAME uri names, from the model path.
            std::string resolve(const XMLElement *uri, const Place &place) const
            {
                const std::string text = trimmed(uri->GetText());
                const std::string scheme = "model://";
                if (text.compare(0, scheme.size(), scheme) != 0 || text.size() == scheme.size())
                    fail(place, uri, "expected model://NAME, got '" + text + "'");
                const std::string name = text.substr(scheme.size(), text.find('/', scheme.size()) - scheme.size());
                std::string searched;
                for (const std::string &dir : options_.modelPath)
                {
                    const fs::path model = fs::path(dir) / name;
                    if (fs::is_regular_file(model / "model.config"))
                        return modelFile(model / "model.config");
                    if (fs::is_regular_file(model / "model.sdf"))
                        return (model / "model.sdf").string();
                    searched += (searched.empty() ? "" : ":") + dir;
                }
                fail(place, uri,
                     "cannot resolve '" + text + "': no " + name + "/model.config or " + name + "/model.sdf in " +
                         (searched.empty() ? std::string("an empty model path") : "the model path " + searched));
            }

            // The SDF file a model.config names (of its <sdf> entries, the highest version).
            static std::string modelFile(const fs::path &config)
            {
                const Document doc(config.string(), "model", "sdf");
                const XMLElement *best = doc.element();
                for (const XMLElement *e = best; e; e = e->NextSiblingElement("sdf"))
                    if (e->DoubleAttribute("version") > best->DoubleAttribute("version"))
                        best = e;
                const std::string name = trimmed(best->GetText());
                if (name.empty())
                    throw ScenarioError(config.string(), best->GetLineNum(), "model/sdf", "empty model file name");
                return (config.parent_path() / name).string();
            }

            const SdfReadOptions &options_;
            SdfWorld result_;
        };
    }  // namespace

    SdfWorld readSdfWorld(const std::string &path, const SdfReadOptions &options)
    {
        return Reader(options).read(path);
    }

    std::vector<std::string> splitModelPath(const std::string &list)
    {
        std::vector<std::string> dirs;
        std::istringstream in(list);
        for (std::string dir; std::getline(in, dir, ':');)
            if (!dir.empty())
                dirs.push_back(dir);
        return dirs;
    }
}  // namespace ompl_frtree
