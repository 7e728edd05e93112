# wallbench_driver: the comparison driver above the core: runs one scenario under many plugins as
# child processes, tabulates, plots, checks baselines. "Run one case" (core) stays separate from
# "decide which cases run where" (here). The scenarios, data and plot script it uses live in
# experiments/.
file(GLOB WALLBENCH_DRIVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wallbench_driver STATIC ${WALLBENCH_DRIVER_SOURCES})
target_include_directories(wallbench_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wallbench_driver PUBLIC wallbench_core CLI11::CLI11)
# The source tree, where a build-tree binary finds the files an install puts under share/wallbench
# (driver/include/wallbench/driver/installed_files.hpp).
target_compile_definitions(wallbench_driver PRIVATE WALLBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(wallbench_driver PRIVATE -Wall -Wextra)
# check-plugin's bounds (the conformance suite's own file) beside the installed scenarios.
install(FILES ${PROJECT_SOURCE_DIR}/tests/conformance/bounds.json DESTINATION ${CMAKE_INSTALL_DATADIR}/wallbench/conformance)
