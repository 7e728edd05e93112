# wallbench_add_plugin(NAME <name> SOURCES <files...> [REGISTER <file>] [LIBRARIES <libs...>])
#
# Builds one boundary treatment as a shared library, libwallbench_<name>.so, that `wallbench`
# loads at run time through Boost.DLL. Used in tree (plugins/<name>/CMakeLists.txt) and out of
# tree after `find_package(wallbench)`.
#
# With REGISTER (the source holding WALLBENCH_REGISTER_PLUGIN, plugins/<name>/register.cpp), the
# SOURCES become an object library, wallbench_plugin_<name>_objects, that tests and fixtures link
# to reach the implementation without its entry points; the module is those objects plus the
# registration. Without REGISTER, SOURCES must contain the registration (a one-file plugin).
function(wallbench_add_plugin)
  cmake_parse_arguments(ARG "" "NAME;REGISTER" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_NAME OR NOT ARG_SOURCES)
    message(FATAL_ERROR "wallbench_add_plugin: NAME and SOURCES are required")
  endif()
  # A plugin links the SDK only (docs/architecture.md "Layers"), never the core.
  if(TARGET wallbench_sdk)  # in tree
    set(sdk wallbench_sdk wallbench_plugin_common)
  else()                     # after find_package(wallbench)
    set(sdk wallbench::sdk wallbench::plugin_common)
  endif()
  set(target wallbench_plugin_${ARG_NAME})
  if(ARG_REGISTER)
    set(objects ${target}_objects)
    add_library(${objects} OBJECT ${ARG_SOURCES})
    target_link_libraries(${objects} PUBLIC ${sdk} ${ARG_LIBRARIES})
    # Tests include "<name>/<name>.hpp": the folder above the plugin's is the include root.
    target_include_directories(${objects} INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
    set_target_properties(${objects} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
    set_property(GLOBAL APPEND PROPERTY WALLBENCH_PLUGIN_OBJECT_LIBRARIES ${objects})
    add_library(${target} MODULE ${ARG_REGISTER})
    target_link_libraries(${target} PRIVATE ${objects})
  else()
    add_library(${target} MODULE ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ${sdk} ${ARG_LIBRARIES})
  endif()
  set_target_properties(${target} PROPERTIES
    OUTPUT_NAME wallbench_${ARG_NAME}
    PREFIX "lib"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(DEFINED WALLBENCH_PLUGIN_OUTPUT_DIR)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${WALLBENCH_PLUGIN_OUTPUT_DIR})
    install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/wallbench/plugins)
  endif()
endfunction()
