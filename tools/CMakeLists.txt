# Command-line tools over scenario files, generators and Gazebo worlds (the reference search is in the baselines
# layer), in build/bin.
frtree_executable(frtree_scenario_info SOURCES frtree_scenario_info.cpp LAYERS baselines LIBS Boost::program_options)
frtree_executable(frtree_generate SOURCES frtree_generate.cpp LAYERS world LIBS Boost::program_options)
frtree_executable(frtree_import_world SOURCES frtree_import_world.cpp LAYERS world LIBS Boost::program_options)
