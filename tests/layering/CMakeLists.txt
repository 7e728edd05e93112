# The layers are enforced by the build (docs/architecture.md "Layers"): each target exposes only
# its own include folder, so a lower layer that includes a higher layer's header does not compile.
# Each probe is one file (probe.cpp) that includes one header, compiled against one layer's
# target, outside `all`; its ctest builds it. A "reaches" probe must fail on exactly the missing
# header; its "control" twin includes the layer's own header through the same mechanism and must
# build, so a failing probe fails because of the layering and not because the probe is broken.
function(wallbench_layering_probe name layer header expect)
  add_library(layering_${name} OBJECT EXCLUDE_FROM_ALL probe.cpp)
  target_link_libraries(layering_${name} PRIVATE ${layer})
  target_compile_definitions(layering_${name} PRIVATE WALLBENCH_PROBE_HEADER=\"${header}\")
  add_test(NAME layering.${name}
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target layering_${name})
  # One probe build at a time: parallel builds in one tree race on its make bookkeeping.
  set_tests_properties(layering.${name} PROPERTIES LABELS layering RESOURCE_LOCK wallbench_build_tree TIMEOUT 300)
  if(expect STREQUAL "unreachable")
    string(REPLACE "." "\\." header_regex "${header}")
    set_tests_properties(layering.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${header_regex}: No such file or directory")
  endif()
endfunction()

# A lower layer cannot include a higher one.
wallbench_layering_probe(base_reaches_geometry   wallbench_base     wallbench/geometry/container.hpp unreachable)
wallbench_layering_probe(geometry_reaches_sdk    wallbench_geometry wallbench/plugin_api.hpp         unreachable)
wallbench_layering_probe(geometry_reaches_core   wallbench_geometry wallbench/simulation.hpp         unreachable)
wallbench_layering_probe(plugin_reaches_core     wallbench_sdk      wallbench/simulation.hpp         unreachable)
wallbench_layering_probe(plugin_reaches_host     wallbench_sdk      wallbench/host/plugin_host.hpp   unreachable)
wallbench_layering_probe(core_reaches_driver     wallbench_core     wallbench/driver/compare.hpp     unreachable)
# Each layer reaches its own headers and those below it.
wallbench_layering_probe(base_control            wallbench_base     wallbench/parameters.hpp         builds)
wallbench_layering_probe(geometry_control        wallbench_geometry wallbench/geometry/container.hpp builds)
wallbench_layering_probe(plugin_control          wallbench_sdk      wallbench/plugin_export.hpp      builds)
wallbench_layering_probe(core_control            wallbench_core     wallbench/simulation.hpp         builds)
wallbench_layering_probe(driver_control          wallbench_driver   wallbench/driver/compare.hpp     builds)
