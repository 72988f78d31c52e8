# Command-line tools over the world layer (scenario files and generators), each in build/bin.
frtree_executable(frtree_scenario_info SOURCES frtree_scenario_info.cpp LAYERS world LIBS Boost::program_options)
frtree_executable(frtree_generate SOURCES frtree_generate.cpp LAYERS world LIBS Boost::program_options)
