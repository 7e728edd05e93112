# wallbench_geometry: CGAL-backed wall geometry, "where is the wall". Above base only. CGAL headers
# are included only by the sources in src/, never by the public headers, so the core and the
# plugins compile without CGAL.
file(GLOB WALLBENCH_GEOMETRY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wallbench_geometry SHARED ${WALLBENCH_GEOMETRY_SOURCES})
add_library(wallbench::geometry ALIAS wallbench_geometry)
target_include_directories(wallbench_geometry PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallbench_geometry PUBLIC wallbench_base PRIVATE CGAL::CGAL)
set_target_properties(wallbench_geometry PROPERTIES EXPORT_NAME geometry)
install(TARGETS wallbench_geometry EXPORT wallbenchTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
