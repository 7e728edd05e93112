// The library entry points of `dynamic` (dynamic.hpp). Registration lives apart from the
// implementation so that tests and fixtures link the implementation (the object library
// wallbench_plugin_dynamic_objects) without a second set of exports.
#include "wallbench/plugin_export.hpp"

#include "dynamic.hpp"

WALLBENCH_REGISTER_PLUGIN(wallbench::plugins::DynamicBoundary)
