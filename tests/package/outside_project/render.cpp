// Uses the installed render component: the picture of an empty scenario, as a PNG.
#include <filesystem>
#include <iostream>

#include "ompl_frtree/render/Renderer.h"
#include "ompl_frtree/world/Scenario.h"

int main()
{
    ompl_frtree::Scenario scenario;
    scenario.world = ompl_frtree::World(ompl_frtree::Box2(Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 3)));
    scenario.goal = Eigen::Vector2d(3, 2);
    ompl_frtree::RenderScene scene;
    scene.scenario = &scenario;
    const std::string file = "outside_render.png";
    ompl_frtree::renderPng(scene, file);
    const auto bytes = std::filesystem::file_size(file);
    std::cout << "picture " << bytes << " bytes\n";
    return bytes > 100 ? 0 : 1;
}
