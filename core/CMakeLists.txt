# wallbench_core: the fixed SPH core above the SDK: simulation, scenario reader, plugin host,
# outputs, `run` of one case. Not part of the installed SDK (its headers are not installed): a
# plugin reaches the core only through the SDK's interfaces.
file(GLOB WALLBENCH_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(wallbench_core SHARED ${WALLBENCH_CORE_SOURCES})
add_library(wallbench::core ALIAS wallbench_core)
target_include_directories(wallbench_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(wallbench_core
  PUBLIC wallbench_sdk
  PRIVATE Boost::filesystem ${CMAKE_DL_LIBS})
# Build facts for run.json, on the one source that writes it: a new commit then recompiles that
# file only, not the whole core.
set_property(SOURCE src/run_manifest.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  WALLBENCH_GIT_SHA="${WALLBENCH_GIT_SHA}"
  WALLBENCH_VERSION="${PROJECT_VERSION}"
  WALLBENCH_CXX_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE}")
# -fno-math-errno: std::sqrt in the pair loops becomes one instruction (no errno branch), so they
# vectorise; nothing here reads errno.
target_compile_options(wallbench_core PRIVATE -Wall -Wextra -Wno-psabi -fno-math-errno)
install(TARGETS wallbench_core LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
