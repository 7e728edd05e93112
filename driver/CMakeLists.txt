# wallbench_driver: the comparison driver above the core: runs one scenario under many plugins as
# child processes, tabulates, plots, checks baselines. "Run one case" (core) stays separate from
# "decide which cases run where" (here). The scenarios and data it uses live in experiments/, the
# plot script it runs in plots/.
file(GLOB WALLBENCH_DRIVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wallbench_driver STATIC ${WALLBENCH_DRIVER_SOURCES})
target_include_directories(wallbench_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wallbench_driver PUBLIC wallbench_core CLI11::CLI11)
# The source tree, where a build-tree binary finds the files an install puts under share/wallbench
# (driver/include/wallbench/driver/installed_files.hpp).
target_compile_definitions(wallbench_driver PRIVATE WALLBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(wallbench_driver PRIVATE -Wall -Wextra)
# The plot script compare runs after its tables (driver/plots/plot_comparison.py).
install(PROGRAMS ${CMAKE_CURRENT_SOURCE_DIR}/plots/plot_comparison.py DESTINATION ${CMAKE_INSTALL_DATADIR}/wallbench/plots)
# check-plugin's bounds (the conformance suite's own file) beside the installed scenarios.
install(FILES ${PROJECT_SOURCE_DIR}/tests/conformance/bounds.json DESTINATION ${CMAKE_INSTALL_DATADIR}/wallbench/conformance)

# MPI (optional, on by default when found): `mpirun/srun wallbench compare ...` spreads the cases
# over the ranks (driver/src/mpi.cpp, docs/compare.md "Running on a cluster"). Without it the
# build and every command work as before; a compare started by an MPI launcher then says so.
option(WALLBENCH_MPI "Spread compare's cases over MPI ranks when started by mpirun/srun (needs MPI)" ON)
set(WALLBENCH_HAVE_MPI OFF CACHE INTERNAL "MPI found and used by the driver")
if(WALLBENCH_MPI)
  # The C API, called from C++ (the project enables no C compiler); not the deprecated C++ bindings.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    target_link_libraries(wallbench_driver PRIVATE MPI::MPI_CXX)
    target_compile_definitions(wallbench_driver PRIVATE WALLBENCH_HAVE_MPI=1)
    set(WALLBENCH_HAVE_MPI ON CACHE INTERNAL "MPI found and used by the driver")
    message(STATUS "wallbench: MPI found (${MPI_CXX_LIBRARIES}): compare can run under mpirun/srun")
  else()
    message(STATUS "wallbench: MPI not found: compare runs on one machine (apt-get install libopenmpi-dev openmpi-bin)")
  endif()
endif()
