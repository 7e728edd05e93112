// The library entry points of `ferrari` (ferrari.hpp). Registration lives apart from the
// implementation so that tests and fixtures link the implementation (the object library
// wallbench_plugin_ferrari_objects) without a second set of exports.
#include "wallbench/plugin_export.hpp"

#include "ferrari.hpp"

WALLBENCH_REGISTER_PLUGIN(wallbench::plugins::Ferrari)
