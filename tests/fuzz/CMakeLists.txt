# The libFuzzer target over the scenario reader (scenario_fuzzer.cpp). Added by the top-level
# CMakeLists.txt only in a clang tree configured with -DWALLBENCH_FUZZ=ON, which compiles the core
# and geometry it links with -fsanitize=fuzzer-no-link,address,undefined, so libFuzzer sees the
# coverage of the parser and the geometry builders, not only of this file.
# run_scenario_fuzzer.sh configures such a tree, builds this one target and runs it (ctest label fuzz).
add_executable(wallbench_scenario_fuzzer scenario_fuzzer.cpp)
target_link_libraries(wallbench_scenario_fuzzer PRIVATE wallbench_core)
target_compile_definitions(wallbench_scenario_fuzzer PRIVATE WALLBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(wallbench_scenario_fuzzer PRIVATE -fsanitize=fuzzer)
target_link_options(wallbench_scenario_fuzzer PRIVATE -fsanitize=fuzzer)
