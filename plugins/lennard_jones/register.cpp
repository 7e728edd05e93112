// The library entry points of `lennard_jones` (lennard_jones.hpp). Registration lives apart from the
// implementation so that tests and fixtures link the implementation (the object library
// wallbench_plugin_lennard_jones_objects) without a second set of exports.
#include "wallbench/plugin_export.hpp"

#include "lennard_jones.hpp"

WALLBENCH_REGISTER_PLUGIN(wallbench::plugins::LennardJones)
