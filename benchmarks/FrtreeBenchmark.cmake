# build/bin/frtree_benchmark: the OMPL benchmark of FRTree against the RRTstar / RRTXstatic baselines.
file(GLOB frtree_benchmark_suite CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/suite/*.cpp)
frtree_executable(frtree_benchmark SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/frtree_benchmark.cpp ${frtree_benchmark_suite}
                  LAYERS baselines world LIBS Boost::program_options)
target_include_directories(frtree_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(frtree_benchmark PRIVATE
    FRTREE_REPORT_SCRIPT="${CMAKE_CURRENT_SOURCE_DIR}/frtree_report.py")

# build/bin/frtree_soak: many seeded random navigations, each in a child process (docs/reliability.md).
frtree_executable(frtree_soak SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/frtree_soak.cpp
                  ${CMAKE_CURRENT_SOURCE_DIR}/suite/NarrowGapGenerator.cpp LAYERS baselines world LIBS Boost::program_options)
target_include_directories(frtree_soak PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
