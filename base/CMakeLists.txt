# wallbench_base: the bottom layer, under everything (docs/architecture.md "Layers"): the error model
# (InputError(where, what, fix), UnsupportedContainer) and plugin parameters. It owns InputError's
# key function, so the exception's vtable has one home that outlives any plugin thrown from.
add_library(wallbench_base SHARED src/errors.cpp src/parameters.cpp)
add_library(wallbench::base ALIAS wallbench_base)
target_include_directories(wallbench_base PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(wallbench_base PUBLIC nlohmann_json::nlohmann_json Boost::headers)
target_compile_features(wallbench_base PUBLIC cxx_std_20)
target_compile_options(wallbench_base PRIVATE -Wall -Wextra)
set_target_properties(wallbench_base PROPERTIES EXPORT_NAME base)
install(TARGETS wallbench_base EXPORT wallbenchTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
