find_package(benchmark REQUIRED)

# Every benchmarks/<layer>/<Name>Benchmark.cpp is one Google Benchmark program build/bin/bench_<Name>.
get_property(frtree_layer_names GLOBAL PROPERTY FRTREE_LAYER_NAMES)  # those configured (render is optional)
foreach(layer ${frtree_layer_names})
    file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*Benchmark.cpp)
    foreach(source ${bench_sources})
        get_filename_component(name ${source} NAME_WE)
        string(REGEX REPLACE "Benchmark$" "" name ${name})
        frtree_executable(bench_${name} SOURCES ${source} LAYERS ${layer} world
                          LIBS benchmark::benchmark benchmark::benchmark_main)
        target_compile_definitions(bench_${name} PRIVATE FRTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    endforeach()
endforeach()

# The whole perception step also builds the regions along each direction.
if(TARGET bench_Perception)
    frtree_link_layers(bench_Perception decomposition)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/frtree_benchmark.cpp)
    include(${CMAKE_CURRENT_SOURCE_DIR}/FrtreeBenchmark.cmake OPTIONAL)
endif()
