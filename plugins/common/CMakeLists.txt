# Helpers several treatments share (wall markers, the run-away reflection, Monaghan's 2005
# profile): a header-only target, installed with the SDK so an out-of-tree copy of a bundled
# plugin builds from the package alone.
add_library(wallbench_plugin_common INTERFACE)
add_library(wallbench::plugin_common ALIAS wallbench_plugin_common)
target_include_directories(wallbench_plugin_common INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallbench_plugin_common INTERFACE wallbench_sdk)
set_target_properties(wallbench_plugin_common PROPERTIES EXPORT_NAME plugin_common)
install(TARGETS wallbench_plugin_common EXPORT wallbenchTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
