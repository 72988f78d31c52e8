# libFuzzer targets over the file readers (clang only; scripts/run-fuzz.sh runs them): build/bin/fuzz_scenario,
# fuzz_map_server, fuzz_benchmark_config and fuzz_sdf_world. The readers' sources are compiled once more here with libFuzzer's
# coverage instrumentation, so the library's own objects (and the tests) stay uninstrumented.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FRTREE_BUILD_FUZZERS needs clang (-fsanitize=fuzzer); configure with CMAKE_CXX_COMPILER=clang++")
endif()

file(GLOB reader_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/geometry/*.cpp ${PROJECT_SOURCE_DIR}/src/world/*.cpp)
set(suite_dir ${PROJECT_SOURCE_DIR}/benchmarks/suite)
add_library(frtree_fuzz_readers OBJECT ${reader_sources} ${suite_dir}/IniFile.cpp ${suite_dir}/SuiteConfig.cpp
                                       ${suite_dir}/NarrowGapGenerator.cpp)
target_include_directories(frtree_fuzz_readers PUBLIC ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/benchmarks)
target_compile_options(frtree_fuzz_readers PRIVATE ${FRTREE_WARNINGS} -fsanitize=fuzzer-no-link)
target_link_libraries(frtree_fuzz_readers PUBLIC Eigen3::Eigen fcl yaml-cpp tinyxml2::tinyxml2)

foreach(pair "fuzz_scenario;ScenarioFuzz.cpp" "fuzz_map_server;MapServerFuzz.cpp"
             "fuzz_benchmark_config;BenchmarkConfigFuzz.cpp" "fuzz_sdf_world;SdfWorldFuzz.cpp")
    list(GET pair 0 target)
    list(GET pair 1 source)
    add_executable(${target} ${source})
    target_compile_options(${target} PRIVATE ${FRTREE_WARNINGS} -fsanitize=fuzzer)
    target_compile_definitions(${target} PRIVATE FRTREE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(${target} PRIVATE frtree_fuzz_readers -fsanitize=fuzzer)
endforeach()
