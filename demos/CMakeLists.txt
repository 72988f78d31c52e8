frtree_executable(frtree_navigate SOURCES frtree_navigate.cpp LAYERS render planner LIBS Boost::program_options)
frtree_executable(frtree_simple_setup_demo SOURCES SimpleSetupDemo.cpp LAYERS planner)
target_compile_definitions(frtree_simple_setup_demo PRIVATE FRTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
