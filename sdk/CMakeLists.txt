# wallbench_sdk: the plugin SDK, header only, and exactly the installed ABI surface
# (docs/architecture.md "Layers"): the plugin API and its ABI tag, the export macro, particles,
# physics, equation of state, kernels, the neighbour grid. A plugin links this (and, for the
# bundled helpers, wallbench::plugin_common) and nothing of the core: what it may include is what
# the host promises to keep stable.
add_library(wallbench_sdk INTERFACE)
add_library(wallbench::sdk ALIAS wallbench_sdk)
target_include_directories(wallbench_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The API hands plugins the wall geometry (wallbench/geometry/container.hpp); the plugins' pair
# loops use OpenMP; Eigen is the plugins' small dense linear algebra.
target_link_libraries(wallbench_sdk INTERFACE wallbench_base wallbench_geometry Eigen3::Eigen OpenMP::OpenMP_CXX)
set_target_properties(wallbench_sdk PROPERTIES EXPORT_NAME sdk)
install(TARGETS wallbench_sdk EXPORT wallbenchTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
add_subdirectory(templates)
