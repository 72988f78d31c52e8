// SdfWorldReader: Gazebo SDF worlds into obstacles (the shipped scenarios/worlds/pillars.world with its included
// model), and one exact error message per kind of bad input, naming the file, line and element.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "ompl_frtree/world/Scenario.h"
#include "ompl_frtree/world/SdfWorldReader.h"

using namespace ompl_frtree;
namespace fs = std::filesystem;

namespace
{
    const std::string kWorlds = FRTREE_SOURCE_DIR "/scenarios/worlds";

    fs::path tempDir()
    {
        const auto *info = testing::UnitTest::GetInstance()->current_test_info();
        const fs::path dir =
            fs::temp_directory_path() / ("frtree_sdf_test_" + std::to_string(::getpid())) / info->name();
        fs::create_directories(dir);
        return dir;
    }

    std::string write(const fs::path &file, const std::string &text)
    {
        fs::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << text;
        return file.string();
    }

    // A world file whose <world> holds \e body (from line 3 on).
    std::string world(const fs::path &dir, const std::string &body)
    {
        return write(dir / "w.world",
                     "<?xml version=\"1.0\"?>\n<sdf version=\"1.6\"><world name=\"w\">\n" + body + "</world></sdf>\n");
    }

    // A static model of one collision (lines 3-5, or 3-6 with \e pose, the collision's pose on line 5) with geometry
    // \e geometry (on line 5, or 6 with a pose).
    std::string model(const std::string &geometry, const std::string &pose = "")
    {
        return "<model name=\"m\"><static>true</static>\n<link name=\"l\"><collision name=\"c\">\n" + pose +
               "<geometry>" + geometry + "</geometry></collision></link></model>\n";
    }

    // The message readSdfWorld throws for \e path, or "" if it does not throw.
    std::string errorOf(const std::string &path, const SdfReadOptions &options = {})
    {
        try
        {
            readSdfWorld(path, options);
        }
        catch (const ScenarioError &e)
        {
            return e.what();
        }
        return "";
    }

    const CircleObstacle &circle(const SdfWorld &w, std::size_t i)
    {
        return std::get<CircleObstacle>(w.obstacles.at(i));
    }
    const BoxObstacle &box(const SdfWorld &w, std::size_t i)
    {
        return std::get<BoxObstacle>(w.obstacles.at(i));
    }
}  // namespace

TEST(SdfWorldReader, ReadsCylindersAndBoxesWithTheirPoses)
{
    SdfReadOptions options;
    options.modelPath = {kWorlds + "/models"};
    const SdfWorld w = readSdfWorld(kWorlds + "/pillars.world", options);
    EXPECT_EQ(w.name, "pillars");
    ASSERT_EQ(w.obstacles.size(), 8u);  // the ground plane and the non-static cart are left out
    EXPECT_EQ(circle(w, 0).center, Eigen::Vector2d(2.5, 1.2));
    EXPECT_EQ(circle(w, 0).radius, 0.2);
    EXPECT_EQ(circle(w, 1).center, Eigen::Vector2d(3.0, 3.8));  // a cylinder's yaw does not matter
    EXPECT_EQ(circle(w, 1).radius, 0.15);
    EXPECT_EQ(box(w, 2).center, Eigen::Vector2d(5.0, 2.5));
    EXPECT_EQ(box(w, 2).size, Eigen::Vector2d(0.6, 0.4));
    EXPECT_EQ(box(w, 2).yaw, 0.5);
    // The bench: model pose (7, 1, 90 deg), link pose (0.5, 0) in the model, collision yaw 0.3 in the link.
    EXPECT_NEAR(box(w, 3).center.x(), 7.0, 1e-12);
    EXPECT_NEAR(box(w, 3).center.y(), 1.5, 1e-12);
    EXPECT_EQ(box(w, 3).size, Eigen::Vector2d(0.8, 0.3));
    EXPECT_NEAR(box(w, 3).yaw, M_PI / 2 + 0.3, 1e-12);
}

TEST(SdfWorldReader, IncludesModelsFromTheModelPathAtTheIncludePose)
{
    SdfReadOptions options;
    options.modelPath = {"/nonexistent", kWorlds + "/models"};
    const SdfWorld w = readSdfWorld(kWorlds + "/pillars.world", options);
    ASSERT_EQ(w.obstacles.size(), 8u);
    // pillar_a at (6.5, 3.8): the footing 0.3 m along x from the post (the model's own pose is replaced).
    EXPECT_NEAR(box(w, 4).center.x(), 6.8, 1e-12);
    EXPECT_NEAR(box(w, 4).center.y(), 3.8, 1e-12);
    EXPECT_EQ(circle(w, 5).center, Eigen::Vector2d(6.5, 3.8));
    EXPECT_EQ(circle(w, 5).radius, 0.1);
    // pillar_b at (8.2, 2.0) turned 45 degrees: the footing is turned with it.
    EXPECT_NEAR(box(w, 6).center.x(), 8.2 + 0.3 * std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(box(w, 6).center.y(), 2.0 + 0.3 * std::sqrt(0.5), 1e-12);
    EXPECT_NEAR(box(w, 6).yaw, M_PI / 4, 1e-12);
    EXPECT_EQ(circle(w, 7).center, Eigen::Vector2d(8.2, 2.0));
}

TEST(SdfWorldReader, WarnsAboutWhatItLeavesOut)
{
    const fs::path dir = tempDir();
    const std::string path =
        world(dir,
              "<model name=\"cart\"><link name=\"l\"><collision name=\"c\"><geometry><box><size>1 1 1</size>"
              "</box></geometry></collision></link></model>\n" +
                  model("<mesh><uri>model://rock/rock.dae</uri></mesh>") + "<state world_name=\"w\"/>\n");
    const SdfWorld w = readSdfWorld(path);
    EXPECT_TRUE(w.obstacles.empty());
    ASSERT_EQ(w.warnings.size(), 3u);
    EXPECT_EQ(w.warnings[0], path + ":3: world/model[cart]: not static: skipped (only static models are obstacles)");
    EXPECT_EQ(w.warnings[1], path +
                                 ":6: world/model[m]/link[l]/collision[c]/geometry/mesh: unsupported geometry "
                                 "<mesh>: skipped (cylinder, box and sphere are read)");
    EXPECT_EQ(w.warnings[2], path + ":7: world/state: the saved state is ignored: models stay at their own poses");
}

TEST(SdfWorldReader, NestedModelsComposeTheirPoses)
{
    const fs::path dir = tempDir();
    // The inner model 1 m along the outer one's x axis, which points along the world's y.
    const std::string path =
        world(dir,
              "<model name=\"outer\"><static>true</static><pose>1 2 0 0 0 1.5707963267948966</pose>\n"
              "<model name=\"inner\"><pose>1 0 0 0 0 0</pose><link name=\"l\"><collision name=\"c\">"
              "<geometry><sphere><radius>0.25</radius></sphere></geometry></collision></link></model>"
              "</model>\n");
    const SdfWorld w = readSdfWorld(path);
    ASSERT_EQ(w.obstacles.size(), 1u);
    EXPECT_NEAR(circle(w, 0).center.x(), 1.0, 1e-12);
    EXPECT_NEAR(circle(w, 0).center.y(), 3.0, 1e-12);
    EXPECT_EQ(circle(w, 0).radius, 0.25);
}

TEST(SdfWorldReader, BadInputNamesFileLineAndElement)
{
    const fs::path dir = tempDir();
    const std::string c = "world/model[m]/link[l]/collision[c]";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {model("<cylinder><radius>-0.2</radius></cylinder>"),
         ":5: " + c + "/geometry/cylinder/radius: must be positive, got '-0.2'"},
        {model("<cylinder><length>1</length></cylinder>"), ":5: " + c + "/geometry/cylinder: missing <radius>"},
        {model("<box><size>1 2</size></box>"),
         ":5: " + c + "/geometry/box/size: expected 3 numbers 'x y z', got '1 2'"},
        {model("<box><size>1 0 1</size></box>"),
         ":5: " + c + "/geometry/box/size: every side must be positive, got '1 0 1'"},
        {model("<sphere><radius>abc</radius></sphere>"),
         ":5: " + c + "/geometry/sphere/radius: expected a number, got 'abc'"},
        {model("<cylinder><radius>1e7</radius></cylinder>"),
         ":5: " + c + "/geometry/cylinder/radius: must be at most 1e6 in magnitude, got '1e7'"},
        {model("", ""), ":5: " + c + "/geometry: empty <geometry>"},
        {model("<box><size>1 1 1</size></box>", "<pose>1 2 0 0.2 0 0</pose>\n"),
         ":5: " + c + "/pose: a tilted pose (roll or pitch not 0) does not fit a 2-D world"},
        {model("<box><size>1 1 1</size></box>", "<pose>1 2 0</pose>\n"),
         ":5: " + c + "/pose: expected 6 numbers 'x y z roll pitch yaw', got '1 2 0'"},
        {model("<box><size>1 1 1</size></box>", "<pose relative_to=\"other\">1 2 0 0 0 0</pose>\n"),
         ":5: " + c + "/pose: poses relative to another frame (relative_to) are not supported"},
        {"<model name=\"m\"><static>maybe</static></model>\n",
         ":3: world/model[m]/static: expected true or false, got 'maybe'"},
        {"<include><uri>file:///x.sdf</uri></include>\n",
         ":3: world/include/uri: expected model://NAME, got 'file:///x.sdf'"},
        {"<include><uri>model://nothere</uri></include>\n",
         ":3: world/include/uri: cannot resolve 'model://nothere': no nothere/model.config or nothere/model.sdf in "
         "an empty model path"},
        {"<include><name>x</name></include>\n", ":3: world/include: missing <uri>"},
        {"<model name=\"m\"></mdl>\n", ":3: XML syntax error: XML_ERROR_MISMATCHED_ELEMENT (XMLElement name=model)"},
    };
    for (const auto &[body, expected] : cases)
    {
        const std::string path = world(dir, body);
        EXPECT_EQ(errorOf(path), path + expected) << body;
    }
    EXPECT_EQ(errorOf(write(dir / "empty.world", "<sdf version=\"1.6\"></sdf>\n")),
              (dir / "empty.world").string() + ":1: expected a <sdf> element with a <world>");
    EXPECT_EQ(errorOf((dir / "none.world").string()),
              (dir / "none.world").string() + ": cannot open file: No such file or directory");
}

TEST(SdfWorldReader, AnIncludeCycleIsStoppedAtTheDepthLimit)
{
    const fs::path dir = tempDir();
    write(dir / "models/loop/model.sdf",
          "<sdf version=\"1.6\"><model name=\"loop\"><static>true</static>\n<include><uri>model://loop</uri>"
          "</include></model></sdf>\n");
    const std::string path = world(dir, "<include><uri>model://loop</uri></include>\n");
    SdfReadOptions options;
    options.modelPath = {(dir / "models").string()};
    options.maxDepth = 4;
    const std::string error = errorOf(path, options);
    EXPECT_EQ(error, (dir / "models/loop/model.sdf").string() +
                         ":2: world/include/model[loop]/include/model[loop]/"
                         "include/model[loop]/include/model[loop]/include: "
                         "models nested deeper "
                         "than 4 levels (an include cycle?)");
}

TEST(SdfWorldReader, AnIncludesStaticReplacesTheModelsOwn)
{
    const fs::path dir = tempDir();
    const std::string path = world(dir,
                                   "<include><uri>model://pillar</uri><static>false</static></include>\n"
                                   "<include><uri>model://pillar</uri><name>kept</name></include>\n");
    SdfReadOptions options;
    options.modelPath = {kWorlds + "/models"};
    const SdfWorld w = readSdfWorld(path, options);
    EXPECT_EQ(w.obstacles.size(), 2u);  // the second pillar only, at its model's own pose
    EXPECT_EQ(circle(w, 1).center, Eigen::Vector2d(100.0, 100.0));
    ASSERT_EQ(w.warnings.size(), 1u);
    EXPECT_EQ(w.warnings[0], kWorlds +
                                 "/models/pillar/model.sdf:3: world/include/model[pillar]: not static: skipped "
                                 "(only static models are obstacles)");
}

TEST(SdfWorldReader, ModelPathSplitsLikeGazeboModelPath)
{
    EXPECT_EQ(splitModelPath("/a:/b::c:"), (std::vector<std::string>{"/a", "/b", "c"}));
    EXPECT_TRUE(splitModelPath("").empty());
}
