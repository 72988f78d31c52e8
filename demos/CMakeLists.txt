# frtree_navigate draws its --png / --svg / --frames pictures with the render component; built without it
# (OMPL_FRTREE_WITH_RENDER=OFF) it refuses those options with a message that says so, and does everything else.
if(OMPL_FRTREE_WITH_RENDER)
    frtree_executable(frtree_navigate SOURCES frtree_navigate.cpp LAYERS render planner LIBS Boost::program_options)
    target_compile_definitions(frtree_navigate PRIVATE FRTREE_WITH_RENDER)
else()
    frtree_executable(frtree_navigate SOURCES frtree_navigate.cpp LAYERS planner LIBS Boost::program_options)
endif()
frtree_executable(frtree_simple_setup_demo SOURCES SimpleSetupDemo.cpp LAYERS planner)
target_compile_definitions(frtree_simple_setup_demo PRIVATE FRTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
